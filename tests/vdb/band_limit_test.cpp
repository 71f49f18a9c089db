// SPDX-License-Identifier: Apache-2.0
// Band-limited sampling (vdb/leaf_bounds.h) against the reference that evaluates every leaf
// a primitive reaches (SamplerOptions::bandLimit = false): the same value and active state
// at every voxel of every grid, on the examples and on random scenes of every potential,
// segments and blending graphs; and fewer evaluations where the bounds settle leaves.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "core/scene_motion.h"
#include "tests/core/test_support.h"
#include "vdb/frame_sampler.h"

namespace clay::vdb {
namespace {

// Every voxel (of either grid's leaves and tiles) has the same value bits and state in both.
template <class GridT>
::testing::AssertionResult sameValues(const GridT* a, const GridT* b) {
  if (!a || !b) return a == b ? ::testing::AssertionSuccess() : ::testing::AssertionFailure();
  if (a->activeVoxelCount() != b->activeVoxelCount()) {
    return ::testing::AssertionFailure()
           << "active voxels " << a->activeVoxelCount() << " vs " << b->activeVoxelCount();
  }
  for (const GridT* g : {a, b}) {
    auto ta = a->getConstAccessor();
    auto tb = b->getConstAccessor();
    for (auto it = g->cbeginValueAll(); it; ++it) {
      // Inactive background tiles (which span the index space around the frame) are skipped:
      // both grids read the background there unless the other holds leaves, checked from
      // its side.
      if (it.getLevel() > 0 && !it.isValueOn() &&
          std::memcmp(&*it, &g->background(), sizeof g->background()) == 0) {
        continue;
      }
      const openvdb::CoordBBox box = it.getBoundingBox();
      for (auto c = box.begin(); c; ++c) {
        const auto x = ta.getValue(*c), y = tb.getValue(*c);
        if (std::memcmp(&x, &y, sizeof x) != 0 || ta.isValueOn(*c) != tb.isValueOn(*c)) {
          return ::testing::AssertionFailure()
                 << "at " << *c << ": " << x << (ta.isValueOn(*c) ? " on" : " off") << " vs " << y
                 << (tb.isValueOn(*c) ? " on" : " off");
        }
      }
    }
  }
  return ::testing::AssertionSuccess();
}

struct Pair {
  SampleStats limited, reference;
};

// Samples `scene` band-limited and not, and compares every grid.
Pair compare(const Scene& scene, double h, const SceneMotion* motion = nullptr) {
  SamplerOptions o(h);
  o.grids.field = false;
  FrameSampler limited(o);
  o.bandLimit = false;
  FrameSampler reference(o);
  Pair p{limited.sampleFull(scene, motion), reference.sampleFull(scene, motion)};
  const frames::Frame &a = limited.frame(), &b = reference.frame();
  EXPECT_TRUE(sameValues(a.density.get(), b.density.get())) << "density";
  EXPECT_TRUE(sameValues(a.surface.get(), b.surface.get())) << "surface";
  EXPECT_TRUE(sameValues(a.velocity.get(), b.velocity.get())) << "vel";
  EXPECT_TRUE(sameValues(a.colour.get(), b.colour.get())) << "Cd";
  EXPECT_TRUE(sameValues(a.component.get(), b.component.get())) << "component";
  EXPECT_FALSE(a.field) << "no raw field unless asked";
  return p;
}

class BandLimitOnExample : public ::testing::TestWithParam<const char*> {};

TEST_P(BandLimitOnExample, SameGridsAsEvaluatingEveryLeaf) {
  const Scene scene = test::loadExample(GetParam());
  const Aabb b = scene.influenceBounds();
  const double h = (b.max - b.min).maxCoeff() / 128;
  const Pair p = compare(scene, h);
  EXPECT_GT(p.limited.insideLeaves + p.limited.outsideLeaves, 0u);
  // At coarse voxels few leaves are settled, and the faces next to them cost a little.
  EXPECT_LT(double(p.limited.evaluations), 1.05 * double(p.reference.evaluations))
      << "leaves: " << p.limited.evaluatedLeaves << " evaluated, " << p.limited.insideLeaves
      << " inside, " << p.limited.outsideLeaves << " outside; " << p.limited.faceVoxels
      << " face voxels";
}

INSTANTIATE_TEST_SUITE_P(Examples, BandLimitOnExample,
                         ::testing::Values("dancer.model", "collision-two.model",
                                           "collision-three.model", "self-collision.model",
                                           "hip-legs.model", "two-objects-blend-all.model",
                                           "arm.model", "segments.model", "dino.model",
                                           "pinocchio.model", "tripod.model", "stickleg.model",
                                           "collision-four.model", "clay-chunk.model", "dali.model",
                                           "two-objects-self-collision.model"));

// A lone sphere at 80 voxels a radius: most leaves are settled, and the contributions are
// about twice the voxels written (measured 2026-12-23: 739,456 against 2,144,556 for every
// leaf, 364,060 voxels written).
TEST(BandLimit, ALoneFineSphereEvaluatesLittleMoreThanItWrites) {
  const Scene scene =
      test::assembleScene({{Primitive::point(Vec3(0.01, 0.02, 0.03), {PotentialKind::Pov, 2, 1})}});
  SamplerOptions o(0.025);
  o.grids = {true, true, false, false, false, false};  // density and surface
  FrameSampler limited(o);
  o.bandLimit = false;
  FrameSampler every(o);
  const SampleStats a = limited.sampleFull(scene), b = every.sampleFull(scene);
  EXPECT_TRUE(sameValues(limited.frame().surface.get(), every.frame().surface.get()));
  EXPECT_TRUE(sameValues(limited.frame().density.get(), every.frame().density.get()));
  EXPECT_GT(double(b.evaluations), 2.6 * double(a.evaluations));
  EXPECT_LT(double(a.evaluations), 2.2 * double(a.activeVoxels));
}

// Random scenes: every potential (Blinn's truncation jump included), segments, negative
// strengths, random blending graphs, and moving primitives for `vel`.
class BandLimitRandom : public ::testing::TestWithParam<unsigned> {};

TEST_P(BandLimitRandom, SameGridsAsEvaluatingEveryLeaf) {
  std::mt19937 rng(GetParam());
  const auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<>(lo, hi)(rng);
  };
  const PotentialKind kinds[] = {PotentialKind::Pov, PotentialKind::Wyvill,
                                 PotentialKind::Nishimura, PotentialKind::Blinn};
  std::vector<std::vector<Primitive>> prims(1 + rng() % 5);
  for (auto& comp : prims) {
    for (int k = 0, n = 1 + int(rng() % 6); k < n; ++k) {
      const double strength = rng() % 8 == 0 ? -uniform(0.2, 0.6) : uniform(0.6, 1.5);
      const Potential pot(kinds[rng() % 4], uniform(0.4, 1.4), strength,
                          rng() % 2 ? kDefaultBlinnBlobbiness : uniform(0.3, 20.0));
      const Vec3 a(uniform(-1.5, 1.5), uniform(-1.5, 1.5), uniform(-1.5, 1.5));
      comp.push_back(
          rng() % 3 == 0
              ? Primitive::segment(a, a + Vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)), pot)
              : Primitive::point(a, pot));
    }
  }
  std::vector<std::pair<int, int>> blendable;
  for (int a = 0; a < int(prims.size()); ++a) {
    for (int b = a + 1; b < int(prims.size()); ++b) {
      if (rng() % 2) blendable.emplace_back(a, b);
    }
  }
  const Scene scene = test::assembleScene(prims, blendable);
  Scene moved = scene;
  for (size_t i = 0; i < moved.primitives.size(); i += 2) {
    const Vec3 d(0.05, -0.02, 0.03);
    moved.primitives[i].center += d;
    moved.primitives[i].end += d;
  }
  const SceneMotion motion = estimateMotion(nullptr, scene, &moved, 24);
  compare(scene, 0.08, &motion);
  compare(scene, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Seeds, BandLimitRandom, ::testing::Range(1u, 41u));

}  // namespace
}  // namespace clay::vdb
