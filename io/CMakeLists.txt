# SPDX-License-Identifier: Apache-2.0
# io/: files: sequences of frame files, meshes as OBJ/PLY, the atomic writer every
# output goes through, and files watched for changes. Depends on the model (core/) only.
add_library(clay_io STATIC
  atomic_file.cpp
  file_watch.cpp
  frame_pattern.cpp
  mesh_io.cpp
  parent_directories.cpp
  plugin_library.cpp
  stale_temporaries.cpp
)
target_link_libraries(clay_io PUBLIC clay_core PRIVATE ${CMAKE_DL_LIBS} clay_warnings)
# Where an installed clay's plugins are, relative to the install prefix (bin/..).
target_compile_definitions(clay_io PRIVATE CLAY_INSTALL_PLUGIN_DIR="${CLAY_INSTALL_PLUGIN_DIR}")
