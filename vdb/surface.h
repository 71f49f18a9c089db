// SPDX-License-Identifier: Apache-2.0
// The isosurface F = Iso of a sampled density as a narrow-band level set: what Houdini's
// VDB nodes, Blender and `vdb_tool -ls2mesh` take as a surface.
#pragma once

#include <openvdb/openvdb.h>

namespace clay::vdb {

/// A level set (GridClass LEVEL_SET, negative inside, |value| ≈ world distance to the
/// isosurface, background = halfWidth × voxel size) of the surface where `density` equals
/// `iso`, inside being density > iso. Built with OpenVDB's mesher and mesh-to-volume
/// (tools::levelSetRebuild), so it is a true distance near the surface, which the ABC field
/// is not. Same transform as `density`. Preconditions: iso > 0, halfWidth >= 1.
openvdb::FloatGrid::Ptr surfaceFromDensity(const openvdb::FloatGrid& density, double iso,
                                           double halfWidth = 3.0);

}  // namespace clay::vdb
