// SPDX-License-Identifier: Apache-2.0
// TetGen tetrahedralisation of closed triangle meshes: volumes against closed forms and the
// divergence theorem, orientation, the quality bound, error handling and the .node/.ele files.
#include "tet/tet_mesh.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace clay::tet {
namespace {

// The box [lo, hi]: 12 triangles, counter-clockwise seen from outside.
TriangleMesh box(const Vec3& lo, const Vec3& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) {
    m.points.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                          i & 4 ? hi.z() : lo.z());
  }
  // Each face as a quad (a, b, c, d) counter-clockwise from outside.
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

TriangleMesh unitCube() {
  return box(Vec3(0, 0, 0), Vec3(1, 1, 1));
}

// An icosahedron subdivided `levels` times, points projected onto the sphere of `radius`.
TriangleMesh icosphere(double radius, int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh m;
  const double raw[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                             {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                             {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (const auto& p : raw) m.points.push_back(Vec3(p[0], p[1], p[2]).normalized() * radius);
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> middle;
    const auto mid = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto found = middle.find(key);
      if (found != middle.end()) return found->second;
      const auto index = static_cast<std::uint32_t>(m.points.size());
      m.points.push_back((m.points[a] + m.points[b]).normalized() * radius);
      middle.emplace(key, index);
      return index;
    };
    std::vector<std::array<std::uint32_t, 3>> finer;
    for (const auto& tri : m.triangles) {
      const std::uint32_t ab = mid(tri[0], tri[1]), bc = mid(tri[1], tri[2]),
                          ca = mid(tri[2], tri[0]);
      finer.push_back({tri[0], ab, ca});
      finer.push_back({tri[1], bc, ab});
      finer.push_back({tri[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    m.triangles = finer;
  }
  return m;
}

// Divergence theorem, written independently of enclosedVolume: sum of (1/3) x . n dA.
double divergenceVolume(const TriangleMesh& m) {
  double sum = 0;
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
    const Vec3 areaNormal = 0.5 * (b - a).cross(c - a);
    sum += ((a + b + c) / 3.0).dot(areaNormal) / 3.0;
  }
  return sum;
}

TEST(TetMesh, CubeVolumeIsOneAndTetsArePositive) {
  TetOptions options;
  options.minRadiusEdgeRatio = 0;  // plain constrained Delaunay: no Steiner points needed
  const TetMesh mesh = tetrahedralize(unitCube(), options);
  const TetStats stats = tetStats(mesh);
  EXPECT_GE(stats.tets, 5u);
  EXPECT_EQ(stats.points, mesh.points.size());
  EXPECT_NEAR(stats.volume, 1.0, 1e-9);
  EXPECT_EQ(stats.nonPositiveTets, 0u);
  EXPECT_TRUE(mesh.tetRegion.empty());
  // -Y: the 8 corners come first, unchanged.
  const TriangleMesh cube = unitCube();
  for (size_t i = 0; i < cube.points.size(); ++i) EXPECT_EQ(mesh.points[i], cube.points[i]);
}

// Debian's TetGen 1.5.0 keeps the radius-edge bound for every tet at ratios >= 1.5 (measured:
// 1.4999 at -q1.5); at 1.2 and 1.1 a few tets near the boundary exceed it, so those are not
// pinned.
TEST(TetMesh, MaxVolumeRefinesAndKeepsTheQualityBound) {
  for (double ratio : {2.0, 1.5}) {
    for (double maxVolume : {0.01, 0.001}) {
      SCOPED_TRACE(testing::Message() << "ratio " << ratio << " volume " << maxVolume);
      TetOptions options;
      options.minRadiusEdgeRatio = ratio;
      options.maxVolume = maxVolume;
      const TetMesh mesh = tetrahedralize(unitCube(), options);
      const TetStats stats = tetStats(mesh);
      EXPECT_GE(stats.tets, maxVolume == 0.01 ? 100u : 1000u);
      EXPECT_NEAR(stats.volume, 1.0, 1e-9);
      EXPECT_EQ(stats.nonPositiveTets, 0u);
      EXPECT_LE(stats.maxRadiusEdgeRatio, ratio * (1 + 1e-9));
      EXPECT_GT(stats.minDihedralDeg, 0.0);
      EXPECT_LT(stats.maxDihedralDeg, 180.0);
      EXPECT_GE(stats.meanRadiusEdgeRatio, std::sqrt(6.0) / 4.0);  // regular tet: the minimum
      EXPECT_LE(stats.meanRadiusEdgeRatio, stats.maxRadiusEdgeRatio);
      double largest = 0;
      size_t over = 0;
      for (const auto& tet : mesh.tets) {
        const Vec3 a = mesh.points[tet[1]] - mesh.points[tet[0]];
        const Vec3 b = mesh.points[tet[2]] - mesh.points[tet[0]];
        const Vec3 c = mesh.points[tet[3]] - mesh.points[tet[0]];
        const double volume = a.dot(b.cross(c)) / 6.0;
        largest = std::max(largest, volume);
        if (volume > maxVolume) ++over;
      }
      // -a is not a hard bound in TetGen 1.5.0: a few tets whose split TetGen rejects stay
      // larger (measured: at most 1.25x, under 1% of the tets).
      EXPECT_LE(largest, 1.5 * maxVolume);
      EXPECT_LE(over, stats.tets / 100);
    }
  }
}

TEST(TetMesh, IcosphereVolumeMatchesTheSurface) {
  const TriangleMesh sphere = icosphere(1.0, 3);
  ASSERT_EQ(sphere.triangles.size(), 1280u);
  const double surfaceVolume = divergenceVolume(sphere);
  EXPECT_NEAR(enclosedVolume(sphere), surfaceVolume, 1e-12);
  const TetStats stats = tetStats(tetrahedralize(sphere, TetOptions{}));
  EXPECT_EQ(stats.nonPositiveTets, 0u);
  EXPECT_NEAR(stats.volume / surfaceVolume, 1.0, 1e-9);
  const double ball = 4.0 / 3.0 * 3.14159265358979323846;
  EXPECT_NEAR(stats.volume / ball, 1.0, 0.02);
  EXPECT_LT(stats.volume, ball);  // inscribed polyhedron
}

TEST(TetMesh, DuplicatePointsAreWelded) {
  // Every triangle gets its own three points, as an unwelded extraction would give.
  const TriangleMesh cube = unitCube();
  TriangleMesh soup;
  for (const auto& t : cube.triangles) {
    const auto base = static_cast<std::uint32_t>(soup.points.size());
    for (int k = 0; k < 3; ++k) soup.points.push_back(cube.points[t[k]]);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  const TetStats stats = tetStats(tetrahedralize(soup, TetOptions{}));
  EXPECT_NEAR(stats.volume, 1.0, 1e-9);
  EXPECT_EQ(stats.nonPositiveTets, 0u);
}

TEST(TetMesh, EmptyMeshIsAModelError) {
  EXPECT_THROW(tetrahedralize(TriangleMesh{}, TetOptions{}), ModelError);
}

TEST(TetMesh, OpenMeshIsAModelError) {
  TriangleMesh open = unitCube();
  open.triangles.resize(10);  // drop the last face
  try {
    tetrahedralize(open, TetOptions{});
    FAIL() << "no exception";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
  }
}

TEST(TetMesh, SelfIntersectingMeshIsAModelError) {
  // Two closed boxes that overlap: every edge is shared twice, but faces cross.
  TriangleMesh both = box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  const TriangleMesh other = box(Vec3(0.5, 0.3, 0.2), Vec3(1.5, 1.2, 1.3));
  const auto offset = static_cast<std::uint32_t>(both.points.size());
  both.points.insert(both.points.end(), other.points.begin(), other.points.end());
  for (auto t : other.triangles)
    both.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  try {
    tetrahedralize(both, TetOptions{});
    FAIL() << "no exception";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("TetGen error code"), std::string::npos) << e.what();
  }
}

TEST(TetMesh, AbsurdMaxVolumeIsALimitErrorBeforeWork) {
  TetOptions options;
  options.maxVolume = 1e-12;  // 1e12 tets for the unit cube
  try {
    tetrahedralize(unitCube(), options);
    FAIL() << "no exception";
  } catch (const RefusedError& e) {
    EXPECT_NE(std::string(e.what()).find("raise the maximum tet volume"), std::string::npos);
  }
  options.maxVolume = 1.0 / (kMaxEstimatedTets * 2);
  EXPECT_THROW(tetrahedralize(unitCube(), options), RefusedError);
}

TEST(TetMesh, StatsOfAKnownTet) {
  TetMesh mesh;
  mesh.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  mesh.tets = {{0, 1, 2, 3}, {0, 2, 1, 3}};  // the second is inverted
  const TetStats stats = tetStats(mesh);
  EXPECT_NEAR(stats.volume, 2.0 / 6.0, 1e-15);
  EXPECT_EQ(stats.nonPositiveTets, 1u);
  EXPECT_NEAR(stats.minDihedralDeg, std::acos(1.0 / std::sqrt(3.0)) * 180 / 3.14159265358979323846,
              1e-9);
  EXPECT_NEAR(stats.maxDihedralDeg, 90.0, 1e-9);
  // Circumradius sqrt(3)/2, shortest edge 1.
  EXPECT_NEAR(stats.maxRadiusEdgeRatio, std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(stats.meanRadiusEdgeRatio, std::sqrt(3.0) / 2.0, 1e-12);
}

std::vector<std::string> dataLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  }
  return lines;
}

class TetMeshFiles : public test::TempDirTest {};

TEST_F(TetMeshFiles, TetGenFilesParseBack) {
  const auto& dir = dir_;
  TetOptions options;
  options.maxVolume = 0.05;
  const TetMesh mesh = tetrahedralize(unitCube(), options);
  const std::string base = (dir / "cube").string();
  writeTetGenFiles(base, mesh);

  const auto nodes = dataLines(base + ".node");
  ASSERT_EQ(nodes.size(), mesh.points.size() + 1);
  size_t count = 0, dim = 0, attrs = 9, markers = 9;
  std::istringstream(nodes[0]) >> count >> dim >> attrs >> markers;
  EXPECT_EQ(count, mesh.points.size());
  EXPECT_EQ(dim, 3u);
  EXPECT_EQ(attrs, 0u);
  EXPECT_EQ(markers, 0u);
  for (size_t i = 0; i < mesh.points.size(); ++i) {
    size_t index = 99;
    Vec3 p;
    std::istringstream(nodes[i + 1]) >> index >> p.x() >> p.y() >> p.z();
    ASSERT_EQ(index, i);  // first index 0
    ASSERT_EQ(p, mesh.points[i]);
  }

  const auto eles = dataLines(base + ".ele");
  ASSERT_EQ(eles.size(), mesh.tets.size() + 1);
  size_t corners = 0;
  std::istringstream(eles[0]) >> count >> corners >> attrs;
  EXPECT_EQ(count, mesh.tets.size());
  EXPECT_EQ(corners, 4u);
  EXPECT_EQ(attrs, 0u);
  TetMesh back;
  back.points = mesh.points;
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    size_t index = 99;
    std::array<std::uint32_t, 4> q;
    std::istringstream(eles[t + 1]) >> index >> q[0] >> q[1] >> q[2] >> q[3];
    ASSERT_EQ(index, t);
    back.tets.push_back(q);
  }
  EXPECT_EQ(back.tets, mesh.tets);
  EXPECT_EQ(tetStats(back).nonPositiveTets, 0u);
  EXPECT_NEAR(tetStats(back).volume, 1.0, 1e-9);
}

TEST_F(TetMeshFiles, WritingToAMissingDirectoryIsAnIoErrorAndLeavesNothing) {
  const auto dir = dir_ / "missing";
  ASSERT_FALSE(std::filesystem::exists(dir));
  const TetMesh mesh = tetrahedralize(unitCube(), TetOptions{});
  EXPECT_THROW(writeTetGenFiles((dir / "cube").string(), mesh), IoError);
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST_F(TetMeshFiles, FailedSecondFileLeavesNoTemporary) {
  // A directory where the .ele file should go makes its rename fail after the .node one
  // was written.
  const auto& dir = dir_;
  std::filesystem::create_directories(dir / "cube.ele" / "occupied");
  const TetMesh mesh = tetrahedralize(unitCube(), TetOptions{});
  EXPECT_THROW(writeTetGenFiles((dir / "cube").string(), mesh), IoError);
  size_t entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_LE(entries, 2u);  // cube.ele (the clash) and possibly cube.node, no temporaries
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_NE(e.path().filename().string().front(), '.') << e.path();  // no hidden temporary
  }
}

}  // namespace
}  // namespace clay::tet
