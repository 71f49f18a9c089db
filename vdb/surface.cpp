// SPDX-License-Identifier: Apache-2.0
#include "vdb/surface.h"

#include <openvdb/tools/LevelSetRebuild.h>

namespace clay::vdb {

openvdb::FloatGrid::Ptr surfaceFromDensity(const openvdb::FloatGrid& density, double iso,
                                           double halfWidth) {
  // OpenVDB's mesher takes values below the isovalue as inside; a density is inside above.
  openvdb::FloatGrid::Ptr negated = density.deepCopy();
  for (auto it = negated->tree().beginValueOn(); it; ++it) it.setValue(-*it);
  auto surface = openvdb::tools::levelSetRebuild(
      *negated, -static_cast<float>(iso), static_cast<float>(halfWidth), &density.transform());
  surface->setGridClass(openvdb::GRID_LEVEL_SET);
  return surface;
}

}  // namespace clay::vdb
