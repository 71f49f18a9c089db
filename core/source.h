// SPDX-License-Identifier: Apache-2.0
// Positions in script files and the text behind them, for diagnostics.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace clay {

/// A position in a source file: 1-based line and column (column counts bytes).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  /// "file:line:column".
  std::string str() const;
};

/// A script's text split into lines, so diagnostics can quote the offending line.
class SourceText {
 public:
  /// `name` is what diagnostics call the file (usually its path).
  SourceText(std::string name, std::string text);

  /// The largest modelling or animation script read (bytes): scripts are written by hand
  /// or by small generators; a bigger file is a mistake (a wrong file given) or an attack.
  static constexpr std::uint64_t kMaxScriptBytes = 16u << 20;

  /// Reads a whole file of at most `maxBytes`. Throws IoError if it cannot be read,
  /// RefusedError (before reading it) if it is larger.
  static SourceText fromFile(const std::string& path, std::uint64_t maxBytes = kMaxScriptBytes);

  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }
  /// The text of 1-based line `line` without its newline; empty if out of range.
  /// Control characters are shown as '?' so a diagnostic never writes them to a terminal.
  std::string lineText(int line) const;

 private:
  std::string name_;
  std::string text_;
  std::vector<size_t> lineStarts_;
};

}  // namespace clay
