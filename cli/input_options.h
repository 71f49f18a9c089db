// SPDX-License-Identifier: Apache-2.0
// The command-line options of the inputs the pipeline opens (pipeline/frame_inputs.h,
// pipeline/anim_inputs.h), registered once for every command that takes them.
#pragma once

#include <CLI/CLI.hpp>

#include "pipeline/anim_inputs.h"
#include "pipeline/frame_inputs.h"

namespace clay::cli {

/// Registers --set and --knob on `cmd`.
void addAnimInputOptions(CLI::App* cmd, pipeline::AnimInputs& inputs);

/// What a command takes as its input.
enum class InputKind {
  ModelOrFrames,  ///< INPUT: a model sampled at --voxel, or .vdb frames (mesh, render, ...).
  Model,          ///< MODEL: a modelling script only, --voxel required (bake).
};

/// Registers the input (INPUT or MODEL), --anim, --motion, --set, --knob, --frames,
/// --voxel, --max-voxels, --frame-offset and --fps into `options`.
void addFrameInputOptions(CLI::App* cmd, pipeline::FrameInputOptions& options,
                          InputKind kind = InputKind::ModelOrFrames);

}  // namespace clay::cli
