// SPDX-License-Identifier: Apache-2.0
// The motion of a scene at one frame, as a velocity field per primitive: what the `vel`
// grid and mesh velocities are weighted from (docs/baking.md, decision 52).
//
// Near primitive i of component C the velocity is v_i(P) = w_i + A_C (P - o_C): each
// component moves as a best-fitting rigid motion (its linear part A_C about its centre o_C)
// plus, per primitive, what the rigid motion does not explain, so that at the primitive's
// reference point the velocity is exactly the finite difference of its positions. A rigid
// limb rotating at ω then gives ω × r everywhere inside it, not only at its primitives.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/math.h"
#include "core/scene.h"

namespace clay {

using Mat3 = Eigen::Matrix3d;

struct SceneMotion {
  /// Per component: the linear part A_C of its velocity field (1 / second).
  std::vector<Mat3> linear;
  /// Per component: the point o_C the linear part turns about (world units).
  std::vector<Vec3> centre;
  /// Per primitive: w_i (world units per second).
  std::vector<Vec3> offset;
  /// The frame rate the velocities were measured at (frames per second).
  double framesPerSecond = 24.0;

  /// True when some velocity is not zero.
  bool moving() const;
  /// v_i(P) for primitive i of component c (world units per second). Precondition: the
  /// indices are the scene's.
  Vec3 velocity(int c, std::uint32_t i, const Vec3& p) const {
    return offset[i] + linear[c] * (p - centre[c]);
  }
};

/// No motion: every velocity zero, sized for `scene`.
SceneMotion stillMotion(const Scene& scene);

/// The motion at the frame of `now` by central differences with the neighbouring frames
/// (`before` = frame t - 1, `after` = t + 1, either may be null: then one-sided; both null:
/// still), `framesPerSecond` > 0 converting per-frame displacements into world units per
/// second. Primitives are matched across frames by component name and rank within the
/// component; a component missing from a neighbour frame, or with another primitive count,
/// is treated as if that neighbour were absent. Each component's rigid part is the
/// least-squares rotation and translation (Kabsch) of its primitives' reference points and
/// segment ends (for collinear points the smallest rotation taking one direction onto the
/// other, for a single point none) when that motion is rigid to a millionth of the largest
/// displacement; a component whose primitives move each their own way (a blob's, a coat of
/// flesh) has no rigid part: its primitives' own velocities carry its motion.
SceneMotion estimateMotion(const Scene* before, const Scene& now, const Scene* after,
                           double framesPerSecond);

}  // namespace clay
