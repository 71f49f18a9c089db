# SPDX-License-Identifier: Apache-2.0
# python/: the `clay` Python package. clay._core is a nanobind module over the very libraries
# the clay executable links (clay_cli and below: one build serves both); python/clay/ is the
# pure-Python part (commands as functions, errors, USD stages). scripts/build.sh builds it
# with the rest; pip packages it from the same build directory (pyproject.toml).
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
execute_process(
  COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
  OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT RESULT_VARIABLE nanobind_found)
if(NOT nanobind_found EQUAL 0)
  message(FATAL_ERROR "nanobind is not importable by ${Python_EXECUTABLE}: run "
    "scripts/setup-python.sh and configure with -DPython_EXECUTABLE=<repo>/.venv/bin/python")
endif()
find_package(nanobind CONFIG REQUIRED)

# NB_SUPPRESS_WARNINGS: nanobind's headers as SYSTEM, so clay_warnings (-Werror) apply to
# Clay's code only.
nanobind_add_module(clay_python NB_STATIC NB_SUPPRESS_WARNINGS
  animation_bindings.cpp
  errors.cpp
  module.cpp
  run_bindings.cpp
  scene_bindings.cpp
  vdb_bindings.cpp
  vocabulary_bindings.cpp
)
set_target_properties(clay_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/clay)
target_include_directories(clay_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_options(clay_python PRIVATE -Wl,--as-needed)
target_link_libraries(clay_python PRIVATE clay_cli clay_warnings)

# Type stubs, generated from the built module: _core.pyi by nanobind's stubgen, and
# commands.pyi (the subcommands as functions, from the CLI's own options).
set(clay_stub_dir ${CMAKE_CURRENT_BINARY_DIR}/clay)
nanobind_add_stub(clay_python_stub
  MODULE _core
  OUTPUT ${clay_stub_dir}/_core.pyi
  MARKER_FILE ${clay_stub_dir}/py.typed
  PYTHON_PATH ${clay_stub_dir}
  PATTERN_FILE ${CMAKE_CURRENT_SOURCE_DIR}/stubgen_patterns.txt
  DEPENDS clay_python)
add_custom_command(
  OUTPUT ${clay_stub_dir}/commands.pyi
  COMMAND "${Python_EXECUTABLE}" ${CMAKE_CURRENT_SOURCE_DIR}/clay/_command_stubs.py
          ${clay_stub_dir} ${clay_stub_dir}/commands.pyi
  DEPENDS clay_python ${CMAKE_CURRENT_SOURCE_DIR}/clay/_command_stubs.py
          ${CMAKE_CURRENT_SOURCE_DIR}/clay/_command_specs.py
  COMMENT "Generating commands.pyi from the clay command line's options")
add_custom_target(clay_python_command_stub ALL DEPENDS ${clay_stub_dir}/commands.pyi)

# The wheel: the module, its stubs and the plugins (clay render and slice load the image
# plugin, view, slice and tet the viewer's from the package; clay/__init__.py points
# CLAY_PLUGIN_DIR there).
install(TARGETS clay_python LIBRARY DESTINATION clay COMPONENT python EXCLUDE_FROM_ALL)
install(TARGETS clay_image clay_viewer_plugin LIBRARY DESTINATION clay COMPONENT python
        EXCLUDE_FROM_ALL)
install(FILES ${clay_stub_dir}/_core.pyi ${clay_stub_dir}/py.typed ${clay_stub_dir}/commands.pyi
        DESTINATION clay COMPONENT python EXCLUDE_FROM_ALL)
# The clay command too, in the environment's bin/ beside clay-usd, clay-farm and clay-plot
# (so it finds them there), with its plugins in the environment's <libdir>/clay as an
# install has them.
# Only pip installs this component (EXCLUDE_FROM_ALL keeps it out of `cmake --install`).
if(SKBUILD_SCRIPTS_DIR AND SKBUILD_DATA_DIR)
  install(TARGETS clay RUNTIME DESTINATION ${SKBUILD_SCRIPTS_DIR} COMPONENT python EXCLUDE_FROM_ALL)
  install(TARGETS clay_image clay_viewer_plugin
          LIBRARY DESTINATION ${SKBUILD_DATA_DIR}/${CLAY_INSTALL_PLUGIN_DIR} COMPONENT python
          EXCLUDE_FROM_ALL)
endif()
