// SPDX-License-Identifier: Apache-2.0
#include "core/math.h"

#include <gtest/gtest.h>

#include <cmath>

namespace clay {
namespace {

TEST(Math, RotationMatchesThePrintedCombinedMatrix) {
  // Thesis 3.2.3 prints M_R = M_Rx M_Ry M_Rz in closed form; compare entry by entry.
  const double ax = 17, ay = -41, az = 73;
  const Mat4 m = rotationMatrix(Vec3(ax, ay, az));
  const double cx = std::cos(radians(ax)), sx = std::sin(radians(ax));
  const double cy = std::cos(radians(ay)), sy = std::sin(radians(ay));
  const double cz = std::cos(radians(az)), sz = std::sin(radians(az));
  const double printed[3][3] = {
      {cy * cz, cy * sz, -sy},
      {sx * sy * cz - cx * sz, sx * sy * sz + cx * cz, sx * cy},
      {cx * sy * cz + sx * sz, cx * sy * sz - sx * cz, cx * cy},
  };
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m(r, c), printed[r][c], 1e-15) << r << c;
    EXPECT_EQ(m(r, 3), 0.0);
    EXPECT_EQ(m(3, r), 0.0);
  }
  EXPECT_EQ(m(3, 3), 1.0);
}

TEST(Math, RowVectorsRotateAsThePrintedMatrices) {
  // [0 1 0] * M_Rx(90) is M_Rx's second row: (0, cos, sin) = (0, 0, 1).
  const Vec3 y = transformPoint(Vec3(0, 1, 0), rotationX(90));
  EXPECT_NEAR((y - Vec3(0, 0, 1)).norm(), 0.0, 1e-15);
  const Vec3 x = transformPoint(Vec3(1, 0, 0), rotationZ(90));
  EXPECT_NEAR((x - Vec3(0, 1, 0)).norm(), 0.0, 1e-15);
  const Vec3 z = transformPoint(Vec3(0, 0, 1), rotationY(90));
  EXPECT_NEAR((z - Vec3(1, 0, 0)).norm(), 0.0, 1e-15);
}

TEST(Math, MatricesComposeInTheOrderTheyApply) {
  // p * R * T rotates first, then translates.
  const Mat4 m = rotationZ(90) * translationMatrix(Vec3(10, 0, 0));
  const Vec3 p = transformPoint(Vec3(1, 0, 0), m);
  EXPECT_NEAR((p - Vec3(10, 1, 0)).norm(), 0.0, 1e-14);
}

TEST(Math, AabbOverlapAndContainment) {
  Aabb a;
  EXPECT_TRUE(a.empty());
  a.extend(Vec3(0, 0, 0));
  a.extend(Vec3(1, 2, 3));
  EXPECT_FALSE(a.empty());
  EXPECT_TRUE(a.contains(Vec3(0.5, 1, 3)));
  EXPECT_FALSE(a.contains(Vec3(0.5, 1, 3.01)));
  Aabb b;
  b.extend(Vec3(1, 2, 3));
  b.extend(Vec3(4, 4, 4));
  EXPECT_TRUE(a.overlaps(b));  // touching faces overlap
  Aabb c;
  c.extend(Vec3(1.01, 0, 0));
  EXPECT_FALSE(a.overlaps(c));
}

}  // namespace
}  // namespace clay
