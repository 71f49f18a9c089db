# vdb/: fields into grids, meshes, tetrahedra and images (OpenVDB, Embree, OIIO, TetGen).
add_library(clay_vdb STATIC
  libraries.cpp
)
target_link_libraries(clay_vdb
  PUBLIC clay_core OpenVDB::openvdb TBB::tbb
  PRIVATE embree clay_tetgen clay_warnings)
