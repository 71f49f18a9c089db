// SPDX-License-Identifier: Apache-2.0
// A cursor over script tokens with the "expected X, found Y" helpers shared by Clay's
// script parsers. Every failure throws ScriptError at the offending token.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"
#include "core/model.h"
#include "core/script_lexer.h"
#include "core/source.h"

namespace clay {

class TokenStream {
 public:
  explicit TokenStream(const SourceText& source);

  const SourceText& source() const { return source_; }
  /// The token k ahead (the EndOfFile token once past the end).
  const Token& peek(size_t k = 0) const;
  Token take();
  bool atEnd() const { return peek().kind == TokenKind::EndOfFile; }
  /// True if the next token is the word `word` (case-sensitive).
  bool atWord(std::string_view word) const;
  /// Consumes the next token if it is the word `word`.
  bool acceptWord(std::string_view word);

  /// Throws ScriptError at `location` with the line excerpt.
  [[noreturn]] void fail(const SourceLocation& location, const std::string& message) const;
  /// Throws at `token`; an Invalid token reports its own problem instead of `message`.
  [[noreturn]] void fail(const Token& token, const std::string& message) const;

  /// Consumes the word `word` or fails with "expected `word` <context>, found ...".
  Token expectWord(std::string_view word, std::string_view context);
  /// Consumes a number; `what` names it in the error ("the radius of influence").
  double expectNumber(std::string_view what, SourceLocation* where = nullptr);
  /// Words that start statements and so cannot be names (`end`, `component`, ...).
  void setReservedWords(std::vector<std::string> words) { reserved_ = std::move(words); }
  bool isReserved(const Token& t) const;
  /// Consumes a name: a word that is not reserved. `what` names it in the error
  /// ("a component name").
  NameRef expectName(std::string_view what);
  /// Consumes `(x, y, z)`; `what` names it in the error ("the point's position") and
  /// `axes` the three coordinates ("xyz", or "rgb" for colours).
  Vec3 expectVector(std::string_view what, SourceLocation* where = nullptr,
                    std::string_view axes = "xyz");

 private:
  void expectPunct(TokenKind kind, std::string_view what, std::string_view context);

  const SourceText& source_;
  std::vector<std::string> reserved_;
  std::vector<Token> tokens_;
  size_t pos_ = 0;
};

}  // namespace clay
