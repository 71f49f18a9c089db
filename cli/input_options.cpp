// SPDX-License-Identifier: Apache-2.0
#include "cli/input_options.h"

#include <cstdint>

namespace clay::cli {

void addAnimInputOptions(CLI::App* cmd, pipeline::AnimInputs& inputs) {
  // One value per occurrence, so `--set 'damping 0.9' MODEL ANIM` leaves the positionals.
  cmd->add_option("--set", inputs.sets,
                  "Override a parameter with a statement of the animation language, e.g. "
                  "--set 'damping 0.9' or --set 'firmness stick 0.8 0.6' (repeatable; wins "
                  "over the script; docs/animation-language.md)")
      ->allow_extra_args(false);
  cmd->add_option("--knob", inputs.knobs,
                  "Set a knob (thesis 4.10), NAME=K with K in [-1, 1]: squash_stretch, "
                  "follow_through, exaggeration (repeatable)")
      ->allow_extra_args(false);
}

void addFrameInputOptions(CLI::App* cmd, pipeline::FrameInputOptions& o, InputKind kind) {
  const bool model = kind == InputKind::Model;
  if (model) {
    cmd->add_option("MODEL", o.input, "Modelling script (.model)")->required();
  } else {
    cmd->add_option("INPUT", o.input,
                    "A modelling script (.model), sampled at --voxel as `clay bake` does, or "
                    "existing frames: a .vdb file or a pattern such as out/dancer.####.vdb")
        ->required();
  }
  auto* anim = cmd->add_option("--anim", o.anim,
                               "Animation script (.anim) to run, frames from 0 up: the same "
                               "frames as what `clay animate` writes (model input)");
  cmd->add_option("--motion", o.motion,
                  "Motion cache (JSON Lines, docs/motion-cache.md) giving every frame's "
                  "primitives; a frame range of it can be taken on its own (model input)")
      ->excludes(anim);
  addAnimInputOptions(cmd, o.animInputs);
  cmd->add_option("--frames", o.frames,
                  "Frames, A-B or N (default: all the input has: the animation's or cache's "
                  "frames, the .vdb files that exist, or frame 1 for a model alone)");
  auto* voxel = cmd->add_option("--voxel", o.voxel,
                                model ? "Voxel size in world units"
                                      : "Voxel size in world units (model input)");
  if (model) voxel->required();
  cmd->add_option("--max-voxels", o.maxVoxels,
                  "Refuse a model frame whose grids would hold more voxels than this, "
                  "counting the per-component accumulators (estimated before allocating), "
                  "or a .vdb grid holding more active voxels (default: half the memory at 48 "
                  "bytes a voxel)")
      ->check(CLI::Range(std::uint64_t{512}, ~std::uint64_t{0}).description("at least 512"));
  cmd->add_option("--frame-offset", o.frameOffset,
                  "Write animation frame t as file number t + K, with `frame` metadata t + K "
                  "(1001 is the studio convention of sequences starting at 1001); the "
                  "animation's own frame is kept as clay_animation_frame (model input)")
      ->capture_default_str();
  cmd->add_option("--fps", o.fps,
                  "Frames per second of the sequence: the unit of `vel` (world units per "
                  "second), written as `fps` metadata on every grid")
      ->capture_default_str()
      ->check(CLI::Range(1e-3, 1e6));
}

}  // namespace clay::cli
