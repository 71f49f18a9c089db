// SPDX-License-Identifier: Apache-2.0
#include "io/mesh_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/check.h"
#include "core/colour.h"
#include "core/error.h"
#include "tests/vdb/vdb_test_support.h"
#include "vdb/frame_sampler.h"
#include "vdb/mesh.h"
#include "tests/support/temp_dir.h"

namespace clay {
namespace {

namespace fs = std::filesystem;

class MeshIo : public test::TempDirTest {};

// A sphere mesh with every attribute, colours on the 1/255 lattice so they survive PLY.
TriangleMesh sphereWithAttributes() {
  const Scene scene =
      test::assembleScene({{Primitive::point({0, 0, 0}, {PotentialKind::Pov, 1, 1})}});
  vdb::FrameSampler sampler{vdb::SamplerOptions(0.1)};
  sampler.sampleFull(scene);
  TriangleMesh mesh = vdb::meshFromDensity(*sampler.frame().field, 0.5, 0.0);
  vdb::addFaceNormals(mesh);
  mesh.colours.resize(mesh.points.size());
  mesh.components.resize(mesh.points.size());
  for (size_t i = 0; i < mesh.points.size(); ++i) {
    mesh.colours[i] = Vec3(double(i % 256), double((7 * i) % 256), double((i / 3) % 256)) / 255.0;
    mesh.components[i] = static_cast<std::int32_t>(i % 5) - 1;
  }
  return mesh;
}

size_t countLines(const std::string& path, const std::string& prefix) {
  std::ifstream in(path);
  size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0;
  return n;
}

TEST_F(MeshIo, PlyRoundTripIsExactToFloatPrecision) {
  const TriangleMesh mesh = sphereWithAttributes();
  ASSERT_GT(mesh.triangles.size(), 100u);
  io::writePly(path("a.ply"), mesh);
  const TriangleMesh back = io::readPly(path("a.ply"));
  ASSERT_EQ(back.points.size(), mesh.points.size());
  ASSERT_EQ(back.normals.size(), mesh.points.size());
  ASSERT_EQ(back.colours.size(), mesh.points.size());
  ASSERT_EQ(back.components.size(), mesh.points.size());
  for (size_t i = 0; i < mesh.points.size(); ++i) {
    for (int a = 0; a < 3; ++a) {
      ASSERT_EQ(back.points[i][a], double(float(mesh.points[i][a])));
      ASSERT_EQ(back.normals[i][a], double(float(mesh.normals[i][a])));
      // Colours are stored as 8-bit sRGB codes (what Blender and MeshLab read).
      const double code = std::round(linearToSrgb(mesh.colours[i][a]) * 255.0);
      ASSERT_NEAR(back.colours[i][a], srgbToLinear(code / 255.0), 1e-15);
      ASSERT_NEAR(linearToSrgb(back.colours[i][a]), linearToSrgb(mesh.colours[i][a]), 0.5 / 255 + 1e-9);
    }
    ASSERT_EQ(back.components[i], mesh.components[i]);
  }
  EXPECT_EQ(back.triangles, mesh.triangles);
  // Header, then 3 + 3 floats, 3 bytes and an int per vertex, 1 + 3 ints per face.
  const auto size = fs::file_size(path("a.ply"));
  EXPECT_GT(size, 31 * mesh.points.size() + 13 * mesh.triangles.size());
  EXPECT_LT(size, 31 * mesh.points.size() + 13 * mesh.triangles.size() + 1000);
  EXPECT_EQ(entries(), std::vector<std::string>{"a.ply"});  // no temporary left
}

TEST_F(MeshIo, PlyWithoutAttributesRoundTrips) {
  TriangleMesh mesh;
  mesh.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  io::writePly(path("t.ply"), mesh);
  const TriangleMesh back = io::readPly(path("t.ply"));
  EXPECT_EQ(back.points, mesh.points);
  EXPECT_EQ(back.triangles, mesh.triangles);
  EXPECT_TRUE(back.normals.empty());
  EXPECT_TRUE(back.colours.empty());
  EXPECT_TRUE(back.components.empty());
}

TEST_F(MeshIo, ReadPlyRejectsAsciiTruncatedAndBadIndices) {
  { std::ofstream(path("ascii.ply")) << "ply\nformat ascii 1.0\nelement vertex 0\nend_header\n"; }
  EXPECT_THROW(io::readPly(path("ascii.ply")), IoError);
  EXPECT_THROW(io::readPly(path("missing.ply")), IoError);
  TriangleMesh mesh;
  mesh.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  io::writePly(path("t.ply"), mesh);
  fs::resize_file(path("t.ply"), fs::file_size(path("t.ply")) - 1);
  EXPECT_THROW(io::readPly(path("t.ply")), IoError);
  // An index out of range: patch the last index (the file's last 4 bytes) to 7.
  io::writePly(path("t.ply"), mesh);
  {
    std::fstream f(path("t.ply"), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-4, std::ios::end);
    const char seven[4] = {7, 0, 0, 0};
    f.write(seven, 4);
  }
  EXPECT_THROW(io::readPly(path("t.ply")), IoError);
}

TEST_F(MeshIo, ObjHasOneLinePerVertexNormalAndFace) {
  const TriangleMesh mesh = sphereWithAttributes();
  io::writeObj(path("a.obj"), mesh);
  EXPECT_EQ(countLines(path("a.obj"), "v "), mesh.points.size());
  EXPECT_EQ(countLines(path("a.obj"), "vn "), mesh.points.size());
  EXPECT_EQ(countLines(path("a.obj"), "f "), mesh.triangles.size());
  // The first face, 1-based, with normal indices equal to the vertex indices.
  std::ifstream in(path("a.obj"));
  std::string line;
  while (std::getline(in, line) && line.rfind("f ", 0) != 0) {
  }
  const auto& t = mesh.triangles[0];
  EXPECT_EQ(line, "f " + std::to_string(t[0] + 1) + "//" + std::to_string(t[0] + 1) + " " +
                      std::to_string(t[1] + 1) + "//" + std::to_string(t[1] + 1) + " " +
                      std::to_string(t[2] + 1) + "//" + std::to_string(t[2] + 1));
  // Vertex lines carry x y z r g b.
  std::ifstream again(path("a.obj"));
  while (std::getline(again, line) && line.rfind("v ", 0) != 0) {
  }
  std::istringstream words(line.substr(2));
  double x, y, z, r, g, b;
  ASSERT_TRUE(words >> x >> y >> z >> r >> g >> b);
  EXPECT_FLOAT_EQ(float(x), float(mesh.points[0].x()));
  EXPECT_FLOAT_EQ(float(g), float(mesh.colours[0].y()));
}

TEST_F(MeshIo, ObjWithoutNormalsHasPlainFaces) {
  TriangleMesh mesh;
  mesh.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  io::writeObj(path("t.obj"), mesh);
  EXPECT_EQ(countLines(path("t.obj"), "vn "), 0u);
  EXPECT_EQ(countLines(path("t.obj"), "f 1 2 3"), 1u);
  EXPECT_EQ(countLines(path("t.obj"), "v 1 0 0"), 1u);
}

TEST_F(MeshIo, WritingIntoAMissingDirectoryThrowsAndLeavesNothing) {
  const TriangleMesh mesh = sphereWithAttributes();
  EXPECT_THROW(io::writePly(path("nowhere/a.ply"), mesh), IoError);
  EXPECT_THROW(io::writeObj(path("nowhere/a.obj"), mesh), IoError);
  EXPECT_FALSE(fs::exists(dir_ / "nowhere"));
  EXPECT_TRUE(entries().empty());
}

TEST_F(MeshIo, ReplacesAnExistingFileWhole) {
  { std::ofstream(path("a.ply")) << "old"; }
  TriangleMesh mesh;
  mesh.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  io::writeMesh(path("a.ply"), mesh);
  EXPECT_EQ(io::readPly(path("a.ply")).triangles, mesh.triangles);
  EXPECT_EQ(entries(), std::vector<std::string>{"a.ply"});
}

TEST_F(MeshIo, InconsistentMeshesAreInternalErrorsBeforeWriting) {
  TriangleMesh mesh;
  mesh.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 3}};
  EXPECT_THROW(io::writePly(path("a.ply"), mesh), InternalError);
  mesh.triangles = {{0, 1, 2}};
  mesh.normals = {{0, 0, 1}};
  EXPECT_THROW(io::writeObj(path("a.obj"), mesh), InternalError);
  EXPECT_TRUE(entries().empty());
}

TEST(MeshFormat, FromTheExtension) {
  EXPECT_EQ(io::meshFormatFor("out/frame.0001.obj"), "obj");
  EXPECT_EQ(io::meshFormatFor("a.PLY"), "ply");
  EXPECT_THROW(io::meshFormatFor("a.stl"), ModelError);
  EXPECT_THROW(io::meshFormatFor("noextension"), ModelError);
  try {
    io::meshFormatFor("a.stl");
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(".obj or .ply"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace clay
