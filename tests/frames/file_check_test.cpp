// SPDX-License-Identifier: Apache-2.0
// The .vdb file check (frames/file_check.h) against OpenVDB itself: on files OpenVDB writes,
// in every compression and precision, the check passes and counts what OpenVDB counts once
// it has read the trees; every truncation and a few thousand corruptions of a real frame are
// refused or read without harm; the hostile files of the fault run are refused quickly.
#include "frames/file_check.h"

#include <gtest/gtest.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetSphere.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/error.h"
#include "tests/core/test_support.h"
#include "frames/frame_reader.h"
#include "vdb/frame_sampler.h"
#include "frames/frame_writer.h"
#include "frames/vdb_info.h"

namespace clay {
namespace {

namespace fs = std::filesystem;
using openvdb::Coord;
using openvdb::CoordBBox;

// Memory-backed where there is such a file system: the tests below write a file thousands
// of times.
std::string tempDir(const std::string& name) {
  std::error_code ec;
  const fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm")
                                                          : fs::path(testing::TempDir());
  const fs::path dir = base / ("clay-check-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string reproducer(const std::string& name) {
  return std::string(CLAY_SOURCE_DIR) + "/tests/data/reliability/" + name;
}

// Grids of every walked type, with voxels, lower and upper tiles, and a root tile.
openvdb::GridPtrVec testGrids() {
  openvdb::initialize();
  auto sphere = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(2.0f, {0.3f, 0, 0}, 0.1f);
  sphere->setName("surface");
  auto fog = openvdb::FloatGrid::create(0.0f);
  fog->setName("density");
  fog->transform().preScale(0.25);
  fog->tree().setValue(Coord(3, -5, 7), 0.75f);
  fog->tree().fill(CoordBBox(Coord(-64, 0, 0), Coord(63, 127, 127)), 1.0f);  // lower tiles
  fog->tree().addTile(1, Coord(8192, 0, 0), 0.5f, true);                     // lower tile
  fog->tree().addTile(2, Coord(0, 8192, 0), 0.25f, true);                    // upper tile
  fog->tree().addTile(3, Coord(-4096, -4096, -4096), 0.125f, true);          // root tile
  auto ints = openvdb::Int32Grid::create(-1);
  ints->setName("component");
  ints->tree().fill(CoordBBox(Coord(0), Coord(20, 3, 9)), 7);
  auto longs = openvdb::Int64Grid::create(3);
  longs->setName("longs");
  longs->tree().setValue(Coord(-100, 200, -300), 1 << 20);
  auto doubles = openvdb::DoubleGrid::create(0.5);
  doubles->setName("doubles");
  doubles->tree().fill(CoordBBox(Coord(-3), Coord(12)), 2.5);
  auto colour = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.1f, 0.2f, 0.3f));
  colour->setName("Cd");
  colour->tree().fill(CoordBBox(Coord(1), Coord(17)), openvdb::Vec3s(1, 0.5f, 0.25f));
  auto vec3d = openvdb::Vec3DGrid::create();
  vec3d->setName("v3d");
  vec3d->tree().setValue(Coord(5), openvdb::Vec3d(1, 2, 3));
  auto vec3i = openvdb::Vec3IGrid::create();
  vec3i->setName("v3i");
  vec3i->tree().setValue(Coord(-5), openvdb::Vec3i(1, 2, 3));
  auto mask = openvdb::BoolGrid::create(false);
  mask->setName("mask");
  mask->tree().setValue(Coord(1), true);
  return {sphere, fog, ints, longs, doubles, colour, vec3d, vec3i, mask};
}

std::string writeGrids(const std::string& path, const openvdb::GridPtrVec& grids,
                       std::uint32_t compression, bool half) {
  for (const auto& g : grids) g->setSaveFloatAsHalf(half);
  openvdb::io::File file(path);
  file.setCompression(compression);
  file.write(grids);
  return path;
}

TEST(VdbFileCheck, CountsWhatOpenVdbCountsInEveryCompressionAndPrecision) {
  const std::string dir = tempDir("counts");
  const openvdb::GridPtrVec grids = testGrids();
  namespace vio = openvdb::io;
  const std::uint32_t zip = vio::COMPRESS_ZIP, blosc = vio::COMPRESS_BLOSC,
                      mask = vio::COMPRESS_ACTIVE_MASK;
  for (const std::uint32_t compression : {0u, mask, zip, zip | mask, blosc, blosc | mask}) {
    for (const bool half : {false, true}) {
      SCOPED_TRACE(::testing::Message() << "compression " << compression << " half " << half);
      const std::string path = writeGrids(dir + "/g.vdb", grids, compression, half);
      const frames::FileCheck check = frames::checkVdbFile(path);
      ASSERT_EQ(check.grids.size(), grids.size());
      openvdb::io::File file(path);
      file.open(false);
      for (const frames::GridCheck& c : check.grids) {
        SCOPED_TRACE(c.name);
        const openvdb::GridBase::Ptr g = file.readGrid(c.name);
        EXPECT_EQ(c.gridType, g->type());
        if (c.name == "mask") {
          EXPECT_FALSE(c.treeChecked);  // bool trees are bounded by the grid's end only
          continue;
        }
        ASSERT_TRUE(c.treeChecked);
        EXPECT_EQ(c.valueType, g->valueType());
        EXPECT_EQ(c.half, half);
        EXPECT_EQ(c.activeVoxels, g->activeVoxelCount());
        EXPECT_EQ(c.leaves, g->baseTree().leafCount());
        EXPECT_EQ(c.internalNodes, g->baseTree().nonLeafCount() - 1);  // less the root
        const CoordBBox box = g->evalActiveVoxelBoundingBox();
        for (int a = 0; a < 3; ++a) {
          EXPECT_EQ(c.activeMin[a], box.min()[a]);
          EXPECT_EQ(c.activeMax[a], box.max()[a]);
        }
        EXPECT_DOUBLE_EQ(c.voxelSize[0], g->voxelSize()[0]);
        EXPECT_TRUE(c.linear);
        // The memory estimate bounds what the read tree takes, not by much.
        EXPECT_GE(c.treeBytes, g->baseTree().memUsage());
        EXPECT_LE(c.treeBytes, 2 * g->baseTree().memUsage() + 4096);
      }
    }
  }
}

TEST(VdbFileCheck, BackgroundsAndInstancesAsOpenVdbHasThem) {
  const std::string dir = tempDir("instances");
  auto a = openvdb::FloatGrid::create(0.25f);
  a->setName("a");
  a->tree().setValue(Coord(1, 2, 3), 1.0f);
  auto b = a->copyGrid();  // shares the tree: OpenVDB writes an instance
  b->setName("b");
  auto c = openvdb::Vec3SGrid::create(openvdb::Vec3s(1, 2, 3));
  c->setName("c");
  openvdb::io::File(dir + "/i.vdb").write({a, b, c});
  const frames::FileCheck check = frames::checkVdbFile(dir + "/i.vdb");
  ASSERT_EQ(check.grids.size(), 3u);
  EXPECT_EQ(check.find("a")->background, "0.25");
  EXPECT_EQ(check.find("c")->background, "(1, 2, 3)");
  EXPECT_EQ(check.find("b")->instanceOf, "a");
  EXPECT_EQ(check.find("b")->activeVoxels, 1u);
  EXPECT_EQ(check.find("b")->treeBytes, 0u);  // shares a's
  EXPECT_EQ(frames::readVdbSummary(dir + "/i.vdb").grids.size(), 3u);
}

// A small real frame, as clay bake writes it.
std::string smallFrame(const std::string& dir) {
  const Scene s = test::loadExample("collision-two.model");
  vdb::FrameSampler sampler(vdb::SamplerOptions(0.5));
  sampler.sampleFull(s);
  frames::Frame f = sampler.frame();
  f.meta.iso = s.iso;
  f.meta.components = s.componentNames();
  const std::string path = dir + "/small.vdb";
  frames::writeFrame(path, f, {});
  return path;
}

// Every grid and metadata entry clay bake writes (issue 13's frames: the raw field, the fog,
// the level set, vel, Cd, component; fps and a renumbered frame) passes the check, counted
// as OpenVDB counts it, and reads back through readFrame, in floats and in halves.
TEST(VdbFileCheck, EveryGridABakeWritesPasses) {
  const std::string dir = tempDir("bake-grids");
  const Scene s = test::loadExample("collision-two.model");
  vdb::FrameSampler sampler(vdb::SamplerOptions(0.5));
  sampler.sampleFull(s);
  frames::Frame f = sampler.frame();
  f.meta.iso = s.iso;
  f.meta.components = s.componentNames();
  f.meta.fileNumber = 1001;
  f.meta.animationFrame = 0;
  f.meta.fps = 30.0;
  ASSERT_TRUE(f.field && f.density && f.surface && f.velocity && f.component && f.colour);
  const std::vector<std::pair<std::string, openvdb::GridBase::ConstPtr>> grids = {
      {"field", f.field},  {"density", f.density},     {"surface", f.surface},
      {"vel", f.velocity}, {"component", f.component}, {"Cd", f.colour}};
  for (const bool half : {false, true}) {
    const std::string path = dir + (half ? "/half.vdb" : "/float.vdb");
    frames::writeFrame(path, f, {half});
    const frames::FileCheck check = frames::checkVdbFile(path);
    for (const auto& [name, grid] : grids) {
      const frames::GridCheck* g = check.find(name);
      ASSERT_NE(g, nullptr) << name;
      EXPECT_TRUE(g->treeChecked) << name;
      EXPECT_EQ(g->valueType, grid->valueType()) << name;
      EXPECT_EQ(g->activeVoxels, grid->activeVoxelCount()) << name;
    }
    const frames::Frame back = frames::readFrame(path);
    EXPECT_TRUE(back.field && back.density && back.surface && back.velocity && back.component &&
                back.colour);
    EXPECT_FALSE(back.legacyDensity);
    EXPECT_EQ(back.density->getGridClass(), openvdb::GRID_FOG_VOLUME);
    EXPECT_EQ(back.surface->getGridClass(), openvdb::GRID_LEVEL_SET);
    EXPECT_EQ(back.meta.fileNumber, 1001);
    EXPECT_EQ(back.meta.animationFrame, std::optional<int>(0));
    EXPECT_DOUBLE_EQ(back.meta.fps, 30.0);
    EXPECT_EQ(frames::readVdbSummary(path).grids.size(), grids.size());
  }
}

TEST(VdbFileCheck, EveryTruncationIsRefusedAsCorrupt) {
  const std::string dir = tempDir("truncated");
  const std::string whole = bytesOf(smallFrame(dir));
  ASSERT_GT(whole.size(), 2000u);
  const std::string path = dir + "/cut.vdb";
  writeBytes(path, whole);
  EXPECT_NO_THROW(frames::checkVdbFile(path));
  // Shorter and shorter: every byte of the first KB and of the last, every 7th between.
  for (std::size_t n = whole.size() - 1; n > 0; --n) {
    if (n > 1024 && n + 1024 < whole.size() && n % 7 != 0) continue;
    fs::resize_file(path, n);
    EXPECT_THROW(frames::checkVdbFile(path), DataError) << n << " bytes";
  }
}

// Corruptions of a real frame: each is refused with one of clay's errors or read whole,
// never crashing (the memory is what the check bounds; a hang is caught by the test's
// timeout, and times are measured in docs/reliability.md, not asserted).
TEST(VdbFileCheck, CorruptFramesAreRefusedOrReadWithoutHarm) {
  const std::string dir = tempDir("corrupt");
  const std::string whole = bytesOf(smallFrame(dir));
  const std::string path = dir + "/bad.vdb";
  std::mt19937 random(14);
  int refused = 0, read = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    std::string bytes = whole;
    const int flips = 1 + trial % 3;
    for (int k = 0; k < flips; ++k) {
      const std::size_t at = random() % bytes.size();
      const int kind = static_cast<int>(random() % 3);
      bytes[at] = kind == 0 ? static_cast<char>(bytes[at] ^ (1 << (random() % 8)))
                  : kind == 1 ? '\xff'
                              : '\0';
    }
    writeBytes(path, bytes);
    try {
      frames::readVdbSummary(path);
      frames::readFrame(path, {1u << 24, 1u << 30});
      ++read;
    } catch (const Error&) {
      ++refused;
    }
  }
  EXPECT_GT(refused, 100);
  EXPECT_GT(read, 100);  // most single flips land in values
}

