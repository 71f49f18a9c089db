# vdb/: fields into grids, meshes, tetrahedra and images (OpenVDB, Embree, OIIO, TetGen).
add_library(clay_vdb STATIC
  component_sums.cpp
  frame_sampler.cpp
  frame_pattern.cpp
  frame_writer.cpp
  libraries.cpp
  surface.cpp
  vdb_info.cpp
  voxel_budget.cpp
)
target_link_libraries(clay_vdb
  PUBLIC clay_core OpenVDB::openvdb TBB::tbb
  PRIVATE embree clay_tetgen clay_warnings)
