// SPDX-License-Identifier: Apache-2.0
// The frame's vocabulary, in one place: the grids a Clay frame file holds (their names,
// value types and OpenVDB classes, in the order they are written) and the metadata keys
// written on the file and on every grid (docs/baking.md). The writer, the reader, the
// checks, `clay bake --grids` and the Python package (clay._core.GRIDS, METADATA_KEYS) all
// take them from here.
#pragma once

#include <openvdb/openvdb.h>

#include <array>

namespace clay::frames {

/// The grids of a frame, in the order a frame file holds them.
enum class GridKind { Density, Velocity, Surface, Colour, Component, Field };

/// What one frame grid is in a file.
struct GridSpec {
  GridKind kind;
  const char* name;       ///< The grid's name in the file ("density", "vel", ...).
  const char* valueType;  ///< OpenVDB's value type name: "float", "vec3s", "int32".
  openvdb::GridClass gridClass;
};

/// Every frame grid, in file order.
inline constexpr std::array<GridSpec, 6> kGrids = {{
    {GridKind::Density, "density", "float", openvdb::GRID_FOG_VOLUME},
    {GridKind::Velocity, "vel", "vec3s", openvdb::GRID_UNKNOWN},
    {GridKind::Surface, "surface", "float", openvdb::GRID_LEVEL_SET},
    {GridKind::Colour, "Cd", "vec3s", openvdb::GRID_UNKNOWN},
    {GridKind::Component, "component", "int32", openvdb::GRID_UNKNOWN},
    {GridKind::Field, "field", "float", openvdb::GRID_UNKNOWN},
}};

/// The spec of `kind` (kGrids is indexed by GridKind).
constexpr const GridSpec& gridSpec(GridKind kind) { return kGrids[static_cast<int>(kind)]; }
/// The file name of `kind`'s grid.
constexpr const char* gridName(GridKind kind) { return gridSpec(kind).name; }

/// The isovalue of the fog `density`: its surface is where it crosses one half.
inline constexpr double kFogIso = 0.5;

/// The metadata keys Clay writes (documented for pipeline scripts in docs/baking.md).
inline constexpr const char* kMetaFrame = "frame";  ///< The file's number in its sequence.
inline constexpr const char* kMetaIso = "isovalue";
inline constexpr const char* kMetaModel = "clay_model";
inline constexpr const char* kMetaComponents = "clay_components";  ///< JSON array of names
inline constexpr const char* kMetaBlendable = "clay_blendable";    ///< JSON array of [a, b]
inline constexpr const char* kMetaFps = "fps";
/// The animation's own frame where a frame offset renumbered the files.
inline constexpr const char* kMetaAnimationFrame = "clay_animation_frame";
/// On `surface` (whose `isovalue` is its own 0): the ABC field's isovalue it was made at.
inline constexpr const char* kMetaFieldIso = "clay_field_isovalue";
/// On the file and every grid: "clay VERSION".
inline constexpr const char* kMetaCreator = "creator";

}  // namespace clay::frames
