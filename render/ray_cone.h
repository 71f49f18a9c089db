// SPDX-License-Identifier: Apache-2.0
// Cones of rays from one point, for gathering once what a bundle of primary rays may meet:
// the exact tracer tests each primitive's bounding ball against a tile's cone instead of
// walking its BVH for every ray (render/exact_surface.h, render/exact_render.cpp).
#pragma once

#include "core/math.h"
#include "render/camera.h"

namespace clay::render {

/// Every ray from `apex` (t >= 0) whose direction is within the half angle of `axis`.
struct RayCone {
  Vec3 apex = Vec3::Zero();
  Vec3 axis{0, 0, -1};  ///< Unit length.
  double cosHalf = -1;  ///< cos and sin of the half angle (< 90 degrees unless `all`).
  double sinHalf = 0;
  bool all = true;  ///< Too wide to test (half angle near 90 degrees or more): every ball meets it.
};

/// The cone of the camera's primary rays through the continuous image rectangle
/// [x0, x1] x [y0, y1] (pixels), widened a little so that rounding never leaves a ray
/// outside. `b` must be camera.basis().
RayCone tileCone(const Camera& camera, const CameraBasis& b, double x0, double y0, double x1,
                 double y1);

/// Whether a ray of the cone may meet the ball (world centre and radius): never false when
/// one does; it may be true for a ball just outside.
bool coneMeetsBall(const RayCone& cone, const Vec3& centre, double radius);

}  // namespace clay::render
