// SPDX-License-Identifier: Apache-2.0
// A primitive (thesis 2.2): a generator (a point or a line segment), its area of influence
// (the set of points closer than R to the generator) and a potential function of the
// distance to it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/math.h"
#include "core/potential.h"

namespace clay {

enum class GeneratorKind : std::uint8_t { Point, Segment };

struct Primitive {
  GeneratorKind generator = GeneratorKind::Point;
  Vec3 center = Vec3::Zero();  ///< The point generator, or the segment's first end.
  Vec3 end = Vec3::Zero();     ///< The segment's second end; equals `center` for points.
  Potential potential;

  static Primitive point(const Vec3& c, const Potential& p);
  static Primitive segment(const Vec3& a, const Vec3& b, const Potential& p);

  double radius() const { return potential.radius(); }
  double strength() const { return potential.strength(); }

  /// Why this primitive cannot be evaluated (degenerate potential, non-finite position),
  /// or nullopt if it can.
  std::optional<std::string> problem() const;

  /// The parameter t in [0, 1] of the generator point closest to p: center + t (end -
  /// center); 0 for points.
  double closestParameter(const Vec3& p) const;
  /// The point that stands for the primitive where it is moved as a whole (coherence,
  /// flesh): the point generator, or the segment's midpoint.
  Vec3 referencePoint() const {
    return generator == GeneratorKind::Segment ? Vec3(0.5 * (center + end)) : center;
  }
  /// The point of the generator closest to p.
  Vec3 closestPoint(const Vec3& p) const;
  /// Squared Euclidean distance from p to the generator (world units²).
  double distanceSquared(const Vec3& p) const { return (p - closestPoint(p)).squaredNorm(); }
  /// Distance from p to the generator and its gradient (a unit vector away from the
  /// generator; zero on the generator itself, where the distance is not differentiable).
  double distance(const Vec3& p, Vec3* gradient) const;

  /// The field f(d(P)) of this primitive alone at p.
  double value(const Vec3& p) const;
  /// The field at p and its gradient with respect to p.
  double valueAndGradient(const Vec3& p, Vec3& gradient) const;

  /// An axis-aligned box containing the whole area of influence.
  Aabb bounds() const;
  /// This primitive moved by the rigid transform m (row-vector convention). m must be a
  /// rotation followed by a translation: distances, hence R, are unchanged.
  Primitive transformed(const Mat4& m) const;
};

}  // namespace clay
