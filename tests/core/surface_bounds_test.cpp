// SPDX-License-Identifier: Apache-2.0
// core/surface_bounds.h: the isosurface's box from a lattice, against the closed forms of a
// lone sphere and of two balls, and empty where nothing reaches iso.
#include "core/surface_bounds.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/test_support.h"

namespace clay {
namespace {

TEST(SurfaceBounds, ALoneSphereIsBoxedWithinACellOfItsIsoRadius) {
  const double r = 2.0, s = 1.0, iso = 0.5, rIso = r * std::sqrt(1 - std::sqrt(iso / s));
  const Vec3 c(0.3, -1.2, 4.0);
  const Scene scene = test::assembleScene({{Primitive::point(c, {PotentialKind::Pov, r, s})}},
                                          {}, iso);
  for (const int cells : {16, 64}) {
    SCOPED_TRACE(cells);
    const Aabb box = surfaceBounds(scene, cells);
    const double cell = 2 * r / cells;  // the influence box is the sphere's of radius R
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(box.min[a], c[a] - rIso, 1.5 * cell);
      EXPECT_NEAR(box.max[a], c[a] + rIso, 1.5 * cell);
      // Much tighter than the areas of influence (R = 2 against r_iso = 1.08).
      EXPECT_GT(box.min[a], c[a] - r + 0.5);
    }
  }
}

TEST(SurfaceBounds, TwoCollidingBallsAreTheUnionOfTheirSpheres) {
  // examples/collision-two.model: centres (-1.5, 0, 0) and (1.5, 0, 0), r_iso 2.165.
  const Scene scene = test::loadExample("collision-two.model");
  const Aabb box = surfaceBounds(scene);
  const double rIso = 4 * std::sqrt(1 - std::sqrt(0.5)), cell = 0.2;
  EXPECT_NEAR(box.max.x(), 1.5 + rIso, cell);
  EXPECT_NEAR(box.min.x(), -1.5 - rIso, cell);
  EXPECT_NEAR(box.max.y(), rIso, cell);
  EXPECT_NEAR(box.min.z(), -rIso, cell);
}

TEST(SurfaceBounds, NothingInsideGivesAnEmptyBox) {
  // A strength below iso: the field never reaches it.
  const Scene weak = test::assembleScene(
      {{Primitive::point(Vec3::Zero(), {PotentialKind::Pov, 2.0, 0.4})}}, {}, 0.5);
  EXPECT_TRUE(surfaceBounds(weak).empty());
}

}  // namespace
}  // namespace clay
