// SPDX-License-Identifier: Apache-2.0
// Camera: projection conventions (centre, top row, y down) and framing.
#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace clay::render {
namespace {

Camera frontCamera() {
  Camera c;
  c.eye = Vec3(1, 2, 8);
  c.target = Vec3(1, 2, 3);
  c.fovDeg = 40;
  c.width = 640;
  c.height = 480;
  return c;
}

TEST(Camera, TargetProjectsToImageCentre) {
  Camera c = frontCamera();
  c.target = Vec3(2, -1, 0);  // an oblique view
  const auto p = c.project(c.target);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x(), 320.0, 1e-9);
  EXPECT_NEAR(p->y(), 240.0, 1e-9);
  const Ray r = c.primaryRay(320, 240);
  EXPECT_NEAR((r.direction - (c.target - c.eye).normalized()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.direction.norm(), 1.0, 1e-12);
  EXPECT_EQ(r.origin, c.eye);
}

TEST(Camera, EdgeOfVerticalFovIsTheTopRow) {
  const Camera c = frontCamera();
  // Just inside the upper edge of the fov: 19.95 degrees above the view axis.
  const double a = radians(19.95);
  const Vec3 p = c.eye + 3.0 * Vec3(0, std::sin(a), -std::cos(a));
  const auto q = c.project(p);
  ASSERT_TRUE(q.has_value());
  EXPECT_GE(q->y(), 0.0);
  EXPECT_LT(q->y(), 1.0);  // row 0: y goes down
  EXPECT_NEAR(q->x(), 320.0, 1e-9);
  // The ray through the top edge makes half the fov with the axis.
  const Ray top = c.primaryRay(320, 0);
  EXPECT_NEAR(std::acos(top.direction.dot(Vec3(0, 0, -1))), radians(20), 1e-12);
  EXPECT_GT(top.direction.y(), 0.0);
  // A point below the axis lands in the bottom half; one to the right in the right half.
  EXPECT_GT(c.project(c.eye + Vec3(0, -0.1, -1))->y(), 240.0);
  EXPECT_GT(c.project(c.eye + Vec3(0.1, 0, -1))->x(), 320.0);
}

TEST(Camera, ProjectInvertsPrimaryRay) {
  const Camera c = frontCamera();
  const Ray r = c.primaryRay(17.25, 401.5);
  const auto q = c.project(r.origin + 7.0 * r.direction);
  ASSERT_TRUE(q.has_value());
  EXPECT_NEAR(q->x(), 17.25, 1e-9);
  EXPECT_NEAR(q->y(), 401.5, 1e-9);
  EXPECT_FALSE(c.project(c.eye + Vec3(0, 0, 1)).has_value());  // behind the eye
}

TEST(Camera, FramingKeepsAllBoxCornersInside) {
  Aabb box;
  box.extend(Vec3(-3, 0.5, -1));
  box.extend(Vec3(2, 4, 6));
  const Vec3 views[] = {Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0, 1, 0),
                        Vec3(-1, -2, 0.5)};
  for (const Vec3& view : views) {
    for (auto [w, h] : {std::pair{640, 480}, std::pair{200, 600}}) {
      const Camera c = framing(box, w, h, 35, view);
      c.validate();
      EXPECT_NEAR((c.target - (box.min + box.max) / 2).norm(), 0.0, 1e-12);
      EXPECT_NEAR((c.target - c.eye).normalized().dot(view.normalized()), 1.0, 1e-12);
      double maxEdge = 0;  // how close the worst corner gets to the border, in pixels
      for (int k = 0; k < 8; ++k) {
        const Vec3 corner((k & 1) ? box.max.x() : box.min.x(), (k & 2) ? box.max.y() : box.min.y(),
                          (k & 4) ? box.max.z() : box.min.z());
        const auto q = c.project(corner);
        ASSERT_TRUE(q.has_value());
        EXPECT_GE(q->x(), 0.0);
        EXPECT_LT(q->x(), double(w));
        EXPECT_GE(q->y(), 0.0);
        EXPECT_LT(q->y(), double(h));
        maxEdge = std::max({maxEdge, std::abs(q->x() - w / 2.0) / (w / 2.0),
                            std::abs(q->y() - h / 2.0) / (h / 2.0)});
      }
      EXPECT_GT(maxEdge, 0.3) << "framing should not leave the box tiny";
    }
  }
}

TEST(Camera, InvalidCamerasAreRejected) {
  Camera c = frontCamera();
  c.target = c.eye;
  EXPECT_THROW(c.validate(), ModelError);
  c = frontCamera();
  c.fovDeg = 180;
  EXPECT_THROW(c.validate(), ModelError);
  c = frontCamera();
  c.height = 0;
  EXPECT_THROW(c.validate(), ModelError);
  EXPECT_THROW(framing(Aabb{}, 10, 10, 40), ModelError);
}

}  // namespace
}  // namespace clay::render
