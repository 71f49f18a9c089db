// The frames `clay mesh`, `clay tet`, `clay volume` and `clay render` work on: a model
// (static, with a motion cache or an animation script) sampled at --voxel as `clay bake`
// would, or existing .vdb frames (a file, or a pattern such as out/dancer.####.vdb).
#pragma once

#include <openvdb/openvdb.h>
#include <CLI/CLI.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/anim_inputs.h"
#include "anim/frame_source.h"
#include "core/scene.h"
#include "core/triangle_mesh.h"
#include "io/frame_pattern.h"
#include "cli/cli_support.h"
#include "vdb/frame_sampler.h"

namespace clay::cli {

struct FrameInputOptions {
  std::string input;  ///< MODEL (.model) or frames (.vdb file or pattern).
  std::string anim;
  std::string motion;
  AnimInputs animInputs;
  std::string frames;
  double voxel = 0.0;
  std::uint64_t maxVoxels = 0;  ///< 0: vdb::defaultMaxVoxels().
  /// False when the command only needs a model frame's scene (the exact renderer): --voxel
  /// is then not required, and frames carry no grids.
  bool sampleGrids = true;
  /// How a model's frames are sampled (the voxel size comes from `voxel`).
  vdb::SamplerOptions sampler;
  /// Resample every model frame from scratch instead of updating it (`clay bake --full`).
  bool full = false;
};

/// Registers INPUT, --anim, --motion, --set, --knob, --frames, --voxel, --max-voxels.
void addFrameInputOptions(CLI::App* cmd, FrameInputOptions& options);

/// One frame of the input: its grids and metadata, and its scene when the input is a model
/// (so analytic normals and colours are at hand).
struct InputFrame {
  int number = 0;  ///< The frame's number in the sequence asked for (names outputs).
  /// The grids (none for a model when sampleGrids is false) and metadata: from the file for
  /// .vdb frames, else the sampler's with `frame` = number and `model` = the script's path.
  vdb::Frame grids;
  std::shared_ptr<const Scene> scene;  ///< Null for .vdb inputs.
  std::string source;                  ///< The .vdb path, or the model's.
};

class FrameInputs {
 public:
  /// Checks the options (UsageError for bad combinations: --voxel missing for a model,
  /// --anim with .vdb frames, no frames found) and opens the input.
  explicit FrameInputs(const FrameInputOptions& options);
  ~FrameInputs();

  FrameRange frames() const { return range_; }
  bool fromModel() const { return static_cast<bool>(source_); }
  /// Warnings of setting up (an animation's), for the caller to print.
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// The frame's grids (none for a model when sampleGrids is false). Frames asked in
  /// increasing order are sampled incrementally. Throws LimitError when a model frame would
  /// exceed --max-voxels.
  InputFrame frame(int frame);
  /// What sampling the last model frame did (zero for .vdb inputs).
  const vdb::SampleStats& lastStats() const { return stats_; }

 private:
  FrameInputOptions options_;
  FrameSelection selection_;
  vdb::SampleStats stats_;
  FrameRange range_;
  std::unique_ptr<anim::FrameSource> source_;  // model inputs
  std::unique_ptr<vdb::FrameSampler> sampler_;
  std::unique_ptr<io::FramePattern> pattern_;  // .vdb inputs
  std::vector<std::string> warnings_;
};

/// The frames of `model`: those of the motion cache if `motion` is given, of the animation
/// script `anim` (with its overrides; `frames` then sets its range, from 0 up), else the
/// model alone at every frame of `frames` (frame 1 by default). Setting-up warnings go to
/// `warnings`. Throws UsageError for a bad --frames, and what the readers throw.
std::unique_ptr<anim::FrameSource> openFrameSource(const Scene& model, const std::string& motion,
                                                   const std::string& anim,
                                                   const AnimInputs& animInputs,
                                                   const FrameSelection& frames,
                                                   std::vector<std::string>* warnings);

/// Which grid a frame's mesh comes from: the density at the isovalue, the level set, or
/// the density when the frame has one with an isovalue (else the level set).
enum class MeshSource { Auto, Density, Surface };

/// The frame's isosurface mesh (vdb::meshFromDensity / meshFromLevelSet), with normals,
/// colours and components when `attributes`: from the ABC field for model inputs, from the
/// grids for .vdb frames. Throws IoError when the grid it needs is missing.
TriangleMesh frameMesh(const InputFrame& frame, double adaptivity, MeshSource from,
                       bool attributes);

/// True if `path` names .vdb frames rather than a modelling script.
bool isVdbInput(const std::string& path);

}  // namespace clay::cli
