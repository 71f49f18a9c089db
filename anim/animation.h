// SPDX-License-Identifier: Apache-2.0
// The animation engine: a FrameSource that animates a model by an animation script. Each
// frame, in this order:
//   1. the dance-notation pose of the frame (4.8, anim/dance.h) places the components by
//      forward kinematics, over the components' current (possibly deformed) local shapes;
//   2. each `move` of the frame's elements, in script order, translates one primitive and
//      coherence propagates it (3.4, anim/coherence.h), then the floor lifts generators
//      (3.5); the result is kept as the components' new local shapes (plastic, 3.5);
//   3. the flesh layer follows (4.9, anim/flesh_motion.h);
//   4. under `preserve volume`, the frame's strengths are corrected (anim/volume_keeper.h),
//      on the output only: the simulation goes on from the uncorrected state.
// Frame 0 is the rest pose unless an element covers it. State carries from frame to frame,
// so asking for frame t simulates every frame up to t (once: frames asked in increasing
// order cost one step each; an earlier frame restarts from the rest pose). The same model,
// script and parameters give the same frames bit for bit.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "anim/anim_script.h"
#include "anim/flesh.h"
#include "anim/frame_source.h"
#include "anim/motion_cache.h"
#include "anim/volume_keeper.h"
#include "core/scene.h"

namespace clay::anim {

/// What happened in the last simulated frame (for progress lines and tests).
struct AnimationFrameReport {
  int frame = 0;
  int coherenceMoved = 0;      ///< Component primitives moved by moves and propagation.
  int breached = 0;            ///< Connections outside their range after the frame's moves.
  int floorLifted = 0;         ///< Generators the floor lifted.
  double kineticEnergy = 0.0;  ///< Of the flesh, after the frame.
  /// (component, rank) of every primitive that differs from the previous frame.
  std::vector<std::pair<int, int>> changed;
  /// Under `preserve volume`: the frame's estimated volumes and their correction.
  std::optional<VolumeCorrection> volume;
};

class AnimationSource : public FrameSource {
 public:
  /// Animates `model` (as loadScene built it) by `script` (parsed for this model). Knobs
  /// are applied to the parameters here. `range` overrides the script's `frames` (default
  /// 0 to the last element's last frame). Throws ModelError for a range before frame 0.
  AnimationSource(const Scene& model, AnimScript script, std::optional<FrameRange> range = {});
  ~AnimationSource() override;

  FrameRange frames() const override { return range_; }
  /// The scene at `frame`, built as MotionCache builds a cache's frame: the model's
  /// components then the flesh components (`Obj/comp/flesh`, `Obj/comp/strand#k`), world
  /// primitives, identity world matrices. Precondition: frames().contains(frame).
  Scene sceneAt(int frame) override;

  /// Warnings found while setting up (long connections, dropped flesh, ...).
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// The last simulated frame's report.
  const AnimationFrameReport& lastReport() const { return report_; }
  /// The parameters after the knobs.
  const AnimParameters& parameters() const { return script_.parameters; }
  /// Every distance constraint: the coherence network (if the script moves primitives) and
  /// each flesh primitive's link to its parent, named as in the frames.
  std::vector<MotionConnection> connections() const;
  /// How many flesh primitives there are.
  int fleshCount() const;
  /// Every sample of the flesh's generation at rest, kept or not (Figs 4.2-4.3's top
  /// rows): the generation run again with a trace, the same layer bit for bit.
  std::vector<FleshSample> fleshSamples() const;
  double iso() const { return rest_.iso; }
  /// Under `preserve volume`, what keeps the volumes (its rest volumes and spacing).
  const VolumeKeeper* volumeKeeper() const;

 private:
  struct State;
  void reset();
  void stepTo(int frame);
  void simulateFrame(int frame);
  Scene frameScene() const;
  /// frameScene() with the volume correction, if any (reported in `correction`).
  Scene outputScene(std::optional<VolumeCorrection>* correction = nullptr) const;

  Scene rest_;  // the model at rest
  Scene base_;  // frameBaseScene(rest_) plus the flesh components
  AnimScript script_;
  FrameRange range_;
  std::vector<std::string> warnings_;
  AnimationFrameReport report_;
  std::unique_ptr<State> state_;
};

}  // namespace clay::anim
