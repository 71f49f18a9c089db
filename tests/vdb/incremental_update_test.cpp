// SPDX-License-Identifier: Apache-2.0
// The incremental update against a full resample of the same frame, on random animations
// that move, resize, add and remove primitives, split regions and merge them.
#include <gtest/gtest.h>

#include <random>

#include "core/field.h"
#include "core/scene_motion.h"
#include "tests/vdb/vdb_test_support.h"
#include "vdb/frame_sampler.h"

namespace clay {
namespace {

struct RandomAnimation {
  std::mt19937 rng;
  std::vector<std::vector<Primitive>> prims;
  std::vector<std::pair<int, int>> blendable;

  explicit RandomAnimation(unsigned seed) : rng(seed) {
    const int components = 1 + int(rng() % 5);
    for (int c = 0; c < components; ++c) {
      prims.emplace_back();
      const int n = 1 + int(rng() % 5);
      for (int k = 0; k < n; ++k) prims[c].push_back(randomPrimitive());
    }
    for (int a = 0; a < components; ++a) {
      for (int b = a + 1; b < components; ++b) {
        if (rng() % 3 == 0) blendable.emplace_back(a, b);
      }
    }
  }

  double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng); }
  Vec3 randomPoint(double extent) {
    return Vec3(uniform(-extent, extent), uniform(-extent, extent), uniform(-extent, extent));
  }
  Potential randomPotential() {
    const PotentialKind kinds[] = {PotentialKind::Pov, PotentialKind::Wyvill,
                                   PotentialKind::Nishimura, PotentialKind::Blinn};
    return Potential(kinds[rng() % 4], uniform(0.4, 1.2), uniform(0.6, 1.5));
  }
  Primitive randomPrimitive() {
    if (rng() % 4 == 0) {
      const Vec3 a = randomPoint(1.5);
      return Primitive::segment(a, a + randomPoint(0.6), randomPotential());
    }
    return Primitive::point(randomPoint(1.5), randomPotential());
  }
  Primitive& pick() {
    std::vector<std::pair<size_t, size_t>> all;
    for (size_t c = 0; c < prims.size(); ++c)
      for (size_t k = 0; k < prims[c].size(); ++k) all.emplace_back(c, k);
    const auto [c, k] = all[rng() % all.size()];
    return prims[c][k];
  }
  size_t primitiveCount() const {
    size_t n = 0;
    for (const auto& p : prims) n += p.size();
    return n;
  }

  /// One frame's worth of changes.
  void step() {
    const int moves = 1 + int(rng() % 3);
    for (int i = 0; i < moves; ++i) {
      Primitive& p = pick();
      const Vec3 d = rng() % 6 == 0 ? randomPoint(2.5) : randomPoint(0.15);  // jumps split
      p.center += d;
      p.end += d;
    }
    switch (rng() % 6) {
      case 0: {  // resize or re-weight
        Primitive& p = pick();
        p.potential = Potential(p.potential.kind(), p.radius() * uniform(0.8, 1.25),
                                p.strength() * uniform(0.8, 1.2));
        break;
      }
      case 1:  // add
        prims[rng() % prims.size()].push_back(randomPrimitive());
        break;
      case 2: {  // remove, from anywhere in a component (later ranks shift)
        auto& comp = prims[rng() % prims.size()];
        if (!comp.empty() && primitiveCount() > 1)
          comp.erase(comp.begin() + long(rng() % comp.size()));
        break;
      }
      case 3: {  // merge: bring one primitive onto another
        const Vec3 target = pick().center;
        Primitive& p = pick();
        const Vec3 d = target + randomPoint(0.3) - p.center;
        p.center += d;
        p.end += d;
        break;
      }
      default:
        break;
    }
  }

  Scene scene() const { return test::assembleScene(prims, blendable); }
};

// The sampler of the incremental tests: always updates, so that the update is what is tested.
// Without the raw field it bounds leaves and skips them (band-limited sampling).
vdb::FrameSampler updatingSampler(double h, bool field = true) {
  vdb::SamplerOptions o(h);
  o.policy = vdb::UpdatePolicy::Incremental;
  o.grids.field = field;
  return vdb::FrameSampler(o);
}

class IncrementalUpdate : public ::testing::TestWithParam<unsigned> {};

