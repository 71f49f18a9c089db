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
#include "core/frame_source.h"
#include "core/scene.h"
#include "core/triangle_mesh.h"
#include "vdb/frame_pattern.h"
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
};

/// Registers INPUT, --anim, --motion, --set, --knob, --frames, --voxel, --max-voxels.
void addFrameInputOptions(CLI::App* cmd, FrameInputOptions& options);

/// One frame's grids, and its scene when the input is a model (so analytic normals and
/// colours are at hand).
struct InputFrame {
  int frame = 0;
  double iso = 0.0;
  openvdb::FloatGrid::Ptr density;     ///< Fog volume, inside where > iso; may be null.
  openvdb::FloatGrid::Ptr surface;     ///< Level set, inside where < 0; may be null.
  openvdb::Int32Grid::Ptr component;   ///< May be null.
  openvdb::Vec3SGrid::Ptr colour;      ///< May be null.
  std::shared_ptr<const Scene> scene;  ///< Null for .vdb inputs.
  std::vector<std::string> componentNames;
  /// .vdb frames: the file's blendable pairs, when it records them.
  std::optional<std::vector<std::pair<int, int>>> blendable;
  std::string source;  ///< The .vdb path, or the model's.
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

 private:
  FrameInputOptions options_;
  FrameRange range_;
  std::unique_ptr<FrameSource> source_;  // model inputs
  std::unique_ptr<vdb::FrameSampler> sampler_;
  std::unique_ptr<vdb::FramePattern> pattern_;  // .vdb inputs
  std::vector<std::string> warnings_;
};

/// The frames of `model`: those of the motion cache if `motion` is given, of the animation
/// script `anim` (with its overrides; `frames` then sets its range, from 0 up), else the
/// model alone at every frame of `frames` (frame 1 by default). Setting-up warnings go to
/// `warnings`. Throws UsageError for a bad --frames, and what the readers throw.
std::unique_ptr<FrameSource> openFrameSource(const Scene& model, const std::string& motion,
                                             const std::string& anim, const AnimInputs& animInputs,
                                             const std::string& frames,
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
