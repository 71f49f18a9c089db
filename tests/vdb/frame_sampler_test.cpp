// SPDX-License-Identifier: Apache-2.0
#include "vdb/frame_sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/field.h"
#include "tests/core/test_support.h"
#include "tests/vdb/vdb_test_support.h"

namespace clay {
namespace {

using openvdb::Coord;

const char* kExamples[] = {"dancer.model",
                           "collision-two.model",
                           "collision-three.model",
                           "self-collision.model",
                           "hip-legs.model",
                           "two-objects-blend-all.model",
                           "arm.model",
                           "segments.model"};

double voxelSizeFor(const Scene& scene, double cells) {
  const Aabb b = scene.influenceBounds();
  return (b.max - b.min).maxCoeff() / cells;
}

Vec3 centre(const Coord& c, double h) {
  return Vec3(c.x() * h, c.y() * h, c.z() * h);
}

class SamplerOnExample : public ::testing::TestWithParam<const char*> {};

TEST_P(SamplerOnExample, VoxelsHoldTheSceneFieldAtTheirCentres) {
  const Scene scene = test::loadExample(GetParam());
  const double h = voxelSizeFor(scene, 48);
  vdb::FrameSampler sampler{vdb::SamplerOptions(h)};
  const auto stats = sampler.sampleFull(scene);
  const auto& g = sampler.frame();
  ASSERT_GT(stats.activeVoxels, 0u);
  const SceneField field(scene);
  auto comp = g.component->getConstAccessor();
  auto surface = g.surface->getConstAccessor();
  const float w = float(sampler.options().halfWidth * h);
  size_t checked = 0;
  for (auto it = g.field->cbeginValueOn(); it; ++it, ++checked) {
    const Vec3 p = centre(it.getCoord(), h);
    const FieldSample want = field.sample(p);
    // Fixed-point sums differ from double sums by < 1e-9; the grid stores floats.
    ASSERT_NEAR(*it, want.value, 1e-6 * (1.0 + std::abs(want.value))) << p.transpose();
    // `component` is kept over the band and the inside only (phi < w).
    if (!comp.isValueOn(it.getCoord())) {
      ASSERT_EQ(comp.getValue(it.getCoord()), -1);
      ASSERT_EQ(surface.getValue(it.getCoord()), w) << p.transpose();
      continue;
    }
    const int got = comp.getValue(it.getCoord());
    if (got != want.component) {
      // Only where two components' fields tie to within the fixed-point resolution.
      const auto values = field.componentValues(p);
      double fGot = 0, fWant = 0;
      for (const auto& v : values) {
        if (v.component == got) fGot = v.f;
        if (v.component == want.component) fWant = v.f;
      }
      ASSERT_NEAR(fGot, fWant, 1e-8) << p.transpose();
    }
  }
  EXPECT_EQ(checked, stats.activeVoxels);
}

TEST_P(SamplerOnExample, ActiveExactlyWhereSomePrimitiveInfluences) {
  const Scene scene = test::loadExample(GetParam());
  const double h = voxelSizeFor(scene, 40);
  vdb::FrameSampler sampler{vdb::SamplerOptions(h)};
  sampler.sampleFull(scene);
  const SceneField field(scene);
  const Aabb b = scene.influenceBounds();
  std::mt19937 rng(7);
  auto acc = sampler.frame().field->getConstAccessor();
  int inside = 0;
  for (int i = 0; i < 20000; ++i) {
    Coord c;
    for (int a = 0; a < 3; ++a) {
      c[a] = std::uniform_int_distribution<int>(int(std::floor(b.min[a] / h)) - 1,
                                                int(std::ceil(b.max[a] / h)) + 1)(rng);
    }
    const bool influenced = !field.componentValues(centre(c, h)).empty();
    inside += influenced;
    ASSERT_EQ(acc.isValueOn(c), influenced) << c;
    if (!influenced) {
      ASSERT_EQ(acc.getValue(c), 0.0f);
      ASSERT_EQ(sampler.frame().component->getConstAccessor().getValue(c), -1);
    }
  }
  EXPECT_GT(inside, 100);
}

INSTANTIATE_TEST_SUITE_P(Examples, SamplerOnExample, ::testing::ValuesIn(kExamples));

// The grids honour the scene's contact rule through combineTerms: `contact max` and the rim
// blend of `smooth R` (whose gradients the sampler takes from the primitives).
TEST(SamplerContact, VoxelsHoldTheSceneFieldUnderMaxAndTheRimBlend) {
  for (const char* name :
       {"collision-three.model", "collision-four.model", "self-collision.model"}) {
    for (const ContactOptions contact :
         {ContactOptions{ContactRule::Max, 0.0}, ContactOptions{ContactRule::Max, 0.5},
          ContactOptions{ContactRule::Overlap, 0.0}, ContactOptions{ContactRule::Sum, 0.5}}) {
      SCOPED_TRACE(std::string(name) + " smooth " + std::to_string(contact.smooth));
      Scene scene = test::loadExample(name);
      scene.contact = contact;
      const double h = voxelSizeFor(scene, 40);
      vdb::FrameSampler sampler{vdb::SamplerOptions(h)};
      sampler.sampleFull(scene);
      const SceneField field(scene);
      int blended = 0;
      for (auto it = sampler.frame().field->cbeginValueOn(); it; ++it) {
        const FieldSample want = field.sample(centre(it.getCoord(), h));
        ASSERT_NEAR(*it, want.value, 1e-6 * (1.0 + std::abs(want.value)));
        blended += want.rimBlend > 0;
      }
      EXPECT_EQ(blended > 0, contact.smooth > 0);
    }
  }
}

TEST(FrameSampler, ColourOfALoneComponentIsItsColour) {
  const Scene s = test::assembleScene({{Primitive::point({0, 0, 0}, {PotentialKind::Pov, 2, 1})}});
  vdb::FrameSampler sampler{vdb::SamplerOptions(0.25)};
  sampler.sampleFull(s);
  const auto& k = s.components[0].colour;
  for (auto it = sampler.frame().colour->cbeginValueOn(); it; ++it) {
    ASSERT_FLOAT_EQ((*it)[0], float(k.r));
    ASSERT_FLOAT_EQ((*it)[1], float(k.g));
    ASSERT_FLOAT_EQ((*it)[2], float(k.b));
  }
  // A point potential of radius 2 at voxel 0.25: the lattice points strictly within 8
  // voxels of the origin.
  std::uint64_t want = 0;
  for (int x = -8; x <= 8; ++x)
    for (int y = -8; y <= 8; ++y)
      for (int z = -8; z <= 8; ++z) want += x * x + y * y + z * z < 64;
  EXPECT_EQ(sampler.frame().field->activeVoxelCount(), want);
}

TEST(FrameSampler, ColourBlendsByFieldValue) {
  // Two blendable components meeting at the origin's plane: equal weights there.
  const Potential pot(PotentialKind::Pov, 2, 1);
  const Scene s = test::assembleScene(
      {{Primitive::point({-1, 0, 0}, pot)}, {Primitive::point({1, 0, 0}, pot)}}, {{0, 1}});
  vdb::FrameSampler sampler{vdb::SamplerOptions(0.25)};
  sampler.sampleFull(s);
  const openvdb::Vec3s got = sampler.frame().colour->getConstAccessor().getValue(Coord(0));
  const auto& a = s.components[0].colour;
  const auto& b = s.components[1].colour;
  EXPECT_NEAR(got[0], 0.5 * (a.r + b.r), 1e-6);
  EXPECT_NEAR(got[1], 0.5 * (a.g + b.g), 1e-6);
}

TEST(FrameSampler, UnchangedSceneReevaluatesNothing) {
  const Scene scene = test::loadExample("dancer.model");
  vdb::FrameSampler sampler(vdb::SamplerOptions(voxelSizeFor(scene, 40)));
  EXPECT_TRUE(sampler.update(scene).full);
  const auto stats = sampler.update(scene);
  EXPECT_FALSE(stats.full);
  EXPECT_EQ(stats.changedPrimitives, 0u);
  EXPECT_EQ(stats.evaluations, 0u);
  EXPECT_EQ(stats.combinedVoxels, 0u);
}

TEST(FrameSampler, StructuralChangesResampleEverything) {
  const Potential pot(PotentialKind::Pov, 2, 1);
  const std::vector<std::vector<Primitive>> prims = {{Primitive::point({-1, 0, 0}, pot)},
                                                     {Primitive::point({1, 0, 0}, pot)}};
  vdb::FrameSampler sampler{vdb::SamplerOptions(0.25)};
  EXPECT_EQ(sampler.update(test::assembleScene(prims)).fullReason, "first frame");
  EXPECT_EQ(sampler.update(test::assembleScene(prims, {}, 0.6)).fullReason, "the isovalue changed");
  EXPECT_EQ(sampler.update(test::assembleScene(prims, {{0, 1}}, 0.6)).fullReason,
            "the blending graph changed");
  auto more = prims;
  more.push_back({Primitive::point({0, 3, 0}, pot)});
  EXPECT_EQ(sampler.update(test::assembleScene(more, {{0, 1}}, 0.6)).fullReason,
            "the component list changed");
  EXPECT_FALSE(sampler.update(test::assembleScene(more, {{0, 1}}, 0.6)).full);
}

// Under `contact max` every voxel of the union of the undeformed components (some F_C >=
// iso at its centre) is inside the grid's surface (density >= iso); under the thesis's sum
// the junctions of three or four are cavities, voxels of the union outside the surface.
TEST(SamplerContact, UnderMaxTheUnionOfTheComponentsIsInside) {
  for (const char* name :
       {"collision-three.model", "collision-four.model", "two-objects-self-collision.model"}) {
    SCOPED_TRACE(name);
    Scene scene = test::loadExample(name);
    const double h = voxelSizeFor(scene, 48);
    const SceneField field(scene);
    auto cavityVoxels = [&](ContactRule rule) {
      scene.contact.rule = rule;
      vdb::FrameSampler sampler{vdb::SamplerOptions(h)};
      sampler.sampleFull(scene);
      size_t cavity = 0, inUnion = 0;
      for (auto it = sampler.frame().field->cbeginValueOn(); it; ++it) {
        double largest = 0;
        for (const auto& t : field.componentValues(centre(it.getCoord(), h))) {
          largest = std::max(largest, t.f);
        }
        if (largest < scene.iso) continue;
        ++inUnion;
        cavity += double(*it) < scene.iso;
      }
      EXPECT_GT(inUnion, 1000u);
      return cavity;
    };
    EXPECT_EQ(cavityVoxels(ContactRule::Max), 0u);
    EXPECT_GT(cavityVoxels(ContactRule::Sum), 0u);
  }
}

}  // namespace
}  // namespace clay
