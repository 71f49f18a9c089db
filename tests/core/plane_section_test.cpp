// SPDX-License-Identifier: Apache-2.0
// Plane sections (core/plane_section.h): axis planes label world coordinates, arbitrary
// planes are orthonormal, and the cut of an area of influence is a circle of radius
// sqrt(R² - d²) for a point and lies exactly at distance R from a segment.
#include "core/plane_section.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace clay {
namespace {

TEST(PlaneSection, AxisPlanesUseWorldCoordinates) {
  const SlicePlane x = axisPlane(0, 1.5), y = axisPlane(1, -2), z = axisPlane(2, 0.25);
  const Vec3 p(3, 4, 5);
  EXPECT_EQ(x.coordinates(p), Eigen::Vector2d(5, 4));  // (z, y)
  EXPECT_EQ(y.coordinates(p), Eigen::Vector2d(3, 5));  // (x, z)
  EXPECT_EQ(z.coordinates(p), Eigen::Vector2d(3, 4));  // (x, y)
  EXPECT_DOUBLE_EQ(x.signedDistance(Vec3(1.5, 9, 9)), 0);
  EXPECT_DOUBLE_EQ(z.signedDistance(Vec3(0, 0, 1.25)), 1);
  EXPECT_EQ(axisFromName("Y"), 1);
  EXPECT_FALSE(axisFromName("w"));
  EXPECT_FALSE(axisFromName("xy"));
}

TEST(PlaneSection, PlaneThroughAPointIsOrthonormal) {
  const SlicePlane p = planeThrough(Vec3(1, 2, 3), Vec3(1, 1, 0.2));
  EXPECT_NEAR(p.u.norm(), 1, 1e-15);
  EXPECT_NEAR(p.v.norm(), 1, 1e-15);
  EXPECT_NEAR(p.u.dot(p.v), 0, 1e-15);
  EXPECT_NEAR(p.normal().dot(Vec3(1, 1, 0.2).normalized()), 1, 1e-15);
  EXPECT_EQ(p.coordinates(Vec3(1, 2, 3)), Eigen::Vector2d(0, 0));
  EXPECT_THROW(planeThrough(Vec3::Zero(), Vec3::Zero()), ModelError);
}

TEST(PlaneSection, PointSectionIsTheCircleOfRadiusSqrtRSquaredMinusDSquared) {
  const Primitive p = Primitive::point(Vec3(1, 2, 0.6), Potential(PotentialKind::Pov, 1.0, 1));
  const auto outline = influenceSection(p, axisPlane(2, 0), 64);
  ASSERT_EQ(outline.size(), 64u);
  for (const auto& q : outline) EXPECT_NEAR((q - Eigen::Vector2d(1, 2)).norm(), 0.8, 1e-11);
  EXPECT_TRUE(influenceSection(p, axisPlane(2, 1.7)).empty());
}

TEST(PlaneSection, SegmentSectionLiesAtDistanceRFromTheGenerator) {
  const SlicePlane plane = planeThrough(Vec3(0, 0, 0), Vec3(0.2, 0.3, 1));
  const Primitive s =
      Primitive::segment(Vec3(-2, 0, -0.5), Vec3(2, 1, 0.8), Potential(PotentialKind::Pov, 1.2, 1));
  const auto outline = influenceSection(s, plane);
  ASSERT_FALSE(outline.empty());
  for (const auto& q : outline) {
    EXPECT_NEAR(std::sqrt(s.distanceSquared(plane.point(q.x(), q.y()))), 1.2, 1e-10);
  }
}

}  // namespace
}  // namespace clay
