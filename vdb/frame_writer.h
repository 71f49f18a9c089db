// Writing a frame's grids as a `.vdb` file that Houdini, Blender and OpenVDB's tools read:
// named grids with their classes, metadata saying what made them, Blosc compression, and
// an atomic replace so an interrupted bake never leaves a truncated file.
#pragma once

#include <openvdb/openvdb.h>

#include <cstdint>
#include <string>
#include <vector>

namespace clay::vdb {

/// The grids of a frame as written; null ones are left out.
struct OutputGrids {
  openvdb::FloatGrid::Ptr density;    ///< written as "density", FOG_VOLUME
  openvdb::FloatGrid::Ptr surface;    ///< "surface", LEVEL_SET
  openvdb::Int32Grid::Ptr component;  ///< "component"
  openvdb::Vec3SGrid::Ptr colour;     ///< "Cd"
};

/// What every grid and the file carry as metadata.
struct FrameMetadata {
  int frame = 1;
  double iso = 0.5;
  std::string model;                    ///< The model script's path as given.
  std::vector<std::string> components;  ///< Component names by index ("Obj/comp").
  /// The blendable pairs (a < b, component indices), so that readers know which touching
  /// components have a contact surface between them.
  std::vector<std::pair<int, int>> blendable;
};

struct WriteOptions {
  bool half = false;     ///< Save float grids as 16-bit halves.
  bool compress = true;  ///< Blosc (zip if OpenVDB was built without Blosc).
};

/// Writes the grids to `path`: first to a temporary file beside it, then renamed over
/// `path`, so readers see the old file or the complete new one. Returns the file's size in
/// bytes. Throws IoError (with the path and the reason) and leaves no temporary behind.
std::uintmax_t writeFrame(const std::string& path, const OutputGrids& grids,
                          const FrameMetadata& meta, const WriteOptions& options);

/// The temporary name writeFrame uses for `path`: hidden, beside it, with the process id.
std::string temporaryPathFor(const std::string& path);

/// The metadata keys Clay writes (documented for pipeline scripts).
inline constexpr const char* kMetaFrame = "frame";
inline constexpr const char* kMetaIso = "isovalue";
inline constexpr const char* kMetaModel = "clay_model";
inline constexpr const char* kMetaComponents = "clay_components";  ///< JSON array of names
inline constexpr const char* kMetaBlendable = "clay_blendable";    ///< JSON array of [a, b]

}  // namespace clay::vdb
