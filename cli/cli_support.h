// SPDX-License-Identifier: Apache-2.0
// Pieces shared by clay's subcommands: image sizes, threads, output directories.
#pragma once

#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/error.h"
#include "anim/frame_source.h"
#include "core/printable.h"
#include "io/parent_directories.h"
#include "pipeline/frame_selection.h"

namespace clay::cli {

using anim::FrameRange;
using pipeline::FrameSelection;
using io::createParentDirectories;

/// Parses a `--size` value "WxH" (pixels), each in [minimum, 8192]. Throws UsageError
/// naming `option` otherwise.
std::array<int, 2> parseImageSize(const std::string& text, const char* option, int minimum);

/// Registers --threads N: the most worker threads a command uses (0: all cores).
void addThreadsOption(CLI::App* cmd, int& threads);

/// Caps TBB's worker threads at `threads` while it lives (0: no cap). Throws UsageError
/// for a negative count.
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  std::unique_ptr<tbb::global_control> control_;
};

}  // namespace clay::cli