TEST(VdbFileCheck, DeclaredCountsBeyondTheFileAreRefusedAtOnce) {
  const std::string dir = tempDir("counts-beyond");
  const std::string whole = bytesOf(smallFrame(dir));
  // The file's metadata count, right after the 8+4+8+1+36 bytes of the header.
  std::string bytes = whole;
  const std::uint32_t huge = 0xFFFFFFF0u;
  std::memcpy(bytes.data() + 57, &huge, 4);
  writeBytes(dir + "/meta.vdb", bytes);
  EXPECT_THROW(frames::checkVdbFile(dir + "/meta.vdb"), DataError);
  writeBytes(dir + "/empty.vdb", "");
  EXPECT_THROW(frames::checkVdbFile(dir + "/empty.vdb"), DataError);
  writeBytes(dir + "/eight.vdb", whole.substr(0, 8));
  EXPECT_THROW(frames::checkVdbFile(dir + "/eight.vdb"), DataError);
  EXPECT_THROW(frames::checkVdbFile(dir + "/missing.vdb"), IoError);
  EXPECT_THROW(frames::checkVdbFile(dir), IoError);  // a directory
}

// Each is refused before any allocation its counts declare (so at once; a hang or a
// runaway allocation would be caught by the test's timeout or the machine, not a timer).
TEST(VdbFileCheck, HostileFilesOfTheFaultRunAreRefused) {
  const auto quick = [](const std::string& name, auto&& f) { f(reproducer(name)); };
  for (const char* name : {"truncated-1024.vdb", "info-bitflip-6GB.vdb", "info-json-invalid-utf8.vdb"}) {
    quick(name, [](const std::string& p) { EXPECT_THROW(frames::checkVdbFile(p), DataError) << p; });
  }
  // 739 bytes declaring 2^38 active voxels in tiles: listed, but not read as a frame.
  quick("mesh-render-tiles-huge.vdb", [](const std::string& p) {
    EXPECT_EQ(frames::checkVdbFile(p).find("density")->activeVoxels, std::uint64_t{1} << 38);
    EXPECT_THROW(frames::readFrame(p), RefusedError);
  });
  quick("mesh-nan-values-exit70.vdb",
        [](const std::string& p) { EXPECT_THROW(frames::readFrame(p), DataError); });
  quick("slice-component-intmax.vdb",
        [](const std::string& p) { EXPECT_THROW(frames::readFrame(p), DataError); });
  quick("slice-component-2e28.vdb",
        [](const std::string& p) { EXPECT_THROW(frames::readFrame(p), DataError); });
  // Metadata that is not UTF-8 (a Latin-1 file name, as clay bake wrote it) is no reason to
  // refuse a file.
  quick("info-json-latin1-model-path.vdb", [](const std::string& p) {
    EXPECT_NO_THROW(frames::readFrame(p));
    const frames::VdbFileSummary s = frames::readVdbSummary(p);
    EXPECT_NE(std::find(s.metadata.begin(), s.metadata.end(),
                        std::pair<std::string, std::string>("clay_model", "caf\xe9.model")),
              s.metadata.end());
  });
}

