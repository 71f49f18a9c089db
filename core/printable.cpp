// SPDX-License-Identifier: Apache-2.0
#include "core/printable.h"

#include <fmt/format.h>

#include <cstdint>

namespace clay {

namespace {

// The length of the UTF-8 sequence starting at `p` (of `n` bytes left), 0 if it is not a
// valid one (overlong forms, surrogates and code points beyond U+10FFFF included).
int utf8Length(const unsigned char* p, std::size_t n, std::uint32_t* codePoint) {
  const unsigned char c = p[0];
  int len = 0;
  std::uint32_t cp = 0, min = 0;
  if (c < 0x80) return *codePoint = c, 1;
  if ((c & 0xE0) == 0xC0) len = 2, cp = c & 0x1Fu, min = 0x80;
  else if ((c & 0xF0) == 0xE0) len = 3, cp = c & 0x0Fu, min = 0x800;
  else if ((c & 0xF8) == 0xF0) len = 4, cp = c & 0x07u, min = 0x10000;
  else return 0;
  if (n < std::size_t(len)) return 0;
  for (int i = 1; i < len; ++i) {
    if ((p[i] & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (p[i] & 0x3Fu);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  *codePoint = cp;
  return len;
}

}  // namespace

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  const auto* p = reinterpret_cast<const unsigned char*>(text.data());
  std::size_t i = 0;
  while (i < text.size()) {
    std::uint32_t cp = 0;
    const int len = utf8Length(p + i, text.size() - i, &cp);
    if (len == 0) {
      out += fmt::format("\\x{:02x}", p[i]);
      ++i;
      continue;
    }
    if (cp == '\n') {
      out += "\\n";
    } else if (cp == '\t') {
      out += "\\t";
    } else if (cp == '\r') {
      out += "\\r";
    } else if (cp < 0x20 || cp == 0x7F) {
      out += fmt::format("\\x{:02x}", cp);
    } else if (cp >= 0x80 && cp < 0xA0) {
      out += fmt::format("\\u{:04x}", cp);
    } else {
      out.append(text.substr(i, std::size_t(len)));
    }
    i += std::size_t(len);
  }
  return out;
}

}  // namespace clay
