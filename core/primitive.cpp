// SPDX-License-Identifier: Apache-2.0
#include "core/primitive.h"

#include <algorithm>
#include <cmath>

namespace clay {

Primitive Primitive::point(const Vec3& c, const Potential& p) {
  Primitive prim;
  prim.generator = GeneratorKind::Point;
  prim.center = c;
  prim.end = c;
  prim.potential = p;
  return prim;
}

Primitive Primitive::segment(const Vec3& a, const Vec3& b, const Potential& p) {
  Primitive prim;
  prim.generator = GeneratorKind::Segment;
  prim.center = a;
  prim.end = b;
  prim.potential = p;
  return prim;
}

std::optional<std::string> Primitive::problem() const {
  if (auto p = potential.problem()) return p->message;
  if (!isFinite(center) || !isFinite(end)) return std::string("position is not finite");
  return std::nullopt;
}

double Primitive::closestParameter(const Vec3& p) const {
  if (generator == GeneratorKind::Point) return 0.0;
  const Vec3 d = end - center;
  const double len2 = d.squaredNorm();
  if (len2 == 0.0) return 0.0;
  return std::clamp((p - center).dot(d) / len2, 0.0, 1.0);
}

Vec3 Primitive::closestPoint(const Vec3& p) const {
  if (generator == GeneratorKind::Point) return center;
  const double t = closestParameter(p);
  return center + t * (end - center);
}

double Primitive::distance(const Vec3& p, Vec3* gradient) const {
  const Vec3 delta = p - closestPoint(p);
  const double d = delta.norm();
  if (gradient) *gradient = d > 0.0 ? Vec3(delta / d) : Vec3::Zero();
  return d;
}

double Primitive::value(const Vec3& p) const {
  return potential.valueSquared(distanceSquared(p));
}

double Primitive::valueAndGradient(const Vec3& p, Vec3& gradient) const {
  const Vec3 delta = p - closestPoint(p);
  double f, slope;
  potential.evaluateSquared(delta.squaredNorm(), f, slope);
  gradient = slope * delta;
  return f;
}

Aabb Primitive::bounds() const {
  const Vec3 r = Vec3::Constant(potential.radius());
  Aabb box;
  box.min = center.cwiseMin(end) - r;
  box.max = center.cwiseMax(end) + r;
  return box;
}

Primitive Primitive::transformed(const Mat4& m) const {
  Primitive out = *this;
  out.center = transformPoint(center, m);
  out.end = transformPoint(end, m);
  return out;
}

}  // namespace clay
