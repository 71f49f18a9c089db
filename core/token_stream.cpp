// SPDX-License-Identifier: Apache-2.0
#include "core/token_stream.h"

#include <fmt/format.h>

#include "core/error.h"

namespace clay {

TokenStream::TokenStream(const SourceText& source) : source_(source), tokens_(tokenize(source)) {}

const Token& TokenStream::peek(size_t k) const {
  const size_t i = pos_ + k;
  return i < tokens_.size() ? tokens_[i] : tokens_.back();
}

Token TokenStream::take() {
  Token t = peek();
  if (pos_ + 1 < tokens_.size()) ++pos_;
  return t;
}

bool TokenStream::atWord(std::string_view word) const {
  return peek().kind == TokenKind::Word && peek().text == word;
}

bool TokenStream::acceptWord(std::string_view word) {
  if (!atWord(word)) return false;
  take();
  return true;
}

void TokenStream::fail(const SourceLocation& location, const std::string& message) const {
  throw ScriptError(location, message, source_.lineText(location.line));
}

void TokenStream::fail(const Token& token, const std::string& message) const {
  fail(token.location, token.kind == TokenKind::Invalid ? token.text : message);
}

Token TokenStream::expectWord(std::string_view word, std::string_view context) {
  if (!atWord(word)) {
    fail(peek(), fmt::format("expected `{}` {}, found {}", word, context, describe(peek())));
  }
  return take();
}

double TokenStream::expectNumber(std::string_view what, SourceLocation* where) {
  if (peek().kind != TokenKind::Number) {
    fail(peek(), fmt::format("expected {} (a number), found {}", what, describe(peek())));
  }
  if (where) *where = peek().location;
  return take().number;
}

bool TokenStream::isReserved(const Token& t) const {
  if (t.kind != TokenKind::Word) return false;
  for (const auto& r : reserved_) {
    if (r == t.text) return true;
  }
  return false;
}

NameRef TokenStream::expectName(std::string_view what) {
  if (peek().kind != TokenKind::Word) {
    fail(peek(), fmt::format("expected {}, found {}", what, describe(peek())));
  }
  if (isReserved(peek())) {
    fail(peek(), fmt::format("expected {}, found the keyword `{}`", what, peek().text));
  }
  Token t = take();
  return {t.text, t.location};
}

void TokenStream::expectPunct(TokenKind kind, std::string_view what, std::string_view context) {
  if (peek().kind != kind) {
    fail(peek(), fmt::format("expected {} {}, found {}", what, context, describe(peek())));
  }
  take();
}

Vec3 TokenStream::expectVector(std::string_view what, SourceLocation* where,
                               std::string_view axes) {
  if (where) *where = peek().location;
  const std::string shape = fmt::format("({},{},{})", axes[0], axes[1], axes[2]);
  const std::string context = fmt::format("in {} {}", what, shape);
  if (peek().kind != TokenKind::LParen) {
    fail(peek(), fmt::format("expected {} as {}, found {}", what, shape, describe(peek())));
  }
  take();
  Vec3 v;
  for (size_t i = 0; i < 3; ++i) {
    if (peek().kind != TokenKind::Number) {
      fail(peek(), fmt::format("expected {} {}, found {}",
                               axes == "xyz" ? fmt::format("the {} coordinate", axes[i])
                                             : fmt::format("the {} value", axes[i]),
                               context, describe(peek())));
    }
    v[static_cast<Eigen::Index>(i)] = take().number;
    if (i < 2) expectPunct(TokenKind::Comma, "','", context);
  }
  expectPunct(TokenKind::RParen, "')'", context);
  return v;
}

}  // namespace clay
