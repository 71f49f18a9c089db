// SPDX-License-Identifier: Apache-2.0
// File names of a frame sequence: `out/dancer.####.vdb`, `dancer_#.vdb`, `dancer.%04d.vdb`,
// with the frame number right before the extension as Blender and Houdini expect.
#pragma once

#include <string>
#include <vector>

namespace clay::io {

class FramePattern {
 public:
  /// Parses `pattern`. `####` pads to as many digits as there are #, `#` does not pad, and
  /// printf's `%d` / `%0Nd` pad to N. Exactly one frame token, directly before the
  /// extension `.vdb`. A pattern without a token is accepted only if `singleFrame` (it is
  /// then the file name). Throws clay::Error with an example of a valid pattern otherwise.
  /// `extensions` are the file types allowed (".vdb" for bake, ".ply"/".obj" for meshes,
  /// ...); the token sits right before the one the pattern ends in.
  FramePattern(const std::string& pattern, bool singleFrame,
               const std::vector<std::string>& extensions = {".vdb"});
  /// Whether the pattern has a frame token (else it names one file).
  bool hasFrameToken() const { return hasToken_; }

  /// The file name of `frame` (negative frames get a leading '-', as Houdini writes them).
  std::string path(int frame) const;
  const std::string& pattern() const { return pattern_; }
  /// The frames whose files exist, ascending: a scan of the pattern's directory for names
  /// made of the pattern with digits (and an optional '-') in place of the token, padded as
  /// the pattern says. A pattern without a token gives {} (the caller knows its frame).
  std::vector<int> existingFrames() const;

 private:
  std::string pattern_;
  std::string prefix_, suffix_;
  int padding_ = 0;
  bool hasToken_ = false;
};

}  // namespace clay::io
