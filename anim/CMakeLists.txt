# SPDX-License-Identifier: Apache-2.0
# anim/: the animation of thesis chapter 4 (dance notation, coherence, flesh, knobs, motion
# caches). Depends on the model (core/) only.
add_library(clay_anim STATIC
  anim_parser.cpp
  anim_parser_names.cpp
  anim_parser_parameters.cpp
  animation.cpp
  coherence.cpp
  dance.cpp
  derived_components.cpp
  distance_constraint.cpp
  flesh.cpp
  flesh_budget.cpp
  flesh_motion.cpp
  json_lines.cpp
  knobs.cpp
  motion_cache.cpp
  motion_cache_writer.cpp
  script_edit.cpp
  state_checkpoints.cpp
  volume_estimate.cpp
  volume_keeper.cpp
)
# nlohmann_json is PUBLIC because anim/json_lines.h declares its checks on nlohmann::json.
target_link_libraries(clay_anim PUBLIC clay_core nlohmann_json::nlohmann_json
  PRIVATE TBB::tbb clay_warnings)
