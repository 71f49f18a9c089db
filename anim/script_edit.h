// SPDX-License-Identifier: Apache-2.0
// What an edit of an animation script can change: the first frame whose simulation may
// differ between two versions of a script for the same model (the live authoring loop keeps
// the states of the frames before it, anim/animation.h).
//
// Frame t's simulation (anim/animation.cpp) reads, besides the state after frame t - 1, the
// set-up (parameters, connections, coats, strands) and the elements with first <= t, in
// script order: the pose at t is the product of every movement of an element that has
// started (one that has not contributes exactly nothing, dance.h poseAt), and the moves at
// t are those of the elements covering t. So the first frame an edit can change is the set-up
// if that differs, else the least t at which the elements starting at t or before differ as
// sequences — the least `first` among the elements added, removed or changed, or of those
// reordered among themselves. Elements and definitions are compared without their source
// locations (editing a line moves every later one), numbers bit for bit.
#pragma once

#include <limits>
#include <string>

#include "anim/anim_script.h"

namespace clay::anim {

struct ScriptEdit {
  /// The set-up differs: no state is the same, not even the rest pose's before frame 0
  /// (under `settle`, the flesh after its settling).
  static constexpr int kSetUp = -1;
  /// No frame differs.
  static constexpr int kNothing = std::numeric_limits<int>::max();
  /// The first frame whose simulation may differ (>= 0), or kSetUp, or kNothing.
  int firstFrame = kNothing;
  /// For people: "the parameters changed", "an element from frame 25 on changed", ...
  std::string what;
};

/// How `after` differs from `before`, two scripts parsed for the same model with the
/// parameters as the animation uses them (after the knobs). Conservative: a difference the
/// simulation would not see (a parameter it does not read for this model) still counts.
ScriptEdit compareScripts(const AnimScript& before, const AnimScript& after);

}  // namespace clay::anim
