// SPDX-License-Identifier: Apache-2.0
#include "vdb/frame_sampler.h"

#include <openvdb/tools/Morphology.h>
#include <openvdb/tools/Prune.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <cmath>

#include "core/check.h"
#include "vdb/union_band.h"
#include "vdb/voxel_combine.h"

namespace clay::vdb {
namespace {

using openvdb::Coord;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool samePrimitive(const Primitive& a, const Primitive& b) {
  return a.generator == b.generator && a.center == b.center && a.end == b.end &&
         a.potential.kind() == b.potential.kind() && a.radius() == b.radius() &&
         a.strength() == b.strength() && a.potential.blobbiness() == b.potential.blobbiness();
}

template <class TreeT>
void removeLeaf(TreeT& tree, const Coord& origin) {
  delete tree.template stealNode<typename TreeT::LeafNodeType>(origin, tree.background(), false);
}

std::vector<double> strengthSums(const Scene& scene) {
  std::vector<double> sums(scene.components.size(), 0.0);
  for (size_t c = 0; c < scene.components.size(); ++c) {
    const auto& comp = scene.components[c];
    for (std::uint32_t k = 0; k < comp.primitiveCount; ++k) {
      sums[c] += std::abs(scene.primitives[comp.firstPrimitive + k].strength());
    }
  }
  return sums;
}

// The fixed-point scale of a scene's component sums (see ComponentSums::fractionBitsFor).
int fractionBitsOf(const Scene& scene) {
  std::vector<std::uint32_t> counts;
  for (const auto& comp : scene.components) counts.push_back(comp.primitiveCount);
  return ComponentSums::fractionBitsFor(strengthSums(scene), counts);
}

// Voxels of a primitive's area of influence, estimated from its box: the work of one full
// evaluation of it.
std::uint64_t estimatedVoxels(const Primitive& p, double h) {
  const Aabb b = p.bounds();
  const Vec3 e = (b.max - b.min) / h;
  // A ball fills pi/6 of its box; a capsule more.
  return static_cast<std::uint64_t>(0.6 * (e.x() + 1) * (e.y() + 1) * (e.z() + 1));
}

// The voxels to recompute: those whose sums may have changed, dilated by one voxel (stage 3
// reads the six neighbours), by leaf.
std::vector<DirtyLeaf> dilated(const std::vector<DirtyLeaf>& dirty) {
  openvdb::MaskTree mask(false);
  for (const DirtyLeaf& d : dirty) {
    auto* leaf = mask.touchLeaf(d.origin);
    auto voxels = leaf->getValueMask();
    voxels |= d.voxels;
    leaf->setValueMask(voxels);
  }
  openvdb::tools::dilateActiveValues(mask, 1, openvdb::tools::NN_FACE,
                                     openvdb::tools::IGNORE_TILES);
  std::vector<DirtyLeaf> out;
  out.reserve(mask.leafCount());
  for (auto it = mask.cbeginLeaf(); it; ++it) out.push_back({it->origin(), it->getValueMask()});
  return out;
}

}  // namespace

// What the previous frame was made of.
struct FrameSampler::Previous {
  double iso = 0.0;
  BlendingGraph blending;
  ContactOptions contact;
  std::unique_ptr<SceneField> gradients;  // under `contact ... smooth R` only
  std::vector<std::string> names;
  std::vector<openvdb::Vec3s> colours;
  std::vector<Vec3> colourValues;                   // colours in double, for blendColours
  std::vector<std::vector<Primitive>> primitives;   // per component, in rank order
  std::vector<std::vector<Vec3>> motions;           // their velocity offsets
  SceneMotion motion;
  UniformGrid componentIndex;                       // components' influence boxes
};

FrameSampler::FrameSampler(SamplerOptions options) : options_(options) {
  CLAY_CHECK(options.voxelSize > 0.0 && std::isfinite(options.voxelSize));
  CLAY_CHECK(options.halfWidth >= 1.0);
}

FrameSampler::~FrameSampler() = default;

openvdb::math::Transform::Ptr FrameSampler::transform() const {
  return openvdb::math::Transform::createLinearTransform(options_.voxelSize);
}

SampleStats FrameSampler::sampleFull(const Scene& scene, const SceneMotion* motion) {
  return resample(scene, motion ? *motion : stillMotion(scene), "full resample requested");
}

std::optional<std::string> FrameSampler::structuralChange(const Scene& scene) const {
  const Previous* p = previous_.get();
  if (!p) return "first frame";
  if (scene.iso != p->iso) return "the isovalue changed";
  if (scene.components.size() != p->names.size()) return "the component list changed";
  for (size_t c = 0; c < p->names.size(); ++c) {
    if (scene.components[c].name != p->names[c]) return "the component list changed";
    const Colour& k = scene.components[c].colour;
    if (openvdb::Vec3s(float(k.r), float(k.g), float(k.b)) != p->colours[c]) {
      return "a component's colour changed";
    }
  }
  if (!(scene.blending == p->blending)) return "the blending graph changed";
  if (scene.contact != p->contact) return "the contact rule changed";
  if (fractionBitsOf(scene) != sums_->fractionBits()) {
    return "strengths changed the fixed-point scale";
  }
  return std::nullopt;
}

void FrameSampler::remember(const Scene& scene, const SceneMotion& motion) {
  auto p = std::make_unique<Previous>();
  p->iso = scene.iso;
  p->blending = scene.blending;
  p->contact = scene.contact;
  // The rim blend's range is a distance, so it needs the components' gradients, which the
  // sums do not hold: they come from the primitives, at the voxels that need them.
  if (p->contact.smooth > 0.0) p->gradients = std::make_unique<SceneField>(scene);
  p->names = scene.componentNames();
  p->primitives.assign(scene.components.size(), {});
  p->motions.assign(scene.components.size(), {});
  p->motion = motion;
  std::vector<Aabb> boxes(scene.components.size());
  for (size_t c = 0; c < scene.components.size(); ++c) {
    const auto& comp = scene.components[c];
    p->colours.emplace_back(float(comp.colour.r), float(comp.colour.g), float(comp.colour.b));
    p->colourValues.emplace_back(p->colours.back()[0], p->colours.back()[1], p->colours.back()[2]);
    for (std::uint32_t k = 0; k < comp.primitiveCount; ++k) {
      const Primitive& prim = scene.primitives[comp.firstPrimitive + k];
      p->primitives[c].push_back(prim);
      p->motions[c].push_back(motion.offset[comp.firstPrimitive + k]);
      boxes[c].extend(prim.bounds());
    }
  }
  p->componentIndex.build(boxes);
  previous_ = std::move(p);
  frame_.meta = frames::sceneMetadata(scene);
}

void FrameSampler::resetGrids() {
  const auto make = [&](auto grid) {
    grid->setTransform(transform());
    return grid;
  };
  const GridSet& g = options_.grids;
  const float w = static_cast<float>(options_.halfWidth * options_.voxelSize);
  frame_.field = make(openvdb::FloatGrid::create(0.0f));
  union_ = g.band() ? make(openvdb::FloatGrid::create(0.0f)) : nullptr;
  frame_.component = g.component ? make(openvdb::Int32Grid::create(-1)) : nullptr;
  frame_.colour = g.colour ? make(openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f))) : nullptr;
  frame_.velocity = g.velocity ? make(openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f))) : nullptr;
  frame_.surface = g.surface ? make(openvdb::FloatGrid::create(w)) : nullptr;
  frame_.density = g.density ? make(openvdb::FloatGrid::create(0.0f)) : nullptr;
  if (frame_.velocity) frame_.velocity->setVectorType(openvdb::VEC_CONTRAVARIANT_RELATIVE);
  if (frame_.surface) frame_.surface->setGridClass(openvdb::GRID_LEVEL_SET);
  if (frame_.density) frame_.density->setGridClass(openvdb::GRID_FOG_VOLUME);
}

