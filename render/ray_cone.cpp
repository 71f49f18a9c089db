// SPDX-License-Identifier: Apache-2.0
#include "render/ray_cone.h"

#include <algorithm>
#include <cmath>

namespace clay::render {

namespace {

// Added to a cone's half angle (radians) and, relative to the distance, to a ball's radius:
// far above double rounding of the tests, far below a pixel.
constexpr double kAngleMargin = 1e-7;
// Beyond this half angle a cone is taken as every direction.
constexpr double kWidestHalfAngle = 1.4;

}  // namespace

RayCone tileCone(const Camera& camera, const CameraBasis& b, double x0, double y0, double x1,
                 double y1) {
  RayCone cone;
  cone.apex = camera.eye;
  Vec3 corners[4];
  Vec3 sum = Vec3::Zero();
  int k = 0;
  for (const double y : {y0, y1}) {
    for (const double x : {x0, x1}) {
      corners[k] = camera.primaryRay(b, x, y).direction.normalized();
      sum += corners[k++];
    }
  }
  if (!(sum.squaredNorm() > 0)) return cone;
  cone.axis = sum.normalized();
  // The rays through a rectangle fill the pyramid of its corner rays, and the direction of
  // a pyramid furthest from an axis inside it is one of its edges.
  double cosMin = 1;
  for (const Vec3& c : corners) cosMin = std::min(cosMin, cone.axis.dot(c));
  const double half = std::acos(std::clamp(cosMin, -1.0, 1.0)) + kAngleMargin;
  if (!(half < kWidestHalfAngle)) return cone;
  cone.cosHalf = std::cos(half);
  cone.sinHalf = std::sin(half);
  cone.all = false;
  return cone;
}

bool coneMeetsBall(const RayCone& cone, const Vec3& centre, double radius) {
  if (cone.all) return true;
  const Vec3 toCentre = centre - cone.apex;
  const double r = radius + kAngleMargin * (toCentre.norm() + radius);
  // Eberly's test: the ball meets the cone iff its centre is in the cone moved back along
  // the axis by r / sin, and then either the centre is in front of the apex's polar cone or
  // the apex is inside the ball.
  const Vec3 d = centre - (cone.apex - (r / cone.sinHalf) * cone.axis);
  const double e = cone.axis.dot(d);
  if (!(e > 0) || e * e < d.squaredNorm() * cone.cosHalf * cone.cosHalf) return false;
  const double back = -cone.axis.dot(toCentre);
  if (back > 0 && back * back >= toCentre.squaredNorm() * cone.sinHalf * cone.sinHalf) {
    return toCentre.squaredNorm() <= r * r;
  }
  return true;
}

}  // namespace clay::render