TEST_P(IncrementalUpdate, EqualsAFullResampleBitForBit) {
  // Every grid, velocities included: each frame's motion from its neighbours, as a bake does.
  RandomAnimation anim(GetParam());
  std::vector<Scene> scenes{anim.scene()};
  for (int frame = 0; frame < 25; ++frame) {
    anim.step();
    scenes.push_back(anim.scene());
  }
  const double h = 0.1;
  vdb::FrameSampler incremental = updatingSampler(h);
  int partial = 0;
  for (size_t f = 0; f < scenes.size(); ++f) {
    const SceneMotion motion = estimateMotion(f > 0 ? &scenes[f - 1] : nullptr, scenes[f],
                                              f + 1 < scenes.size() ? &scenes[f + 1] : nullptr, 24);
    const auto stats = incremental.update(scenes[f], &motion);
    if (f == 0) {
      ASSERT_TRUE(stats.full);
    }
    partial += !stats.full;
    vdb::FrameSampler full{vdb::SamplerOptions(h)};
    full.sampleFull(scenes[f], &motion);
    ASSERT_TRUE(test::sameFrame(incremental.frame(), full.frame()))
        << "seed " << GetParam() << " frame " << f;
  }
  EXPECT_GT(partial, 20) << "most frames should be incremental";
}

// Band-limited: tiles inside, nothing outside, and the faces next to changed leaves.
TEST_P(IncrementalUpdate, EqualsAFullResampleBitForBitWhenBandLimited) {
  RandomAnimation anim(GetParam() + 100);
  std::vector<Scene> scenes{anim.scene()};
  for (int frame = 0; frame < 25; ++frame) {
    anim.step();
    scenes.push_back(anim.scene());
  }
  const double h = 0.1;
  vdb::FrameSampler incremental = updatingSampler(h, false);
  std::uint64_t tiles = 0;
  for (size_t f = 0; f < scenes.size(); ++f) {
    const SceneMotion motion = estimateMotion(f > 0 ? &scenes[f - 1] : nullptr, scenes[f],
                                              f + 1 < scenes.size() ? &scenes[f + 1] : nullptr, 24);
    const auto stats = incremental.update(scenes[f], &motion);
    tiles += stats.insideLeaves + stats.outsideLeaves;
    vdb::SamplerOptions o(h);
    o.grids.field = false;
    vdb::FrameSampler full{o};
    full.sampleFull(scenes[f], &motion);
    ASSERT_TRUE(test::sameFrame(incremental.frame(), full.frame()))
        << "seed " << GetParam() + 100 << " frame " << f;
  }
  EXPECT_GT(tiles, 0u) << "some leaves should be settled by their bounds";
}

INSTANTIATE_TEST_SUITE_P(Seeds, IncrementalUpdate, ::testing::Range(1u, 13u));

// Under `contact max smooth R` the rim blend reads the components' gradients at each voxel
// (from the primitives, not the sums): still a function of the voxel's influences alone.
TEST(IncrementalUpdate, EqualsAFullResampleBitForBitUnderMaxWithTheRimBlend) {
  for (unsigned seed : {3u, 5u, 8u}) {
    RandomAnimation anim(seed);
    auto scene = [&] {
      Scene s = anim.scene();
      s.contact = {ContactRule::Max, 0.2};
      return s;
    };
    const double h = 0.1;
    vdb::FrameSampler incremental = updatingSampler(h);
    ASSERT_TRUE(incremental.update(scene()).full);
    int partial = 0, blended = 0;
    for (int frame = 0; frame < 12; ++frame) {
      anim.step();
      const Scene s = scene();
      partial += !incremental.update(s).full;
      vdb::FrameSampler full{vdb::SamplerOptions(h)};
      full.sampleFull(s);
      ASSERT_TRUE(test::sameFrame(incremental.frame(), full.frame()))
          << "seed " << seed << " frame " << frame;
      const SceneField field(s);
      for (auto it = full.frame().field->cbeginValueOn(); it; ++it) {
        const auto c = it.getCoord();
        blended += field.sample(Vec3(c.x() * h, c.y() * h, c.z() * h)).rimBlend > 0;
      }
    }
    EXPECT_GT(partial, 8);
    if (anim.prims.size() > 1) {
      EXPECT_GT(blended, 0) << "seed " << seed;
    }
  }
  // A different contact rule is a structural change.
  RandomAnimation anim(3);
  vdb::FrameSampler sampler = updatingSampler(0.1);
  sampler.update(anim.scene());
  Scene s = anim.scene();
  s.contact.rule = ContactRule::Max;
  EXPECT_TRUE(sampler.update(s).full);
}

TEST(IncrementalUpdate, TouchesOnlyTheChangedPrimitivesNeighbourhood) {
  // Two far-apart blobs; moving one must not touch the other's leaves.
  const Potential pot(PotentialKind::Pov, 1, 1);
  std::vector<std::vector<Primitive>> prims = {{Primitive::point({-10, 0, 0}, pot)},
                                               {Primitive::point({10, 0, 0}, pot)}};
  vdb::FrameSampler sampler = updatingSampler(0.1);
  const auto first = sampler.update(test::assembleScene(prims));
  prims[1][0].center.x() += 0.05;
  const auto second = sampler.update(test::assembleScene(prims));
  EXPECT_FALSE(second.full);
  EXPECT_EQ(second.changedPrimitives, 1u);
  EXPECT_LT(second.combinedVoxels, first.combinedVoxels / 2 + 512 * 8);
  EXPECT_GT(second.evaluations, 0u);
  EXPECT_LE(second.evaluations, first.evaluations);  // old and new sphere of one of two
}

