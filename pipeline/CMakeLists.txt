# SPDX-License-Identifier: Apache-2.0
# pipeline/: how a frame is made — the inputs opened (a model with an animation script or a
# motion cache, or existing .vdb frames), scenes kept for velocities, a frame's numbers and
# metadata, the bake's frame loop, the live authoring loop's session, scenes as JSON. The command line (cli/) and the Python
# module (python/) both call it; it knows neither.
add_library(clay_pipeline STATIC
  anim_inputs.cpp
  bake.cpp
  frame_inputs.cpp
  frame_numbering.cpp
  frame_selection.cpp
  grid_selection.cpp
  live_session.cpp
  progress_line.cpp
  scene_json.cpp
)
target_link_libraries(clay_pipeline
  PUBLIC clay_vdb clay_frames clay_anim clay_io clay_core nlohmann_json::nlohmann_json
  PRIVATE clay_warnings)
