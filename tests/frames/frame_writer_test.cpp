// SPDX-License-Identifier: Apache-2.0
#include "frames/frame_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "tests/core/test_support.h"
#include "vdb/frame_sampler.h"
#include "frames/vdb_info.h"

namespace clay {
namespace {

namespace fs = std::filesystem;

struct Written {
  vdb::FrameSampler sampler{{0.1}};
  frames::Frame grids;
  frames::FrameMetadata& meta = grids.meta;
  Written() {
    const Scene s = test::loadExample("collision-two.model");
    sampler.sampleFull(s);
    grids = sampler.frame();
    meta.fileNumber = 7;
    meta.model = "examples/collision-two.model";
  }
};

std::string tempDir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("clay-writer-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

TEST(FrameWriter, WritesNamedGridsWithClassesAndMetadata) {
  Written w;
  const std::string path = tempDir("meta") + "/f.0007.vdb";
  EXPECT_GT(frames::writeFrame(path, w.grids, {}), 0u);
  openvdb::io::File file(path);
  file.open();
  auto grids = file.getGrids();
  ASSERT_EQ(grids->size(), 6u);
  const char* names[] = {"density", "vel", "surface", "Cd", "component", "field"};
  const openvdb::GridClass classes[] = {openvdb::GRID_FOG_VOLUME, openvdb::GRID_UNKNOWN,
                                        openvdb::GRID_LEVEL_SET,  openvdb::GRID_UNKNOWN,
                                        openvdb::GRID_UNKNOWN,    openvdb::GRID_UNKNOWN};
  for (size_t i = 0; i < 6; ++i) {
    const auto g = file.readGrid(names[i]);
    EXPECT_EQ(g->getGridClass(), classes[i]) << names[i];
    EXPECT_EQ(g->getCreator(), std::string("clay ") + CLAY_VERSION);
    EXPECT_EQ(g->metaValue<int>(frames::kMetaFrame), 7);
    EXPECT_EQ(g->metaValue<double>(frames::kMetaFps), 24.0);
    EXPECT_EQ(g->metaValue<std::string>(frames::kMetaModel), w.meta.model);
    EXPECT_DOUBLE_EQ(g->voxelSize()[0], 0.1);
  }
  // Each grid's own isovalue where it has one; the field's under its own name elsewhere.
  EXPECT_EQ(file.readGrid("field")->metaValue<double>(frames::kMetaIso), w.meta.iso);
  EXPECT_EQ(file.readGrid("density")->metaValue<double>(frames::kMetaIso), 0.5);
  EXPECT_EQ(file.readGrid("surface")->metaValue<double>(frames::kMetaIso), 0.0);
  EXPECT_EQ(file.readGrid("surface")->metaValue<double>(frames::kMetaFieldIso), w.meta.iso);
  EXPECT_EQ(file.readGrid("vel")->getVectorType(), openvdb::VEC_CONTRAVARIANT_RELATIVE);
  EXPECT_EQ(file.readGrid("component")->metaValue<std::string>(frames::kMetaComponents),
            R"(["Left/ball","Right/ball"])");
  // Values survive the round trip (not saved as half by default).
  auto density = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("field"));
  EXPECT_EQ(density->activeVoxelCount(), w.grids.field->activeVoxelCount());
  auto acc = w.grids.field->getConstAccessor();
  for (auto it = density->cbeginValueOn(); it; ++it) ASSERT_EQ(*it, acc.getValue(it.getCoord()));
  EXPECT_EQ(file.getMetadata()->metaValue<int>(frames::kMetaFrame), 7);
  // No temporary left beside the frame.
  EXPECT_EQ(
      std::distance(fs::directory_iterator(fs::path(path).parent_path()), fs::directory_iterator()),
      1);
}

TEST(FrameWriter, HalfFloatsAreSmallerAndCloseToTheFloats) {
  Written w;
  const std::string dir = tempDir("half");
  const auto full = frames::writeFrame(dir + "/a.vdb", w.grids, {});
  frames::WriteOptions half;
  half.half = true;
  const auto small = frames::writeFrame(dir + "/b.vdb", w.grids, half);
  EXPECT_LT(small, full);
  for (const auto& g : frames::readVdbSummary(dir + "/b.vdb").grids) {
    EXPECT_EQ(g.savedAsHalf, g.type != "int32") << g.name;
  }
  openvdb::io::File file(dir + "/b.vdb");
  file.open();
  auto density = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("field"));
  auto acc = w.grids.field->getConstAccessor();
  for (auto it = density->cbeginValueOn(); it; ++it) {
    ASSERT_NEAR(*it, acc.getValue(it.getCoord()), 1e-3 * (1.0 + std::abs(double(*it))));
  }
}

TEST(FrameWriter, ReplacesAnExistingFileWhole) {
  Written w;
  const std::string path = tempDir("replace") + "/f.vdb";
  { std::ofstream(path) << "old contents"; }
  frames::writeFrame(path, w.grids, {});
  EXPECT_EQ(frames::readVdbSummary(path).grids.size(), 6u);
}

TEST(FrameWriter, UnwritableDirectoryIsAnIoErrorAndLeavesNothing) {
  Written w;
  const std::string dir = tempDir("missing") + "/no/such/dir";
  EXPECT_THROW(frames::writeFrame(dir + "/f.vdb", w.grids, {}), IoError);
  EXPECT_FALSE(fs::exists(dir));
}

// A file that is there but is no VDB file is invalid input (exit 1); one that cannot be
// read is a file error (exit 3).
TEST(VdbSummary, NotAVdbFileIsADataErrorAndAMissingOneAnIoError) {
  const std::string path = tempDir("garbage") + "/f.vdb";
  { std::ofstream(path) << "this is not a vdb file"; }
  EXPECT_THROW(frames::readVdbSummary(path), DataError);
  EXPECT_THROW(frames::readVdbSummary(path + ".missing"), IoError);
}

}  // namespace
}  // namespace clay
