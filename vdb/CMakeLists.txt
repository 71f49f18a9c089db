# vdb/: the ABC field in sparse OpenVDB grids: per-component sums and the incremental
# sampler, the level set, reading and writing frames, meshing from grids, slices of grids.
add_library(clay_vdb STATIC
  byte_reader.cpp
  component_sums.cpp
  file_check.cpp
  frame_check.cpp
  frame_reader.cpp
  frame_sampler.cpp
  frame_writer.cpp
  libraries.cpp
  mesh.cpp
  node_overhead.cpp
  slice_raster.cpp
  surface.cpp
  tree_check.cpp
  vdb_info.cpp
  union_band.cpp
  voxel_budget.cpp
  voxel_combine.cpp
)
target_link_libraries(clay_vdb
  PUBLIC clay_core clay_io OpenVDB::openvdb TBB::tbb
  PRIVATE nlohmann_json::nlohmann_json clay_warnings)
