// One frame of a sequence as grids: what the sampler produces, the writer writes, the
// reader returns and the frame commands work on.
#pragma once

#include <openvdb/openvdb.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace clay::vdb {

/// What a frame's grids describe; written as metadata on the file and on every grid.
struct FrameMetadata {
  int frame = 1;
  double iso = 0.0;                     ///< The ABC field's isovalue; 0 when unknown.
  std::string model;                    ///< The model script's path as given.
  std::vector<std::string> components;  ///< Component names by index ("Obj/comp").
  /// The blendable pairs (a < b, component indices), so that readers know which touching
  /// components have a contact surface between them; nullopt when unknown (files from
  /// other tools, or from Clay before it wrote them).
  std::optional<std::vector<std::pair<int, int>>> blendable;
};

/// The grids of one frame; any may be null. Grids a sampler makes share one transform
/// (voxel (i,j,k) centred at (i,j,k)·h, world units) and the density's active topology.
struct Frame {
  openvdb::FloatGrid::Ptr density;    ///< "density": F_Wdef at voxel centres; background 0.
  openvdb::FloatGrid::Ptr surface;    ///< "surface": level set, negative inside.
  openvdb::Int32Grid::Ptr component;  ///< "component": winning component; background -1.
  openvdb::Vec3SGrid::Ptr colour;     ///< "Cd": field-weighted linear RGB; background 0.
  FrameMetadata meta;
};

/// The metadata keys Clay writes (documented for pipeline scripts in docs/baking.md).
inline constexpr const char* kMetaFrame = "frame";
inline constexpr const char* kMetaIso = "isovalue";
inline constexpr const char* kMetaModel = "clay_model";
inline constexpr const char* kMetaComponents = "clay_components";  ///< JSON array of names
inline constexpr const char* kMetaBlendable = "clay_blendable";    ///< JSON array of [a, b]

}  // namespace clay::vdb
