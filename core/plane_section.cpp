// SPDX-License-Identifier: Apache-2.0
#include "core/plane_section.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/error.h"

namespace clay {

SlicePlane axisPlane(int axis, double at) {
  SlicePlane p;
  // (u, v) per axis; normals are then -x, -y, +z (u x v), views from -x, -y and +z.
  static const int kU[3] = {2, 0, 0}, kV[3] = {1, 2, 1};
  p.u = Vec3::Unit(kU[axis]);
  p.v = Vec3::Unit(kV[axis]);
  p.origin = Vec3::Zero();
  p.origin[axis] = at;
  return p;
}

SlicePlane planeThrough(const Vec3& point, const Vec3& normal) {
  if (!point.allFinite() || !normal.allFinite() || !(normal.squaredNorm() > 0)) {
    throw ModelError("slice plane: the point must be finite and the normal non-zero");
  }
  const Vec3 n = normal.normalized();
  int least = 0;
  for (int a = 1; a < 3; ++a) {
    if (std::abs(n[a]) < std::abs(n[least])) least = a;
  }
  SlicePlane p;
  p.origin = point;
  p.u = (Vec3::Unit(least) - n[least] * n).normalized();
  p.v = n.cross(p.u);
  return p;
}

std::optional<int> axisFromName(const std::string& name) {
  if (name.size() != 1) return std::nullopt;
  const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(name[0])));
  if (c < 'x' || c > 'z') return std::nullopt;
  return c - 'x';
}

std::vector<Eigen::Vector2d> influenceSection(const Primitive& p, const SlicePlane& plane,
                                              int samples) {
  const double r = p.radius();
  // The generator point nearest the plane: an end, or where the segment crosses it.
  const double da = plane.signedDistance(p.center), db = plane.signedDistance(p.end);
  Vec3 nearest = std::abs(da) <= std::abs(db) ? p.center : p.end;
  if (p.generator == GeneratorKind::Segment && da * db < 0) {
    nearest = p.center + (da / (da - db)) * (p.end - p.center);
  }
  const double d = std::abs(plane.signedDistance(nearest));
  if (!(d < r)) return {};
  // Its projection is inside the (convex) section: march out from it along each direction.
  const Vec3 inner = nearest - plane.signedDistance(nearest) * plane.normal();
  const Eigen::Vector2d c = plane.coordinates(inner);
  const double far = r + (p.end - p.center).norm() + 1.0;
  std::vector<Eigen::Vector2d> out;
  out.reserve(static_cast<size_t>(samples));
  for (int k = 0; k < samples; ++k) {
    const double angle = 2 * M_PI * k / samples;
    const Vec3 dir = std::cos(angle) * plane.u + std::sin(angle) * plane.v;
    double lo = 0, hi = far;
    while (hi - lo > 1e-12 * r) {
      const double mid = 0.5 * (lo + hi);
      (p.distanceSquared(inner + mid * dir) < r * r ? lo : hi) = mid;
    }
    out.push_back(c + lo * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  return out;
}

}  // namespace clay
