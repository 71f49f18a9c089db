// SPDX-License-Identifier: Apache-2.0
// Frames written while the next one is sampled: a queue one frame deep. Writing a frame
// (Blosc, fsync, freeing its grids) is serial work, a third of a Dancer frame; beside the
// next frame's sampling it runs on the core the sampler leaves idle. At most two frames'
// grids are in memory: the one being written and the one being sampled.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <future>
#include <optional>
#include <string>

#include "frames/frame.h"
#include "frames/frame_writer.h"

namespace clay::frames {

/// A frame's file, once it is whole.
struct WrittenFrame {
  std::uintmax_t bytes = 0;
  std::chrono::steady_clock::time_point end;  ///< When it was committed.
};

class FrameWriteQueue {
 public:
  /// Called on the caller's thread, in order, for each frame written.
  using Done = std::function<void(const WrittenFrame&)>;

  /// `overlap` false writes each frame before push returns (one thread).
  explicit FrameWriteQueue(bool overlap = overlapByDefault());
  /// Waits for a write still running; its error, if any, is dropped (drain() reports it).
  ~FrameWriteQueue();
  FrameWriteQueue(const FrameWriteQueue&) = delete;
  FrameWriteQueue& operator=(const FrameWriteQueue&) = delete;

  /// Waits for the frame before (calling its `done`, or throwing its write's error), then
  /// writes `frame` to `path` (writeFrame) in the background. The grids must not change
  /// while they are written: FrameSampler copies a grid it does not hold alone before it
  /// changes it.
  void push(std::string path, Frame frame, WriteOptions options, Done done);
  /// Waits for the frame being written, calls its `done`; throws its write's error.
  void drain();

  /// Whether writes overlap sampling: not when TBB may use a single thread (--threads 1).
  static bool overlapByDefault();

 private:
  struct Pending {
    std::future<WrittenFrame> written;
    Done done;
  };
  bool overlap_;
  std::optional<Pending> pending_;
};

}  // namespace clay::frames
