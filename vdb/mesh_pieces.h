// SPDX-License-Identifier: Apache-2.0
// A level set's zero surface kept as pieces, one per block of kBlockVoxels³ voxels, so that
// after an incremental update (vdb/frame_sampler.h) only the blocks the changed leaves reach
// are meshed again — what `clay view --watch` redraws after an edit. Each block is meshed
// from a copy of the grid's nodes around it (one leaf of margin) and keeps the polygons whose
// centroid falls in it: together the pieces hold exactly the polygons meshFromLevelSet gives
// the whole grid at adaptivity 0 (the pieces' seams repeat their vertices; positions agree).
#pragma once

#include <openvdb/openvdb.h>

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "core/triangle_mesh.h"

namespace clay::vdb {

class MeshPieces {
 public:
  /// A block's edge in voxels: a multiple of the leaf's 8.
  static constexpr int kBlockVoxels = 64;
  /// Called on each piece meshed, before it is shared (attributes, e.g. addFieldAttributes).
  using Finish = std::function<void(TriangleMesh&)>;
  using Pieces = std::map<openvdb::Coord, std::shared_ptr<const TriangleMesh>>;

  /// Meshes every block of `surface` (a narrow-band level set, negative inside) anew.
  /// Returns how many pieces there are.
  std::size_t rebuild(const openvdb::FloatGrid& surface, const Finish& finish = {});
  /// Meshes again the blocks within two voxels of the leaves at `changedLeaves` (origins,
  /// index space): where FrameSampler::update changed values (SampleStats::updatedLeaves).
  /// Precondition: `surface` differs from the grid of the last rebuild or update only
  /// there, and has the same transform. Returns how many pieces were meshed again: blocks
  /// meshed that hold surface (a block left with none only loses its piece).
  std::size_t update(const openvdb::FloatGrid& surface,
                     const std::vector<openvdb::Coord>& changedLeaves, const Finish& finish = {});

  /// The pieces by block (index of the block: voxel coordinates / kBlockVoxels). A piece
  /// not meshed again keeps its pointer, so a viewer redraws only the pieces that differ.
  const Pieces& pieces() const { return pieces_; }
  std::size_t triangleCount() const;

 private:
  /// Meshes `blocks` into pieces_ (a block with no surface loses its piece); returns how
  /// many of them hold surface.
  std::size_t meshBlocks(const openvdb::FloatGrid& surface,
                         const std::vector<openvdb::Coord>& blocks, const Finish& finish);
  Pieces pieces_;
};

/// The block (kBlockVoxels³ voxels) holding voxel `ijk`.
openvdb::Coord blockOf(const openvdb::Coord& ijk);

}  // namespace clay::vdb
