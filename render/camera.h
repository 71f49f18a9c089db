// SPDX-License-Identifier: Apache-2.0
// A pinhole camera for the mesh renderer: primary rays through pixels and a framing that
// fits a box in view. Image coordinates are continuous pixels with x to the right and y
// down (row 0 at the top, as images are stored); pixel (x, y) covers [x, x+1) x [y, y+1),
// so its centre is (x + 0.5, y + 0.5).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <optional>

#include "core/math.h"

namespace clay::render {

/// A ray origin + t * direction (world units) for t in [tMin, tMax].
struct Ray {
  Vec3 origin = Vec3::Zero();
  Vec3 direction{0, 0, -1};  ///< Unit length for primary rays; t is then a distance.
  double tMin = 0;
};

/// The camera's orthonormal frame: `forward` towards the target, `right` and `up` spanning
/// the image plane (image x grows along right, image y along -up).
struct CameraBasis {
  Vec3 forward, right, up;
  double tanHalfFov = 0;  ///< tan(fovDeg / 2): the image plane's half height at distance 1.
};

struct Camera {
  Vec3 eye{0, 0, 5};
  Vec3 target{0, 0, 0};
  /// Approximate up; only its component orthogonal to the view direction matters. When it
  /// is parallel to the view direction a perpendicular axis is chosen instead.
  Vec3 up{0, 1, 0};
  double fovDeg = 40;  ///< Vertical field of view in degrees, in (0, 180).
  int width = 640, height = 480;

  /// Throws ModelError when eye == target, the fov is outside (0, 180) degrees, a size is
  /// not positive or a vector is not finite. The other functions assume a valid camera.
  void validate() const;

  /// The camera frame (see CameraBasis).
  CameraBasis basis() const;

  /// The ray from the eye through the image point (px, py) in continuous pixel coordinates
  /// (pass x + sx, y + sy with sub-pixel offsets sx, sy in [0, 1)); unit direction, tMin 0.
  Ray primaryRay(double px, double py) const;
  /// The same ray with the frame computed once by the caller (`b` must be basis()), for
  /// loops over many pixels.
  Ray primaryRay(const CameraBasis& b, double px, double py) const;

  /// Where the world point `p` lands in continuous pixel coordinates (possibly outside the
  /// image); nullopt when p is not in front of the eye.
  std::optional<Eigen::Vector2d> project(const Vec3& p) const;
};

/// A camera of the given image size and vertical fov (degrees) looking along
/// `viewDirection` (world, need not be unit; default -z, the thesis's front view) at the
/// centre of `bounds`, as close as possible while the bounds' bounding sphere stays in view
/// both vertically and horizontally, with a 5% margin. Throws ModelError for empty bounds,
/// a zero view direction or a fov outside (0, 180); a point-like box gets a radius of 1.
Camera framing(const Aabb& bounds, int width, int height, double fovDeg,
               Vec3 viewDirection = Vec3(0, 0, -1));

}  // namespace clay::render
