// SPDX-License-Identifier: Apache-2.0
// Each object's volume by voxels, as `clay volume` counts it (tet/object_volumes.h): the
// measure the volume keeper's test and benchmark hold `preserve volume` to.
#pragma once

#include <vector>

#include "core/scene.h"

namespace clay::vdb {

/// Each object's volume (world units³, by Scene::objects index): `scene` sampled at
/// `voxel` (world units), the voxels whose raw field is above the isovalue counted to the
/// object of the component that wins there. Precondition: voxel > 0.
std::vector<double> objectVoxelVolumes(const Scene& scene, double voxel);

}  // namespace clay::vdb
