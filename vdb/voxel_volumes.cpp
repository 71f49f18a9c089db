// SPDX-License-Identifier: Apache-2.0
#include "vdb/voxel_volumes.h"

#include "vdb/frame_sampler.h"

namespace clay::vdb {

std::vector<double> objectVoxelVolumes(const Scene& scene, double voxel) {
  SamplerOptions options(voxel);
  options.grids = {false, false, false, false, true, true};  // component and field
  FrameSampler sampler(options);
  sampler.sampleFull(scene);
  const frames::Frame& f = sampler.frame();
  std::vector<double> volume(scene.objects.size(), 0.0);
  const auto winners = f.component->getConstAccessor();
  // The raw field has leaves only (no active tiles): each active value is one voxel.
  for (auto it = f.field->cbeginValueOn(); it; ++it) {
    if (!(double(*it) > scene.iso)) continue;
    const int w = winners.getValue(it.getCoord());
    if (w >= 0) volume[static_cast<size_t>(scene.components[size_t(w)].object)] += 1;
  }
  for (double& v : volume) v *= voxel * voxel * voxel;
  return volume;
}

}  // namespace clay::vdb
