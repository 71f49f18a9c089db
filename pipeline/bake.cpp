// SPDX-License-Identifier: Apache-2.0
#include "pipeline/bake.h"

#include <chrono>
#include <filesystem>

#include "core/check.h"
#include "frames/frame_check.h"
#include "frames/frame_write_queue.h"
#include "io/parent_directories.h"

namespace clay::pipeline {

BakeSummary bakeFrames(FrameInputs& inputs, const BakeOptions& options,
                       const std::function<void(const BakedFrame&)>& beforeFrame,
                       const std::function<void(const BakedFrame&)>& onFrame) {
  using Clock = std::chrono::steady_clock;
  CLAY_CHECK(options.pattern != nullptr);
  const FrameRange range = inputs.frames();
  BakeSummary sum;
  frames::FrameWriteQueue queue;  // frame N is written while frame N+1 is sampled
  for (int frame = range.first; frame <= range.last; ++frame) {
    BakedFrame baked;
    baked.step = frame - range.first + 1;
    baked.fileNumber = inputs.fileNumberOf(frame);
    baked.path = options.pattern->path(baked.fileNumber);
    if (options.skipExisting && std::filesystem::exists(baked.path)) {
      // A leftover of a crash or a full disk is no finished frame: only whole files count.
      if (frames::isWholeFrameFile(baked.path, options.grids, &baked.rebakeReason)) {
        queue.drain();
        baked.skipped = true;
        ++sum.skipped;
        onFrame(baked);
        continue;
      }
      beforeFrame(baked);
    }
    const auto t0 = Clock::now();
    frames::Frame out;
    try {
      out = inputs.frame(frame).grids;
    } catch (...) {
      queue.drain();  // the frame before is whole, or its error is the first one
      throw;
    }
    baked.stats = inputs.lastStats();
    sum.evaluations += baked.stats.evaluations;
    if (baked.stats.full) sum.fullEvaluations += baked.stats.evaluations;
    if (!options.writeField) out.field = nullptr;
    io::createParentDirectories(baked.path);
    const std::string path = baked.path;
    queue.push(
        path, std::move(out), options.write,
        [&sum, &onFrame, t0, baked = std::move(baked)](const frames::WrittenFrame& w) mutable {
          sum.bytes += w.bytes;
          ++sum.written;
          baked.seconds = std::chrono::duration<double>(w.end - t0).count();
          onFrame(baked);
        });
  }
  queue.drain();
  return sum;
}

}  // namespace clay::pipeline
