// SPDX-License-Identifier: Apache-2.0
#include "vdb/union_band.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/field.h"
#include "core/scene_motion.h"
#include "tests/core/test_support.h"
#include "tests/vdb/vdb_test_support.h"
#include "vdb/frame_sampler.h"
#include "vdb/mesh.h"

namespace clay {
namespace {

// One POV ball of radius R and strength 1 at iso 0.5: the sphere of radius R sqrt(1 -
// sqrt(1/2)) (thesis 3.2.1).
class LoneBall : public ::testing::Test {
 protected:
  static constexpr double kVoxel = 0.05;
  const Vec3 centre{0.3, -0.2, 0.1};
  const Potential pot{PotentialKind::Pov, 2.0, 1.0};
  const Scene scene = test::assembleScene({{Primitive::point(centre, pot)}}, {}, 0.5);
  const double r = *pot.isoRadius(0.5);
  vdb::FrameSampler sampler{vdb::SamplerOptions(kVoxel)};
  void SetUp() override { sampler.sampleFull(scene); }
  double distance(const openvdb::Vec3d& p) const {
    return (Vec3(p.x(), p.y(), p.z()) - centre).norm() - r;
  }
};

TEST_F(LoneBall, DensityIsAFogOneInsideZeroOutside) {
  const auto& fog = *sampler.frame().density;
  EXPECT_EQ(fog.getGridClass(), openvdb::GRID_FOG_VOLUME);
  EXPECT_EQ(fog.background(), 0.0f);
  const openvdb::Coord c = fog.transform().worldToIndexCellCentered({0.3, -0.2, 0.1});
  EXPECT_EQ(fog.tree().getValue(c), 1.0f);
  size_t inside = 0, ramp = 0;
  for (auto it = fog.cbeginValueOn(); it; ++it) {
    ASSERT_GE(*it, 0.0f);
    ASSERT_LE(*it, 1.0f);
    const double d = distance(fog.indexToWorld(it.getCoord()));
    ASSERT_LT(d, 1.5 * kVoxel) << it.getCoord();  // nothing active well outside
    if (d < -1.5 * kVoxel) {
      ASSERT_EQ(*it, 1.0f) << it.getCoord();
      ++inside;
    } else {
      ++ramp;
    }
  }
  // Inside voxels are active tiles or voxels: count them from the active voxel count.
  EXPECT_GT(fog.activeVoxelCount(), 4.0 / 3.0 * 3.14159 * std::pow(r / kVoxel - 2, 3));
  EXPECT_GT(ramp, 1000u);
  (void)inside;
}

TEST_F(LoneBall, TheFogCrossesOneHalfOnTheSurface) {
  const auto& fog = *sampler.frame().density;
  auto acc = fog.getConstAccessor();
  // Along the axes from the centre's voxel, the linear interpolation of the 0.5 crossing.
  const openvdb::Coord c = fog.transform().worldToIndexCellCentered({0.3, -0.2, 0.1});
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      openvdb::Coord step(0, 0, 0);
      step[axis] = sign;
      openvdb::Coord p = c;
      while (acc.getValue(p + step) >= 0.5f) p += step;
      const double a = acc.getValue(p), b = acc.getValue(p + step);
      const openvdb::Vec3d wa = fog.indexToWorld(p), wb = fog.indexToWorld(p + step);
      const openvdb::Vec3d crossing = wa + (wb - wa) * ((a - 0.5) / (a - b));
      EXPECT_NEAR(distance(crossing), 0.0, 0.1 * kVoxel) << axis << " " << sign;
    }
  }
}

TEST_F(LoneBall, SurfaceIsTheSignedDistanceNearTheSphere) {
  const auto& surface = *sampler.frame().surface;
  EXPECT_EQ(surface.getGridClass(), openvdb::GRID_LEVEL_SET);
  EXPECT_FLOAT_EQ(surface.background(), float(3.0 * kVoxel));
  size_t near = 0;
  for (auto it = surface.cbeginValueOn(); it; ++it) {
    const double d = distance(surface.indexToWorld(it.getCoord()));
    ASSERT_LE(std::abs(*it), 3.0 * kVoxel + 1e-6);
    if (std::abs(d) < kVoxel) {
      ++near;
      // The first-order estimate (iso - U) / |grad U| on a sphere 25 voxels across.
      ASSERT_NEAR(*it, d, 0.05 * kVoxel) << it.getCoord();
    }
    // Far from the surface the band is clamped but keeps the sign.
    if (std::abs(d) > kVoxel) {
      ASSERT_EQ(*it < 0.0f, d < 0.0) << it.getCoord();
    }
  }
  EXPECT_GT(near, 10000u);
}

TEST(UnionBand, BandDistanceIsClampedAndSignedWhereTheGradientVanishes) {
  EXPECT_DOUBLE_EQ(vdb::bandDistance(0.5, 2.0, 0.5, 0.3), 0.0);
  EXPECT_DOUBLE_EQ(vdb::bandDistance(0.7, 2.0, 0.5, 0.3), -0.1);
  EXPECT_DOUBLE_EQ(vdb::bandDistance(0.3, 2.0, 0.5, 0.3), 0.1);
  EXPECT_DOUBLE_EQ(vdb::bandDistance(5.0, 2.0, 0.5, 0.3), -0.3);
  EXPECT_DOUBLE_EQ(vdb::bandDistance(0.9, 0.0, 0.5, 0.3), -0.3);
  EXPECT_DOUBLE_EQ(vdb::bandDistance(0.1, 0.0, 0.5, 0.3), 0.3);
}

