// SPDX-License-Identifier: Apache-2.0
// What frames read from files are held to (frames/frame_check.h): finite values, component
// indices the file names, the voxel and memory limits, and whole files for --skip-existing.
#include "frames/frame_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/error.h"
#include "tests/core/test_support.h"
#include "frames/frame_reader.h"
#include "vdb/frame_sampler.h"
#include "frames/frame_writer.h"

namespace clay {
namespace {

namespace fs = std::filesystem;
using openvdb::Coord;

std::string tempDir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("clay-frame-check-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

frames::Frame sampled() {
  const Scene s = test::loadExample("collision-two.model");
  vdb::FrameSampler sampler(vdb::SamplerOptions(0.25));
  sampler.sampleFull(s);
  frames::Frame f = sampler.frame();
  f.meta.iso = s.iso;
  f.meta.components = s.componentNames();
  // Deep copies: the tests below change values.
  f.density = f.density->deepCopy();
  f.component = f.component->deepCopy();
  f.colour = f.colour->deepCopy();
  return f;
}

TEST(FrameCheck, ASampledFramePassesAndReadsBack) {
  const std::string path = tempDir("ok") + "/f.vdb";
  frames::writeFrame(path, sampled(), {});
  const frames::Frame back = frames::readFrame(path);
  EXPECT_NO_THROW(frames::checkFrameValues(back, path));
  std::string why;
  EXPECT_TRUE(frames::isWholeFrameFile(path, {"density", "component", "Cd"}, &why)) << why;
}

TEST(FrameCheck, NonFiniteValuesAreInvalidInputSayingWhere) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  {
    frames::Frame f = sampled();
    const Coord c = f.density->cbeginValueOn().getCoord();
    f.density->tree().setValue(c, nan);
    try {
      frames::checkFrameValues(f, "f.vdb");
      FAIL() << "NaN accepted";
    } catch (const DataError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("grid 'density' holds nan at voxel (" + std::to_string(c.x()) + ", "),
                std::string::npos)
          << m;
    }
  }
  {
    frames::Frame f = sampled();
    f.density->tree().addTile(2, Coord(8192, 0, 0), inf, false);  // an inactive tile
    EXPECT_THROW(frames::checkFrameValues(f, "f.vdb"), DataError);
  }
  {
    frames::Frame f = sampled();
    f.colour->tree().setValue(Coord(100, 100, 100), openvdb::Vec3s(0, inf, 0));
    EXPECT_THROW(frames::checkFrameValues(f, "f.vdb"), DataError);
  }
  {
    frames::Frame f = sampled();
    f.density->tree().root().setBackground(nan, false);
    EXPECT_THROW(frames::checkFrameValues(f, "f.vdb"), DataError);
  }
}

TEST(FrameCheck, ComponentIndicesMustNameAComponent) {
  frames::Frame f = sampled();
  ASSERT_EQ(f.meta.components.size(), 2u);
  f.component->tree().setValue(Coord(0), 1);
  EXPECT_NO_THROW(frames::checkFrameValues(f, "f.vdb"));
  f.component->tree().setValue(Coord(0), 2);
  EXPECT_THROW(frames::checkFrameValues(f, "f.vdb"), DataError);
  f.component->tree().setValue(Coord(0), -2);
  EXPECT_THROW(frames::checkFrameValues(f, "f.vdb"), DataError);
  f.meta.components.clear();  // unnamed: any index below the bound
  f.component->tree().setValue(Coord(0), frames::kMaxUnnamedComponents - 1);
  EXPECT_NO_THROW(frames::checkFrameValues(f, "f.vdb"));
  f.component->tree().setValue(Coord(0), std::numeric_limits<int>::max());
  EXPECT_THROW(frames::checkFrameValues(f, "f.vdb"), DataError);
}

TEST(FrameCheck, LimitsAreAppliedBeforeReading) {
  const std::string path = tempDir("limits") + "/f.vdb";
  const frames::Frame f = sampled();
  frames::writeFrame(path, f, {});
  // The limit is per grid: the largest of the frame's grids (the field's, wider than the fog).
  std::uint64_t active = 0;
  for (const openvdb::GridBase::ConstPtr& g :
       {openvdb::GridBase::ConstPtr(f.field), openvdb::GridBase::ConstPtr(f.density),
        openvdb::GridBase::ConstPtr(f.surface), openvdb::GridBase::ConstPtr(f.velocity),
        openvdb::GridBase::ConstPtr(f.component), openvdb::GridBase::ConstPtr(f.colour)}) {
    if (g) active = std::max<std::uint64_t>(active, g->activeVoxelCount());
  }
  EXPECT_NO_THROW(frames::readFrame(path, {active, 0}));
  EXPECT_THROW(frames::readFrame(path, {active - 1, 0}), RefusedError);
  EXPECT_THROW(frames::readFrame(path, {0, 1000}), RefusedError);  // bytes of the trees
}

TEST(FrameCheck, WrongTypesAreRefusedBeforeReading) {
  const std::string path = tempDir("types") + "/f.vdb";
  auto g = openvdb::DoubleGrid::create(0.0);
  g->setName("density");
  g->tree().setValue(Coord(0), 1.0);
  openvdb::io::File(path).write({g});
  EXPECT_THROW(frames::readFrame(path), DataError);
}

TEST(FrameCheck, TruncatedEmptyOrIncompleteFilesAreNotWholeFrames) {
  const std::string dir = tempDir("whole");
  const std::string path = dir + "/f.vdb";
  frames::Frame f = sampled();
  f.surface = nullptr;  // as `--grids density,component,Cd` writes it
  frames::writeFrame(path, f, {});
  std::string why;
  EXPECT_FALSE(frames::isWholeFrameFile(path, {"density", "surface"}, &why));
  EXPECT_NE(why.find("no grid 'surface'"), std::string::npos) << why;
  const auto size = fs::file_size(path);
  fs::resize_file(path, size / 2);
  EXPECT_FALSE(frames::isWholeFrameFile(path, {"density"}, &why));
  EXPECT_NE(why.find("truncated"), std::string::npos) << why;
  fs::resize_file(path, 0);
  EXPECT_FALSE(frames::isWholeFrameFile(path, {"density"}, &why));
  EXPECT_FALSE(frames::isWholeFrameFile(dir + "/none.vdb", {"density"}, &why));
}

}  // namespace
}  // namespace clay
