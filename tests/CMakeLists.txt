# SPDX-License-Identifier: Apache-2.0
# The test suite: GoogleTest for the libraries, and pytest (the .venv's interpreter, which sees
# Debian's pyopenvdb too) for the command line and the Python module. Run everything with
# scripts/test.sh, or `ctest --test-dir build`.
file(GLOB_RECURSE CLAY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(clay_tests ${CLAY_TEST_SOURCES})
# The image plugin's code is compiled in for its own tests, which also load the built
# plugin from its directory (never the test binary's: one test checks a missing plugin).
target_sources(clay_tests PRIVATE ${PROJECT_SOURCE_DIR}/render/image_output.cpp)
target_link_libraries(clay_tests PRIVATE clay_pipeline clay_frames clay_viewer clay_tet clay_render clay_vdb clay_anim clay_io
  clay_core OpenImageIO::OpenImageIO
  GTest::gtest_main clay_warnings
  hwy::hwy)  # tests/vdb/leaf_sums_test.cpp runs the kernel on each instruction set
target_compile_definitions(clay_tests PRIVATE
  CLAY_IMAGE_PLUGIN_TEST_DIR="$<TARGET_FILE_DIR:clay_image>")
add_dependencies(clay_tests clay_image)
target_compile_definitions(clay_tests PRIVATE
  CLAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CLAY_BINARY="$<TARGET_FILE:clay>")
target_include_directories(clay_tests PRIVATE ${PROJECT_SOURCE_DIR})
include(GoogleTest)
gtest_discover_tests(clay_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# The design's five libraries, each doing one real job (tests/deps/libraries_check.cpp).
add_executable(clay_dependency_check deps/libraries_check.cpp)
target_link_libraries(clay_dependency_check PRIVATE OpenVDB::openvdb OpenImageIO::OpenImageIO
  embree clay_tetgen ${VTK_LIBRARIES} GTest::gtest_main)
vtk_module_autoinit(TARGETS clay_dependency_check MODULES ${VTK_LIBRARIES})
gtest_discover_tests(clay_dependency_check DISCOVERY_TIMEOUT 60)

# The Python tests, all under pytest by the .venv's interpreter (made with
# --system-site-packages, so Debian's pyopenvdb is importable too; scripts/build.sh always
# builds the module, and with it Python_EXECUTABLE). One CTest test a file:
# - py.<folder>.<name>: the command line's tests, tests/*/*_test.py (cli, figures, bench,
#   core, ...), which run the clay binary (tests/support/clay_support.py);
# - pytest.<name>: the Python module's, tests/python/test_*.py, on the module as installed
#   in .venv. The first fixture installs this build's module, so the tests never see a
#   stale one (pip only packages the build: a second or two).
if(TARGET clay_python)
  file(GLOB CLAY_PY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*_test.py)
  foreach(test ${CLAY_PY_TESTS})
    get_filename_component(name ${test} NAME_WE)
    get_filename_component(dir ${test} DIRECTORY)
    get_filename_component(area ${dir} NAME)
    add_test(NAME py.${area}.${name}
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
      WORKING_DIRECTORY ${dir})
    set_tests_properties(py.${area}.${name} PROPERTIES
      ENVIRONMENT "CLAY=$<TARGET_FILE:clay>;CLAY_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
  add_test(NAME pytest.install_module
    COMMAND ${CMAKE_COMMAND} -E env CLAY_BUILD_DIR=${PROJECT_BINARY_DIR}
            CLAY_BUILD_TYPE=${CMAKE_BUILD_TYPE}
            ${PROJECT_SOURCE_DIR}/scripts/install-python-module.sh)
  set_tests_properties(pytest.install_module PROPERTIES FIXTURES_SETUP clay_module)
  file(GLOB CLAY_PYTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test ${CLAY_PYTESTS})
    get_filename_component(name ${test} NAME_WE)
    add_test(NAME pytest.${name}
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(pytest.${name} PROPERTIES
      FIXTURES_REQUIRED clay_module
      ENVIRONMENT "CLAY=$<TARGET_FILE:clay>;CLAY_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
  # The figure scripts' plots evaluate Clay through the module installed in .venv, and
  # `clay volume --plot` runs its clay-plot: not while the fixture reinstalls it.
  set_tests_properties(py.figures.figures_test py.figures.figure_fonts_test
                       py.cli.mesh_render_test PROPERTIES
                       FIXTURES_REQUIRED clay_module)
endif()
