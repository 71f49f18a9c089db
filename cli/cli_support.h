// Pieces shared by clay's subcommands: frame ranges on the command line and usage errors.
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

namespace clay::cli {

using anim::FrameRange;

/// A bad option value (--frames, -o, --grids, --voxel, ...): a command-line error, exit 2,
/// whatever layer noticed it.
class UsageError : public Error {
 public:
  using Error::Error;
};

/// A `--frames` value, parsed once: "A-B", "N", or nothing given.
class FrameSelection {
 public:
  /// Parses `text` ("" for none). Throws UsageError naming --frames for bad syntax or a
  /// backwards range.
  explicit FrameSelection(std::string text = "");
  bool given() const { return range_.has_value(); }
  /// The range given, or nullopt.
  const std::optional<FrameRange>& range() const { return range_; }
  /// The range given, checked to lie in `available`; `available` itself when none was
  /// given. Throws UsageError naming --frames and the available frames.
  FrameRange within(const FrameRange& available) const;

 private:
  std::string text_;
  std::optional<FrameRange> range_;
};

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

/// Creates the directories an output file will go in (nothing for a bare name); a failure
/// shows when the file itself is written.
void createParentDirectories(const std::string& path);

/// `text` safe to print to a terminal: control characters (C0, DEL and C1) and bytes that
/// are not UTF-8 become escapes (\n, \t, \xNN, \u0080); valid UTF-8 passes unchanged. For
/// names and metadata read from files, which may hold escape sequences.
std::string printable(std::string_view text);

/// Runs f, turning any clay::Error it throws into a UsageError.
template <class F>
auto asUsage(F&& f) {
  try {
    return f();
  } catch (const UsageError&) {
    throw;
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
}

}  // namespace clay::cli
