// SPDX-License-Identifier: Apache-2.0
#include "vdb/leaf_bounds.h"

#include <algorithm>
#include <cmath>

namespace clay::vdb {
namespace {

// Where |df/dr| peaks, as a fraction of R: each potential's slope rises from 0 to there and
// falls after, so its largest slope over a distance interval is at the point of the
// interval nearest the peak.
double slopePeak(const Potential& p) {
  switch (p.kind()) {
    case PotentialKind::Pov:
      return 1.0 / std::sqrt(3.0);
    case PotentialKind::Wyvill:
      return 0.50347;
    case PotentialKind::Nishimura:
      return 1.0 / 3.0;
    case PotentialKind::Blinn:
      return std::min(1.0, 1.0 / std::sqrt(2.0 * p.blobbiness()));
  }
  return 0.5;
}

struct Box {
  Vec3 lo, hi;
};

double pointBoxDistance2(const Vec3& p, const Box& b) {
  double d = 0;
  for (int a = 0; a < 3; ++a) {
    const double e = std::max({0.0, b.lo[a] - p[a], p[a] - b.hi[a]});
    d += e * e;
  }
  return d;
}

// The smallest and largest squared distances from the primitive's generator to the box.
void distanceRange(const PackedPrimitive& g, const Box& b, double& lo, double& hi) {
  hi = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 c((corner & 1) ? b.hi.x() : b.lo.x(), (corner & 2) ? b.hi.y() : b.lo.y(),
                 (corner & 4) ? b.hi.z() : b.lo.z());
    hi = std::max(hi, g.distance2(c));  // convex in the point: largest at a corner
  }
  if (g.isPoint()) {
    lo = pointBoxDistance2(g.a, b);
    return;
  }
  // The distance to the box along the segment is convex in t: golden-section search, then
  // a margin for the search's tolerance (the distance moves at most |d| per unit of t).
  double t0 = 0, t1 = 1;
  constexpr double kInvPhi = 0.6180339887498949;
  double m1 = t1 - kInvPhi * (t1 - t0), m2 = t0 + kInvPhi * (t1 - t0);
  double f1 = pointBoxDistance2(g.a + m1 * g.d, b), f2 = pointBoxDistance2(g.a + m2 * g.d, b);
  for (int i = 0; i < 48; ++i) {
    if (f1 < f2) {
      t1 = m2;
      m2 = m1;
      f2 = f1;
      m1 = t1 - kInvPhi * (t1 - t0);
      f1 = pointBoxDistance2(g.a + m1 * g.d, b);
    } else {
      t0 = m1;
      m1 = m2;
      f1 = f2;
      m2 = t0 + kInvPhi * (t1 - t0);
      f2 = pointBoxDistance2(g.a + m2 * g.d, b);
    }
  }
  double best = std::min({f1, f2, pointBoxDistance2(g.a, b), pointBoxDistance2(g.a + g.d, b)});
  const double slack = std::sqrt(g.length2) * (t1 - t0 + 1e-9);
  const double d = std::max(0.0, std::sqrt(best) - slack);
  lo = d * d;
}

// Per axis, a bound of |(x - G(x))_i| / |x - G(x)| over the box, where G(x) is the
// generator's point closest to x: how much of the primitive's gradient direction can lie
// along each axis (1 where the box comes within `nearest` = 0 of the generator).
Vec3 directionBound(const PackedPrimitive& g, const Box& b, double nearest) {
  if (!(nearest > 0)) return Vec3::Ones();
  const Vec3 e = g.a + g.d;
  const Vec3 lo = g.a.cwiseMin(e), hi = g.a.cwiseMax(e);
  Vec3 m;
  for (int a = 0; a < 3; ++a) {
    const double reach = std::max(std::abs(b.hi[a] - lo[a]), std::abs(hi[a] - b.lo[a]));
    m[a] = std::min(1.0, reach / nearest);
  }
  return m;
}

}  // namespace

// One component's bounds over the leaf's box.
struct LeafBounds::Term {
  int component;
  double lo = 0, hi = 0;      // F_C
  Vec3 slope = Vec3::Zero();  // per axis: bounds of |dF_C/dx_i| over the box
  double jump = 0;            // discontinuities of F_C
  std::uint32_t count = 0;
  bool still = true;
};

LeafBounds::LeafBounds(const Scene& scene, double voxelSize, double halfWidth, int fractionBits,
                       TileNeeds needs, const SceneMotion* motion, bool enabled)
    : blending_(scene.blending),
      iso_(scene.iso),
      h_(voxelSize),
      w_(halfWidth * voxelSize),
      fixedUnit_(std::ldexp(1.0, -fractionBits)),
      needs_(needs),
      enabled_(enabled && scene.iso > 0) {
  prims_.resize(scene.primitives.size());
  stillComponent_.assign(scene.components.size(), true);
  for (std::size_t c = 0; c < scene.components.size(); ++c) {
    const auto& comp = scene.components[c];
    if (motion && !motion->linear[c].isZero(0.0)) stillComponent_[c] = false;
    for (std::uint32_t k = 0; k < comp.primitiveCount; ++k) {
      const std::size_t i = comp.firstPrimitive + k;
      const Primitive& p = scene.primitives[i];
      Prim& q = prims_[i];
      q.packed = PackedPrimitive(p, static_cast<int>(c));
      q.peak = slopePeak(p.potential) * p.radius();
      if (p.potential.kind() == PotentialKind::Blinn) {
        q.jump = 1.01 * std::abs(p.strength()) * std::exp(-p.potential.blobbiness());
      }
      q.still = !motion || motion->offset[i].isZero(0.0);
    }
  }
}

