#include "cli/cli_support.h"

#include <fmt/format.h>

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
