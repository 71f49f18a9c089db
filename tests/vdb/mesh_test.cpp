// SPDX-License-Identifier: Apache-2.0
#include "vdb/mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include "core/error.h"
#include "core/field.h"
#include "tests/core/test_support.h"
#include "tests/vdb/vdb_test_support.h"
#include "vdb/frame_sampler.h"

namespace clay {
namespace {

constexpr double kPi = 3.14159265358979323846;

// One POV primitive of radius R and strength s at the isovalue iso is the sphere of
// radius R sqrt(1 - sqrt(iso / s)).
double isoRadius(double R, double s, double iso) {
  return R * std::sqrt(1.0 - std::sqrt(iso / s));
}

frames::Frame sample(const Scene& scene, double voxel) {
  vdb::FrameSampler sampler{vdb::SamplerOptions(voxel)};
  sampler.sampleFull(scene);
  return sampler.frame();
}

::testing::AssertionResult closedAndOriented(const vdb::MeshStats& s) {
  if (!s.closed) return ::testing::AssertionFailure() << "not closed";
  if (!s.consistentlyOriented) return ::testing::AssertionFailure() << "not oriented";
  return ::testing::AssertionSuccess();
}

class SphereMesh : public ::testing::Test {
 protected:
  static constexpr double kR = 2.0, kS = 1.0, kIso = 0.5, kVoxel = 0.05;
  const Vec3 centre{0.3, -0.2, 0.1};
  const Scene scene =
      test::assembleScene({{Primitive::point(centre, {PotentialKind::Pov, kR, kS})}}, {}, kIso);
  const frames::Frame grids = sample(scene, kVoxel);
  const double r = isoRadius(kR, kS, kIso);
};

TEST_F(SphereMesh, IsAClosedOutwardSphereOfTheRightSize) {
  const TriangleMesh mesh = vdb::meshFromDensity(*grids.field, kIso, 0.0);
  const vdb::MeshStats s = vdb::meshStats(mesh);
  EXPECT_TRUE(closedAndOriented(s));
  EXPECT_EQ(s.eulerCharacteristic, 2);
  EXPECT_EQ(s.components, 1);
  EXPECT_EQ(s.vertices, mesh.points.size());
  EXPECT_GT(s.triangles, 5000u);
  EXPECT_NEAR(s.area, 4 * kPi * r * r, 0.01 * 4 * kPi * r * r);
  // Positive: the triangles are counter-clockwise seen from outside.
  EXPECT_NEAR(s.enclosedVolume, 4.0 / 3.0 * kPi * r * r * r, 0.01 * 4.0 / 3.0 * kPi * r * r * r);
}

TEST_F(SphereMesh, VerticesLieOnTheIsosurface) {
  const TriangleMesh mesh = vdb::meshFromDensity(*grids.field, kIso, 0.0);
  ASSERT_FALSE(mesh.empty());
  double worst = 0.0;
  for (const Vec3& p : mesh.points) worst = std::max(worst, std::abs((p - centre).norm() - r));
  EXPECT_LT(worst, 0.1 * kVoxel);  // observed: 0.016 voxel
  RecordProperty("worst_distance_voxels", std::to_string(worst / kVoxel));
}

TEST_F(SphereMesh, FieldAttributesPointOutwardWithTheComponentColour) {
  TriangleMesh mesh = vdb::meshFromDensity(*grids.field, kIso, 0.0);
  const SceneField field(scene);
  vdb::addFieldAttributes(mesh, field, scene);
  ASSERT_EQ(mesh.normals.size(), mesh.points.size());
  ASSERT_EQ(mesh.colours.size(), mesh.points.size());
  ASSERT_EQ(mesh.components.size(), mesh.points.size());
  const Colour& k = scene.components[0].colour;
  for (size_t i = 0; i < mesh.points.size(); ++i) {
    const Vec3 d = mesh.points[i] - centre;
    ASSERT_NEAR(mesh.normals[i].norm(), 1.0, 1e-12);
    ASSERT_GT(mesh.normals[i].dot(d), 0.99 * d.norm()) << i;
    ASSERT_EQ(mesh.components[i], 0);
    ASSERT_NEAR(mesh.colours[i].x(), k.r, 1e-12);
    ASSERT_NEAR(mesh.colours[i].y(), k.g, 1e-12);
    ASSERT_NEAR(mesh.colours[i].z(), k.b, 1e-12);
  }
}

TEST_F(SphereMesh, GridAttributesAgreeWithTheField) {
  TriangleMesh mesh = vdb::meshFromDensity(*grids.field, kIso, 0.0);
  const openvdb::FloatGrid::Ptr surface = grids.surface;  // the frame's level set
  for (int which = 0; which < 2; ++which) {
    frames::Frame g;
    (which == 0 ? g.field : g.surface) = which == 0 ? grids.field : surface;
    g.colour = grids.colour;
    g.component = grids.component;
    vdb::addGridAttributes(mesh, g, which == 1 ? vdb::MeshSource::Surface : vdb::MeshSource::Field);
    const Colour& k = scene.components[0].colour;
    for (size_t i = 0; i < mesh.points.size(); ++i) {
      const Vec3 d = mesh.points[i] - centre;
      ASSERT_GT(mesh.normals[i].dot(d), 0.99 * d.norm()) << which << " " << i;
      ASSERT_EQ(mesh.components[i], 0);
      ASSERT_NEAR(mesh.colours[i].x(), k.r, 1e-6);
      ASSERT_NEAR(mesh.colours[i].z(), k.b, 1e-6);
    }
  }
  // With no scalar grid, the normals come from the triangles.
  mesh.normals.clear();
  vdb::addGridAttributes(mesh, {}, vdb::MeshSource::Field);
  ASSERT_EQ(mesh.normals.size(), mesh.points.size());
  for (size_t i = 0; i < mesh.points.size(); ++i) {
    const Vec3 d = mesh.points[i] - centre;
    ASSERT_GT(mesh.normals[i].dot(d), 0.95 * d.norm()) << i;
  }
}

TEST_F(SphereMesh, AdaptivityGivesFewerTrianglesAndStaysClosed) {
  const vdb::MeshStats uniform = vdb::meshStats(vdb::meshFromDensity(*grids.field, kIso, 0.0));
  const vdb::MeshStats slight = vdb::meshStats(vdb::meshFromDensity(*grids.field, kIso, 0.01));
  const vdb::MeshStats half = vdb::meshStats(vdb::meshFromDensity(*grids.field, kIso, 0.5));
  for (const vdb::MeshStats* s : {&slight, &half}) {
    EXPECT_TRUE(closedAndOriented(*s));
    EXPECT_EQ(s->eulerCharacteristic, 2);
    EXPECT_LT(s->triangles, uniform.triangles / 2);
  }
  EXPECT_NEAR(slight.enclosedVolume, uniform.enclosedVolume, 0.01 * uniform.enclosedVolume);
  // Adaptive meshing merges up to leaf-sized (8³ voxel) blocks: on this sphere of radius 21
  // voxels that is a polyhedron of about 600 triangles, whose volume is ~6% short.
  EXPECT_LT(half.triangles, uniform.triangles / 10);
  EXPECT_NEAR(half.enclosedVolume, uniform.enclosedVolume, 0.07 * uniform.enclosedVolume);
  RecordProperty("half_triangles", std::to_string(half.triangles));
  RecordProperty("half_volume_ratio", std::to_string(half.enclosedVolume / uniform.enclosedVolume));
}

TEST(Mesh, AdaptivityKeepsTheVolumeOfALargeSphere) {
  // Radius 43 voxels: the merged facets follow the sphere to within 2.5% in volume.
  const Scene scene =
      test::assembleScene({{Primitive::point({0, 0, 0}, {PotentialKind::Pov, 4, 1})}});
  const frames::Frame grids = sample(scene, 0.05);
  const vdb::MeshStats uniform = vdb::meshStats(vdb::meshFromDensity(*grids.field, 0.5, 0.0));
  const vdb::MeshStats half = vdb::meshStats(vdb::meshFromDensity(*grids.field, 0.5, 0.5));
  EXPECT_TRUE(closedAndOriented(half));
  EXPECT_LT(half.triangles, uniform.triangles / 10);
  EXPECT_NEAR(half.enclosedVolume, uniform.enclosedVolume, 0.025 * uniform.enclosedVolume);
  const double r = isoRadius(4, 1, 0.5);
  EXPECT_NEAR(uniform.enclosedVolume, 4.0 / 3.0 * kPi * r * r * r,
              0.01 * 4.0 / 3.0 * kPi * r * r * r);
}

TEST_F(SphereMesh, LevelSetPathAgreesInVolume) {
  const openvdb::FloatGrid::Ptr surface = grids.surface;  // the frame's level set
  const vdb::MeshStats fromDensity =
      vdb::meshStats(vdb::meshFromDensity(*grids.field, kIso, 0.0));
  const vdb::MeshStats fromSurface = vdb::meshStats(vdb::meshFromLevelSet(*surface, 0.0));
  EXPECT_TRUE(closedAndOriented(fromSurface));
  EXPECT_EQ(fromSurface.eulerCharacteristic, 2);
  EXPECT_NEAR(fromSurface.enclosedVolume, fromDensity.enclosedVolume,
              0.02 * fromDensity.enclosedVolume);
}

TEST_F(SphereMesh, RejectsBadParameters) {
  EXPECT_THROW(vdb::meshFromDensity(*grids.field, 0.0, 0.0), ModelError);
  EXPECT_THROW(vdb::meshFromDensity(*grids.field, -1.0, 0.0), ModelError);
  EXPECT_THROW(vdb::meshFromDensity(*grids.field, kIso, -0.1), ModelError);
  EXPECT_THROW(vdb::meshFromDensity(*grids.field, kIso, 1.5), ModelError);
  EXPECT_THROW(vdb::meshFromDensity(*grids.field, kIso, std::nan("")), ModelError);
  EXPECT_THROW(vdb::meshFromLevelSet(*grids.field, 2.0), ModelError);
}

TEST(Mesh, EmptyDensityGivesAnEmptyMesh) {
  const openvdb::FloatGrid::Ptr empty = openvdb::FloatGrid::create(0.0f);
  const TriangleMesh mesh = vdb::meshFromDensity(*empty, 0.5, 0.0);
  EXPECT_TRUE(mesh.empty());
  EXPECT_TRUE(mesh.points.empty());
  EXPECT_EQ(vdb::meshStats(mesh).components, 0);
}

TEST(Mesh, TwoSeparatedSpheresAreTwoPieces) {
  const Potential pot(PotentialKind::Pov, 1.0, 1.0);
  const Scene scene = test::assembleScene(
      {{Primitive::point({-2, 0, 0}, pot)}, {Primitive::point({2, 0, 0}, pot)}});
  const frames::Frame grids = sample(scene, 0.05);
  const vdb::MeshStats s = vdb::meshStats(vdb::meshFromDensity(*grids.field, 0.5, 0.0));
  EXPECT_TRUE(closedAndOriented(s));
  EXPECT_EQ(s.components, 2);
  EXPECT_EQ(s.eulerCharacteristic, 4);
  const double r = isoRadius(1.0, 1.0, 0.5);
  EXPECT_NEAR(s.enclosedVolume, 2 * 4.0 / 3.0 * kPi * r * r * r,
              0.02 * 8.0 / 3.0 * kPi * r * r * r);
}

TEST(Mesh, RingOfPrimitivesIsATorus) {
  std::vector<Primitive> ring;
  const int n = 16;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * kPi * k / n;
    ring.push_back(
        Primitive::point({3 * std::cos(a), 3 * std::sin(a), 0}, {PotentialKind::Pov, 1.2, 1.0}));
  }
  const Scene scene = test::assembleScene({ring});
  const frames::Frame grids = sample(scene, 0.05);
  const TriangleMesh mesh = vdb::meshFromDensity(*grids.field, 0.5, 0.0);
  const vdb::MeshStats s = vdb::meshStats(mesh);
  EXPECT_TRUE(closedAndOriented(s));
  EXPECT_EQ(s.components, 1);
  EXPECT_EQ(s.eulerCharacteristic, 0);
  EXPECT_GT(s.enclosedVolume, 0.0);
}

TEST(Mesh, CollisionOfTwoObjectsIsClosedAndOriented) {
  const Scene scene = test::loadExample("collision-two.model");
  const frames::Frame grids = sample(scene, 0.05);
  TriangleMesh mesh = vdb::meshFromDensity(*grids.field, scene.iso, 0.0);
  const vdb::MeshStats s = vdb::meshStats(mesh);
  EXPECT_TRUE(closedAndOriented(s));
  // The deformed objects meet on the plane x = 0, where the field is exactly the
  // isovalue: density >= iso counts as inside, so the pair is one closed piece.
  EXPECT_EQ(s.components, 1);
  EXPECT_EQ(s.eulerCharacteristic, 2);
  EXPECT_GT(s.enclosedVolume, 0.0);
  RecordProperty("collision_pieces", std::to_string(s.components));
  RecordProperty("collision_euler", std::to_string(s.eulerCharacteristic));
  // Each vertex takes its side's component and, the two objects being unblendable, its
  // object's own colour: the colour changes crisply at the contact.
  const SceneField field(scene);
  vdb::addFieldAttributes(mesh, field, scene);
  const Colour& left = scene.components[0].colour;
  const Colour& right = scene.components[1].colour;
  for (size_t i = 0; i < mesh.points.size(); ++i) {
    const Vec3& p = mesh.points[i];
    if (std::abs(p.x()) > 0.5 * 0.05) {
      ASSERT_EQ(mesh.components[i], p.x() < 0 ? 0 : 1) << p.transpose();
    }
    const Colour& own = mesh.components[i] == 0 ? left : right;
    ASSERT_EQ(mesh.colours[i], Vec3(own.r, own.g, own.b)) << p.transpose();
  }
}

// Edges used by one triangle (boundary) and by more than two (non-manifold), counted
// independently of meshStats.
struct EdgeCounts {
  size_t boundary = 0, nonManifold = 0;
};

EdgeCounts countEdges(const TriangleMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = t[static_cast<size_t>(e)], b = t[static_cast<size_t>((e + 1) % 3)];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  EdgeCounts out;
  for (const auto& [edge, n] : uses) {
    out.boundary += n == 1;
    out.nonManifold += n > 2;
  }
  return out;
}

// Fig 3.21 (top): two objects whose components all blend, in collision. The X-shaped slits
// of its 3D view are cliffs of the ABC field itself: the thesis's blending term counts a
// blendable component only where it is greater than every component unblendable with it
// (3.3.2), so where one of Q's components overtakes a component blending with P's winner,
// P's field drops by that component's field (by about 0.6 between the points below,
// where the naive rule, which counts every blendable component, is continuous). The meshes of every
// grid still close over the cliff's face: no tear in the sampling or the mesh.
TEST(Mesh, TwoObjectsThatBlendAllAreClosedAndManifoldAcrossTheFieldsCliffs) {
  const Scene scene = test::loadExample("two-objects-blend-all.model");
  const SceneField conditional(scene);
  FieldOptions naiveOptions;
  naiveOptions.rule = BlendingRule::Naive;
  const SceneField naive(scene, naiveOptions);
  const Vec3 before(-0.34, 0.2, 0.9), after(-0.28, 0.2, 0.9);  // on the slit of P's front
  EXPECT_GT(conditional.value(before), scene.iso);
  EXPECT_LT(conditional.value(after), scene.iso);
  EXPECT_GT(conditional.value(before) - conditional.value(after), 0.5);
  EXPECT_LT(std::abs(naive.value(before) - naive.value(after)), 0.15);

  const frames::Frame grids = sample(scene, 0.05);
  for (const vdb::MeshSource from :
       {vdb::MeshSource::Surface, vdb::MeshSource::Density, vdb::MeshSource::Field}) {
    const TriangleMesh mesh = vdb::meshFromFrame(grids, from, 0.0);
    const EdgeCounts edges = countEdges(mesh);
    EXPECT_GT(mesh.triangles.size(), 10000u) << int(from);
    EXPECT_EQ(edges.boundary, 0u) << int(from);
    EXPECT_EQ(edges.nonManifold, 0u) << int(from);
    const vdb::MeshStats s = vdb::meshStats(mesh);
    EXPECT_TRUE(closedAndOriented(s)) << int(from);
    EXPECT_GT(s.enclosedVolume, 0.0) << int(from);
  }
}

TEST(MeshStats, CountsATetrahedron) {
  TriangleMesh tet;
  tet.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  vdb::MeshStats s = vdb::meshStats(tet);
  EXPECT_TRUE(closedAndOriented(s));
  EXPECT_EQ(s.eulerCharacteristic, 2);
  EXPECT_EQ(s.components, 1);
  EXPECT_NEAR(s.enclosedVolume, 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(s.area, 1.5 + std::sqrt(3.0) / 2.0, 1e-15);
  // One face flipped: still closed, no longer oriented.
  tet.triangles[3] = {1, 3, 2};
  s = vdb::meshStats(tet);
  EXPECT_TRUE(s.closed);
  EXPECT_FALSE(s.consistentlyOriented);
  // One face removed: open.
  tet.triangles.pop_back();
  s = vdb::meshStats(tet);
  EXPECT_FALSE(s.closed);
  EXPECT_TRUE(s.consistentlyOriented);
}

}  // namespace
}  // namespace clay

