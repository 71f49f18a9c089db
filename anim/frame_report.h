// SPDX-License-Identifier: Apache-2.0
// What the animation engine (anim/animation.h) reports of a frame it simulated.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "anim/volume_keeper.h"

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

}  // namespace clay::anim
