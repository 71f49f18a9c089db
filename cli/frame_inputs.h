// The frames `clay mesh`, `clay tet`, `clay volume` and `clay render` work on: a model
// (static, with a motion cache or an animation script) sampled at --voxel as `clay bake`
// would, or existing .vdb frames (a file, or a pattern such as out/dancer.####.vdb).
#pragma once

#include <openvdb/openvdb.h>
#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "cli/anim_inputs.h"
#include "core/frame_source.h"
#include "core/scene.h"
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
  /// The frame's grids. Frames asked in increasing order are sampled incrementally.
  /// Throws LimitError when a model frame would exceed --max-voxels.
  InputFrame frame(int frame);

 private:
  FrameInputOptions options_;
  FrameRange range_;
  std::unique_ptr<FrameSource> source_;  // model inputs
  std::unique_ptr<vdb::FrameSampler> sampler_;
  std::unique_ptr<vdb::FramePattern> pattern_;  // .vdb inputs
  std::vector<std::string> warnings_;
};

/// True if `path` names .vdb frames rather than a modelling script.
bool isVdbInput(const std::string& path);

}  // namespace clay::cli