namespace clay {
namespace {

TEST(MeshBudget, CountsLeavesVoxelsAndTilesAndRefusesOverTheBudget) {
  auto g = openvdb::FloatGrid::create(0.0f);
  g->setName("density");
  for (int i = 0; i < 100; ++i) g->tree().setValueOn(openvdb::Coord(8 * i, 0, 0), 1.0f);
  const double leaves = 1.5 * (8192.0 + 64.0);
  EXPECT_EQ(vdb::meshMemoryEstimate(*g), std::uint64_t(100 * leaves));
  // An active leaf-sized tile of a lower node (8^3 voxels) counts as the leaf it spans.
  g->tree().addTile(1, openvdb::Coord(4096, 0, 0), 1.0f, true);
  ASSERT_EQ(g->activeVoxelCount(), 100u + 512u);
  EXPECT_EQ(vdb::meshMemoryEstimate(*g),
            std::uint64_t(100 * leaves + 1.5 * (8192.0 + 512.0 * 64.0)));
  EXPECT_NO_THROW(vdb::checkMeshBudget(*g, vdb::meshMemoryEstimate(*g)));
  try {
    vdb::checkMeshBudget(*g, vdb::meshMemoryEstimate(*g) - 1);
    FAIL() << "expected RefusedError";
  } catch (const RefusedError& e) {
    EXPECT_NE(std::string(e.what()).find("grid 'density'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("100 leaves"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace clay
