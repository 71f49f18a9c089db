# SPDX-License-Identifier: Apache-2.0
# frames/: the frame file: reading and writing `.vdb` frames as Houdini, Blender and
# OpenVDB's tools do, hardened (every file's structure checked before OpenVDB reads it),
# and the frame's vocabulary (grid names, types, classes, metadata keys).
add_library(clay_frames STATIC
  byte_reader.cpp
  file_check.cpp
  frame.cpp
  frame_check.cpp
  frame_reader.cpp
  frame_writer.cpp
  frame_write_queue.cpp
  tree_check.cpp
  vdb_info.cpp
)
target_link_libraries(clay_frames
  PUBLIC clay_core clay_io OpenVDB::openvdb TBB::tbb
  PRIVATE nlohmann_json::nlohmann_json clay_warnings)