// Where U jumps because `a` starts or stops counting in a winner's blending term. It counts
// while it beats every component unblendable with it (countsInBlendingTerm), so U jumps
// where one of those, u, overtakes it, by a's value there, which is u's: at most the smaller
// of the two. Nothing else jumps: the winner's own field is continuous where the winner
// changes (the two are equal there), and a component counted for one winner but not for the
// other would have to beat the other, hence both. A component with no blendable partner
// here is never counted.
double LeafBounds::countingJump(const std::vector<Term>& terms, const Term& a) const {
  bool blends = false;
  double overtaker = 0;
  for (const Term& u : terms) {
    if (&u == &a) continue;
    if (blending_.blendable(a.component, u.component)) {
      blends = true;
    } else if (a.lo <= u.hi && u.lo <= a.hi) {
      overtaker = std::max(overtaker, std::max(std::abs(u.lo), std::abs(u.hi)));
    }
  }
  return blends ? std::min(std::max(std::abs(a.lo), std::abs(a.hi)), overtaker) : 0.0;
}

LeafVerdict LeafBounds::classify(const openvdb::Coord& o, const std::uint32_t* begin,
                                 const std::uint32_t* end) const {
  if (!enabled_ || begin == end) return {begin == end ? LeafClass::Outside : LeafClass::Evaluate};
  // The voxel centres of the leaf and the neighbours its central differences read.
  const Box box{Vec3((o.x() - 1) * h_, (o.y() - 1) * h_, (o.z() - 1) * h_),
                Vec3((o.x() + 8) * h_, (o.y() + 8) * h_, (o.z() + 8) * h_)};
  thread_local std::vector<Term> terms;
  terms.clear();
  std::uint32_t n = 0;
  for (const std::uint32_t* it = begin; it != end; ++it) {
    const Prim& q = prims_[*it];
    double d2lo, d2hi;
    distanceRange(q.packed, box, d2lo, d2hi);
    if (!(d2lo < q.packed.radius2)) continue;  // influences no voxel of the box
    const double fNear = q.packed.potential.valueSquared(d2lo);
    const double fFar = q.packed.potential.valueSquared(d2hi);
    if (terms.empty() || terms.back().component != q.packed.component) {
      terms.push_back({q.packed.component});
      terms.back().still = stillComponent_[static_cast<std::size_t>(q.packed.component)];
    }
    Term& t = terms.back();
    // Monotone in the distance; beyond R (when the box reaches past it) the value is 0.
    t.lo += std::min(fNear, fFar);
    t.hi += std::max(fNear, fFar);
    // The steepest slope over the distances to the box (1% over, for the roundings).
    const double radius = q.packed.potential.radius();
    const double r0 = std::sqrt(d2lo), r1 = std::min(std::sqrt(d2hi), radius * (1 - 1e-12));
    const double steepest =
        1.01 * std::abs(q.packed.potential.derivative(std::clamp(q.peak, r0, std::max(r0, r1))));
    t.slope += steepest * directionBound(q.packed, box, r0);
    if (d2hi >= q.packed.radius2) t.jump += q.jump;  // the truncation sphere crosses the box
    t.still = t.still && q.still;
    ++t.count;
    ++n;
  }
  if (terms.empty()) return {LeafClass::Outside};
  // Bounds of U = F_W + the blending term, over every possible winner W.
  double hiU = 0, loMax = -1e300, negative = 0, jump = 0;
  Vec3 slope = Vec3::Zero();
  for (const Term& a : terms) {
    double t = a.hi;
    for (const Term& b : terms) {
      if (&b != &a && blending_.blendable(a.component, b.component)) t += std::max(b.hi, 0.0);
    }
    hiU = std::max(hiU, t);
    loMax = std::max(loMax, a.lo);
    negative += std::min(a.lo, 0.0);
    slope += a.slope;
    jump += a.jump + std::max(0.0, -a.lo);
    jump += countingJump(terms, a);
  }
  double loU = loMax + negative;
  if (!(loMax > 0)) loU = std::min(loU, 0.0);
  // Roundings: the fixed-point contributions, U stored as a float, the differences of floats.
  const double eps = n * fixedUnit_ + std::max(std::abs(loU), std::abs(hiU)) * 0x1p-22 + 1e-12;
  // Wherever U is differentiable its gradient is a sum of some of the primitives' gradients
  // (the winner's and the counted blendable components'), so each central difference is
  // bounded axis by axis by the slopes times how much of each primitive's direction lies
  // along the axis, plus the jumps.
  const double gradient = (slope + Vec3::Constant(jump / (2 * h_) + eps / h_)).norm() * (1 + 1e-6);
  if (hiU + eps < iso_ && iso_ - (hiU + eps) >= w_ * gradient) return {LeafClass::Outside};
  if (!(loU - eps > iso_ && (loU - eps) - iso_ >= w_ * gradient)) return {LeafClass::Evaluate};
  // Inside. A tile also needs constant colour, component and velocity.
  LeafVerdict inside{LeafClass::Inside, -1};
  if (needs_.still) {
    for (const Term& t : terms) {
      if (!t.still) return {LeafClass::Evaluate};
    }
  }
  if (!needs_.winner) return inside;
  for (const Term& a : terms) {
    bool alone = a.lo > 0;
    for (const Term& b : terms) {
      if (&b == &a) continue;
      // W beats every other component everywhere (with the roundings' margin), and no
      // component blendable with it adds a positive field (its colour would mix in).
      const double margin = (a.count + b.count) * fixedUnit_ + 1e-12;
      if (!(a.lo - margin > b.hi) || (blending_.blendable(a.component, b.component) && b.hi > 0)) {
        alone = false;
        break;
      }
    }
    if (alone) {
      inside.winner = a.component;
      return inside;
    }
  }
  return {LeafClass::Evaluate};
}

}  // namespace clay::vdb
