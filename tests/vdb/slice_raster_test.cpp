// SPDX-License-Identifier: Apache-2.0
// Slices of the field (vdb/slice_raster.h): two colliding balls give two regions meeting
// on the bisector, a self-collision shows the joint between its two links, contacts are
// found only between unblendable components, and a baked frame's slice agrees with the
// model's.
#include "vdb/slice_raster.h"

#include <gtest/gtest.h>

#include <filesystem>
#include "core/error.h"
#include "tests/core/test_support.h"

#include "frames/frame_reader.h"
#include "vdb/frame_sampler.h"
#include "frames/frame_writer.h"
#include "tests/support/temp_dir.h"

namespace clay::vdb {
namespace {

int componentNamed(const SliceRaster& r, const std::string& name) {
  for (std::size_t c = 0; c < r.names.size(); ++c) {
    if (r.names[c] == name) return int(c);
  }
  return -1;
}

TEST(SliceRaster, CollidingBallsMeetOnTheBisector) {
  const Scene scene = test::loadExample("collision-two.model");
  const SlicePlane plane = axisPlane(2, 0);
  const SliceRaster r =
      sliceScene(scene, {}, plane, fitWindow(scene.influenceBounds(), plane, 240, 200));
  const int left = componentNamed(r, "Left/ball"), right = componentNamed(r, "Right/ball");
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  ASSERT_EQ(r.contactPairs.size(), 1u);
  EXPECT_EQ(r.contactPairs[0], std::make_pair(std::min(left, right), std::max(left, right)));
  int rows = 0;
  for (int j = 0; j < r.window.height; ++j) {
    // Where a row passes from the left ball's region straight into the right one's.
    for (int i = 0; i + 1 < r.window.width; ++i) {
      if (r.winner[r.index(i, j)] == left && r.winner[r.index(i + 1, j)] == right) {
        ++rows;
        const double x = r.window.aMin + (i + 1) * r.window.pixel;
        EXPECT_NEAR(x, 0.0, r.window.pixel) << "row " << j;
      }
    }
  }
  EXPECT_GT(rows, 20);
}

// Fig 3.7's bottom left: overlapping balls have no contact line, and the later (Right)
// covers the whole lens, its round outline reaching into Left's half: a row passes from
// Left into Right left of the bisector, at Right's undeformed edge x = 1.5 - r_iso.
TEST(SliceRaster, OverlappingBallsShowTheLaterOneWhole) {
  Scene scene = test::loadExample("collision-two.model");
  scene.contact.rule = ContactRule::Overlap;
  const SlicePlane plane = axisPlane(2, 0);
  const SliceRaster r =
      sliceScene(scene, {}, plane, fitWindow(scene.influenceBounds(), plane, 240, 200));
  const int left = componentNamed(r, "Left/ball"), right = componentNamed(r, "Right/ball");
  EXPECT_TRUE(r.contactPairs.empty());
  const double rIso = *scene.primitives[0].potential.isoRadius(scene.iso);
  const int mid = r.window.height / 2;
  int edges = 0;
  for (int i = 0; i + 1 < r.window.width; ++i) {
    if (r.winner[r.index(i, mid)] == left && r.winner[r.index(i + 1, mid)] == right) {
      ++edges;
      EXPECT_NEAR(r.window.aMin + (i + 1) * r.window.pixel, 1.5 - rIso, r.window.pixel);
    }
  }
  EXPECT_EQ(edges, 1);
}

TEST(SliceRaster, SelfCollisionShowsTheJointBetweenTheLinks) {
  const Scene scene = test::loadExample("self-collision.model");
  const SlicePlane plane = axisPlane(2, 0);
  const SliceRaster r =
      sliceScene(scene, {}, plane, fitWindow(scene.influenceBounds(), plane, 300, 240));
  const int left = componentNamed(r, "Vee/left"), hinge = componentNamed(r, "Vee/hinge"),
            right = componentNamed(r, "Vee/right");
  // The row through y = -0.5 (the hinge's level): left, then hinge, then right.
  const int j = int((r.window.bMax + 0.5) / r.window.pixel);
  std::vector<int> runs;
  for (int i = 0; i < r.window.width; ++i) {
    const int w = r.winner[r.index(i, j)];
    if (w >= 0 && (runs.empty() || runs.back() != w)) runs.push_back(w);
  }
  EXPECT_EQ(runs, (std::vector<int>{left, hinge, right}));
  // Hinge and links blend, so the only contact is left against right.
  ASSERT_EQ(r.contactPairs.size(), 1u);
  EXPECT_EQ(r.contactPairs[0], std::make_pair(std::min(left, right), std::max(left, right)));
  EXPECT_EQ(r.sections.size(), 3u);
}

TEST(SliceRaster, BakedGridsGiveTheModelsRegions) {
  const Scene scene = test::loadExample("collision-three.model");
  FrameSampler sampler{SamplerOptions(0.05)};
  sampler.sampleFull(scene);
  const frames::Frame& g = sampler.frame();
  const SlicePlane plane = axisPlane(2, 0.1);
  const SliceWindow w = fitWindow(scene.influenceBounds(), plane, 160, 120);
  const SliceRaster a = sliceScene(scene, {}, plane, w);
  const SliceRaster b = sliceGrids(g, plane, w);
  int inside = 0, same = 0;
  for (std::size_t k = 0; k < a.winner.size(); ++k) {
    if (a.winner[k] < 0) continue;
    ++inside;
    same += a.winner[k] == b.winner[k];
  }
  ASSERT_GT(inside, 1000);
  EXPECT_GT(double(same) / inside, 0.98);
  EXPECT_EQ(a.contactPairs, b.contactPairs);
  EXPECT_EQ(b.names, a.names);
}

class SliceRasterFiles : public test::TempDirTest {};

TEST_F(SliceRasterFiles, BakedFramesKeepTheBlendingGraphForContacts) {
  // The hinge blends with both links; only the links collide. A baked frame records the
  // blendable pairs, so its slice draws the one contact the model has.
  const Scene scene = test::loadExample("self-collision.model");
  FrameSampler sampler{SamplerOptions(0.05)};
  sampler.sampleFull(scene);
  frames::Frame out;
  out.field = sampler.frame().field;
  out.component = sampler.frame().component;
  out.meta = sampler.frame().meta;
  const std::string vdbPath = path("blending.vdb");
  frames::writeFrame(vdbPath, out, {});
  const frames::Frame file = frames::readFrame(vdbPath);
  ASSERT_TRUE(file.meta.blendable);
  EXPECT_EQ(*file.meta.blendable, scene.blending.pairs());
  const SlicePlane plane = axisPlane(2, 0);
  const SliceWindow w = fitWindow(scene.influenceBounds(), plane, 200, 160);
  const SliceRaster model = sliceScene(scene, {}, plane, w);
  const SliceRaster withGraph = sliceGrids(file, plane, w);
  frames::Frame unrecorded = file;
  unrecorded.meta.blendable.reset();
  const SliceRaster without = sliceGrids(unrecorded, plane, w);
  EXPECT_EQ(withGraph.contactPairs, model.contactPairs);
  EXPECT_EQ(model.contactPairs.size(), 1u);
  EXPECT_EQ(without.contactPairs.size(), 3u);  // every touching pair, hinge-link ones too
}

TEST(SliceRaster, RefusesHugeWindows) {
  const Scene scene = test::loadExample("collision-two.model");
  SliceWindow w;
  w.width = w.height = 20000;
  EXPECT_THROW(sliceScene(scene, {}, axisPlane(2, 0), w), RefusedError);
}

}  // namespace
}  // namespace clay::vdb
