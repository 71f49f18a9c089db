// SPDX-License-Identifier: Apache-2.0
#include "anim/volume_keeper.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "anim/anim_parser.h"
#include "anim/animation.h"
#include "anim/volume_estimate.h"
#include "tests/core/test_support.h"
#include "vdb/voxel_volumes.h"

namespace clay::anim {
namespace {

constexpr double kPi = 3.14159265358979323846;

AnimationSource samba(const Scene& model, const std::vector<std::string>& sets) {
  std::vector<SourceText> overrides;
  for (const auto& s : sets) overrides.emplace_back("--set", s);
  return AnimationSource(
      model, loadAnimation(test::sourcePath("examples/stickleg-samba.anim"), model, overrides));
}

// The lattice estimate of one POV sphere against its closed form, at the spacing
// `preserve volume` picks (a third of the radius in isolation): the plain partial volume
// was 3.1% over there (its error in (h / r)²), the extrapolated one is 0.5% over.
TEST(VolumeEstimate, SphereIsWithinSixTenthsOfAPercentAtTheAutomaticSpacing) {
  constexpr double kR = 2.0, kIso = 0.5;
  const double r = kR * std::sqrt(1.0 - std::sqrt(kIso));  // POV, strength 1
  for (const double x : {0.0, 0.037, 0.111}) {
    const Scene scene = test::assembleScene(
        {{Primitive::point({x, 0.4 * x, -x}, {PotentialKind::Pov, kR, 1.0})}}, {}, kIso);
    const double h = volumeSpacing(scene);
    EXPECT_NEAR(h, r / 3, 1e-12);
    const double exact = 4.0 / 3.0 * kPi * r * r * r;
    EXPECT_NEAR(estimateVolumes(scene, h).objects[0] / exact, 1.0, 6e-3) << "offset " << x;
  }
}

// Decision 70's samba, every frame, measured independently of the keeper's estimate by
// clay volume's voxel count. 0.125 is the coarsest voxel that measures these frames to
// 0.3%, with or without the keeper (0.23% at most against voxels of 0.05, where 0.15 is up
// to 0.42% off; docs/benchmarks/volume.md); the tolerance is 1%.
TEST(VolumeKeeper, SambaKeepsEveryFrameWithinTheToleranceByClayVolumesVoxels) {
  constexpr double kVoxel = 0.125;
  const Scene model = test::loadExample("stickleg.model");
  AnimationSource kept = samba(model, {"preserve volume"});
  ASSERT_NE(kept.volumeKeeper(), nullptr);
  const double tolerance = kept.volumeKeeper()->tolerance();
  const FrameRange range = kept.frames();
  ASSERT_EQ(range.last - range.first + 1, 20);
  double rest = 0;
  for (int f = range.first; f <= range.last; ++f) {
    const double v = vdb::objectVoxelVolumes(kept.sceneAt(f), kVoxel)[0];
    if (f == range.first) rest = v;
    EXPECT_LE(std::abs(v / rest - 1), tolerance) << "frame " << f;
  }
  // Without it the stretch at frame 9 loses 13% (the check can fail).
  AnimationSource free = samba(model, {"frames 0 9"});
  EXPECT_LT(vdb::objectVoxelVolumes(free.sceneAt(9), kVoxel)[0] / rest - 1, -0.1);
}

}  // namespace
}  // namespace clay::anim
