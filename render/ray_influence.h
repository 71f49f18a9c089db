// SPDX-License-Identifier: Apache-2.0
// A primitive's area of influence and field along a ray, for the exact ray tracer
// (render/exact_surface.h): where the ray is inside the area (a ball or a capsule), the field
// there as a polynomial in the ray parameter, and an upper bound of it used to skip the
// pieces of a ray that cannot hold the surface. World units throughout; ray directions
// need not be unit length.
#pragma once

#include <cstdint>

#include "core/math.h"
#include "core/packed_primitive.h"
#include "core/potential.h"
#include "render/camera.h"
#include "render/polynomial.h"

namespace clay::render {

/// A world primitive as the exact tracer stores it: the field's packed form (its a, d,
/// length2, radius2, potential and component) with what the tracer adds.
struct RayPrimitive : PackedPrimitive {
  RayPrimitive() = default;
  RayPrimitive(const Primitive& p, int owner);
  bool polynomial = false;     ///< POV or Wyvill: a polynomial in r².
  Vec3 centre = Vec3::Zero();  ///< Bounding sphere of the area of influence (for the BVH).
  double boundRadius = 0.0;    ///< Its radius.
};

/// A primitive's stretch of a ray, [t0, t1], with what bounds its field there. The bound
/// uses that every potential is s g(r / R) with g decreasing: points carry their
/// r²(t) = A t² + B t + C, so a piece's bound is the potential at its smallest r²; segments
/// carry `peak`, the potential at the distance between the ray's and the segment's lines.
/// Negative strengths are bounded by 0.
struct RayInfluence {
  std::uint32_t prim;
  double t0, t1;
  double A, B, C;
  double peak;
  bool point;
};

/// Where the area of influence of p (a ball or a capsule, both convex) holds the ray, as
/// [t0, t1]; false when it does not.
bool influenceInterval(const RayPrimitive& p, const Ray& ray, double& t0, double& t1);

/// The field of p along the ray as a polynomial in u = t - tm, valid while the closest
/// generator point stays in the regime (end a, interior, end b) it is in at tm.
/// Precondition: p.polynomial (POV or Wyvill).
Polynomial primitivePolynomial(const RayPrimitive& p, const Ray& ray, double tm);

/// The influence of primitive `id` (= p) on [t0, t1] with the data of its field bound.
RayInfluence boundedInfluence(const RayPrimitive& p, const Ray& ray, std::uint32_t id, double t0,
                              double t1);

/// influenceInterval and boundedInfluence in one: the influence of primitive `id` (= p)
/// over the whole interval where the ray is in its area, false when there is none. The
/// tracer's per-candidate step, with a point's quadratic computed once.
bool rayInfluence(const RayPrimitive& p, const Ray& ray, std::uint32_t id, RayInfluence& out);

/// An upper bound of the influence's field on [ta, tb] (within its interval).
double fieldBound(const RayInfluence& in, const RayPrimitive& p, double ta, double tb);

}  // namespace clay::render
