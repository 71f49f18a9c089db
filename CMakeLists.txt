# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.18)
# C as well as CXX: VTK's VTK::mpi target needs MPI::MPI_C.
project(Clay VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# A wheel built by pip alone (scikit-build-core defines SKBUILD) needs only the module; the
# development build (scripts/build.sh) builds everything, the module included, once.
if(SKBUILD)
  set(clay_default_all OFF)
else()
  set(clay_default_all ON)
endif()
option(CLAY_WERROR "Treat warnings as errors" OFF)
option(CLAY_BUILD_TESTS "Build the test suite" ${clay_default_all})
option(CLAY_BUILD_BENCH "Build the benchmarks" ${clay_default_all})
option(CLAY_BUILD_PYTHON "Build the clay Python module (python/, nanobind)" OFF)
option(CLAY_FUZZ "Build the libFuzzer targets of fuzz/ (clang; see scripts/fuzz.sh)" OFF)

# Installed layout: bin/clay and its plugins in <libdir>/clay, found relative to the binary.
include(GNUInstallDirs)
set(CLAY_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/clay)

# Every static library is position-independent, so that the Python module links the very
# libraries the clay executable does (one build for both; no measurable cost on x86-64).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Warnings apply to Clay's own targets only, never to the libraries' headers.
add_library(clay_warnings INTERFACE)
target_compile_options(clay_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
  -Wconversion -Wno-sign-conversion -Wdouble-promotion -Wformat=2)
if(CLAY_WERROR)
  target_compile_options(clay_warnings INTERFACE -Werror)
endif()

# --- The design's dependencies, found once here (Debian packages: scripts/install-deps.sh;
# the pitfalls met: docs/building.md). ---
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(Threads REQUIRED)
# TBB before OpenVDB, or VTK's own TBB lookup later fails on duplicate targets.
find_package(TBB CONFIG REQUIRED)
find_package(OpenVDB REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel RenderingCore
  RenderingOpenGL2 InteractionStyle RenderingFreeType RenderingAnnotation
  InteractionWidgets IOImage IOXML FiltersCore FiltersSources ImagingCore)
find_library(TET_LIB tet REQUIRED)
find_path(TET_INCLUDE_DIR tetgen.h REQUIRED)
find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
# Google Highway: the vector kernel of the sums (vdb/leaf_rows.cpp), dispatched at run time.
find_package(hwy CONFIG REQUIRED)

add_library(clay_tetgen INTERFACE)
target_include_directories(clay_tetgen SYSTEM INTERFACE ${TET_INCLUDE_DIR})
target_compile_definitions(clay_tetgen INTERFACE TETLIBRARY)
target_link_libraries(clay_tetgen INTERFACE ${TET_LIB})

add_subdirectory(core)
add_subdirectory(anim)
add_subdirectory(io)
add_subdirectory(frames)
add_subdirectory(vdb)
add_subdirectory(render)
add_subdirectory(tet)
add_subdirectory(pipeline)
add_subdirectory(viewer)
add_subdirectory(cli)
if(CLAY_BUILD_PYTHON OR SKBUILD)
  add_subdirectory(python)
endif()

if(CLAY_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  add_subdirectory(tests)
endif()
if(CLAY_FUZZ OR CLAY_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
if(CLAY_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(bench)
endif()
