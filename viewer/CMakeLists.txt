# SPDX-License-Identifier: Apache-2.0
# viewer/: slices and cross-sections in VTK (renders through X: use xvfb-run off screen).
add_library(clay_viewer STATIC
  libraries.cpp
  interactive_view.cpp
  slice_view.cpp
  vtu_writer.cpp
)
target_link_libraries(clay_viewer PUBLIC clay_vdb clay_render clay_tet clay_io PRIVATE ${VTK_LIBRARIES} clay_warnings)
vtk_module_autoinit(TARGETS clay_viewer MODULES ${VTK_LIBRARIES})
