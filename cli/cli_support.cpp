#include "cli/cli_support.h"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

namespace clay::cli {

FrameRange parseFrames(const std::string& text, const FrameRange& available) {
  if (text.empty()) return available;
  int a = 0, b = 0;
  char dash = 0, extra = 0;
  const int n = std::sscanf(text.c_str(), "%d%c%d%c", &a, &dash, &b, &extra);
  FrameRange r;
  if (n == 1) {
    r = {a, a};
  } else if (n == 3 && dash == '-') {
    r = {a, b};
  } else {
    throw Error(fmt::format("--frames '{}': expected A-B (e.g. 1-48) or one frame number", text));
  }
  if (r.last < r.first) throw Error(fmt::format("--frames {}: the range is backwards", text));
  if (!available.contains(r.first) || !available.contains(r.last)) {
    throw Error(fmt::format("--frames {}: the input has frames {} to {}", text, available.first,
                            available.last));
  }
  return r;
}

void createParentDirectories(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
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
