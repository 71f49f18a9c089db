// SPDX-License-Identifier: Apache-2.0
// The ABC field of a frame sampled on a sparse voxel lattice (thesis 5.2.3 and Appendix B),
// and kept up to date from frame to frame by re-evaluating only where primitives changed.
//
// A frame is made leaf by leaf (8³ voxels; docs/baking.md). Each leaf that some primitive's
// box reaches (vdb/leaf_influence.h) is first bounded (vdb/leaf_bounds.h): wholly outside the
// band, it is left to the backgrounds; wholly inside, it becomes tiles; otherwise its voxels
// are evaluated in three stages:
//   1. per-component fixed-point sums of the contributions of the leaf's primitives (and of
//      their field-weighted velocities), the leaf visited once for all of them
//      (vdb/leaf_sums.h);
//   2. per voxel, from those sums alone: the ABC field, the winner, the colour, the union
//      field and the velocity (vdb/voxel_combine.h);
//   3. per voxel, from the union field there and at its six neighbours: the level set
//      `surface`, the fog `density`, and where `vel`, `Cd` and `component` are active: the
//      band and the inside (vdb/union_band.h).
// A leaf's values are a function of its primitives (and, on its faces, of its neighbours'),
// so an update re-evaluates the leaves a changed primitive reaches (before or after) and the
// faces next to them, and the result equals a full resample bit for bit.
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
#include "frames/frame.h"
#include "vdb/leaf_sums.h"

namespace clay::vdb {

class LeafInfluence;

/// Which grids a sampler makes (each costs memory and time).
struct GridSet {
  bool density = true, surface = true, velocity = true, colour = true, component = true;
  /// The raw ABC field over every area of influence: every leaf a primitive reaches is then
  /// evaluated (no band-limited sampling). Not in `clay bake`'s default set
  /// (pipeline/grid_selection.h).
  bool field = true;
  /// Every grid, `field` included.
  static GridSet all() { return {true, true, true, true, true, true}; }
  /// Whether the union field and stage 3 are needed.
  bool band() const { return density || surface || velocity || colour || component; }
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
  /// Bound leaves before evaluating them (vdb/leaf_bounds.h): false evaluates every leaf a
  /// primitive reaches, the reference the tests and benchmarks compare with (same values).
  bool bandLimit = true;
};

/// What the last sample or update did.
struct SampleStats {
  bool full = false;                 ///< Whether everything was resampled.
  std::string fullReason;            ///< Why ("first frame", "cheaper than an update").
  size_t changedPrimitives = 0;      ///< Primitives added, removed, moved or re-timed.
  std::uint64_t evaluations = 0;     ///< Primitive contributions computed at voxels.
  std::uint64_t combinedVoxels = 0;  ///< Voxels recombined (stage 2), faces included.
  std::uint64_t activeVoxels = 0;    ///< Active voxels of the band grids or the field.
  /// Leaves (of those that may have changed) evaluated, made tiles (inside) and left out
  /// (outside), and the voxels of neighbours' faces evaluated for their union field.
  std::uint64_t evaluatedLeaves = 0, insideLeaves = 0, outsideLeaves = 0;
  std::uint64_t faceVoxels = 0;
  /// The work estimates the Auto policy compared: the primitives of the leaves an update
  /// re-evaluates, and of every leaf, times 512 (contributions at most). It resamples when
  /// the update would not save a tenth.
  std::uint64_t updateEstimate = 0, fullEstimate = 0;
  /// After an update (full false): the origins (index space, sorted, unique) of the leaves
  /// it re-evaluated; values changed only there and one voxel deep into their neighbours.
  /// Empty after a full resample (everything may have changed) and when nothing changed.
  std::vector<openvdb::Coord> updatedLeaves;
  double sumsSeconds = 0, combineSeconds = 0, bandSeconds = 0;  ///< Time per stage.
};

/// One primitive entering, leaving or moving within a component between two frames (null:
/// absent on that side), with its velocity offsets w (SceneMotion::offset, world units per
/// second) on each side.
struct PrimitiveChange {
  int component = 0;
  const Primitive* before = nullptr;
  const Primitive* after = nullptr;
  Vec3 motionBefore = Vec3::Zero();
  Vec3 motionAfter = Vec3::Zero();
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
  /// to be less work. A different component list, blending graph, contact rule, isovalue, colours
  /// or fixed-point scale, or the first call, resamples everything. The result equals
  /// sampleFull(scene, motion) bit for bit.
  SampleStats update(const Scene& scene, const SceneMotion* motion = nullptr);

  /// Whether leaves are bounded before they are evaluated: not when the raw field is
  /// kept, and not under the rules whose union field is not continuous (the naive rule,
  /// `contact overlap`, the rim blend of `contact ... smooth R`).
  bool bandLimited(const Scene& scene) const;

  /// The current frame: the grids of options().grids and the metadata the scene gives
  /// (isovalue, component names, blendable pairs; the frame number, fps and model path are
  /// the caller's). The grids are shared with the sampler, which never changes one that
  /// someone else still holds: an update copies it first (copy on write), so a frame kept
  /// stays that frame's, and may be read (written to disk) while the next one is sampled.
  /// Modify a copy, not these.
  const frames::Frame& frame() const { return frame_; }
  const SamplerOptions& options() const { return options_; }
  /// The index-to-world transform of every grid: voxel (i,j,k) centred at (i,j,k)·h.
  openvdb::math::Transform::Ptr transform() const;

 private:
  struct Previous;
  SampleStats resample(const Scene& scene, const SceneMotion& motion, std::string reason);
  /// The primitives that differ from the previous frame.
  std::vector<PrimitiveChange> changesFrom(const Scene& scene, const SceneMotion& motion) const;
  /// Why `scene` cannot be updated incrementally from the previous frame, or nullopt.
  std::optional<std::string> structuralChange(const Scene& scene) const;
  /// Brings the leaves at `dirty` (origins, sorted, unique) to `scene` and the faces next to
  /// them; `scene` is remembered already.
  void evaluate(const Scene& scene, const SceneMotion& motion, const LeafInfluence& influence,
                const std::vector<openvdb::Coord>& dirty, SampleStats& stats);
  void remember(const Scene& scene, const SceneMotion& motion);
  void resetGrids();
  /// Replaces each grid that someone besides the sampler holds with a deep copy of it.
  void detachShared();
  void pruneGrids();
  /// Active voxels of the field, or else of the larger of `surface` and `density`.
  std::uint64_t activeVoxels() const;

  SamplerOptions options_;
  frames::Frame frame_;
  openvdb::FloatGrid::Ptr union_;       // F_W plus the blending term (TermGroup::unionValue)
  std::unique_ptr<Previous> previous_;  // what the previous frame was made of
};

}  // namespace clay::vdb
