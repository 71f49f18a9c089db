#include "cli/cli_support.h"

#include <fmt/format.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>

namespace clay::cli {

FrameSelection::FrameSelection(std::string text) : text_(std::move(text)) {
  if (text_.empty()) return;
  int a = 0, b = 0;
  char dash = 0, extra = 0;
  const int n = std::sscanf(text_.c_str(), "%d%c%d%c", &a, &dash, &b, &extra);
  FrameRange r;
  if (n == 1) {
    r = {a, a};
  } else if (n == 3 && dash == '-') {
    r = {a, b};
  } else {
    throw UsageError(
        fmt::format("--frames '{}': expected A-B (e.g. 1-48) or one frame number", text_));
  }
  if (r.last < r.first) throw UsageError(fmt::format("--frames {}: the range is backwards", text_));
  range_ = r;
}

FrameRange FrameSelection::within(const FrameRange& available) const {
  if (!range_) return available;
  if (!available.contains(range_->first) || !available.contains(range_->last)) {
    throw UsageError(fmt::format("--frames {}: the input has frames {} to {}", text_,
                                 available.first, available.last));
  }
  return *range_;
}

void addThreadsOption(CLI::App* cmd, int& threads) {
  cmd->add_option("--threads", threads,
                  "Use at most N worker threads (default 0: every core; for shared farm nodes)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
}

ThreadLimit::ThreadLimit(int threads) {
  if (threads < 0) throw UsageError(fmt::format("--threads {}: expected 0 or more", threads));
  if (threads > 0) {
    control_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                     static_cast<size_t>(threads));
  }
}

ThreadLimit::~ThreadLimit() = default;

void createParentDirectories(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
}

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

std::array<int, 2> parseImageSize(const std::string& text, const char* option, int minimum) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
      w < minimum || h < minimum || w > 8192 || h > 8192) {
    throw UsageError(fmt::format("{} '{}': expected WxH with each from {} to 8192 pixels", option,
                                 text, minimum));
  }
  return {w, h};
}

}  // namespace clay::cli
