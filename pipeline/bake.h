// SPDX-License-Identifier: Apache-2.0
// The bake's frame loop: every frame of the input sampled (incrementally where primitives
// moved) and written whole as a .vdb file, or left alone when --skip-existing finds it
// whole. `clay bake` and the Python module run it; the command line only reports it.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "frames/frame_writer.h"
#include "io/frame_pattern.h"
#include "pipeline/frame_inputs.h"

namespace clay::pipeline {

struct BakeOptions {
  /// The output's file names, by file number.
  const io::FramePattern* pattern = nullptr;
  /// The grids each file must hold for --skip-existing to leave it (gridNames()).
  std::vector<std::string> grids;
  bool skipExisting = false;
  bool writeField = false;  ///< Keep the raw `field` grid (--grids field or all).
  frames::WriteOptions write;
};

/// What happened to one frame of the loop.
struct BakedFrame {
  int step = 0;        ///< 1 for the first frame of the range.
  int fileNumber = 0;  ///< pipeline/frame_numbering.h
  std::string path;
  bool skipped = false;      ///< A whole file was there (--skip-existing).
  std::string rebakeReason;  ///< Why an existing file was baked again ("" if none was there).
  double seconds = 0.0;      ///< Sampling, then writing beside the next frame's (0 when skipped).
  vdb::SampleStats stats;    ///< What sampling did (zero when skipped).
};

/// The loop's totals.
struct BakeSummary {
  int written = 0, skipped = 0;
  std::uintmax_t bytes = 0;
  std::uint64_t evaluations = 0;      ///< Field contributions computed.
  std::uint64_t fullEvaluations = 0;  ///< Of them, in full samples.
};

/// Bakes every frame of `inputs.frames()` in order to `options.pattern`, creating its
/// directories. `beforeFrame` is told of an existing file that is baked again (before the
/// work), `onFrame` of each frame once it is done or skipped, in order. Frame N is written
/// while frame N+1 is sampled (frames/frame_write_queue.h: two frames in memory). Throws what
/// FrameInputs and writeFrame throw; the files written before stay whole. Precondition:
/// options.pattern is set.
BakeSummary bakeFrames(FrameInputs& inputs, const BakeOptions& options,
                       const std::function<void(const BakedFrame&)>& beforeFrame,
                       const std::function<void(const BakedFrame&)>& onFrame);

}  // namespace clay::pipeline