SampleStats FrameSampler::resample(const Scene& scene, const SceneMotion& motion,
                                   std::string reason) {
  CLAY_CHECK(motion.offset.size() == scene.primitives.size() &&
             motion.linear.size() == scene.components.size());
  const auto t0 = Clock::now();
  std::vector<PrimitiveChange> changes;
  changes.reserve(scene.primitives.size());
  SampleStats stats;
  for (size_t c = 0; c < scene.components.size(); ++c) {
    const auto& comp = scene.components[c];
    for (std::uint32_t k = 0; k < comp.primitiveCount; ++k) {
      const Primitive& p = scene.primitives[comp.firstPrimitive + k];
      const Vec3 w = options_.grids.velocity ? motion.offset[comp.firstPrimitive + k] : Vec3::Zero();
      changes.push_back({static_cast<int>(c), nullptr, &p, Vec3::Zero(), w});
      stats.fullEstimate += estimatedVoxels(p, options_.voxelSize);
    }
  }
  sums_ = std::make_unique<ComponentSums>(options_.voxelSize, fractionBitsOf(scene),
                                          scene.components.size());
  const auto dirty = sums_->apply(changes);
  resetGrids();
  remember(scene, motion);
  stats.full = true;
  stats.fullReason = std::move(reason);
  stats.changedPrimitives = changes.size();
  stats.evaluations = sums_->lastEvaluations();
  stats.sumsSeconds = secondsSince(t0);
  refresh(dirty, stats);
  return stats;
}

