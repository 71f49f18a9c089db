// SPDX-License-Identifier: Apache-2.0
// The volume of each object of a frame, two ways (`clay volume`): from the voxels inside
// the isosurface that the object wins, and from TetGen's tetrahedralisation of the
// object's own closed surface. The thesis names volume conservation as missing (5.2.2);
// these figures show how far a squash or a stretch drifts.
#pragma once

#include <openvdb/openvdb.h>

#include <cstdint>
#include <string>
#include <vector>

#include "tet/tet_mesh.h"

namespace clay::tet {

struct ObjectVolume {
  std::string object;
  std::uint64_t voxels = 0;  ///< Voxels with density > iso that a component of it wins.
  double voxelVolume = 0.0;  ///< voxels * voxel size^3 (world units^3).
  double tetVolume = 0.0;    ///< Of the tetrahedralised surface of its region.
  std::size_t tets = 0;
};

/// Each component's object index, objects numbered in order of first appearance, from the
/// component names ("Object/component"); the objects' names go to `objectNames`.
std::vector<int> componentObjects(const std::vector<std::string>& componentNames,
                                  std::vector<std::string>* objectNames = nullptr);

/// The objects of `componentNames` ("Object/component", in component-index order) and
/// their volumes in one frame. `component` holds each voxel's winning component index.
/// Preconditions: iso > 0; the grids share a transform. Throws ModelError for a winner
/// index outside the names.
std::vector<ObjectVolume> objectVolumes(const openvdb::FloatGrid& density,
                                        const openvdb::Int32Grid& component,
                                        const std::vector<std::string>& componentNames, double iso,
                                        const TetOptions& tetOptions);

}  // namespace clay::tet