TEST(IncrementalUpdate, AutoPolicyResamplesWhenThatIsLessWork) {
  // Every primitive moves: an update would evaluate each twice, a resample once.
  const Potential pot(PotentialKind::Pov, 1, 1);
  std::vector<std::vector<Primitive>> prims = {{Primitive::point({0, 0, 0}, pot)},
                                               {Primitive::point({1, 0, 0}, pot)}};
  vdb::FrameSampler sampler{vdb::SamplerOptions(0.1)};
  sampler.update(test::assembleScene(prims));
  for (auto& c : prims) c[0].center.y() += 0.2;
  const auto all = sampler.update(test::assembleScene(prims));
  EXPECT_TRUE(all.full);
  EXPECT_EQ(all.fullReason, "cheaper than an update");
  EXPECT_GE(all.updateEstimate, all.fullEstimate);
  // One of many moving: an update.
  std::vector<std::vector<Primitive>> many;
  for (int k = 0; k < 8; ++k) many.push_back({Primitive::point({3.0 * k, 0, 0}, pot)});
  vdb::FrameSampler auto8{vdb::SamplerOptions(0.1)};
  auto8.update(test::assembleScene(many));
  many[3][0].center.z() += 0.1;
  const auto one = auto8.update(test::assembleScene(many));
  EXPECT_FALSE(one.full);
  EXPECT_LT(one.updateEstimate, one.fullEstimate);
}
TEST(IncrementalUpdate, AnEmptiedComponentLeavesNoVoxelsBehind) {
  const Potential pot(PotentialKind::Pov, 1, 1);
  std::vector<std::vector<Primitive>> prims = {{Primitive::point({0, 0, 0}, pot)},
                                               {Primitive::point({3, 0, 0}, pot)}};
  // Voxel centres exact in binary: the two balls match.
  vdb::FrameSampler sampler = updatingSampler(0.25);
  sampler.update(test::assembleScene(prims));
  const auto both = sampler.frame().field->activeVoxelCount();
  prims[1].clear();
  sampler.update(test::assembleScene(prims));
  EXPECT_EQ(sampler.frame().field->activeVoxelCount() * 2, both);
  vdb::FrameSampler full{vdb::SamplerOptions(0.25)};
  full.sampleFull(test::assembleScene(prims));
  EXPECT_TRUE(test::sameFrame(sampler.frame(), full.frame()));
}

TEST(IncrementalUpdate, StrengthsThatChangeTheFixedPointScaleResample) {
  std::vector<std::vector<Primitive>> prims = {
      {Primitive::point({0, 0, 0}, {PotentialKind::Pov, 1, 1})}};
  vdb::FrameSampler sampler = updatingSampler(0.1);
  sampler.update(test::assembleScene(prims));
  prims[0][0].potential = Potential(PotentialKind::Pov, 1, 1e6);
  EXPECT_EQ(sampler.update(test::assembleScene(prims)).fullReason,
            "strengths changed the fixed-point scale");
}

// The bake writes frame N while frame N+1 is sampled: a frame kept by the caller must not
// change under it (the sampler copies a grid it does not hold alone before changing it).
TEST(IncrementalUpdate, AFrameKeptStaysThatFrameWhileTheNextIsSampled) {
  const Potential pot(PotentialKind::Pov, 1, 1);
  std::vector<std::vector<Primitive>> prims;
  for (int k = 0; k < 4; ++k) prims.push_back({Primitive::point({1.5 * k, 0, 0}, pot)});
  for (bool field : {true, false}) {
    vdb::FrameSampler sampler = updatingSampler(0.1, field);
    sampler.update(test::assembleScene(prims));
    const frames::Frame kept = sampler.frame();
    vdb::FrameSampler before{sampler.options()};
    before.sampleFull(test::assembleScene(prims));
    prims[1][0].center.y() += 0.3;
    const auto stats = sampler.update(test::assembleScene(prims));
    ASSERT_FALSE(stats.full);
    EXPECT_TRUE(test::sameFrame(kept, before.frame())) << "field " << field;
    EXPECT_NE(kept.surface, sampler.frame().surface);
    // Held by the sampler alone, a grid is updated in place.
    const openvdb::FloatGrid* alone = sampler.frame().surface.get();
    prims[2][0].center.y() += 0.3;
    ASSERT_FALSE(sampler.update(test::assembleScene(prims)).full);
    EXPECT_EQ(sampler.frame().surface.get(), alone);
    prims[1][0].center.y() -= 0.3;
    prims[2][0].center.y() -= 0.3;
  }
}

}  // namespace
}  // namespace clay
