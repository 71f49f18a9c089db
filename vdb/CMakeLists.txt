# vdb/: fields into grids, meshes, tetrahedra and images (OpenVDB, Embree, OIIO, TetGen).
add_library(clay_vdb STATIC
  camera.cpp
  component_sums.cpp
  embree_mesh.cpp
  exact_render.cpp
  exact_surface.cpp
  ray_influence.cpp
  frame_sampler.cpp
  frame_pattern.cpp
  frame_reader.cpp
  frame_writer.cpp
  image_plugin.cpp
  libraries.cpp
  mesh.cpp
  mesh_io.cpp
  object_volumes.cpp
  polynomial.cpp
  render.cpp
  slice_raster.cpp
  sample_pattern.cpp
  surface.cpp
  tet_mesh.cpp
  tetgen_process.cpp
  vdb_info.cpp
  volume_plot.cpp
  voxel_budget.cpp
)
target_link_libraries(clay_vdb
  PUBLIC clay_core OpenVDB::openvdb TBB::tbb
  PRIVATE embree clay_tetgen ${CMAKE_DL_LIBS} clay_warnings)

# Images go through OpenImageIO in a plugin that clay loads only when it writes one
# (vdb/image_plugin.h): linking OIIO into clay would load ~260 shared libraries at every
# start (docs/decisions.md, command line). It sits next to the clay executable.
add_library(clay_image SHARED image_output.cpp)
target_include_directories(clay_image PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(clay_image PRIVATE OpenImageIO::OpenImageIO Eigen3::Eigen clay_warnings)
set_target_properties(clay_image PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/cli
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
