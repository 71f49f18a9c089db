// SPDX-License-Identifier: Apache-2.0
#include "render/ray_influence.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace clay::render {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// {t : A t² + B t + C < 0} for A >= 0 as [t0, t1]; false when empty.
bool quadraticBelow(double A, double B, double C, double& t0, double& t1) {
  if (!(A > 0)) {
    if (C < 0) {
      t0 = -kInf;
      t1 = kInf;
      return true;
    }
    return false;
  }
  const double disc = B * B - 4 * A * C;
  if (!(disc > 0)) return false;
  const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
  double x0 = q / A, x1 = q != 0 ? C / q : -x0;
  if (x0 > x1) std::swap(x0, x1);
  t0 = x0;
  t1 = x1;
  return true;
}

// v without its component along the segment direction s.
Vec3 perpendicular(const Vec3& v, const RayPrimitive& p) {
  return v - (v.dot(p.d) / p.length2) * p.d;
}

}  // namespace

// Where the area of influence of p (a ball or a capsule, both convex) holds the ray.
RayPrimitive::RayPrimitive(const Primitive& p, int owner)
    : PackedPrimitive(p, owner),
      polynomial(p.potential.kind() == PotentialKind::Pov ||
                 p.potential.kind() == PotentialKind::Wyvill),
      centre(a + 0.5 * d),
      boundRadius(0.5 * std::sqrt(length2) + p.radius()) {}

bool influenceInterval(const RayPrimitive& p, const Ray& ray, double& t0, double& t1) {
  const Vec3& d = ray.direction;
  auto ball = [&](const Vec3& c, double& u0, double& u1) {
    const Vec3 e = ray.origin - c;
    return quadraticBelow(d.dot(d), 2 * e.dot(d), e.dot(e) - p.radius2, u0, u1);
  };
  if (p.length2 == 0) return ball(p.a, t0, t1);
  t0 = kInf;
  t1 = -kInf;
  double u0, u1;
  for (const Vec3& c : {p.a, Vec3(p.a + p.d)}) {
    if (ball(c, u0, u1)) {
      t0 = std::min(t0, u0);
      t1 = std::max(t1, u1);
    }
  }
  const Vec3 e = ray.origin - p.a;
  const Vec3 ep = perpendicular(e, p), dp = perpendicular(d, p);
  if (quadraticBelow(dp.dot(dp), 2 * ep.dot(dp), ep.dot(ep) - p.radius2, u0, u1)) {
    // Cut by the slab 0 <= lambda(t) <= 1 of the segment's parameter.
    const double ds = d.dot(p.d), es = e.dot(p.d);
    double l0 = -kInf, l1 = kInf;
    if (ds != 0) {
      l0 = -es / ds;
      l1 = (p.length2 - es) / ds;
      if (l0 > l1) std::swap(l0, l1);
    } else if (es < 0 || es > p.length2) {
      l0 = kInf;
    }
    u0 = std::max(u0, l0);
    u1 = std::min(u1, l1);
    if (u0 < u1) {
      t0 = std::min(t0, u0);
      t1 = std::max(t1, u1);
    }
  }
  return t0 < t1;
}

// The field of p along the ray as a polynomial in u = t - tm, valid while the closest
// generator point stays in the regime (end a, interior, end b) it is in at tm.
Polynomial primitivePolynomial(const RayPrimitive& p, const Ray& ray, double tm) {
  const Vec3& d = ray.direction;
  Vec3 e = ray.origin + tm * d - p.a, dir = d;
  if (p.length2 > 0) {
    const double lambda = e.dot(p.d) / p.length2;
    if (lambda >= 1) {
      e -= p.d;
    } else if (lambda > 0) {
      e = perpendicular(e, p);
      dir = perpendicular(d, p);
    }
  }
  Polynomial x;  // (r / R)²
  x.degree = 2;
  x.c = {e.dot(e) / p.radius2, 2 * e.dot(dir) / p.radius2, dir.dot(dir) / p.radius2};
  const double s = p.potential.strength();
  if (p.potential.kind() == PotentialKind::Pov) {
    // s (1 - x)² expanded: with q = 1 - x = q0 + q1 u + q2 u².
    const double q0 = 1 - x.c[0], q1 = -x.c[1], q2 = -x.c[2];
    Polynomial f;
    f.degree = 4;
    f.c = {s * q0 * q0,
           s * 2 * q0 * q1,
           s * (q1 * q1 + 2 * q0 * q2),
           s * 2 * q1 * q2,
           s * q2 * q2,
           0,
           0};
    return f;
  }
  // Wyvill: s (1 - 22/9 x + 17/9 x² - 4/9 x³), by Horner on polynomials.
  Polynomial h;
  h.c[0] = -4.0 / 9.0;
  h = h.times(x);
  h.c[0] += 17.0 / 9.0;
  h = h.times(x);
  h.c[0] += -22.0 / 9.0;
  h = h.times(x);
  h.c[0] += 1;
  for (double& c : h.c) c *= s;
  return h;
}

// The influence of p on [t0, t1] with the data of its field bound (see RayInfluence). The
// potentials decrease with distance (s g with g monotone), so a smallest distance bounds
// the field from above; negative strengths are bounded by 0.
RayInfluence boundedInfluence(const RayPrimitive& p, const Ray& ray, std::uint32_t id, double t0,
                              double t1) {
  RayInfluence in{id, t0, t1, 0, 0, 0, 0, p.length2 == 0};
  const double s = p.potential.strength();
  const Vec3& d = ray.direction;
  const Vec3 e = ray.origin - p.a;
  if (in.point) {
    in.A = d.dot(d);
    in.B = 2 * e.dot(d);
    in.C = e.dot(e);
    in.peak = s > 0 ? s : 0.0;
    return in;
  }
  if (!(s > 0)) return in;
  const Vec3 n = d.cross(p.d);
  const double n2 = n.squaredNorm();
  // Lines nearly parallel: the distance of the origin from the segment's line.
  const double dist2 = n2 > 1e-12 * d.squaredNorm() * p.length2 ? e.dot(n) * e.dot(n) / n2
                                                                : perpendicular(e, p).squaredNorm();
  in.peak = p.potential.valueSquared(dist2);
  return in;
}

bool rayInfluence(const RayPrimitive& p, const Ray& ray, std::uint32_t id, RayInfluence& out) {
  if (p.length2 > 0) {
    double t0, t1;
    if (!influenceInterval(p, ray, t0, t1)) return false;
    out = boundedInfluence(p, ray, id, t0, t1);
    return true;
  }
  // The same expressions as influenceInterval's ball and boundedInfluence's point.
  const Vec3& d = ray.direction;
  const Vec3 e = ray.origin - p.a;
  const double A = d.dot(d), B = 2 * e.dot(d), C = e.dot(e);
  double t0, t1;
  if (!quadraticBelow(A, B, C - p.radius2, t0, t1)) return false;
  const double s = p.potential.strength();
  out = RayInfluence{id, t0, t1, A, B, C, s > 0 ? s : 0.0, true};
  return true;
}

// The bound of the influence's field on [ta, tb] (within its interval).
double fieldBound(const RayInfluence& in, const RayPrimitive& p, double ta, double tb) {
  if (!in.point || in.peak == 0) return in.peak;
  const double t = std::clamp(-0.5 * in.B / in.A, ta, tb);
  return p.potential.valueSquared(std::max(0.0, (in.A * t + in.B) * t + in.C));
}

}  // namespace clay::render
