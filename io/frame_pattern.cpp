// SPDX-License-Identifier: Apache-2.0
#include "io/frame_pattern.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <regex>

#include "core/error.h"

namespace clay::io {
namespace {

std::string example(const std::string& ext) {
  return fmt::format("e.g. 'out/dancer.####{0}' or 'dancer.%04d{0}'", ext);
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

FramePattern::FramePattern(const std::string& pattern, bool singleFrame,
                           const std::vector<std::string>& extensions)
    : pattern_(pattern) {
  std::string ext;
  for (const std::string& e : extensions) {
    if (endsWith(pattern, e)) ext = e;
  }
  if (ext.empty()) {
    std::string list;
    for (size_t i = 0; i < extensions.size(); ++i) {
      list += (i == 0 ? "" : i + 1 == extensions.size() ? " or " : ", ") + extensions[i];
    }
    throw Error(fmt::format("output '{}' must end in {} ({})", pattern, list,
                            example(extensions.empty() ? ".vdb" : extensions.front())));
  }
  const std::string hint = example(ext);
  // Every frame token, wherever it is: there must be exactly one, before the extension.
  static const std::regex token(R"(#+|%0?([0-9]*)d)");
  const std::string stem = pattern.substr(0, pattern.size() - ext.size());
  const auto begin = std::sregex_iterator(stem.begin(), stem.end(), token);
  const auto count = std::distance(begin, std::sregex_iterator());
  const auto slash = stem.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : stem.substr(0, slash + 1);
  if (count == 0) {
    if (!singleFrame) {
      throw Error(fmt::format("output '{}' has no frame number; put #### (or %04d) before {}, {}",
                              pattern, ext, hint));
    }
    prefix_ = stem;
    suffix_ = ext;
    return;
  }
  if (count > 1) {
    throw Error(fmt::format("output '{}' has {} frame numbers; use one, {}", pattern, count, hint));
  }
  const std::smatch m = *begin;
  if (static_cast<size_t>(m.position(0) + m.length(0)) != stem.size() ||
      static_cast<size_t>(m.position(0)) < dir.size()) {
    throw Error(fmt::format(
        "output '{}': the frame number must sit right before {}, as Blender and Houdini "
        "expect ({})",
        pattern, ext, hint));
  }
  hasToken_ = true;
  prefix_ = stem.substr(0, static_cast<size_t>(m.position(0)));
  suffix_ = ext;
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

std::vector<int> FramePattern::existingFrames() const {
  std::vector<int> frames;
  if (!hasToken_) return frames;
  const std::filesystem::path stem(prefix_);
  const std::filesystem::path dir = stem.has_parent_path() ? stem.parent_path() : ".";
  const std::string head = stem.filename().string();
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= head.size() + suffix_.size() || name.compare(0, head.size(), head) != 0 ||
        name.compare(name.size() - suffix_.size(), suffix_.size(), suffix_) != 0) {
      continue;
    }
    const std::string digits = name.substr(head.size(), name.size() - head.size() - suffix_.size());
    static const std::regex number(R"(-?[0-9]{1,9})");
    if (!std::regex_match(digits, number)) continue;
    const int frame = std::atoi(digits.c_str());
    if (std::filesystem::path(path(frame)).filename().string() == name) frames.push_back(frame);
  }
  std::sort(frames.begin(), frames.end());
  return frames;
}

}  // namespace clay::io
