// SPDX-License-Identifier: Apache-2.0
// The ABC isosurface F_Wdef = iso itself as a ray-traceable object (thesis Appendix A, the
// `exact` method of `clay render`), with no grid or mesh in between.
//
// A ray's intersection is found in the two stages of A.3:
//  1. Influences along the ray (A.3.1): an Embree user geometry whose primitives are the
//     bounding spheres of the primitives' areas of influence (for a segment, the sphere
//     around its capsule). Its intersect callback records every sphere the ray's
//     traversal reaches into a per-ray context and reports no hit, so Embree's BVH visits
//     them all; each candidate's exact influence interval along the ray (sphere or capsule,
//     in double precision) is then computed here. Primary rays, which share the eye, skip
//     the BVH: renderExact tests the bounding balls once against the cone of each 64x64
//     block and then of each 8x8 tile of pixels (render/ray_cone.h), and a ray sweeps its
//     tile's list, with the same influences and so the same hit, bit for bit.
//  2. Intersections in each interval (A.3.2): between consecutive interval ends (and, for
//     segments, the points where the closest generator point switches between an end and
//     the interior) every primitive's r² is a quadratic in t, so POV (degree 4) and Wyvill
//     (degree 6) fields and each component's F_C are polynomials. The ABC combination
//     (core/field.h combineTerms) is linear in the F_C once the order of the F_C and their
//     comparisons with iso and 0 are fixed, so the pieces are further cut at the sign
//     changes of F_A - F_B, F_C - iso and F_C; on each sub-piece the scene field is one
//     polynomial (its coefficients are obtained by running combineTerms itself on the
//     coefficients, carried in the gradient slots, so the rule lives in one place), whose
//     first sign change of F - iso is found exactly (render/polynomial.h).
//     Nishimura and Blinn fields are not polynomial: pieces where such a primitive acts are
//     searched by sampling SceneField::value (step R_min / 64) and bisection.
// A hit is the first t where the state "F >= iso" changes from its state at the ray's
// start, so a ray starting inside sees the surface from inside (as the mesh renderer sees
// back faces).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "core/field.h"
#include "core/math.h"
#include "core/scene.h"
#include "render/camera.h"
#include "render/exact_work.h"
#include "render/ray_cone.h"

namespace clay::render {

/// The first crossing of a ray with the isosurface.
struct SurfaceHit {
  bool hit = false;
  double t = std::numeric_limits<double>::infinity();  ///< Ray parameter (world distance
                                                       ///< for a unit direction).
  Vec3 point = Vec3::Zero();                           ///< origin + t * direction (world).
  Vec3 normal = Vec3::Zero();  ///< Outward unit normal -grad F / |grad F| (zero if grad = 0).
  /// The colours of the winner's blending group (SceneField::winnerGroup) weighted by their
  /// undeformed fields F_C > 0 at the point (blendColours, as mesh vertices and the Cd grid
  /// are coloured): crisp across a contact surface; grey 0.5 where none is positive.
  Vec3 colour = Vec3::Constant(0.5);
  int component = -1;  ///< The winning component W at the point (-1 for none).
};

/// The primitives a cone of rays may meet, ascending (component order, which the sweep
/// relies on): only ExactSurface::candidates fills one, so the order holds by construction
/// and no ray has to check it.
class CandidateList {
 public:
  std::size_t size() const { return ids_.size(); }
  const std::vector<std::uint32_t>& ids() const { return ids_; }

 private:
  friend class ExactSurface;
  std::vector<std::uint32_t> ids_;
};

class ExactSurface {
 public:
  /// Builds the influence BVH of `scene`'s world primitives and its SceneField. The scene
  /// may change or go away afterwards. Precondition: scene.validate() passes. Throws
  /// RefusedError when Embree runs out of memory or there are more than 2^32 - 1 primitives,
  /// ModelError for other Embree errors.
  explicit ExactSurface(const Scene& scene, FieldOptions options = {});
  ~ExactSurface();
  ExactSurface(ExactSurface&&) noexcept;
  ExactSurface& operator=(ExactSurface&&) noexcept;
  ExactSurface(const ExactSurface&) = delete;
  ExactSurface& operator=(const ExactSurface&) = delete;

  /// The first crossing of the isosurface with t in (ray.tMin, tMax] (world units along the
  /// direction, which must be non-zero and need not be unit length), with its point,
  /// normal, colour and component. Thread-safe. Each call adds its work to `work` when
  /// given (one per thread: it is not synchronised).
  SurfaceHit intersect(const Ray& ray, double tMax = std::numeric_limits<double>::infinity(),
                       ExactWork* work = nullptr) const;
  /// intersect for a ray from the apex of a cone and inside it, whose `candidates` (from
  /// the cone, see candidates()) replace the BVH's gathering: the same hit, bit for bit,
  /// at a fraction of the cost for a bundle of primary rays. Precondition: the ray is in
  /// the cone (t >= 0 from its apex). Thread-safe.
  SurfaceHit intersect(const Ray& ray, const CandidateList& candidates, double tMax,
                       ExactWork* work = nullptr) const;
  /// Into `out`, in primitive order: the primitives whose bounding balls a ray of `cone` may
  /// meet, tested among `within` (such a list of a cone holding this one) or among all
  /// primitives when it is null. Thread-safe.
  void candidates(const RayCone& cone, const CandidateList* within, CandidateList& out) const;
  /// Only the t of that crossing (+inf for none): cheaper than intersect. Thread-safe.
  double firstCrossing(const Ray& ray, double tMax = std::numeric_limits<double>::infinity(),
                       ExactWork* work = nullptr) const;
  /// True if the ray crosses the isosurface with t in (ray.tMin, tMax]. Thread-safe.
  bool occluded(const Ray& ray, double tMax, ExactWork* work = nullptr) const;

  const SceneField& field() const;
  /// Box around every area of influence (world): the field is 0 outside it.
  const Aabb& bounds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace clay::render
