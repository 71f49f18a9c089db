# SPDX-License-Identifier: Apache-2.0
# tet/: tetrahedral meshes (TetGen, run in a child process) and the volumes of objects
# measured from them and from the grids.
add_library(clay_tet STATIC
  libraries.cpp
  object_volumes.cpp
  tet_mesh.cpp
  tetgen_process.cpp
)
target_link_libraries(clay_tet PUBLIC clay_vdb clay_io PRIVATE clay_tetgen clay_warnings)
