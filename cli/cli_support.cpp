// SPDX-License-Identifier: Apache-2.0
#include "cli/cli_support.h"

#include <fmt/format.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>

namespace clay::cli {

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