std::vector<PrimitiveChange> FrameSampler::changesFrom(const Scene& scene, const SceneMotion& motion,
                                                       SampleStats& stats) const {
  const Previous& prev = *previous_;
  const bool velocity = options_.grids.velocity;
  std::vector<PrimitiveChange> changes;
  for (size_t c = 0; c < scene.components.size(); ++c) {
    const auto& comp = scene.components[c];
    const auto& old = prev.primitives[c];
    // A component whose rigid motion changed changes the velocity of all its voxels.
    const bool turned =
        velocity && (motion.linear[c] != prev.motion.linear[c] ||
                     (!motion.linear[c].isZero(0.0) && motion.centre[c] != prev.motion.centre[c]));
    const size_t n = std::max<size_t>(old.size(), comp.primitiveCount);
    for (size_t k = 0; k < n; ++k) {
      const Primitive* before = k < old.size() ? &old[k] : nullptr;
      const Primitive* after =
          k < comp.primitiveCount ? &scene.primitives[comp.firstPrimitive + k] : nullptr;
      const Vec3 wBefore = before && velocity ? prev.motions[c][k] : Vec3::Zero();
      const Vec3 wAfter =
          after && velocity ? motion.offset[comp.firstPrimitive + k] : Vec3::Zero();
      if (before && after && !turned && wBefore == wAfter && samePrimitive(*before, *after)) {
        continue;
      }
      changes.push_back({static_cast<int>(c), before, after, wBefore, wAfter});
      if (before) stats.updateEstimate += estimatedVoxels(*before, options_.voxelSize);
      if (after) stats.updateEstimate += estimatedVoxels(*after, options_.voxelSize);
    }
    for (std::uint32_t k = 0; k < comp.primitiveCount; ++k) {
      stats.fullEstimate += estimatedVoxels(scene.primitives[comp.firstPrimitive + k],
                                            options_.voxelSize);
    }
  }
  return changes;
}

SampleStats FrameSampler::update(const Scene& scene, const SceneMotion* motionIn) {
  const SceneMotion still = motionIn ? SceneMotion{} : stillMotion(scene);
  const SceneMotion& motion = motionIn ? *motionIn : still;
  if (options_.policy == UpdatePolicy::Full) {
    return resample(scene, motion, "full resample requested");
  }
  if (auto reason = structuralChange(scene)) return resample(scene, motion, *reason);

  // Why this is exact: every value of a voxel is a function of the component sums at that
  // voxel and at its six neighbours (and of the blending graph, isovalue, colours and the
  // components' rigid motions, which are compared above or in changesFrom). A component's
  // sums at a voxel add the contributions of the primitives whose area of influence holds
  // the voxel centre. A primitive that did not change contributes the same everywhere, and a
  // changed one contributes only inside its old and new areas of influence. So outside the
  // union of those areas, dilated by one voxel, nothing changes; inside it the integer sums
  // are updated exactly (component_sums.h) and every value is recomputed.
  SampleStats stats;
  const auto changes = changesFrom(scene, motion, stats);
  stats.changedPrimitives = changes.size();
  if (changes.empty()) {
    stats.activeVoxels = frame_.field->activeVoxelCount();
    return stats;
  }
  if (options_.policy == UpdatePolicy::Auto && stats.updateEstimate >= stats.fullEstimate) {
    SampleStats full = resample(scene, motion, "cheaper than an update");
    full.updateEstimate = stats.updateEstimate;
    return full;
  }
  const auto t0 = Clock::now();
  const auto dirty = sums_->apply(changes);  // reads the old primitives: before remember
  remember(scene, motion);
  stats.evaluations = sums_->lastEvaluations();
  stats.sumsSeconds = secondsSince(t0);
  refresh(dirty, stats);
  return stats;
}

