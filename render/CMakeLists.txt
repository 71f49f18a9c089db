# SPDX-License-Identifier: Apache-2.0
# render/: ray tracing and images: cameras, Embree on meshes, the exact method of
# Appendix A, and image files through OpenImageIO (in a plugin loaded on demand).
add_library(clay_render STATIC
  camera.cpp
  embree_mesh.cpp
  exact_render.cpp
  exact_surface.cpp
  ray_cone.cpp
  image_plugin.cpp
  libraries.cpp
  polynomial.cpp
  ray_influence.cpp
  render.cpp
  sample_pattern.cpp
)
target_link_libraries(clay_render
  PUBLIC clay_core clay_io TBB::tbb
  PRIVATE embree ${CMAKE_DL_LIBS} clay_warnings)

# Images go through OpenImageIO in a plugin that clay loads only when it writes one
# (render/image_plugin.h): linking OIIO into clay would load ~260 shared libraries at every
# start (docs/decisions.md, command line). It sits next to the clay executable.
add_library(clay_image SHARED image_output.cpp)
target_include_directories(clay_image PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(clay_image PRIVATE OpenImageIO::OpenImageIO Eigen3::Eigen clay_warnings)
set_target_properties(clay_image PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/cli
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
