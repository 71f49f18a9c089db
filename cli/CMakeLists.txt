# SPDX-License-Identifier: Apache-2.0
# cli/: the `clay` command (CLI11). The commands are the clay_cli library, run through
# runClay (cli/run.h) by the `clay` executable and, in-process, by the Python module.
add_library(clay_cli STATIC
  animate_command.cpp
  bake_command.cpp
  cli_support.cpp
  external_command.cpp
  field_command.cpp
  input_options.cpp
  info_command.cpp
  interrupt.cpp
  mesh_command.cpp
  output_capture.cpp
  points_file.cpp
  progress.cpp
  render_command.cpp
  run.cpp
  slice_command.cpp
  tet_command.cpp
  usd_stage.cpp
  view_command.cpp
  watch_loop.cpp
  volume_command.cpp
)
target_link_libraries(clay_cli
  PUBLIC clay_pipeline clay_viewer clay_tet clay_render clay_vdb clay_anim clay_io clay_core CLI11::CLI11
  nlohmann_json::nlohmann_json
  PRIVATE clay_warnings)

add_executable(clay main.cpp)
# Only the libraries clay really calls are loaded at start-up (hundreds otherwise).
target_link_options(clay PRIVATE -Wl,--as-needed)
target_link_libraries(clay PRIVATE clay_cli clay_warnings)
add_dependencies(clay clay_image clay_viewer_plugin)

# `cmake --install BUILD --prefix P`: P/bin/clay and its plugins in P/<libdir>/clay, where
# clay looks for them relative to itself (io/plugin_library.cpp), so an install runs from
# anywhere with no path back into the build. The Python package (pip) is installed apart.
install(TARGETS clay RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS clay_image clay_viewer_plugin
        LIBRARY DESTINATION ${CLAY_INSTALL_PLUGIN_DIR} COMPONENT runtime)
