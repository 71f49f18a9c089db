// SPDX-License-Identifier: Apache-2.0
// The pieces of a level set's surface against the surface meshed whole, and pieces updated
// after an edit against pieces made afresh: the same triangles, vertex for vertex.
#include "vdb/mesh_pieces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

#include "tests/core/test_support.h"
#include "vdb/frame_sampler.h"
#include "vdb/mesh.h"

namespace clay {
namespace {

using Corner = std::array<double, 3>;
using Triangle = std::array<Corner, 3>;

// Every triangle by its corners' positions, each turned to start at its least corner (the
// orientation kept), sorted: meshes with the same triangles give the same list.
std::vector<Triangle> triangles(const std::vector<const TriangleMesh*>& meshes) {
  std::vector<Triangle> out;
  for (const TriangleMesh* m : meshes) {
    for (const auto& t : m->triangles) {
      Triangle tri;
      for (int i = 0; i < 3; ++i) {
        const Vec3& p = m->points[t[i]];
        tri[i] = {p.x(), p.y(), p.z()};
      }
      std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
      out.push_back(tri);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<const TriangleMesh*> piecesOf(const vdb::MeshPieces& pieces) {
  std::vector<const TriangleMesh*> out;
  for (const auto& [block, piece] : pieces.pieces()) out.push_back(piece.get());
  return out;
}

vdb::SamplerOptions surfaceOnly(const Scene& scene, double cells) {
  const Aabb b = scene.influenceBounds();
  vdb::SamplerOptions o((b.max - b.min).maxCoeff() / cells);
  o.grids = {false, true, false, false, false, false};
  return o;
}

TEST(MeshPieces, TogetherArePolygonForPolygonTheWholeSurface) {
  const Scene scene = test::loadExample("dancer.model");
  vdb::FrameSampler sampler(surfaceOnly(scene, 200));
  sampler.sampleFull(scene);
  const openvdb::FloatGrid& surface = *sampler.frame().surface;
  vdb::MeshPieces pieces;
  pieces.rebuild(surface);
  ASSERT_GT(pieces.pieces().size(), 8u) << "the scene should span several blocks";
  const TriangleMesh whole = vdb::meshFromLevelSet(surface, 0.0);
  EXPECT_EQ(pieces.triangleCount(), whole.triangles.size());
  EXPECT_EQ(triangles(piecesOf(pieces)), triangles({&whole}));
}

TEST(MeshPieces, AnUpdateMeshesOnlyTheBlocksAnEditReachesAndEqualsAFreshBuild) {
  Scene scene = test::loadExample("dancer.model");
  vdb::FrameSampler sampler(surfaceOnly(scene, 200));
  sampler.sampleFull(scene);
  vdb::MeshPieces pieces;
  const std::size_t all = pieces.rebuild(*sampler.frame().surface);
  const auto before = pieces.pieces();

  // One primitive grows by a fifth: an edit of its radius in the script.
  Primitive& p = scene.primitives[scene.primitives.size() / 2];
  p.potential = Potential(p.potential.kind(), 1.2 * p.radius(), p.strength());
  const vdb::SampleStats stats = sampler.update(scene);
  ASSERT_FALSE(stats.full) << stats.fullReason;
  ASSERT_FALSE(stats.updatedLeaves.empty());
  const std::size_t meshed = pieces.update(*sampler.frame().surface, stats.updatedLeaves);
  EXPECT_GT(meshed, 0u);
  EXPECT_LT(meshed, all);

  vdb::MeshPieces fresh;
  fresh.rebuild(*sampler.frame().surface);
  ASSERT_EQ(pieces.pieces().size(), fresh.pieces().size());
  std::size_t kept = 0;
  for (const auto& [block, piece] : pieces.pieces()) {
    ASSERT_TRUE(fresh.pieces().count(block)) << block;
    EXPECT_EQ(triangles({piece.get()}), triangles({fresh.pieces().at(block).get()})) << block;
    const auto old = before.find(block);
    if (old != before.end() && old->second == piece) ++kept;
  }
  // The blocks the edit did not reach keep their meshes, pointer and all.
  EXPECT_GT(kept, 0u);
  // Every piece is either kept or counted as meshed again.
  EXPECT_EQ(kept + meshed, pieces.pieces().size());
}

}  // namespace
}  // namespace clay
