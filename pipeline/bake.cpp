// SPDX-License-Identifier: Apache-2.0
#include "pipeline/bake.h"

#include <chrono>
#include <filesystem>

#include "core/check.h"
#include "frames/frame_check.h"
#include "io/parent_directories.h"

namespace clay::pipeline {
BakeSummary bakeFrames(FrameInputs& inputs, const BakeOptions& options,
                       const std::function<void(const BakedFrame&)>& beforeFrame,
                       const std::function<void(const BakedFrame&)>& onFrame) {
  CLAY_CHECK(options.pattern != nullptr);
  const FrameRange range = inputs.frames();
  BakeSummary sum;
  for (int frame = range.first; frame <= range.last; ++frame) {
    BakedFrame baked;
    baked.step = frame - range.first + 1;
    baked.fileNumber = inputs.fileNumberOf(frame);
    baked.path = options.pattern->path(baked.fileNumber);
    if (options.skipExisting && std::filesystem::exists(baked.path)) {
      // A leftover of a crash or a full disk is no finished frame: only whole files count.
      if (frames::isWholeFrameFile(baked.path, options.grids, &baked.rebakeReason)) {
        baked.skipped = true;
        ++sum.skipped;
        onFrame(baked);
        continue;
      }
      beforeFrame(baked);
    }
    const auto t0 = std::chrono::steady_clock::now();
    InputFrame input = inputs.frame(frame);
    baked.stats = inputs.lastStats();
    sum.evaluations += baked.stats.evaluations;
    if (baked.stats.full) sum.fullEvaluations += baked.stats.evaluations;
    frames::Frame& out = input.grids;
    if (!options.writeField) out.field = nullptr;
    io::createParentDirectories(baked.path);
    sum.bytes += frames::writeFrame(baked.path, out, options.write);
    ++sum.written;
    baked.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    onFrame(baked);
  }
  return sum;
}

}  // namespace clay::pipeline
