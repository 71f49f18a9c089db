// SPDX-License-Identifier: Apache-2.0
// Tet meshes as VTK XML unstructured grids (.vtu): what ParaView, Houdini (through its VTK
// importers) and simulation tools read for `clay tet --vtu` and `clay volume`.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "tet/tet_mesh.h"

namespace clay::viewer {

/// Named per-tet values (one double per tet), written as VTK cell data.
using TetCellData = std::vector<std::pair<std::string, std::vector<double>>>;

/// Writes `tets` to `path` as a .vtu: points as 64-bit doubles (world units, exact), one
/// VTK_TETRA cell per tet (TetMesh's orientation is VTK's), the `cellData` arrays as
/// Float64 cell data and, when tets.tetRegion is set, an Int32 cell array "region".
/// Binary appended data, zlib compressed, 64-bit headers. Written to a temporary beside
/// `path`, then renamed over it. Throws ModelError when a tet refers to a missing point or
/// an array's size differs from the tet count, IoError (nothing left behind) when the file
/// cannot be written. No rendering, so no X display is needed.
void writeVtu(const std::string& path, const tet::TetMesh& tets, const TetCellData& cellData = {});

/// Reads a .vtu written by writeVtu (or any .vtu whose cells are all tetrahedra): points as
/// doubles, tets, the "region" array into tetRegion, and when `cellData` is given, every
/// other cell array with one component (converted to double). Throws IoError when the file
/// is missing or unreadable or has a cell that is not a tetrahedron.
tet::TetMesh readVtu(const std::string& path, TetCellData* cellData = nullptr);

}  // namespace clay::viewer
