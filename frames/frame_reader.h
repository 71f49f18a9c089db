// SPDX-License-Identifier: Apache-2.0
// Reading back the frames `clay bake` writes (or any .vdb with a fog `density` or a level
// set `surface`), for the commands that take existing frames: `clay mesh in.####.vdb`,
// `clay tet`, `clay volume`, `clay render --method mesh`, `clay slice`.
#pragma once

#include <string>

#include "core/math.h"
#include "frames/frame.h"
#include "frames/frame_check.h"

namespace clay::frames {

/// Reads the grids of a frame file by name (kGrids: field, density, surface, vel,
/// component, Cd; others are ignored) and its metadata (frame and isovalue 0 when absent).
/// The file is checked before OpenVDB reads it (checkVdbFile, checkFrameFile against
/// `limits`) and its values after (checkFrameValues). Throws IoError if the file cannot be
/// read; DataError (invalid input, as a bad script is) for a malformed file, invalid
/// values, a grid of the wrong type, or none of a float `field` with an `isovalue`, a fog
/// `density` or a level set `surface`; RefusedError over the limits.
Frame readFrame(const std::string& path, const FrameLimits& limits = {});

/// The world box of the active voxels of a frame file's `surface` grid (else `density`,
/// else `field`: the grid a mesh of it comes from), from the grid's descriptor
/// (file_bbox_min/max) without reading voxels. Empty when none of them has active voxels.
/// The file is checked first, as by readFrame (DataError, RefusedError). Throws IoError if
/// the file cannot be read.
Aabb readFrameBounds(const std::string& path);

}  // namespace clay::frames
