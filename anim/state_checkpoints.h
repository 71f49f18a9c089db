// SPDX-License-Identifier: Apache-2.0
// Snapshots of an animation's simulation state (anim/animation.h), so that a frame asked for
// out of order is simulated from the nearest earlier snapshot rather than from the rest pose:
// scrubbing a viewer's frames backwards, and the live authoring loop's edits of an animation
// script (the frames before the first one an edit can change keep their states).
//
// Policy: the state after frame f is kept when f + 1 is a multiple of the spacing K, which
// starts at 1 (every frame). The state before frame 0 (the rest pose, the flesh settled) is
// always kept. When keeping a state would take the store over its budget, K doubles and the
// states it no longer names are dropped (every other one), until the new state fits or only
// the state before frame 0 is left: nothing is refused, the checkpoints thin. The default
// budget is 128 MiB: about 3,400 frames of the Dancer with hair (40 KB a state: 71
// primitives of 96 bytes, world and local, and 80 flesh primitives of 200 bytes), 2,600 of
// Stickleg's samba (51 KB, 233 flesh primitives); a coat of a million flesh primitives
// (200 MB a state) keeps only the state before frame 0.
//
// States are immutable once kept and shared (std::shared_ptr), so a store can take over
// another's without copying them.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <optional>

#include "anim/flesh_motion.h"
#include "anim/frame_report.h"
#include "core/scene.h"

namespace clay::anim {

/// Everything a frame's simulation changes, after frame `frame` (-1: before frame 0). The
/// coherence network, the flesh as generated and the volume keeper do not change as frames
/// are simulated and are not part of it. Copyable: a copy continues exactly as the original.
struct SimulationState {
  int frame = -1;
  Scene scene;  ///< The model's components with their current local shapes, world primitives.
  std::optional<FleshSimulator> flesh;  ///< The flesh's primitives, velocities and step count.
  /// The frame's report as its simulation made it (`changed` and `volume` empty: they
  /// belong to the frame's output).
  AnimationFrameReport report;
};

/// About how many bytes a copy of `state` holds: its arrays of primitives, components and
/// flesh (an estimate for the budget, not an allocator's count).
std::size_t stateBytes(const SimulationState& state);

class StateCheckpoints {
 public:
  static constexpr std::size_t kDefaultBudget = std::size_t{128} << 20;  ///< Bytes.

  /// An empty store of at most `budgetBytes` (the state before frame 0 aside).
  explicit StateCheckpoints(std::size_t budgetBytes = kDefaultBudget);

  /// Keeps a copy of `state` if the policy names its frame and it is not kept yet, thinning
  /// the store first if the copy would take it over its budget. Precondition: `state` is
  /// the state after its frame of the animation whose states this store holds.
  void offer(const SimulationState& state);
  /// The kept state of frame `frame`, or null.
  std::shared_ptr<const SimulationState> at(int frame) const;
  /// The kept state of the latest frame before `frame` (strictly), or null if none is.
  std::shared_ptr<const SimulationState> latestBefore(int frame) const;
  /// Takes over `older`'s states of frames before `frame` (shared, not copied) and its
  /// spacing, in place of this store's. Their bytes count against this store's budget, which
  /// thins them if it is smaller. Precondition: those frames of `older`'s animation are
  /// bit for bit this store's animation's.
  void adopt(const StateCheckpoints& older, int frame);
  /// Sets the budget (bytes), thinning the states kept if they are over it.
  void setBudget(std::size_t budgetBytes);

  std::size_t budget() const { return budget_; }
  std::size_t bytes() const { return bytes_; }  ///< Of the states kept (stateBytes).
  std::size_t count() const { return kept_.size(); }
  int spacing() const { return spacing_; }  ///< K: frames f with (f + 1) % K == 0 are kept.
  /// The latest frame whose state is kept (-1 for only the state before frame 0; -2 empty).
  int lastFrame() const { return kept_.empty() ? -2 : kept_.rbegin()->first; }

 private:
  bool named(int frame) const { return (frame + 1) % spacing_ == 0; }
  // Doubles the spacing and drops what it no longer names, until the states kept and the
  // `extra` bytes of a state after frame `incoming` (if the spacing still names it; -2 for
  // none) fit in the budget, or nothing but the state before frame 0 is left to drop.
  void thin(std::size_t extra, int incoming);

  struct Kept {
    std::shared_ptr<const SimulationState> state;
    std::size_t bytes = 0;
  };
  std::map<int, Kept> kept_;  // by frame
  std::size_t budget_;
  std::size_t bytes_ = 0;
  int spacing_ = 1;
};

}  // namespace clay::anim
