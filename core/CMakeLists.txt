# core/: the model of the thesis. No OpenVDB, Embree, VTK or OIIO here.
add_library(clay_core STATIC
  anim_parser.cpp
  anim_parser_names.cpp
  anim_parser_parameters.cpp
  animation.cpp
  blending.cpp
  coherence.cpp
  colour.cpp
  dance.cpp
  derived_components.cpp
  distance_constraint.cpp
  error.cpp
  field.cpp
  flesh.cpp
  flesh_motion.cpp
  json_lines.cpp
  knobs.cpp
  math.cpp
  model_parser.cpp
  motion_cache.cpp
  motion_cache_writer.cpp
  positioning.cpp
  plane_section.cpp
  potential.cpp
  primitive.cpp
  scene.cpp
  scene_builder.cpp
  script_lexer.cpp
  source.cpp
  spatial_index.cpp
  suggest.cpp
  token_stream.cpp
)
target_include_directories(clay_core PUBLIC ${PROJECT_SOURCE_DIR})
# nlohmann_json is PUBLIC because core/json_lines.h declares its checks on nlohmann::json.
target_link_libraries(clay_core PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE clay_warnings)
target_compile_definitions(clay_core PUBLIC CLAY_VERSION="${PROJECT_VERSION}")
