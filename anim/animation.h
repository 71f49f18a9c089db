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
// so asking for frame t simulates every frame up to t: frames asked in increasing order cost
// one step each. The state after each frame is kept (anim/state_checkpoints.h: every
// frame's, thinned to every K-th under a budget of 128 MiB): a frame asked again is restored
// from its state when the previous frame's is kept too (or was the last output); any other
// earlier frame, or a later one past a checkpoint, is simulated from the latest state kept
// before it. The same model, script and parameters give the same
// frames bit for bit, whatever order they are asked in. An animation of an edited script can
// take over the checkpoints of the previous version's before the first frame the edit can
// change (anim/script_edit.h), so the live authoring loop simulates only from there.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "anim/anim_script.h"
#include "anim/flesh.h"
#include "anim/frame_report.h"
#include "anim/frame_source.h"
#include "anim/motion_cache.h"
#include "anim/script_edit.h"
#include "anim/state_checkpoints.h"
#include "anim/volume_keeper.h"
#include "core/scene.h"

namespace clay::anim {

/// What an animation took over from the animation of the previous version of its script.
struct AnimationTakeover {
  /// How the script changed (firstFrame ScriptEdit::kSetUp for an animation made afresh).
  ScriptEdit edit{ScriptEdit::kSetUp, ""};
  /// Frames 0 to framesKept - 1 are never simulated again: the latest state taken over is
  /// frame framesKept - 1's (0: none but, unless the set-up changed, the rest state's).
  int framesKept = 0;
};

class AnimationSource : public FrameSource {
 public:
  /// Animates `model` (as loadScene built it) by `script` (parsed for this model). Knobs
  /// are applied to the parameters here. `range` overrides the script's `frames` (default
  /// 0 to the last element's last frame). Throws ModelError for a range before frame 0.
  AnimationSource(const Scene& model, AnimScript script, std::optional<FrameRange> range = {});
  /// The same animation, taking over from `previous` — the animation of an earlier version
  /// of the script for the same model (the caller checks the model: same modelling script),
  /// with the same overrides — what the edit cannot change (compareScripts of the two, and
  /// a different start of the range changes the set-up): unless the set-up changed, the
  /// flesh as generated, the coherence network, the state before frame 0 and the
  /// checkpoints of the frames before the first the edit can change, and the volume
  /// keeper if that frame is after 0. `previous` is left as it was (the states are shared).
  AnimationSource(const Scene& model, AnimScript script, std::optional<FrameRange> range,
                  const AnimationSource& previous);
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

  /// Frames simulated since construction, the frame 0 the volume keeper measures included
  /// (settling is not counted): a deterministic measure of the work done.
  long framesSimulated() const;
  /// What this animation took over from a previous one (nothing for the first constructor).
  const AnimationTakeover& takeover() const;
  /// How `script` (parsed for this animation's model, its knobs not yet applied) differs
  /// from this animation's: compareScripts after the knobs. The range is not compared.
  ScriptEdit editTo(const AnimScript& script) const;
  /// The simulation's checkpoints (their count, spacing and bytes).
  const StateCheckpoints& checkpoints() const;
  /// Sets the checkpoints' budget in bytes (default StateCheckpoints::kDefaultBudget),
  /// thinning those kept if they are over it. The frames made do not depend on it.
  void setCheckpointBudget(std::size_t bytes);

 private:
  struct State;
  AnimationSource(const Scene& model, AnimScript script, std::optional<FrameRange> range,
                  const AnimationSource* previous);
  // The set-up (network, flesh) made afresh, or taken from `previous` when `sameSetUp`.
  void setUp(const AnimationSource* previous, bool sameSetUp);
  // The state before frame 0: the rest pose, the flesh made and settled; kept as a checkpoint.
  void setUpRest();
  void restore(const SimulationState& state);
  void stepTo(int frame);
  void simulateFrame(int frame);
  // The frame scene of `state` (the model's then the flesh components' primitives).
  Scene frameScene(const SimulationState& state) const;
  // frameScene() with the volume correction, if any (reported in `correction`).
  Scene outputScene(const SimulationState& state,
                    std::optional<VolumeCorrection>* correction = nullptr) const;

  Scene rest_;  // the model at rest
  Scene base_;  // frameBaseScene(rest_) plus the flesh components
  AnimScript script_;
  FrameRange range_;
  std::vector<std::string> warnings_;
  AnimationFrameReport report_;
  std::unique_ptr<State> state_;
};

}  // namespace clay::anim
