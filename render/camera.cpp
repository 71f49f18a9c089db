// SPDX-License-Identifier: Apache-2.0
#include "render/camera.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace clay::render {

namespace {

double tanHalfFov(double fovDeg) {
  return std::tan(radians(fovDeg) / 2);
}

void checkFov(double fovDeg) {
  if (!(fovDeg > 0 && fovDeg < 180)) {
    throw ModelError("camera: vertical field of view must be in (0, 180) degrees, got " +
                     std::to_string(fovDeg));
  }
}

// An up vector usable with `forward`: the given one unless (nearly) parallel. Then a view
// along y (top or bottom view) puts -z (the back) at the top of the image when looking
// down; any other view takes the world axis least aligned with forward.
Vec3 usableUp(const Vec3& forward, const Vec3& up) {
  const Vec3 side = forward.cross(up);
  if (side.squaredNorm() > 1e-12 * up.squaredNorm() && up.squaredNorm() > 0) return up;
  const Vec3 a = forward.cwiseAbs();
  if (a.y() >= a.x() && a.y() >= a.z()) return Vec3(0, 0, forward.y() < 0 ? -1 : 1);
  if (a.x() <= a.y() && a.x() <= a.z()) return Vec3::UnitX();
  if (a.y() <= a.z()) return Vec3::UnitY();
  return Vec3::UnitZ();
}

}  // namespace

void Camera::validate() const {
  if (!isFinite(eye) || !isFinite(target) || !isFinite(up)) {
    throw ModelError("camera: eye, target and up must be finite");
  }
  if ((target - eye).squaredNorm() == 0) throw ModelError("camera: eye and target coincide");
  checkFov(fovDeg);
  if (width <= 0 || height <= 0) {
    throw ModelError("camera: image size must be positive, got " + std::to_string(width) + "x" +
                     std::to_string(height));
  }
}

CameraBasis Camera::basis() const {
  CameraBasis b;
  b.forward = (target - eye).normalized();
  b.right = b.forward.cross(usableUp(b.forward, up)).normalized();
  b.up = b.right.cross(b.forward);
  b.tanHalfFov = tanHalfFov(fovDeg);
  return b;
}

Ray Camera::primaryRay(double px, double py) const {
  return primaryRay(basis(), px, py);
}

Ray Camera::primaryRay(const CameraBasis& b, double px, double py) const {
  const double th = b.tanHalfFov;
  const double aspect = double(width) / double(height);
  // Image plane at distance 1: the vertical extent is [-th, th], top row first.
  const double sx = (2 * px / double(width) - 1) * th * aspect;
  const double sy = (1 - 2 * py / double(height)) * th;
  Ray ray;
  ray.origin = eye;
  ray.direction = (b.forward + sx * b.right + sy * b.up).normalized();
  return ray;
}

std::optional<Eigen::Vector2d> Camera::project(const Vec3& p) const {
  const CameraBasis b = basis();
  const Vec3 d = p - eye;
  const double z = d.dot(b.forward);
  if (!(z > 0)) return std::nullopt;
  const double th = tanHalfFov(fovDeg);
  const double aspect = double(width) / double(height);
  const double sx = d.dot(b.right) / z, sy = d.dot(b.up) / z;
  return Eigen::Vector2d((sx / (th * aspect) + 1) * double(width) / 2,
                         (1 - sy / th) * double(height) / 2);
}

Camera framing(const Aabb& bounds, int width, int height, double fovDeg, Vec3 viewDirection) {
  if (bounds.empty()) throw ModelError("camera framing: the bounds are empty");
  if (!isFinite(viewDirection) || viewDirection.squaredNorm() == 0) {
    throw ModelError("camera framing: the view direction must be a finite non-zero vector");
  }
  checkFov(fovDeg);
  if (width <= 0 || height <= 0) throw ModelError("camera framing: image size must be positive");
  const Vec3 centre = (bounds.min + bounds.max) / 2;
  double radius = (bounds.max - bounds.min).norm() / 2;
  if (!(radius > 0)) radius = 1;
  // The sphere fits when its angular radius asin(r / d) is at most the smaller half-fov.
  const double th = tanHalfFov(fovDeg);
  const double halfAngle = std::atan(th * std::min(1.0, double(width) / double(height)));
  const double distance = 1.05 * radius / std::sin(halfAngle);
  Camera camera;
  camera.width = width;
  camera.height = height;
  camera.fovDeg = fovDeg;
  camera.target = centre;
  camera.eye = centre - distance * viewDirection.normalized();
  camera.up = usableUp(viewDirection.normalized(), Vec3::UnitY());
  return camera;
}

}  // namespace clay::render
