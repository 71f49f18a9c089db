// Pieces shared by clay's subcommands: frame ranges on the command line and usage errors.
#pragma once

#include <array>
#include <string>

#include "core/error.h"
#include "core/frame_source.h"

namespace clay::cli {

/// A bad option value (--frames, -o, --grids, --voxel, ...): a command-line error, exit 2,
/// whatever layer noticed it.
class UsageError : public Error {
 public:
  using Error::Error;
};

/// Parses `--frames` text, "A-B" or "N", and checks it lies in `available`. Empty text
/// gives `available`. Throws Error with a message naming the option.
FrameRange parseFrames(const std::string& text, const FrameRange& available);

/// Parses a `--size` value "WxH" (pixels), each in [minimum, 8192]. Throws UsageError
/// naming `option` otherwise.
std::array<int, 2> parseImageSize(const std::string& text, const char* option, int minimum);

/// Creates the directories an output file will go in (nothing for a bare name); a failure
/// shows when the file itself is written.
void createParentDirectories(const std::string& path);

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
