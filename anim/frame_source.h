// SPDX-License-Identifier: Apache-2.0
// The seam between animation and baking: a source of "the scene at frame t". A static
// model, a motion cache (anim/motion_cache.h) and the animation engine (anim/animation.h)
// all look the same to the sampler, which finds out itself what changed between two frames.
#pragma once

#include <climits>
#include <memory>
#include <string>

#include "core/scene.h"

namespace clay::anim {

/// An inclusive range of frame numbers.
struct FrameRange {
  int first = 1;
  int last = 1;
  bool contains(int frame) const { return frame >= first && frame <= last; }
  int count() const { return last - first + 1; }
};

/// Every frame number a sequence of files or a static model may use (room left either side
/// for arithmetic on frame numbers).
inline constexpr FrameRange kAnyFrames{INT_MIN / 2, INT_MAX / 2};
/// The last frame an animation may run to: a script's `frames` and `clay animate --frames`
/// alike (a million frames is over eleven hours at 24 fps).
inline constexpr int kMaxAnimationFrame = 1'000'000;
/// The frames an animation script may run: from 0 up to kMaxAnimationFrame.
inline constexpr FrameRange kAnimationFrames{0, kMaxAnimationFrame};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// The frames this source can produce.
  virtual FrameRange frames() const = 0;
  /// The scene at `frame` (world primitives filled, scene.validate() passes). Frames are
  /// usually asked for in increasing order, but any order must work, so that a frame range
  /// can be baked in chunks. Precondition: frames().contains(frame). Throws Error
  /// subclasses on bad input (ScriptError for a malformed file).
  virtual Scene sceneAt(int frame) = 0;
};

/// A model that does not move: every frame in `range` is the same scene.
class StaticFrameSource : public FrameSource {
 public:
  StaticFrameSource(Scene scene, FrameRange range) : scene_(std::move(scene)), range_(range) {}
  FrameRange frames() const override { return range_; }
  Scene sceneAt(int) override { return scene_; }

 private:
  Scene scene_;
  FrameRange range_;
};

}  // namespace clay::anim