TEST(UnionBand, ThreeCollidingBallsAreOneSphereLikePieceWithoutTheFieldsCavity) {
  // Fig 3.13: at the centre the thesis's deformed field is below iso (a cavity where the
  // three contact planes meet); the union's grids are inside there and mesh as one closed
  // genus-0 surface, while the field's isosurface has internal walls.
  const Scene s = test::loadExample("collision-three.model");
  const SceneField field(s);
  ASSERT_LT(field.value({0, 0, 0}), s.iso);
  vdb::FrameSampler sampler{vdb::SamplerOptions(0.08)};
  sampler.sampleFull(s);
  const frames::Frame& f = sampler.frame();
  EXPECT_LT(f.surface->tree().getValue(openvdb::Coord(0, 0, 0)), 0.0f);
  EXPECT_EQ(f.density->tree().getValue(openvdb::Coord(0, 0, 0)), 1.0f);
  const vdb::MeshStats fromSurface =
      vdb::meshStats(vdb::meshFromFrame(f, vdb::MeshSource::Surface, 0.0));
  EXPECT_TRUE(fromSurface.closed);
  EXPECT_EQ(fromSurface.components, 1);
  EXPECT_EQ(fromSurface.eulerCharacteristic, 2);
  const vdb::MeshStats fromDensity =
      vdb::meshStats(vdb::meshFromFrame(f, vdb::MeshSource::Density, 0.0));
  EXPECT_EQ(fromDensity.eulerCharacteristic, 2);
  const vdb::MeshStats fromField =
      vdb::meshStats(vdb::meshFromFrame(f, vdb::MeshSource::Field, 0.0));
  EXPECT_NE(fromField.eulerCharacteristic, 2);
}

Vec3 rotateZ(const Vec3& p, double angle) {
  return {std::cos(angle) * p.x() - std::sin(angle) * p.y(),
          std::sin(angle) * p.x() + std::cos(angle) * p.y(), p.z()};
}

TEST(UnionBand, VelOfATranslatingBallIsItsStepTimesTheFrameRate) {
  const Potential pot(PotentialKind::Pov, 1.0, 1.0);
  const Vec3 c(0.1, 0.2, 0.3), step(0.02, 0.0, -0.01);
  const auto ball = [&](double t) {
    return test::assembleScene({{Primitive::point(c + t * step, pot)}});
  };
  const Scene before = ball(-1), now = ball(0), after = ball(1);
  const SceneMotion motion = estimateMotion(&before, now, &after, 24.0);
  vdb::FrameSampler sampler{vdb::SamplerOptions(0.05)};
  sampler.sampleFull(now, &motion);
  const frames::Frame& f = sampler.frame();
  const openvdb::Vec3s expected(0.48f, 0.0f, -0.24f);
  EXPECT_EQ(f.velocity->getVectorType(), openvdb::VEC_CONTRAVARIANT_RELATIVE);
  ASSERT_GT(f.velocity->activeVoxelCount(), 1000u);
  for (auto it = f.velocity->cbeginValueOn(); it; ++it) {
    ASSERT_LT((*it - expected).length(), 1e-5f) << it.getCoord();
  }
  // Active wherever the fog or the level set is.
  auto vel = f.velocity->getConstAccessor();
  for (auto it = f.surface->cbeginValueOn(); it; ++it) ASSERT_TRUE(vel.isValueOn(it.getCoord()));
  for (auto it = f.density->cbeginValueOn(); it; ++it) ASSERT_TRUE(vel.isValueOn(it.getCoord()));
}

TEST(UnionBand, VelOfARotatingArmIsOmegaCrossR) {
  const Potential pot(PotentialKind::Pov, 0.6, 1.0);
  const auto arm = [&](double angle) {
    const Vec3 elbow = rotateZ({1.2, 0.1, 0.0}, angle), hand = rotateZ({1.9, 0.8, 0.3}, angle);
    return test::assembleScene({{Primitive::segment({0, 0, 0}, elbow, pot),
                                 Primitive::segment(elbow, hand, pot)}});
  };
  const double theta = 0.01, fps = 24.0;
  const Scene before = arm(-theta), now = arm(0), after = arm(theta);
  const SceneMotion motion = estimateMotion(&before, now, &after, fps);
  vdb::FrameSampler sampler{vdb::SamplerOptions(0.05)};
  sampler.sampleFull(now, &motion);
  const auto& vel = *sampler.frame().velocity;
  const Vec3 omega(0, 0, fps * std::sin(theta));
  size_t checked = 0;
  for (auto it = vel.cbeginValueOn(); it; ++it) {
    const openvdb::Vec3d w = vel.indexToWorld(it.getCoord());
    const Vec3 expected = omega.cross(Vec3(w.x(), w.y(), w.z()));
    const Vec3 got((*it).x(), (*it).y(), (*it).z());
    ASSERT_LT((got - expected).norm(), 1e-5 * (1.0 + expected.norm())) << it.getCoord();
    ++checked;
  }
  EXPECT_GT(checked, 1000u);
}

}  // namespace
}  // namespace clay
