# cli/: the `clay` command (CLI11).
add_executable(clay
  anim_inputs.cpp
  animate_command.cpp
  bake_command.cpp
  cli_support.cpp
  field_command.cpp
  frame_inputs.cpp
  info_command.cpp
  interrupt.cpp
  main.cpp
  mesh_command.cpp
  points_file.cpp
  progress.cpp
  render_command.cpp
  scene_json.cpp
  slice_command.cpp
  tet_command.cpp
  view_command.cpp
  volume_command.cpp
)
# Only the libraries clay really calls are loaded at start-up (hundreds otherwise).
target_link_options(clay PRIVATE -Wl,--as-needed)
target_link_libraries(clay PRIVATE clay_viewer clay_tet clay_render clay_vdb clay_anim clay_io clay_core
  CLI11::CLI11
  nlohmann_json::nlohmann_json clay_warnings)
add_dependencies(clay clay_image)
