// SPDX-License-Identifier: Apache-2.0
// Positions in script files and the text behind them, for diagnostics.
#pragma once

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

  /// Reads a whole file. Throws IoError if it cannot be read.
  static SourceText fromFile(const std::string& path);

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
