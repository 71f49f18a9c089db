// SPDX-License-Identifier: Apache-2.0
// What a `.vdb` file holds, for `clay info FILE.vdb`: its grids, their classes, voxel sizes,
// active voxels and metadata, and the file's own metadata.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace clay::frames {

struct GridSummary {
  std::string name;
  std::string type;                 ///< OpenVDB's value type name: "float", "int32", "vec3s".
  std::string gridClass;            ///< "fog volume", "level set", "unknown", ...
  double voxelSize[3] = {0, 0, 0};  ///< World units.
  /// Whether the active voxels were counted: for the tree types the file check walks
  /// (float, double, int32, int64, vec3i, vec3s, vec3d), not for bool, mask or points.
  bool counted = true;
  std::uint64_t activeVoxels = 0;  ///< Tiles counted at their full extent.
  int indexMin[3] = {0, 0, 0};  ///< Active voxel bounding box (index space, inclusive).
  int indexMax[3] = {0, 0, 0};
  std::string background;  ///< The background value as text.
  bool savedAsHalf = false;
  std::vector<std::pair<std::string, std::string>> metadata;  ///< Sorted by key.
};

struct VdbFileSummary {
  std::string path;
  std::string version;  ///< File format and library version that wrote it.
  std::vector<std::pair<std::string, std::string>> metadata;
  std::vector<GridSummary> grids;
};

/// Summarises `path`: checks its structure (frames/file_check.h, which counts the active
/// voxels), then has OpenVDB read its metadata and transforms, not its trees. Throws
/// IoError if it cannot be read, DataError if it is not a valid VDB file.
VdbFileSummary readVdbSummary(const std::string& path);

}  // namespace clay::frames
