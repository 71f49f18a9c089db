// What a `.vdb` file holds, for `clay info FILE.vdb`: its grids, their classes, voxel sizes,
// active voxels and metadata, and the file's own metadata.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace clay::vdb {

struct GridSummary {
  std::string name;
  std::string type;                 ///< OpenVDB's value type name: "float", "int32", "vec3s".
  std::string gridClass;            ///< "fog volume", "level set", "unknown", ...
  double voxelSize[3] = {0, 0, 0};  ///< World units.
  std::uint64_t activeVoxels = 0;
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

/// Reads `path` (every grid, to count active voxels). Throws IoError if it cannot be read
/// as a VDB file.
VdbFileSummary readVdbSummary(const std::string& path);

}  // namespace clay::vdb
