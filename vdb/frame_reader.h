// Reading back the frames `clay bake` writes (or any .vdb with a fog `density` or a level
// set `surface`), for the commands that take existing frames: `clay mesh in.####.vdb`,
// `clay tet`, `clay volume`, `clay render --method mesh`.
#pragma once

#include <openvdb/openvdb.h>

#include <optional>
#include <string>
#include <vector>

namespace clay::vdb {

struct FrameFile {
  std::string path;
  openvdb::FloatGrid::Ptr density;      ///< Null if the file has none.
  openvdb::FloatGrid::Ptr surface;      ///< Null if the file has none.
  openvdb::Int32Grid::Ptr component;    ///< Null if the file has none.
  openvdb::Vec3SGrid::Ptr colour;       ///< `Cd`; null if the file has none.
  double iso = 0.0;                     ///< The file's `isovalue` metadata; 0 if absent.
  int frame = 0;                        ///< The file's `frame` metadata; 0 if absent.
  std::vector<std::string> components;  ///< From `clay_components`; empty if absent.
  /// From `clay_blendable`: the blendable pairs (a < b); nullopt if absent (files from
  /// other tools, or from Clay before it wrote them).
  std::optional<std::vector<std::pair<int, int>>> blendable;
};

/// Reads the grids of a frame file by name (density, surface, component, Cd: others are
/// ignored). Throws IoError if the file cannot be read or holds neither a float `density`
/// with an `isovalue` nor a float `surface`; a grid of the wrong type is an IoError too.
FrameFile readFrameFile(const std::string& path);

}  // namespace clay::vdb
