// SPDX-License-Identifier: Apache-2.0
// Tokens of Clay's script languages (the thesis's modelling language and the animation
// language of anim/): words, numbers, parentheses and commas. Newlines are not significant;
// `#` at the start of a word begins a comment to the end of the line (so instance names
// such as `groin#2` stay one word).
#pragma once

#include <string>
#include <vector>

#include "core/source.h"

namespace clay {

enum class TokenKind { Word, Number, LParen, RParen, Comma, EndOfFile, Invalid };

struct Token {
  TokenKind kind = TokenKind::EndOfFile;
  std::string text;     ///< The characters as written (for Invalid: what went wrong).
  double number = 0.0;  ///< For Number tokens.
  SourceLocation location;
};

/// How a token reads in a diagnostic: "word 'foo'", "number 3", "'('", "end of file".
std::string describe(const Token& token);

/// Splits a script into tokens, ending with one EndOfFile token located just after the
/// last real token. Never throws: malformed input yields an Invalid token that the parser
/// reports where it stands, and lexing stops there (as it does past 4 million tokens).
std::vector<Token> tokenize(const SourceText& source);

}  // namespace clay