void FrameSampler::refresh(const std::vector<DirtyLeaf>& sumsDirty, SampleStats& stats) {
  const std::vector<DirtyLeaf> dirty = dilated(sumsDirty);
  const GridSet& g = options_.grids;
  // Tree topology changes only outside the parallel loops.
  std::vector<CombineLeaves> combine(dirty.size());
  std::vector<BandLeaves> band(dirty.size());
  for (size_t t = 0; t < dirty.size(); ++t) {
    const Coord& o = dirty[t].origin;
    combine[t].field = frame_.field->tree().touchLeaf(o);
    if (union_) combine[t].unionField = union_->tree().touchLeaf(o);
    if (frame_.component) combine[t].component = frame_.component->tree().touchLeaf(o);
    if (frame_.colour) combine[t].colour = frame_.colour->tree().touchLeaf(o);
    if (frame_.velocity) combine[t].velocity = band[t].velocity = frame_.velocity->tree().touchLeaf(o);
    if (frame_.surface) band[t].surface = frame_.surface->tree().touchLeaf(o);
    if (frame_.density) band[t].density = frame_.density->tree().touchLeaf(o);
  }
  const Previous& prev = *previous_;
  const CombineContext context{*sums_,         prev.componentIndex, prev.blending,
                               prev.iso,       options_.rule,       options_.voxelSize,
                               prev.colourValues, g.velocity ? &prev.motion : nullptr,
                               prev.contact,   prev.gradients.get()};
  auto t0 = Clock::now();
  std::atomic<std::uint64_t> combined{0};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, dirty.size()), [&](const auto& r) {
    CombineScratch scratch;
    std::uint64_t local = 0;
    for (size_t t = r.begin(); t != r.end(); ++t) {
      local += combineLeaf(context, dirty[t].origin, dirty[t].voxels, combine[t], scratch);
    }
    combined += local;
  });
  stats.combinedVoxels = combined;
  stats.combineSeconds = secondsSince(t0);
  t0 = Clock::now();
  if (g.band()) {
    const BandContext bandContext{union_->tree(), prev.iso, options_.voxelSize, options_.halfWidth};
    tbb::parallel_for(tbb::blocked_range<size_t>(0, dirty.size()), [&](const auto& r) {
      for (size_t t = r.begin(); t != r.end(); ++t) {
        bandLeaf(bandContext, dirty[t].origin, dirty[t].voxels, band[t]);
      }
    });
  }
  // Leaves left without active voxels go, and internal nodes left without leaves become
  // background tiles, as in a fresh sample; constant ones become tiles.
  for (size_t t = 0; t < dirty.size(); ++t) {
    if (!combine[t].field->isEmpty()) continue;
    const Coord& o = dirty[t].origin;
    removeLeaf(frame_.field->tree(), o);
    if (union_) removeLeaf(union_->tree(), o);
    if (frame_.component) removeLeaf(frame_.component->tree(), o);
    if (frame_.colour) removeLeaf(frame_.colour->tree(), o);
  }
  openvdb::tools::pruneInactive(frame_.field->tree());
  if (union_) openvdb::tools::pruneInactive(union_->tree());
  if (frame_.component) openvdb::tools::pruneInactive(frame_.component->tree());
  if (frame_.colour) openvdb::tools::pruneInactive(frame_.colour->tree());
  if (frame_.velocity) openvdb::tools::pruneInactive(frame_.velocity->tree());
  if (frame_.surface) openvdb::tools::pruneLevelSet(frame_.surface->tree());
  if (frame_.density) {
    openvdb::tools::pruneInactive(frame_.density->tree());
    openvdb::tools::prune(frame_.density->tree());
  }
  stats.bandSeconds = secondsSince(t0);
  stats.activeVoxels = frame_.field->activeVoxelCount();
}

}  // namespace clay::vdb
