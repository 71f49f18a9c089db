# SPDX-License-Identifier: Apache-2.0
# viewer/: slices and cross-sections in VTK (renders through X: use xvfb-run off screen).
# clay_viewer is the whole room, for the tests; clay itself calls the VTK half only through
# the plugin libclay_viewer.so (viewer/viewer_api.h), so that no other command loads VTK.
add_library(clay_viewer STATIC
  libraries.cpp
  interactive_view.cpp
  slice_view.cpp
  surface_actors.cpp
  view_keys.cpp
  viewer_api.cpp
  vtu_writer.cpp
)
target_link_libraries(clay_viewer PUBLIC clay_vdb clay_render clay_tet clay_io PRIVATE ${VTK_LIBRARIES} clay_warnings)
vtk_module_autoinit(TARGETS clay_viewer MODULES ${VTK_LIBRARIES})

add_library(clay_viewer_plugin MODULE viewer_plugin.cpp)
target_include_directories(clay_viewer_plugin PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(clay_viewer_plugin PRIVATE clay_viewer ${VTK_LIBRARIES} clay_warnings)
vtk_module_autoinit(TARGETS clay_viewer_plugin MODULES ${VTK_LIBRARIES})
# Its own copies of Clay's static libraries stay private: only clay_viewer_api is exported.
target_link_options(clay_viewer_plugin PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(clay_viewer_plugin PROPERTIES
  OUTPUT_NAME clay_viewer
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/cli
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
