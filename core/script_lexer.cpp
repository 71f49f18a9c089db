// SPDX-License-Identifier: Apache-2.0
#include "core/script_lexer.h"

#include "core/suggest.h"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>

namespace clay {
namespace {

bool isWordStart(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}

bool isWordChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '/' ||
         c == '#' || c == '.';
}

bool isDigit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

std::string printable(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x21 && u < 0x7f) return fmt::format("'{}'", c);
  return fmt::format("byte 0x{:02x}", u);
}

// Words and numbers a script may have (about 200 bytes of memory each).
constexpr std::size_t kMaxTokens = 4'000'000;

class Lexer {
 public:
  explicit Lexer(const SourceText& source) : src_(source), text_(source.text()) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    while (true) {
      skipSpaceAndComments();
      if (pos_ >= text_.size()) break;
      out.push_back(next());
      // The parser stops at the first bad token: lexing on past it only costs memory (16 MB
      // of NULs made 16 million tokens, 3.7 GB, for an error at 1:1).
      if (out.back().kind == TokenKind::Invalid) break;
      if (out.size() >= kMaxTokens) {
        Token t;
        t.kind = TokenKind::Invalid;
        t.text = fmt::format("more than {} words and numbers in one script", kMaxTokens);
        t.location = out.back().location;
        out.back() = t;
        break;
      }
    }
    Token eof;
    eof.kind = TokenKind::EndOfFile;
    eof.location = out.empty() ? location() : endOf(out.back());
    out.push_back(eof);
    return out;
  }

 private:
  SourceLocation location() const { return {src_.name(), line_, column_}; }

  SourceLocation endOf(const Token& t) const {
    SourceLocation loc = t.location;
    loc.column += static_cast<int>(t.text.size());
    return loc;
  }

  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }

  void skipSpaceAndComments() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') advance();
      } else if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v') {
        advance();
      } else {
        break;
      }
    }
  }

  Token next() {
    Token t;
    t.location = location();
    const size_t start = pos_;
    const char c = text_[pos_];
    if (c == '(' || c == ')' || c == ',') {
      t.kind = c == '(' ? TokenKind::LParen : c == ')' ? TokenKind::RParen : TokenKind::Comma;
      t.text = std::string(1, c);
      advance();
      return t;
    }
    if (isWordStart(c)) {
      while (pos_ < text_.size() && isWordChar(text_[pos_])) advance();
      t.kind = TokenKind::Word;
      t.text = text_.substr(start, pos_ - start);
      return t;
    }
    if (isDigit(c) || c == '-' || c == '+' || c == '.') return number(t);
    t.kind = TokenKind::Invalid;
    // A non-ASCII letter is shown whole, so the message reads 'é', not two bytes.
    const auto u = static_cast<unsigned char>(c);
    size_t n = u >= 0xc2 && u <= 0xdf   ? 2
               : u >= 0xe0 && u <= 0xef ? 3
               : u >= 0xf0 && u <= 0xf4 ? 4
                                        : 1;
    for (size_t k = 1; k < n; ++k) {
      if (pos_ + k >= text_.size() || (static_cast<unsigned char>(text_[pos_ + k]) >> 6) != 2)
        n = 1;
    }
    if (n > 1) {
      t.text = fmt::format("unexpected character '{}': names use ASCII letters, digits and _ - .",
                           text_.substr(pos_, n));
    } else {
      t.text = fmt::format("unexpected character {}", printable(c));
    }
    for (size_t k = 0; k < n; ++k) advance();
    return t;
  }

  // [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?
  Token number(Token& t) {
    const size_t start = pos_;
    auto digits = [&] {
      size_t n = 0;
      while (pos_ < text_.size() && isDigit(text_[pos_])) {
        advance();
        ++n;
      }
      return n;
    };
    if (text_[pos_] == '-' || text_[pos_] == '+') advance();
    size_t mantissa = digits();
    if (pos_ < text_.size() && text_[pos_] == '.') {
      advance();
      mantissa += digits();
    }
    bool ok = mantissa > 0;
    if (ok && pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      const size_t save = pos_;
      const int saveCol = column_;
      advance();
      if (pos_ < text_.size() && (text_[pos_] == '-' || text_[pos_] == '+')) advance();
      if (digits() == 0) {
        pos_ = save;
        column_ = saveCol;
      }
    }
    // A number running into letters ("5x", "1.2.3") is one malformed token, not two.
    while (pos_ < text_.size() && isWordChar(text_[pos_])) {
      ok = false;
      advance();
    }
    t.text = text_.substr(start, pos_ - start);
    if (!ok) {
      t.kind = TokenKind::Invalid;
      t.text = fmt::format("malformed number '{}'", abbreviate(t.text));
      return t;
    }
    const char* first = t.text.data();
    if (*first == '+') ++first;
    double value = 0.0;
    auto [ptr, ec] = std::from_chars(first, t.text.data() + t.text.size(), value);
    if (ec == std::errc::result_out_of_range || !std::isfinite(value)) {
      t.kind = TokenKind::Invalid;
      t.text = fmt::format("number '{}' is out of range", abbreviate(t.text));
      return t;
    }
    if (ec != std::errc() || ptr != t.text.data() + t.text.size()) {
      t.kind = TokenKind::Invalid;
      t.text = fmt::format("malformed number '{}'", abbreviate(t.text));
      return t;
    }
    t.kind = TokenKind::Number;
    t.number = value;
    return t;
  }

  const SourceText& src_;
  const std::string& text_;
  size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace

std::string describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::Word:
      return fmt::format("'{}'", abbreviate(token.text));
    case TokenKind::Number:
      return fmt::format("number {}", abbreviate(token.text));
    case TokenKind::LParen:
      return "'('";
    case TokenKind::RParen:
      return "')'";
    case TokenKind::Comma:
      return "','";
    case TokenKind::EndOfFile:
      return "end of file";
    case TokenKind::Invalid:
      return token.text;
  }
  return token.text;
}

std::vector<Token> tokenize(const SourceText& source) {
  return Lexer(source).run();
}

}  // namespace clay
