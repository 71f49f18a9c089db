# SPDX-License-Identifier: Apache-2.0
# core/: the model of the thesis (chapters 2 and 3): potentials, primitives, modelling
# scripts, the appearance graph, blending and the ABC field. No OpenVDB, Embree, VTK or OIIO.
add_library(clay_core STATIC
  blending.cpp
  check.cpp
  colour.cpp
  error.cpp
  field.cpp
  memory_budget.cpp
  math.cpp
  model_parser.cpp
  positioning.cpp
  plane_section.cpp
  potential.cpp
  primitive.cpp
  printable.cpp
  rim_blend.cpp
  scene.cpp
  scene_builder.cpp
  scene_motion.cpp
  script_lexer.cpp
  source.cpp
  spatial_index.cpp
  surface_bounds.cpp
  suggest.cpp
  token_stream.cpp
)
target_include_directories(clay_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clay_core PUBLIC Eigen3::Eigen fmt::fmt PRIVATE clay_warnings)
target_compile_definitions(clay_core PUBLIC CLAY_VERSION="${PROJECT_VERSION}")
