// SPDX-License-Identifier: Apache-2.0
#include "anim/distance_constraint.h"

#include <algorithm>
#include <cmath>

namespace clay::anim {
namespace {

// The lowest field on the segment between two generators d apart:
// min over x in [0, d] of f_a(x) + f_b(d - x). The sum need not be unimodal (a potential
// is concave near its generator and convex further out), so a dense scan finds the basin
// and a golden-section search polishes it.
double minimumAlongSegment(const Potential& a, const Potential& b, double d) {
  auto sum = [&](double x) { return a.value(x) + b.value(d - x); };
  constexpr int kSamples = 512;
  int best = 0;
  double bestValue = sum(0.0);
  for (int k = 1; k <= kSamples; ++k) {
    const double v = sum(d * k / kSamples);
    if (v < bestValue) {
      bestValue = v;
      best = k;
    }
  }
  double lo = d * std::max(0, best - 1) / kSamples;
  double hi = d * std::min(kSamples, best + 1) / kSamples;
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - phi * (hi - lo);
  double x2 = lo + phi * (hi - lo);
  double f1 = sum(x1);
  double f2 = sum(x2);
  for (int i = 0; i < 60 && hi - lo > 1e-12 * (1.0 + d); ++i) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - phi * (hi - lo);
      f1 = sum(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + phi * (hi - lo);
      f2 = sum(x2);
    }
  }
  return std::min({bestValue, f1, f2});
}

// The point at distance r from `centre` on the ray origin + t * dir (|dir| = 1, t >= 0)
// that the ray reaches last: the exit point when the origin is inside the sphere, the
// entry point (smaller root) when it starts outside and points at it.
Vec3 raySphere(const Vec3& origin, const Vec3& dir, const Vec3& centre, double r, bool inside) {
  const Vec3 oc = origin - centre;
  const double b = dir.dot(oc);
  const double c = oc.squaredNorm() - r * r;
  const double disc = std::max(0.0, b * b - c);
  const double root = std::sqrt(disc);
  const double t = inside ? -b + root : -b - root;
  return origin + std::max(0.0, t) * dir;
}

}  // namespace

double maxCoherenceDistance(const Potential& a, const Potential& b, double iso) {
  if (a.value(0.0) + b.value(0.0) < iso) return 0.0;
  // The lowest field is non-increasing in d (a longer segment only adds lower points), so
  // the largest d keeping it >= iso is found by bisection; at R_a + R_b it is 0.
  double lo = 0.0;
  double hi = a.radius() + b.radius();
  for (int i = 0; i < 100 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (minimumAlongSegment(a, b, mid) >= iso)
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

DistanceRange firmnessRange(double dInit, double dMax, Firmness firmness) {
  DistanceRange r;
  r.rMin = firmness.fMin * dInit;
  r.rMax = dMax + firmness.fMax * (dInit - dMax);
  r.rMax = std::max(r.rMax, dInit);
  return r;
}

FollowResult followMotion(const Vec3& pm0, const Vec3& pm1, const Vec3& pf0,
                          const DistanceRange& range) {
  FollowResult out{FollowAction::None, pf0};
  const Vec3 motion = pm1 - pm0;
  const double side = (pm0 - pf0).dot(motion);
  const double dist = (pm1 - pf0).norm();
  if (dist < range.rMin) {
    // Pushed away from the mover: along pm0 -> pf0 (the thesis), else pm1 -> pf0 when the
    // mover passed the follower or came from the side, else along the motion.
    Vec3 dir = pf0 - pm0;
    if (!(side < 0.0) || dir.squaredNorm() == 0.0) dir = pf0 - pm1;
    if (dir.squaredNorm() == 0.0) dir = motion;
    if (dir.squaredNorm() == 0.0) dir = Vec3::UnitY();
    dir.normalize();
    out.action = FollowAction::Push;
    out.position = raySphere(pf0, dir, pm1, range.rMin, /*inside=*/true);
  } else if (dist > range.rMax) {
    // Pulled towards the mover's new position; the ray from outside meets the sphere first
    // at distance dist - R_max. The same ray serves the sideways case.
    const Vec3 dir = (pm1 - pf0) / dist;
    out.action = FollowAction::Pull;
    out.position = raySphere(pf0, dir, pm1, range.rMax, /*inside=*/false);
  }
  return out;
}

Vec3 clampToShell(const Vec3& centre, const Vec3& p, const DistanceRange& range, bool* clamped) {
  const Vec3 v = p - centre;
  const double d = v.norm();
  double target = d;
  if (d < range.rMin)
    target = range.rMin;
  else if (d > range.rMax)
    target = range.rMax;
  if (clamped) *clamped = target != d;
  if (target == d) return p;
  const Vec3 dir = d > 0.0 ? Vec3(v / d) : Vec3(Vec3::UnitY());
  return centre + target * dir;
}

}  // namespace clay::anim
