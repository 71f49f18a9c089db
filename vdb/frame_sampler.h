// The ABC field of a frame sampled on a sparse voxel lattice (thesis 5.2.3 and Appendix B),
// and kept up to date from frame to frame by re-evaluating only where primitives changed.
//
// Active voxels are those whose centre lies in some primitive's area of influence. Each
// sample combines, with the ABC rule of core/field.h, the fixed-point component sums of
// vdb/component_sums.h, so a voxel's values are a function of the sums at that voxel and
// nothing else.
#pragma once

#include <openvdb/openvdb.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/field.h"
#include "core/scene.h"
#include "core/spatial_index.h"
#include "vdb/component_sums.h"
#include "vdb/frame.h"

namespace clay::vdb {

struct SamplerOptions {
  double voxelSize = 0.1;  ///< World units per voxel edge. > 0.
  BlendingRule rule = BlendingRule::Conditional;
  /// Also build the `surface` level set (vdb/surface.h), rebuilt only when the density
  /// changed.
  bool surface = false;
  double halfWidth = 3.0;  ///< The level set's narrow band, in voxels. >= 1.
};

/// What the last sample or update did.
struct SampleStats {
  bool full = false;                 ///< Whether everything was resampled.
  std::string fullReason;            ///< Why a full resample was needed ("first frame").
  size_t changedPrimitives = 0;      ///< Primitives added, removed or changed.
  std::uint64_t evaluations = 0;     ///< Primitive contributions computed at voxels.
  std::uint64_t combinedVoxels = 0;  ///< Voxels whose ABC value was recombined.
  std::uint64_t activeVoxels = 0;    ///< Active voxels of the density grid afterwards.
};

class FrameSampler {
 public:
  /// Precondition: options.voxelSize > 0 and finite.
  explicit FrameSampler(SamplerOptions options);

  /// Samples `scene` from scratch. Precondition: scene.validate() passes.
  SampleStats sampleFull(const Scene& scene);

  /// Brings the grids to `scene`. Only voxels in the union of the old and new areas of
  /// influence of the primitives that differ from the previous frame are re-evaluated
  /// (primitives are matched by component and rank within it). A different component
  /// list, blending graph, contact rule, isovalue or colours, or the first call, resamples
  /// everything.
  /// The result equals sampleFull(scene) bit for bit.
  SampleStats update(const Scene& scene);

  /// The current frame: density, component and Cd grids (all sharing the density's active
  /// topology), the surface if asked for, and the metadata the scene gives (isovalue,
  /// component names, blendable pairs; the frame number and model path are the caller's).
  /// The grids are shared with the sampler: copy before modifying.
  const Frame& frame() const { return frame_; }
  const SamplerOptions& options() const { return options_; }
  /// The index-to-world transform of every grid: voxel (i,j,k) centred at (i,j,k)·h.
  openvdb::math::Transform::Ptr transform() const;

 private:
  SampleStats resample(const Scene& scene, std::string reason);
  /// Recombines the ABC value of the given voxels (those whose sums may have changed);
  /// returns how many are influenced.
  std::uint64_t combine(const std::vector<DirtyLeaf>& dirty);
  struct LeafTargets;
  struct CombineScratch;
  /// combine's work on one dirty leaf, writing into the three grids' leaves there.
  std::uint64_t combineLeaf(const DirtyLeaf& dirty, const LeafTargets& targets,
                            CombineScratch& scratch) const;
  /// Rebuilds the surface after the density changed (when asked for).
  void rebuildSurface();
  /// Why `scene` cannot be updated incrementally from the previous frame, or nullopt.
  std::optional<std::string> structuralChange(const Scene& scene) const;
  void remember(const Scene& scene);

  SamplerOptions options_;
  Frame frame_;
  std::unique_ptr<ComponentSums> sums_;
  // What the previous frame was made of.
  bool sampled_ = false;
  double iso_ = 0.0;
  BlendingGraph blending_;
  ContactOptions contact_;
  std::unique_ptr<SceneField> gradientField_;  // under `contact ... smooth R` only
  std::vector<std::string> names_;
  std::vector<openvdb::Vec3s> colours_;
  std::vector<Vec3> colourValues_;  // colours_ in double, as blendColours takes them
  std::vector<std::vector<Primitive>> primitives_;  // per component, in rank order
  UniformGrid componentIndex_;                      // components' influence boxes
};

}  // namespace clay::vdb
