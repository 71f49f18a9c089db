// SPDX-License-Identifier: Apache-2.0
#include "vdb/mesh_pieces.h"

#include <tbb/parallel_for.h>

#include <algorithm>

#include "vdb/mesh.h"

namespace clay::vdb {
namespace {

using openvdb::Coord;
using openvdb::CoordBBox;
using LeafT = openvdb::FloatTree::LeafNodeType;
constexpr int kBlock = MeshPieces::kBlockVoxels;
constexpr int kLeaf = int(LeafT::DIM);
static_assert(kBlock % kLeaf == 0, "blocks are made of whole leaves");

int floorDiv(int a, int b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

// A block's voxels with one leaf of margin: every voxel a polygon centred in the block
// depends on (its cell's corners and their neighbours, within two voxels) is there.
CoordBBox marginBox(const Coord& block) {
  const Coord lo(block.x() * kBlock - kLeaf, block.y() * kBlock - kLeaf,
                 block.z() * kBlock - kLeaf);
  return CoordBBox(lo, lo + Coord(kBlock + 2 * kLeaf - 1));
}

// The nodes of `surface` over `box` (leaf-aligned) copied into a grid of their own: leaves
// as they are, tiles as leaf-sized tiles (inactive ones too: inside, they carry the sign).
openvdb::FloatGrid::Ptr copyAround(const openvdb::FloatGrid& surface, const CoordBBox& box) {
  auto out = openvdb::FloatGrid::create(surface.background());
  out->setTransform(surface.transform().copy());
  out->setGridClass(openvdb::GRID_LEVEL_SET);
  openvdb::FloatTree& tree = out->tree();
  const auto acc = surface.getConstAccessor();
  const float background = surface.background();
  for (int x = box.min().x(); x <= box.max().x(); x += kLeaf) {
    for (int y = box.min().y(); y <= box.max().y(); y += kLeaf) {
      for (int z = box.min().z(); z <= box.max().z(); z += kLeaf) {
        const Coord o(x, y, z);
        if (const LeafT* leaf = acc.probeConstLeaf(o)) {
          tree.addLeaf(new LeafT(*leaf));
          continue;
        }
        float value = background;
        const bool on = acc.probeValue(o, value);
        if (on || value != background) tree.addTile(1, o, value, on);
      }
    }
  }
  return out;
}

// The blocks a polygon centred within `reach` voxels of `leaf` (its origin) may fall in.
void appendBlocksNear(const Coord& leaf, int reach, std::vector<Coord>& blocks) {
  const Coord lo = leaf - Coord(reach), hi = leaf + Coord(kLeaf - 1 + reach);
  for (int x = floorDiv(lo.x(), kBlock); x <= floorDiv(hi.x(), kBlock); ++x) {
    for (int y = floorDiv(lo.y(), kBlock); y <= floorDiv(hi.y(), kBlock); ++y) {
      for (int z = floorDiv(lo.z(), kBlock); z <= floorDiv(hi.z(), kBlock); ++z) {
        blocks.emplace_back(x, y, z);
      }
    }
  }
}

void sortUnique(std::vector<Coord>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

Coord blockOf(const Coord& ijk) {
  return Coord(floorDiv(ijk.x(), kBlock), floorDiv(ijk.y(), kBlock), floorDiv(ijk.z(), kBlock));
}

std::size_t MeshPieces::rebuild(const openvdb::FloatGrid& surface, const Finish& finish) {
  // Polygons lie where the sign changes, next to the band's leaves (the sampler's inside
  // tiles meet the outside only through band leaves).
  std::vector<Coord> blocks;
  for (auto leaf = surface.tree().cbeginLeaf(); leaf; ++leaf) {
    appendBlocksNear(leaf->origin(), 2, blocks);
  }
  sortUnique(blocks);
  pieces_.clear();
  meshBlocks(surface, blocks, finish);
  return pieces_.size();
}

std::size_t MeshPieces::update(const openvdb::FloatGrid& surface,
                               const std::vector<Coord>& changedLeaves, const Finish& finish) {
  // Values changed in those leaves and one voxel into their neighbours; a polygon depends
  // on the voxels within one of its cell: two voxels around the leaves.
  std::vector<Coord> blocks;
  for (const Coord& leaf : changedLeaves) appendBlocksNear(leaf, 2, blocks);
  sortUnique(blocks);
  return meshBlocks(surface, blocks, finish);
}

std::size_t MeshPieces::meshBlocks(const openvdb::FloatGrid& surface,
                                   const std::vector<Coord>& blocks, const Finish& finish) {
  std::vector<std::shared_ptr<TriangleMesh>> meshed(blocks.size());
  tbb::parallel_for(std::size_t(0), blocks.size(), [&](std::size_t i) {
    const Coord block = blocks[i];
    const openvdb::FloatGrid::Ptr part = copyAround(surface, marginBox(block));
    auto mesh = std::make_shared<TriangleMesh>(meshFromLevelSetWhere(
        *part, [&](const openvdb::Vec3d& c) { return blockOf(Coord::floor(c)) == block; }));
    if (mesh->empty()) return;
    if (finish) finish(*mesh);
    meshed[i] = std::move(mesh);
  });
  std::size_t count = 0;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (meshed[i]) {
      pieces_[blocks[i]] = std::move(meshed[i]);
      ++count;
    } else {
      pieces_.erase(blocks[i]);
    }
  }
  return count;
}

std::size_t MeshPieces::triangleCount() const {
  std::size_t n = 0;
  for (const auto& [block, piece] : pieces_) n += piece->triangles.size();
  return n;
}

}  // namespace clay::vdb
