// SPDX-License-Identifier: Apache-2.0
#include "core/primitive.h"

#include <gtest/gtest.h>

#include <random>

namespace clay {
namespace {

const Potential kPov(PotentialKind::Pov, 3.0, 1.0);

TEST(Primitive, PointDistanceIsEuclidean) {
  const Primitive p = Primitive::point(Vec3(1, 2, 3), kPov);
  Vec3 g;
  EXPECT_DOUBLE_EQ(p.distance(Vec3(4, 6, 3), &g), 5.0);
  EXPECT_NEAR((g - Vec3(0.6, 0.8, 0)).norm(), 0.0, 1e-15);
  p.distance(Vec3(1, 2, 3), &g);
  EXPECT_EQ(g, Vec3::Zero());  // on the generator the gradient is taken as zero
}

TEST(Primitive, SegmentDistanceUsesTheClosestPoint) {
  const Primitive s = Primitive::segment(Vec3(0, 0, 0), Vec3(10, 0, 0), kPov);
  Vec3 g;
  EXPECT_DOUBLE_EQ(s.distance(Vec3(4, 3, 0), &g), 3.0);  // perpendicular foot inside
  EXPECT_NEAR((g - Vec3(0, 1, 0)).norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(s.distance(Vec3(-3, 4, 0), &g), 5.0);  // beyond the first end
  EXPECT_NEAR((g - Vec3(-0.6, 0.8, 0)).norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(s.distance(Vec3(13, 0, 4), nullptr), 5.0);  // beyond the second end
  EXPECT_EQ(s.closestPoint(Vec3(7, -2, 9)), Vec3(7, 0, 0));
}

TEST(Primitive, FieldIsPotentialOfDistance) {
  const Primitive s = Primitive::segment(Vec3(0, 0, 0), Vec3(0, 5, 0), kPov);
  EXPECT_DOUBLE_EQ(s.value(Vec3(1, 2.5, 0)), kPov.value(1.0));
  EXPECT_DOUBLE_EQ(s.value(Vec3(0, 7, 0)), kPov.value(2.0));
  EXPECT_EQ(s.value(Vec3(3, 2, 0)), 0.0);
}

TEST(Primitive, GradientMatchesFiniteDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  const Primitive prims[] = {
      Primitive::point(Vec3(0.3, -0.2, 0.1), Potential(PotentialKind::Pov, 3.0, 1.2)),
      Primitive::segment(Vec3(-1, 0, 0), Vec3(1, 1, 0), Potential(PotentialKind::Wyvill, 3, 1)),
      Primitive::segment(Vec3(0, -1, 0), Vec3(0, 2, 1), Potential(PotentialKind::Nishimura, 3, 1)),
      Primitive::point(Vec3(0, 0, 0), Potential(PotentialKind::Blinn, 3.5, 0.8, 5.0)),
  };
  for (const auto& prim : prims) {
    for (int i = 0; i < 200; ++i) {
      const Vec3 p(u(rng), u(rng), u(rng));
      const double r = prim.distance(p, nullptr);
      if (r > prim.radius() - 1e-3 || r < 1e-3) continue;
      Vec3 g;
      prim.valueAndGradient(p, g);
      const double h = 1e-6;
      for (int a = 0; a < 3; ++a) {
        Vec3 d = Vec3::Zero();
        d[a] = h;
        const double fd = (prim.value(p + d) - prim.value(p - d)) / (2 * h);
        EXPECT_NEAR(g[a], fd, 2e-7) << "axis " << a;
      }
    }
  }
}

TEST(Primitive, BoundsContainTheAreaOfInfluence) {
  const Primitive s = Primitive::segment(Vec3(1, 2, 3), Vec3(-2, 5, 3), kPov);
  const Aabb b = s.bounds();
  EXPECT_EQ(b.min, Vec3(-5, -1, 0));
  EXPECT_EQ(b.max, Vec3(4, 8, 6));
}

TEST(Primitive, RigidTransformPreservesTheField) {
  const Primitive s = Primitive::segment(Vec3(1, 0, 0), Vec3(2, 1, 0), kPov);
  const Mat4 m = rotationMatrix(Vec3(10, 20, 30)) * translationMatrix(Vec3(5, -3, 2));
  const Primitive t = s.transformed(m);
  for (const Vec3& p : {Vec3(1.5, 0.2, 0.3), Vec3(2, 2, 0), Vec3(0, 0, 1)}) {
    EXPECT_NEAR(t.value(transformPoint(p, m)), s.value(p), 1e-14);
  }
}

TEST(Primitive, ProblemsReportDegenerateInput) {
  EXPECT_FALSE(Primitive::point(Vec3(0, 0, 0), kPov).problem());
  EXPECT_TRUE(Primitive::point(Vec3(NAN, 0, 0), kPov).problem());
  EXPECT_TRUE(Primitive::point(Vec3(0, 0, 0), Potential(PotentialKind::Pov, 0, 1)).problem());
}

}  // namespace
}  // namespace clay
