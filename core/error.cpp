// SPDX-License-Identifier: Apache-2.0
#include "core/error.h"

#include <fmt/format.h>

#include <algorithm>

namespace clay {
namespace {

bool isContinuationByte(char c) {
  return (static_cast<unsigned char>(c) >> 6) == 0x2;
}

// The caret goes under byte `column` (1-based) of `text`: tabs are copied so it lines up
// whatever the terminal's tab width, and UTF-8 continuation bytes take no column.
std::string caretLine(const std::string& text, size_t column) {
  std::string caret;
  for (size_t i = 0; i + 1 < column && i < text.size(); ++i) {
    if (text[i] == '\t') {
      caret += '\t';
    } else if (!isContinuationByte(text[i])) {
      caret += ' ';
    }
  }
  caret += '^';
  return caret;
}

// A window of at most ~120 bytes of `line` around `column`, so a megabyte line does not
// fill the terminal; `column` is updated to the window.
std::string excerpt(const std::string& line, size_t& column) {
  constexpr size_t kMax = 120, kBefore = 60;
  if (line.size() <= kMax) return line;
  const size_t at = std::min(column > 0 ? column - 1 : 0, line.size());
  size_t start = at > kBefore ? at - kBefore : 0;
  while (start > 0 && isContinuationByte(line[start])) --start;
  size_t end = std::min(line.size(), start + kMax);
  while (end < line.size() && isContinuationByte(line[end])) ++end;
  const std::string prefix = start > 0 ? "..." : "";
  column = column - start + prefix.size();
  return prefix + line.substr(start, end - start) + (end < line.size() ? "..." : "");
}

std::string formatDiagnostic(const SourceLocation& loc, const std::string& message,
                             const std::string& lineText) {
  std::string out = fmt::format("{}: {}", loc.str(), message);
  if (!lineText.empty()) {
    size_t column = static_cast<size_t>(std::max(loc.column, 1));
    const std::string shown = excerpt(lineText, column);
    out += fmt::format("\n    {}\n    {}", shown, caretLine(shown, column));
  }
  return out;
}

}  // namespace

ScriptError::ScriptError(SourceLocation location, std::string message, const std::string& lineText)
    : Error(formatDiagnostic(location, message, lineText)),
      location_(std::move(location)),
      message_(std::move(message)) {}

}  // namespace clay
