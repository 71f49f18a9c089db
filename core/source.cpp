#include "core/source.h"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "core/error.h"

namespace clay {

std::string SourceLocation::str() const { return fmt::format("{}:{}:{}", file, line, column); }

SourceText::SourceText(std::string name, std::string text)
    : name_(std::move(name)), text_(std::move(text)) {
  lineStarts_.push_back(0);
  for (size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\n') lineStarts_.push_back(i + 1);
  }
}

SourceText SourceText::fromFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("{}: cannot open file for reading", path));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw IoError(fmt::format("{}: read error", path));
  return SourceText(path, buffer.str());
}

std::string SourceText::lineText(int line) const {
  if (line < 1 || static_cast<size_t>(line) > lineStarts_.size()) return {};
  const size_t begin = lineStarts_[static_cast<size_t>(line - 1)];
  size_t end = text_.find('\n', begin);
  if (end == std::string::npos) end = text_.size();
  std::string out = text_.substr(begin, end - begin);
  if (!out.empty() && out.back() == '\r') out.pop_back();
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\t') || u == 0x7f) c = '?';
  }
  return out;
}

}  // namespace clay
