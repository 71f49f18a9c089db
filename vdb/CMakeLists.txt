# SPDX-License-Identifier: Apache-2.0
# vdb/: the ABC field in sparse OpenVDB grids: per-component sums and the incremental
# sampler, the level set, the voxel budget, meshing from grids, slices of grids.
add_library(clay_vdb STATIC
  leaf_sums.cpp
  leaf_bounds.cpp
  leaf_influence.cpp
  leaf_pass.cpp
  leaf_rows.cpp
  frame_sampler.cpp
  libraries.cpp
  mesh.cpp
  mesh_pieces.cpp
  node_overhead.cpp
  slice_raster.cpp
  union_band.cpp
  voxel_budget.cpp
  voxel_combine.cpp
  voxel_volumes.cpp
)
target_link_libraries(clay_vdb
  PUBLIC clay_frames clay_core OpenVDB::openvdb TBB::tbb
  PRIVATE clay_warnings hwy::hwy)
# The vector kernel must give the scalar arithmetic's bits on every instruction set: no
# multiply-add contraction where Highway's AVX2 and AVX-512 targets enable FMA.
set_source_files_properties(leaf_rows.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
