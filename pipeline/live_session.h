// SPDX-License-Identifier: Apache-2.0
// The live authoring loop's model (`clay view --watch`): a model, with its animation script
// or motion cache, kept up to date with the scripts as they are saved. On a reload the
// scripts are read again; when they read, the new frame is an incremental update of the last
// one shown (vdb/frame_sampler.h matches primitives by component and rank and re-evaluates
// only the leaves the changed ones reach) and only the surface's pieces over those leaves are
// meshed again (vdb/mesh_pieces.h). When they do not read, the error is thrown and the session
// stays as it was, so the last good picture stays on screen.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/frame_inputs.h"
#include "vdb/mesh_pieces.h"

namespace clay::pipeline {

/// One frame of the loop.
struct LiveFrame {
  int frame = 0;
  std::shared_ptr<const Scene> scene;
  /// The frame's metadata (component names). Its grids are not kept, so that the sampler
  /// updates them in place rather than copying grids still held (copy on write).
  frames::FrameMetadata meta;
  /// The surface's pieces, with normals, colours and components from the ABC field. Pieces
  /// that did not change keep their pointers from the previous frame.
  vdb::MeshPieces::Pieces pieces;
  vdb::SampleStats stats;        ///< What the sampler did.
  std::size_t meshedPieces = 0;  ///< How many pieces were meshed again.
  /// Wall-clock seconds: reading the scripts (reload only), sampling the frame (simulation
  /// included), meshing the pieces with their attributes.
  double readSeconds = 0, sampleSeconds = 0, meshSeconds = 0;
  /// With an animation script, on a reload: what was simulated again.
  struct AnimationUpdate {
    /// Frames whose states were taken over from the previous version (0 to framesKept - 1).
    int framesKept = 0;
    /// Frames the new version simulated, its set-up and this frame's included.
    long framesSimulated = 0;
    std::string edit;  ///< Why no more were kept (FrameInputs::animationEdit).
  };
  std::optional<AnimationUpdate> animation;
};

/// The files whose saves remake a model's frames: the model, and the animation script or
/// motion cache if given. Throws UsageError for .vdb inputs: there is no script to re-read.
std::vector<std::string> scriptPaths(const FrameInputOptions& input);

class LiveSession {
 public:
  /// Opens the model (and animation) as FrameInputs does; `options.input` must be a model and
  /// options.voxel set. The grids made are the level set `surface` only. Throws what
  /// FrameInputs throws.
  explicit LiveSession(FrameInputOptions options);
  ~LiveSession();

  FrameRange frames() const { return inputs_->frames(); }
  /// scriptPaths of the session's inputs.
  std::vector<std::string> scripts() const { return scriptPaths(options_); }
  /// Frame `frame` (clamped to frames()), updated from the last frame made.
  LiveFrame frame(int frame);
  /// Reads the scripts again and makes frame `frame` of the new version, updated from the
  /// last frame made. An animation script's new version simulates only from the first frame
  /// the edit can change (the states before it are taken over, FrameInputs). Throws what the
  /// readers throw (ScriptError for a script that does not read, IoError for one that is
  /// gone), the session then unchanged.
  LiveFrame reload(int frame);

 private:
  FrameInputOptions options_;
  std::unique_ptr<FrameInputs> inputs_;
  vdb::MeshPieces pieces_;
};

}  // namespace clay::pipeline
