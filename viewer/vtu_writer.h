// SPDX-License-Identifier: Apache-2.0
// Tet meshes as VTK XML unstructured grids (.vtu): what ParaView, Houdini (through its VTK
// importers) and simulation tools read for `clay tet --vtu` and `clay volume`.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "tet/tet_mesh.h"

namespace clay::viewer {

/// Arrays written beside a tet mesh.
struct TetArrays {
  /// Named per-tet values (one double per tet), written as Float64 cell data.
  std::vector<std::pair<std::string, std::vector<double>>> cellValues;
  /// A named per-tet label: an index into `names` per tet (-1: none), written as an Int32
  /// cell array `name`, with `names` as the string array `<name>_names` of the field data
  /// (ParaView and VTK readers show both; index k's name is entry k).
  struct Labels {
    std::string name;
    std::vector<std::int32_t> values;
    std::vector<std::string> names;
  };
  std::vector<Labels> cellLabels;
  /// Named per-point vectors (one per mesh point), written as 3-component Float64 point
  /// data: e.g. the field's gradient (field units per world unit), the velocity (world
  /// units per second).
  std::vector<std::pair<std::string, std::vector<Vec3>>> pointVectors;
};

/// Writes `tets` to `path` as a .vtu: points as 64-bit doubles (world units, exact), one
/// VTK_TETRA cell per tet (TetMesh's orientation is VTK's), the arrays of `arrays` and, when
/// tets.tetRegion is set, an Int32 cell array "region". Binary appended data, zlib
/// compressed, 64-bit headers. Written to a temporary beside `path`, then renamed over it.
/// Internal error (CheckError) when a tet refers to a missing point or an array's size
/// differs from the tet or point count, or a label is outside its names; IoError (nothing
/// left behind) when the file cannot be written. No rendering, so no X display is needed.
void writeVtu(const std::string& path, const tet::TetMesh& tets, const TetArrays& arrays = {});

/// Reads a .vtu written by writeVtu (or any .vtu whose cells are all tetrahedra): points as
/// doubles, tets, the "region" array into tetRegion, and when `arrays` is given, the other
/// cell arrays with one component (integer ones with a `<name>_names` string array as
/// labels, the others converted to double) and the 3-component point arrays. Throws IoError
/// when the file is missing or unreadable or has a cell that is not a tetrahedron.
tet::TetMesh readVtu(const std::string& path, TetArrays* arrays = nullptr);

}  // namespace clay::viewer
