// SPDX-License-Identifier: Apache-2.0
// Checking a .vdb file before OpenVDB reads it. OpenVDB believes every size a file declares
// (string lengths, tile and child counts, compressed block sizes) and keeps reading past a
// failed stream, so a 1 KB file can make it allocate gigabytes, loop for minutes or write
// past a buffer. This check walks the file's whole structure with every length checked
// against the bytes that are there: the header, the file's and each grid's metadata, the
// grid descriptors, the transforms, and the trees (node masks, tiles, compressed blocks),
// and counts what the trees hold. Only a file that passes is handed to OpenVDB, and only
// after its counts were held to the limits (frames/frame_check.h). See docs/reliability.md.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace clay::frames {

/// Index coordinates a checked grid may reach: OpenVDB's 32-bit index space less room for
/// the arithmetic of meshing and sampling (the same bound as the sampler's).
inline constexpr std::int64_t kMaxIndex = std::int64_t{1} << 30;

/// World units a voxel may measure along each axis in a checked grid.
inline constexpr double kMinVoxelSize = 1e-9;
inline constexpr double kMaxVoxelSize = 1e9;
/// The largest translation (world units, each axis) a grid's transform may have: with
/// kMaxIndex voxels of kMaxVoxelSize either side, world positions stay finite in float.
inline constexpr double kMaxTranslation = 1e15;

/// What the check found about one grid.
struct GridCheck {
  std::string name;        ///< The descriptor's name, as OpenVDB's File names it.
  std::string uniqueName;  ///< With OpenVDB's suffix for repeated names.
  std::string gridType;    ///< OpenVDB's grid type ("Tree_float_5_4_3").
  std::string valueType;   ///< "float", "int32", "vec3s", ... ("" if the tree is not walked).
  bool half = false;       ///< Floats stored as 16-bit halves.
  std::string instanceOf;  ///< The parent grid's unique name for an instance, else "".
  /// Whether the tree was walked: trees of float, double, int32, int64, vec3i, vec3s and
  /// vec3d grids are; others (bool, mask, points) are only bounded by the grid's end.
  bool treeChecked = false;
  bool linear = true;  ///< The transform is linear (not a frustum).
  std::array<double, 3> voxelSize{0, 0, 0};  ///< World units; 0 for a frustum.
  std::string background;                    ///< The background value as text.
  std::uint64_t activeVoxels = 0;  ///< Tiles counted at their full extent; saturates.
  std::uint64_t leaves = 0, internalNodes = 0, rootTiles = 0;
  /// Bounding box of the active voxels (index space, inclusive); empty if none.
  std::array<std::int64_t, 3> activeMin{0, 0, 0}, activeMax{0, 0, 0};
  /// The memory OpenVDB allocates to hold the tree (nodes, buffers, the root's table).
  std::uint64_t treeBytes = 0;
  std::uint64_t offset = 0;  ///< Where the grid's data starts in the file.
};

struct FileCheck {
  std::string path;
  std::uint32_t fileVersion = 0;
  std::uint32_t libraryMajor = 0, libraryMinor = 0;
  /// Whether the file records where each grid is (files OpenVDB's File and clay write do;
  /// without them OpenVDB reads every grid's tree as it opens the file).
  bool gridOffsets = true;
  std::vector<GridCheck> grids;  ///< In file order.
  /// The first grid named `name` (as OpenVDB's File::readGrid finds it), or null.
  const GridCheck* find(const std::string& name) const;
};

/// Walks the structure of the .vdb file at `path` as described above; reads it once,
/// allocating no more than its metadata and a few bytes a leaf. Throws IoError if it cannot
/// be read, DataError naming the byte offset when it is not a VDB file of format 222-224
/// (OpenVDB 3 and later), is truncated or malformed, or has a transform that is not finite
/// and invertible with voxels of kMinVoxelSize to kMaxVoxelSize world units, or nodes
/// beyond kMaxIndex.
FileCheck checkVdbFile(const std::string& path);

/// Refuses (RefusedError) a checked file whose grid descriptors OpenVDB cannot list
/// without reading every tree (no grid offsets) when those trees would take more than the
/// memory budget. For every descriptors-only reader: `clay info`, readFrameBounds, the USD
/// stage's header reader.
void checkDescriptorsReadable(const FileCheck& file);

}  // namespace clay::frames
