// SPDX-License-Identifier: Apache-2.0
// The ABC field of a frame sampled on a sparse voxel lattice (thesis 5.2.3 and Appendix B),
// and kept up to date from frame to frame by re-evaluating only where primitives changed.
//
// Three stages make a frame (docs/baking.md):
//   1. per-component fixed-point sums of the primitives' contributions (and of their
//      field-weighted velocities), updated by subtracting each changed primitive's old
//      contribution and adding its new one (vdb/component_sums.h);
//   2. per voxel, from those sums alone: the ABC field, the winner, the colour, the union
//      field and the velocity (vdb/voxel_combine.h);
//   3. per voxel, from the union field there and at its six neighbours: the level set
//      `surface`, the fog `density` and where `vel` is active (vdb/union_band.h).
// Stage 2 depends on a voxel's sums, stage 3 on its neighbours' stage-2 values, so an update
// recomputes exactly the voxels whose sums changed, dilated by one voxel, and the result
// equals a full resample bit for bit.
#pragma once

#include <openvdb/openvdb.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/field.h"
#include "core/scene.h"
#include "core/scene_motion.h"
#include "core/spatial_index.h"
#include "vdb/component_sums.h"
#include "frames/frame.h"

namespace clay::vdb {

/// Which grids a sampler makes (each costs memory and time; `field` is always made).
struct GridSet {
  bool density = true, surface = true, velocity = true, colour = true, component = true;
  bool field = true;  ///< Kept in the frame (it is computed in any case).
  /// Whether the union band (stage 3) is needed.
  bool band() const { return density || surface || velocity; }
};

/// How update() brings the grids to a new frame.
enum class UpdatePolicy : std::uint8_t {
  Auto,         ///< The cheaper of an update and a full resample, by estimated work.
  Incremental,  ///< Always an update (unless the frame's structure changed).
  Full,         ///< Always a full resample.
};

struct SamplerOptions {
  SamplerOptions(double voxel = 0.1, BlendingRule blending = BlendingRule::Conditional)
      : voxelSize(voxel), rule(blending) {}
  double voxelSize = 0.1;  ///< World units per voxel edge. > 0.
  BlendingRule rule = BlendingRule::Conditional;
  GridSet grids;
  double halfWidth = 3.0;  ///< The level set's narrow band, in voxels. >= 1.
  UpdatePolicy policy = UpdatePolicy::Auto;
};

/// What the last sample or update did.
struct SampleStats {
  bool full = false;                 ///< Whether everything was resampled.
  std::string fullReason;            ///< Why ("first frame", "cheaper than an update").
  size_t changedPrimitives = 0;      ///< Primitives added, removed, moved or re-timed.
  std::uint64_t evaluations = 0;     ///< Primitive contributions computed at voxels.
  std::uint64_t combinedVoxels = 0;  ///< Voxels recombined (stage 2).
  std::uint64_t activeVoxels = 0;    ///< Active voxels of the field afterwards.
  /// The work estimates the Auto policy compared (contributions).
  std::uint64_t updateEstimate = 0, fullEstimate = 0;
  double sumsSeconds = 0, combineSeconds = 0, bandSeconds = 0;  ///< Time per stage.
};

class FrameSampler {
 public:
  /// Precondition: options.voxelSize > 0 and finite, options.halfWidth >= 1.
  explicit FrameSampler(SamplerOptions options);
  ~FrameSampler();

  /// Samples `scene` from scratch. `motion` (SceneMotion, sized for `scene`) gives the
  /// velocities; null means still. Precondition: scene.validate() passes.
  SampleStats sampleFull(const Scene& scene, const SceneMotion* motion = nullptr);

  /// Brings the grids to `scene`: only voxels in the union of the old and new areas of
  /// influence of the primitives that differ from the previous frame (in geometry or in
  /// velocity; matched by component and rank within it), dilated by one voxel, are
  /// re-evaluated; with UpdatePolicy::Auto a full resample instead when that is estimated
  /// to be less work. A different component list, blending graph, contact rule, isovalue, colours or
  /// fixed-point scale, or the first call, resamples everything. The result equals
  /// sampleFull(scene, motion) bit for bit.
  SampleStats update(const Scene& scene, const SceneMotion* motion = nullptr);

  /// The current frame: the grids of options().grids and the metadata the scene gives
  /// (isovalue, component names, blendable pairs; the frame number, fps and model path are
  /// the caller's). The grids are shared with the sampler: copy before modifying.
  const frames::Frame& frame() const { return frame_; }
  const SamplerOptions& options() const { return options_; }
  /// The index-to-world transform of every grid: voxel (i,j,k) centred at (i,j,k)·h.
  openvdb::math::Transform::Ptr transform() const;

 private:
  struct Previous;
  SampleStats resample(const Scene& scene, const SceneMotion& motion, std::string reason);
  /// The primitives that differ from the previous frame, and the work estimates.
  std::vector<PrimitiveChange> changesFrom(const Scene& scene, const SceneMotion& motion,
                                           SampleStats& stats) const;
  /// Why `scene` cannot be updated incrementally from the previous frame, or nullopt.
  std::optional<std::string> structuralChange(const Scene& scene) const;
  /// Stages 2 and 3 over the voxels whose sums may have changed.
  void refresh(const std::vector<DirtyLeaf>& dirty, SampleStats& stats);
  void remember(const Scene& scene, const SceneMotion& motion);
  void resetGrids();

  SamplerOptions options_;
  frames::Frame frame_;
  openvdb::FloatGrid::Ptr union_;  // F_W plus the blending term (TermGroup::unionValue)
  std::unique_ptr<ComponentSums> sums_;
  std::unique_ptr<Previous> previous_;  // what the previous frame was made of
};

}  // namespace clay::vdb
