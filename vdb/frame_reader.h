// Reading back the frames `clay bake` writes (or any .vdb with a fog `density` or a level
// set `surface`), for the commands that take existing frames: `clay mesh in.####.vdb`,
// `clay tet`, `clay volume`, `clay render --method mesh`, `clay slice`.
#pragma once

#include <string>

#include "core/math.h"
#include "vdb/frame.h"

namespace clay::vdb {

/// Reads the grids of a frame file by name (density, surface, component, Cd: others are
/// ignored) and its metadata (frame and isovalue 0 when absent). Throws IoError if the
/// file cannot be read or holds neither a float `density` with an `isovalue` nor a float
/// `surface`; a grid of the wrong type is an IoError too.
Frame readFrame(const std::string& path);

/// The world box of the active voxels of a frame file's `surface` grid (else `density`,
/// else `field`: the grid a mesh of it comes from), from the grid's descriptor
/// (file_bbox_min/max) without reading voxels. Empty when none of them has active voxels.
/// Throws IoError if the file cannot be read.
Aabb readFrameBounds(const std::string& path);

}  // namespace clay::vdb
