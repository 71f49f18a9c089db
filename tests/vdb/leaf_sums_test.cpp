// SPDX-License-Identifier: Apache-2.0
// One primitive's sums in one leaf against an independent reference: each voxel's field from
// SceneField's arithmetic (PackedPrimitive::distance2, Potential::valueSquared), rounded as
// llrint rounds. The vector kernel (vdb/leaf_rows.h) must give these bits on whatever
// instruction set the processor has, and the scalar path (Blinn, face layers) too.
#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <cmath>
#include <random>

#include "core/packed_primitive.h"
#include "vdb/leaf_rows.h"
#include "vdb/leaf_sums.h"

namespace clay {
namespace {

using openvdb::Coord;
using openvdb::CoordBBox;

constexpr double kVoxel = 0.1;

struct Reference {
  std::int64_t sums[vdb::SumLeaf::SIZE] = {};
  std::int64_t velocity[3][vdb::SumLeaf::SIZE] = {};
  std::uint64_t influenced = 0;
};

// The sums of p over `box` of the leaf at `origin`, voxel by voxel.
Reference reference(const Primitive& p, const Vec3& motion, const vdb::FixedPoint& fixed,
                    const CoordBBox& box) {
  Reference r;
  const PackedPrimitive g(p, 0);
  const Vec3 w =
      motion.cwiseMax(Vec3::Constant(-vdb::kMaxSpeed)).cwiseMin(Vec3::Constant(vdb::kMaxSpeed)) *
      fixed.velocityScale;
  for (auto it = box.beginXYZ(); it; ++it) {
    const Coord c = *it;
    const Vec3 x(c.x() * kVoxel, c.y() * kVoxel, c.z() * kVoxel);
    const double r2 = g.distance2(x);
    if (!(r2 < g.radius2)) continue;
    const double f = p.potential.valueSquared(r2);
    const openvdb::Index n = vdb::SumLeaf::coordToOffset(c);
    r.sums[n] += std::llrint(f * fixed.scale) * (std::int64_t{1} << vdb::kCountBits) + 1;
    for (int a = 0; a < 3; ++a) r.velocity[a][n] += std::llrint(f * w[a]);
    ++r.influenced;
  }
  return r;
}

Primitive randomPrimitive(std::mt19937& rng, PotentialKind kind, bool point) {
  std::uniform_real_distribution<double> u(-0.2, 1.0), radius(0.05, 0.9), strength(-1.5, 2.5);
  const Potential potential(kind, radius(rng), strength(rng));
  const Vec3 a(u(rng), u(rng), u(rng));
  if (point) return Primitive::point(a, potential);
  return Primitive::segment(a, Vec3(u(rng), u(rng), u(rng)), potential);
}

void expectSameSums(PotentialKind kind, bool point) {
  std::mt19937 rng(static_cast<unsigned>(kind) * 2 + point + 17);
  // A velocity scale far above the sampler's (2^44 rather than 2^(b - 9)) makes the
  // velocity sums hold f to within 2^-7 of a unit, so they tell apart fields that differ in
  // their last bit (an operation reordered, a multiply-add fused); |f w| stays below 2^51.
  vdb::FixedPoint fixed(24);
  fixed.velocityScale = std::ldexp(1.0, 44);
  std::uniform_real_distribution<double> speed(-30.0, 30.0);
  std::uint64_t influenced = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Primitive p = randomPrimitive(rng, kind, point);
    const Vec3 motion(speed(rng), speed(rng), speed(rng));
    // Half the trials restrict the leaf to a box (a neighbour's faces, a dirty part),
    // some of them one voxel deep in z (the face-layer path).
    const Coord origin(0, 0, 0);
    CoordBBox within = CoordBBox::createCube(origin, 8);
    if (trial % 2) {
      std::uniform_int_distribution<int> lo(0, 7);
      const Coord a(lo(rng), lo(rng), lo(rng)), b(lo(rng), lo(rng), lo(rng));
      within = CoordBBox(Coord::minComponent(a, b), Coord::maxComponent(a, b));
      if (trial % 4 == 1) within.max().z() = within.min().z();
    }
    vdb::SumLeaf leaf(origin, 0);
    vdb::VelocityLeaf velocity;
    const std::uint64_t got =
        vdb::accumulatePrimitive(leaf, &velocity, p, motion, fixed, within, kVoxel);
    // Rows are taken whole along z unless `within` is one voxel deep there (as
    // accumulatePrimitive says): the reference takes the rows the kernels take.
    CoordBBox box = vdb::voxelBounds(p, kVoxel);
    box.intersect(leaf.getNodeBoundingBox());
    box.intersect(within);
    if (box.empty()) {
      EXPECT_EQ(got, 0u);
      continue;
    }
    if (box.min().z() != box.max().z()) {
      box.min().z() = 0;
      box.max().z() = 7;
    }
    const Reference want = reference(p, motion, fixed, box);
    ASSERT_EQ(got, want.influenced) << "trial " << trial;
    influenced += got;
    for (openvdb::Index n = 0; n < vdb::SumLeaf::SIZE; ++n) {
      ASSERT_EQ(leaf.buffer().data()[n], want.sums[n]) << "trial " << trial << " voxel " << n;
      for (int a = 0; a < 3; ++a) {
        ASSERT_EQ(velocity.v[a][n], want.velocity[a][n]) << "trial " << trial << " voxel " << n;
      }
    }
  }
  // The trials reach into the leaf (a test that never adds anything proves nothing).
  EXPECT_GT(influenced, 5000u);
}

// Every potential, points and segments, on every instruction set compiled in that this
// processor runs (AVX2, SSE4, ... down to the scalar emulation), not only the best.
void expectSameSumsOnEveryTarget(PotentialKind kind) {
  const std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_FALSE(targets.empty());
  for (const std::int64_t target : targets) {
    SCOPED_TRACE(hwy::TargetName(target));
    hwy::SetSupportedTargetsForTest(target);
    expectSameSums(kind, true);
    expectSameSums(kind, false);
  }
  hwy::SetSupportedTargetsForTest(0);
}

TEST(LeafSums, PovPrimitivesEqualTheFieldsArithmetic) {
  expectSameSumsOnEveryTarget(PotentialKind::Pov);
}
TEST(LeafSums, WyvillPrimitivesEqualTheFieldsArithmetic) {
  expectSameSumsOnEveryTarget(PotentialKind::Wyvill);
}
TEST(LeafSums, NishimuraPrimitivesEqualTheFieldsArithmetic) {
  expectSameSumsOnEveryTarget(PotentialKind::Nishimura);
}
TEST(LeafSums, BlinnPrimitivesEqualTheFieldsArithmetic) {
  expectSameSumsOnEveryTarget(PotentialKind::Blinn);
}

TEST(LeafSums, TheVectorKernelRunsOnANamedInstructionSet) {
  EXPECT_TRUE(vdb::hasVectorRows(PotentialKind::Pov));
  EXPECT_FALSE(vdb::hasVectorRows(PotentialKind::Blinn));
  EXPECT_STRNE(vdb::leafRowsTarget(), "");
}

}  // namespace
}  // namespace clay
