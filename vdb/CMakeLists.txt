# SPDX-License-Identifier: Apache-2.0
# vdb/: the ABC field in sparse OpenVDB grids: per-component sums and the incremental
# sampler, the level set, the voxel budget, meshing from grids, slices of grids.
add_library(clay_vdb STATIC
  leaf_sums.cpp
  leaf_bounds.cpp
  leaf_influence.cpp
  leaf_pass.cpp
  frame_sampler.cpp
  libraries.cpp
  mesh.cpp
  node_overhead.cpp
  slice_raster.cpp
  union_band.cpp
  voxel_budget.cpp
  voxel_combine.cpp
)
target_link_libraries(clay_vdb
  PUBLIC clay_frames clay_core OpenVDB::openvdb TBB::tbb
  PRIVATE clay_warnings)
