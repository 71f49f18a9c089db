// SPDX-License-Identifier: Apache-2.0
#include "core/source.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace clay {

std::string SourceLocation::str() const {
  return fmt::format("{}:{}:{}", file, line, column);
}

SourceText::SourceText(std::string name, std::string text)
    : name_(std::move(name)), text_(std::move(text)) {
  lineStarts_.push_back(0);
  for (size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\n') lineStarts_.push_back(i + 1);
  }
}

SourceText SourceText::fromFile(const std::string& path, std::uint64_t maxBytes) {
  // A directory opens as a stream of no bytes: say what it is rather than parse nothing.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw IoError(fmt::format("{}: cannot open file for reading: it is a directory", path));
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > maxBytes) {
    throw RefusedError(fmt::format("{}: {} bytes, more than the {} a script may have (is it "
                                   "the right file?)",
                                   path, size, maxBytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw IoError(fmt::format("{}: cannot open file for reading: {}", path, std::strerror(errno)));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw IoError(fmt::format("{}: read error", path));
  return SourceText(path, buffer.str());
}

namespace {

// Length of the valid UTF-8 sequence starting at s[i], or 0 if the bytes there are not one.
size_t utf8Length(const std::string& s, size_t i) {
  const auto b = static_cast<unsigned char>(s[i]);
  size_t n = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xe ? 3 : (b >> 3) == 0x1e ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return 0;
  }
  return n;
}

}  // namespace

std::string SourceText::lineText(int line) const {
  if (line < 1 || static_cast<size_t>(line) > lineStarts_.size()) return {};
  const size_t begin = lineStarts_[static_cast<size_t>(line - 1)];
  size_t end = text_.find('\n', begin);
  if (end == std::string::npos) end = text_.size();
  std::string raw = text_.substr(begin, end - begin);
  if (!raw.empty() && raw.back() == '\r') raw.pop_back();
  // Keep the byte count (columns count bytes) but never send control characters or
  // broken UTF-8 to a terminal.
  std::string out = raw;
  for (size_t i = 0; i < raw.size();) {
    const auto u = static_cast<unsigned char>(raw[i]);
    const size_t n = utf8Length(raw, i);
    if (n == 0 || (u < 0x20 && raw[i] != '\t') || u == 0x7f) {
      out[i] = '?';
      ++i;
    } else {
      i += n;
    }
  }
  return out;
}

}  // namespace clay
