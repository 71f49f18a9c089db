#include "core/error.h"

#include <fmt/format.h>

namespace clay {
namespace {

// Tabs are kept in the excerpt and copied into the caret line, so the caret stays under
// the column on terminals whatever their tab width.
std::string caretLine(const std::string& lineText, int column) {
  std::string caret;
  for (int i = 1; i < column; ++i) {
    const auto idx = static_cast<size_t>(i - 1);
    caret += (idx < lineText.size() && lineText[idx] == '\t') ? '\t' : ' ';
  }
  caret += '^';
  return caret;
}

std::string formatDiagnostic(const SourceLocation& loc, const std::string& message,
                             const std::string& lineText) {
  std::string out = fmt::format("{}: {}", loc.str(), message);
  if (!lineText.empty()) {
    out += fmt::format("\n    {}\n    {}", lineText, caretLine(lineText, loc.column));
  }
  return out;
}

}  // namespace

ScriptError::ScriptError(SourceLocation location, std::string message,
                         const std::string& lineText)
    : Error(formatDiagnostic(location, message, lineText)),
      location_(std::move(location)),
      message_(std::move(message)) {}

}  // namespace clay
