// SPDX-License-Identifier: Apache-2.0
#include "frames/frame_write_queue.h"

#include <tbb/global_control.h>

#include <memory>
#include <system_error>
#include <utility>

namespace clay::frames {

FrameWriteQueue::FrameWriteQueue(bool overlap) : overlap_(overlap) {}

FrameWriteQueue::~FrameWriteQueue() {
  if (pending_ && pending_->written.valid()) pending_->written.wait();
}

bool FrameWriteQueue::overlapByDefault() {
  return tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism) > 1;
}

void FrameWriteQueue::drain() {
  if (!pending_) return;
  Pending p = std::move(*pending_);
  pending_.reset();
  const WrittenFrame w = p.written.get();  // rethrows the write's error
  if (p.done) p.done(w);
}

void FrameWriteQueue::push(std::string path, Frame frame, WriteOptions options, Done done) {
  drain();
  auto write = [path = std::move(path), frame = std::move(frame), options]() mutable {
    WrittenFrame w;
    w.bytes = writeFrame(path, frame, options);
    w.end = std::chrono::steady_clock::now();
    frame = Frame{};  // the grids are freed here too, beside the sampling
    return w;
  };
  // Shared, so that the frame is still here to write if no thread can be started.
  const auto job = std::make_shared<decltype(write)>(std::move(write));
  if (overlap_) {
    try {
      pending_ =
          Pending{std::async(std::launch::async, [job] { return (*job)(); }), std::move(done)};
      return;
    } catch (const std::system_error&) {
      // No thread to be had (a process limit): this frame is written here, as with one.
    }
  }
  const WrittenFrame w = (*job)();
  if (done) done(w);
}

}  // namespace clay::frames
