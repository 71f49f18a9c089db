#include "vdb/frame_pattern.h"

#include <fmt/format.h>

#include <cstdlib>
#include <regex>

#include "core/error.h"

namespace clay::vdb {
namespace {

constexpr const char* kExample = "e.g. 'out/dancer.####.vdb' or 'dancer.%04d.vdb'";

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

FramePattern::FramePattern(const std::string& pattern, bool singleFrame) : pattern_(pattern) {
  if (!endsWith(pattern, ".vdb")) {
    throw Error(fmt::format("output '{}' must end in .vdb ({})", pattern, kExample));
  }
  // Every frame token, wherever it is: there must be exactly one, before ".vdb".
  static const std::regex token(R"(#+|%0?([0-9]*)d)");
  const std::string stem = pattern.substr(0, pattern.size() - 4);
  const auto begin = std::sregex_iterator(stem.begin(), stem.end(), token);
  const auto count = std::distance(begin, std::sregex_iterator());
  const auto slash = stem.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : stem.substr(0, slash + 1);
  if (count == 0) {
    if (!singleFrame) {
      throw Error(fmt::format("output '{}' has no frame number; put #### (or %04d) before .vdb, {}",
                              pattern, kExample));
    }
    prefix_ = stem;
    suffix_ = ".vdb";
    return;
  }
  if (count > 1) {
    throw Error(
        fmt::format("output '{}' has {} frame numbers; use one, {}", pattern, count, kExample));
  }
  const std::smatch m = *begin;
  if (static_cast<size_t>(m.position(0) + m.length(0)) != stem.size() ||
      static_cast<size_t>(m.position(0)) < dir.size()) {
    throw Error(fmt::format(
        "output '{}': the frame number must sit right before .vdb, as Blender and Houdini "
        "expect ({})",
        pattern, kExample));
  }
  hasToken_ = true;
  prefix_ = stem.substr(0, static_cast<size_t>(m.position(0)));
  suffix_ = ".vdb";
  const std::string t = m.str(0);
  if (t[0] == '#') {
    padding_ = t.size() == 1 ? 0 : static_cast<int>(t.size());
  } else {
    padding_ = m[1].length() ? std::atoi(m.str(1).c_str()) : 0;
    if (padding_ > 12) throw Error(fmt::format("output '{}': padding over 12 digits", pattern));
  }
}

std::string FramePattern::path(int frame) const {
  if (!hasToken_) return prefix_ + suffix_;
  const std::string digits = fmt::format("{:0{}}", std::abs(static_cast<long>(frame)), padding_);
  return prefix_ + (frame < 0 ? "-" : "") + digits + suffix_;
}

}  // namespace clay::vdb
