// SPDX-License-Identifier: Apache-2.0
// A world primitive laid out for evaluation. The scene field, the grid sampler and the
// exact ray tracer all read primitives in this form and measure distances with the same
// arithmetic, so the voxels the sampler counts as influenced are exactly the points where
// the field sees the primitive.
#pragma once

#include <algorithm>

#include "core/math.h"
#include "core/potential.h"
#include "core/primitive.h"

namespace clay {

struct PackedPrimitive {
  Vec3 a = Vec3::Zero();  ///< The point, or the segment's start (world units).
  Vec3 d = Vec3::Zero();  ///< The segment's end minus its start; zero for points.
  double length2 = 0.0;     ///< |d|²; 0 for points.
  double invLength2 = 0.0;  ///< 1 / |d|²; 0 for points (and zero-length segments).
  double radius2 = 0.0;     ///< R², the squared radius of influence.
  Potential potential;
  int component = 0;  ///< Index of the component owning the primitive.

  PackedPrimitive() = default;
  PackedPrimitive(const Primitive& p, int owner)
      : a(p.center),
        d(p.generator == GeneratorKind::Segment ? Vec3(p.end - p.center) : Vec3::Zero()),
        length2(d.squaredNorm()),
        invLength2(length2 > 0.0 ? 1.0 / length2 : 0.0),
        radius2(p.radius() * p.radius()),
        potential(p.potential),
        component(owner) {}

  bool isPoint() const { return invLength2 == 0.0; }
  /// x minus the generator point closest to it (world units).
  Vec3 offset(const Vec3& x) const {
    Vec3 delta = x - a;
    if (invLength2 > 0.0) {
      const double t = std::clamp(delta.dot(d) * invLength2, 0.0, 1.0);
      delta -= t * d;
    }
    return delta;
  }
  /// The squared distance from x to the generator (world units²).
  double distance2(const Vec3& x) const { return offset(x).squaredNorm(); }
};

}  // namespace clay
