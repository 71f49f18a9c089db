// SPDX-License-Identifier: Apache-2.0
// The frame's `surface` level set (FrameSampler), against closed forms and the field.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/test_support.h"
#include "tests/vdb/vdb_test_support.h"
#include "vdb/frame_sampler.h"

namespace clay {
namespace {

TEST(Surface, IsTheSignedDistanceToALoneBlobsIsoSphere) {
  const Potential pot(PotentialKind::Pov, 2.0, 1.0);
  const Scene s = test::assembleScene({{Primitive::point({0.3, -0.2, 0.1}, pot)}}, {}, 0.5);
  const double h = 0.05;
  vdb::FrameSampler sampler{vdb::SamplerOptions(h)};
  sampler.sampleFull(s);
  const auto& surface = sampler.frame().surface;  // half-width 3 voxels by default
  EXPECT_EQ(surface->getGridClass(), openvdb::GRID_LEVEL_SET);
  EXPECT_FLOAT_EQ(surface->background(), float(3.0 * h));
  EXPECT_DOUBLE_EQ(surface->voxelSize()[0], h);
  const double rIso = *pot.isoRadius(s.iso);
  size_t near = 0;
  for (auto it = surface->cbeginValueOn(); it; ++it) {
    const openvdb::Vec3d p = surface->indexToWorld(it.getCoord());
    const double d = (Vec3(p.x(), p.y(), p.z()) - Vec3(0.3, -0.2, 0.1)).norm() - rIso;
    ASSERT_LE(std::abs(*it), 3.0 * h + 1e-6);
    if (std::abs(d) < 2.0 * h) {
      ++near;
      // Marching-cubes facets on a sphere of 25 voxels radius: within a tenth of a voxel.
      ASSERT_NEAR(*it, d, 0.1 * h) << it.getCoord();
    }
  }
  EXPECT_GT(near, 10000u);
}

TEST(Surface, NegativeInsideWhereTheDensityExceedsIso) {
  const Scene s = test::loadExample("collision-two.model");
  vdb::FrameSampler sampler{vdb::SamplerOptions(0.1)};
  sampler.sampleFull(s);
  const auto& density = *sampler.frame().field;
  const auto& surface = sampler.frame().surface;
  auto acc = density.getConstAccessor();
  size_t checked = 0;
  for (auto it = surface->cbeginValueOn(); it; ++it) {
    const float f = acc.getValue(it.getCoord());
    // More than a voxel from the surface the sign must agree (within a voxel, marching
    // cubes cuts the corner where the contact plane meets the outer surface in a crease).
    // The contact plane, where the field is exactly Iso between two insides, is inside.
    if (std::abs(*it) < 0.1f || double(f) == s.iso) continue;
    ++checked;
    ASSERT_EQ(*it<0.0f, double(f)> s.iso) << it.getCoord() << " " << f << " " << *it;
  }
  EXPECT_GT(checked, 1000u);
}

}  // namespace
}  // namespace clay