TEST(VdbFileCheck, TransformsOutsideTheVoxelRangeAreRefused) {
  const std::string dir = tempDir("transforms");
  // A voxel of 1e300 (as OpenVDB writes it) and of 1e-10 (patched in: OpenVDB takes such a
  // scale for zero).
  for (const double h : {1e300, 1e-10}) {
    auto g = openvdb::FloatGrid::create(0.0f);
    g->setName("density");
    g->setTransform(openvdb::math::Transform::createLinearTransform(h > 1 ? h : 0.5));
    g->tree().setValue(Coord(0), 1.0f);
    openvdb::io::File(dir + "/h.vdb").write({g});
    std::string bytes = bytesOf(dir + "/h.vdb");
    if (h < 1) {
      // UniformScaleMap: scale, voxel size, 1/scale, 1/scale^2, 1/(2 scale).
      const std::string type = "UniformScaleMap";
      const std::size_t at = bytes.find(type) + type.size();
      ASSERT_NE(at, std::string::npos + type.size());
      const double v[5] = {h, h, 1 / h, 1 / (h * h), 0.5 / h};
      for (int k = 0; k < 5; ++k) {
        for (int a = 0; a < 3; ++a) std::memcpy(bytes.data() + at + (3 * k + a) * 8, &v[k], 8);
      }
      writeBytes(dir + "/h.vdb", bytes);
    }
    try {
      frames::checkVdbFile(dir + "/h.vdb");
      FAIL() << h << " accepted";
    } catch (const DataError& e) {
      EXPECT_NE(std::string(e.what()).find("voxel size of"), std::string::npos) << e.what();
    }
  }
  auto g = openvdb::FloatGrid::create(0.0f);
  g->setName("density");
  g->setTransform(openvdb::math::Transform::createFrustumTransform(
      openvdb::BBoxd(openvdb::Vec3d(0), openvdb::Vec3d(10)), 0.5, 2.0, 1.0));
  g->tree().setValue(Coord(0), 1.0f);
  openvdb::io::File(dir + "/f.vdb").write({g});
  EXPECT_FALSE(frames::checkVdbFile(dir + "/f.vdb").grids.at(0).linear);
  EXPECT_THROW(frames::readFrame(dir + "/f.vdb"), DataError);
}

}  // namespace
}  // namespace clay
