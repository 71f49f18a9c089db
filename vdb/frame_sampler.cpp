// SPDX-License-Identifier: Apache-2.0
#include "vdb/frame_sampler.h"

#include <openvdb/tools/Prune.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>

#include "core/check.h"
#include "core/stopwatch.h"
#include "vdb/leaf_bounds.h"
#include "vdb/leaf_influence.h"
#include "vdb/leaf_pass.h"
#include "vdb/union_band.h"
#include "vdb/voxel_combine.h"

namespace clay::vdb {
namespace {

using openvdb::Coord;
using Clock = std::chrono::steady_clock;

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

// The fixed-point scale of a scene's component sums (see FixedPoint::fractionBitsFor).
int fractionBitsOf(const Scene& scene) {
  std::vector<std::uint32_t> counts;
  for (const auto& comp : scene.components) counts.push_back(comp.primitiveCount);
  return FixedPoint::fractionBitsFor(strengthSums(scene), counts);
}

// The work of re-evaluating `leaves` (all of them when null): their primitives, 512 voxels
// each at most.
std::uint64_t leafWork(const LeafInfluence& influence, const std::vector<Coord>* leaves) {
  std::uint64_t pairs = 0;
  if (!leaves) {
    for (std::size_t k = 0; k < influence.leafCount(); ++k) {
      pairs += static_cast<std::uint64_t>(influence.end(k) - influence.begin(k));
    }
  } else {
    for (const Coord& o : *leaves) {
      const std::size_t k = influence.find(o);
      if (k != LeafInfluence::npos) {
        pairs += static_cast<std::uint64_t>(influence.end(k) - influence.begin(k));
      }
    }
  }
  return pairs * 512;
}

void sortUnique(std::vector<Coord>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

// The leaves within two face steps of `dirty` (sorted): the pass evaluates the dirty ones,
// the faces of their neighbours next to them, and for those faces' band the neighbours'
// own neighbours (vdb/leaf_pass.h), so each is looked up in the influence.
std::vector<Coord> withinTwoSteps(const std::vector<Coord>& dirty) {
  constexpr int d = static_cast<int>(SumLeaf::DIM);
  static const Coord kSteps[7] = {Coord(0, 0, 0),  Coord(d, 0, 0), Coord(-d, 0, 0), Coord(0, d, 0),
                                  Coord(0, -d, 0), Coord(0, 0, d), Coord(0, 0, -d)};
  std::vector<Coord> out;
  out.reserve(dirty.size() * 25);
  for (const Coord& o : dirty) {
    for (const Coord& a : kSteps) {
      for (const Coord& b : kSteps) out.push_back(o + a + b);
    }
  }
  sortUnique(out);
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
  std::vector<Vec3> colourValues;                  // colours in double, for blendColours
  std::vector<std::vector<Primitive>> primitives;  // per component, in rank order
  std::vector<std::vector<Vec3>> motions;          // their velocity offsets
  SceneMotion motion;
  int fractionBits = 0;
  std::vector<int> componentOf;  // per primitive of the scene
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
  if (fractionBitsOf(scene) != p->fractionBits) {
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
  p->fractionBits = fractionBitsOf(scene);
  p->componentOf.resize(scene.primitives.size());
  for (size_t c = 0; c < scene.components.size(); ++c) {
    const auto& comp = scene.components[c];
    p->colours.emplace_back(float(comp.colour.r), float(comp.colour.g), float(comp.colour.b));
    p->colourValues.emplace_back(p->colours.back()[0], p->colours.back()[1], p->colours.back()[2]);
    for (std::uint32_t k = 0; k < comp.primitiveCount; ++k) {
      const Primitive& prim = scene.primitives[comp.firstPrimitive + k];
      p->primitives[c].push_back(prim);
      p->motions[c].push_back(motion.offset[comp.firstPrimitive + k]);
      p->componentOf[comp.firstPrimitive + k] = static_cast<int>(c);
    }
  }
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
  frame_.field = g.field ? make(openvdb::FloatGrid::create(0.0f)) : nullptr;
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
  SampleStats stats;
  const auto t0 = Clock::now();
  const LeafInfluence influence(scene, options_.voxelSize);
  stats.sumsSeconds = secondsSince(t0);  // the leaves' lists are the sums stage's start
  stats.fullEstimate = leafWork(influence, nullptr);
  std::vector<Coord> dirty;  // every leaf: LeafInfluence's origins are sorted and unique
  for (std::size_t k = 0; k < influence.leafCount(); ++k) dirty.push_back(influence.origin(k));
  resetGrids();
  remember(scene, motion);
  stats.full = true;
  stats.fullReason = std::move(reason);
  stats.changedPrimitives = scene.primitives.size();
  evaluate(scene, motion, influence, dirty, stats);
  return stats;
}

std::vector<PrimitiveChange> FrameSampler::changesFrom(const Scene& scene,
                                                       const SceneMotion& motion) const {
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
      const Vec3 wAfter = after && velocity ? motion.offset[comp.firstPrimitive + k] : Vec3::Zero();
      if (before && after && !turned && wBefore == wAfter && samePrimitive(*before, *after)) {
        continue;
      }
      changes.push_back({static_cast<int>(c), before, after, wBefore, wAfter});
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

  // Why this is exact: a leaf's bounds and stage-1 and -2 values are a function of the
  // primitives whose boxes reach it (and of the blending graph, isovalue, colours and the
  // components' rigid motions, which are compared above or in changesFrom); its stage-3
  // values also of its neighbours' union field next to it. A primitive that did not change
  // reaches the same leaves with the same contributions, and a changed one reaches only the
  // leaves of its old and new boxes. So outside those leaves and the faces next to them
  // nothing changes; there every value is recomputed as a full resample computes it.
  SampleStats stats;
  const auto changes = changesFrom(scene, motion);
  stats.changedPrimitives = changes.size();
  if (changes.empty()) {
    stats.activeVoxels = activeVoxels();
    return stats;
  }
  std::vector<Coord> dirty;  // reads the old primitives: before remember
  for (const PrimitiveChange& ch : changes) {
    if (ch.before) appendLeafOrigins(*ch.before, options_.voxelSize, dirty);
    if (ch.after) appendLeafOrigins(*ch.after, options_.voxelSize, dirty);
  }
  sortUnique(dirty);
  const auto t0 = Clock::now();
  // Only the leaves the pass looks at are listed, not every leaf of the frame.
  const LeafInfluence influence(scene, options_.voxelSize, withinTwoSteps(dirty));
  stats.sumsSeconds = secondsSince(t0);
  stats.updateEstimate = leafWork(influence, &dirty);
  stats.fullEstimate = 512 * influencePairs(scene, options_.voxelSize);
  // An update also recombines the faces next to its leaves and copies the grids a writer
  // still holds: it must save a tenth of the work to pay.
  if (options_.policy == UpdatePolicy::Auto &&
      10 * stats.updateEstimate >= 9 * stats.fullEstimate) {
    SampleStats full = resample(scene, motion, "cheaper than an update");
    full.updateEstimate = stats.updateEstimate;
    full.sumsSeconds += stats.sumsSeconds;
    return full;
  }
  remember(scene, motion);
  detachShared();
  evaluate(scene, motion, influence, dirty, stats);
  stats.updatedLeaves = std::move(dirty);
  return stats;
}

namespace {

// A grid (or its tree) held outside the sampler is copied before the sampler changes it.
// The count only falls while we look: at worst a copy that was no longer needed.
template <class GridT>
void detach(typename GridT::Ptr& grid) {
  if (!grid) return;
  // constTreePtr() itself holds one reference while it is asked.
  if (grid.use_count() > 1 || grid->constTreePtr().use_count() > 2) grid = grid->deepCopy();
}

}  // namespace

void FrameSampler::detachShared() {
  detach<openvdb::FloatGrid>(frame_.field);
  detach<openvdb::FloatGrid>(frame_.density);
  detach<openvdb::FloatGrid>(frame_.surface);
  detach<openvdb::Vec3SGrid>(frame_.velocity);
  detach<openvdb::Int32Grid>(frame_.component);
  detach<openvdb::Vec3SGrid>(frame_.colour);
}

void FrameSampler::evaluate(const Scene& scene, const SceneMotion& motion,
                            const LeafInfluence& influence, const std::vector<Coord>& dirty,
                            SampleStats& stats) {
  const auto t0 = Clock::now();
  const GridSet& g = options_.grids;
  const Previous& prev = *previous_;
  const SceneMotion* velocities = g.velocity ? &motion : nullptr;
  const LeafBounds bounds(scene, options_.voxelSize, options_.halfWidth, prev.fractionBits,
                          {g.colour || g.component, g.velocity}, velocities, bandLimited(scene));
  const CombineContext combine{scene.primitives,
                               prev.componentOf,
                               FixedPoint(prev.fractionBits),
                               prev.blending,
                               prev.iso,
                               options_.rule,
                               options_.voxelSize,
                               prev.colourValues,
                               velocities,
                               prev.contact,
                               prev.gradients.get()};
  // Without a band grid there is no union field: an empty tree stands in for stage 3.
  const openvdb::FloatTree none(0.0f);
  const BandContext band{union_ ? union_->tree() : none, prev.iso, options_.voxelSize,
                         options_.halfWidth};
  stats.sumsSeconds += secondsSince(t0);
  const auto t1 = Clock::now();
  const PassCounts counts =
      runPass(combine, band, influence, bounds, dirty,
              {frame_, union_.get(), static_cast<float>(options_.halfWidth * options_.voxelSize)});
  stats.combineSeconds = secondsSince(t1);
  const auto t2 = Clock::now();
  pruneGrids();
  stats.bandSeconds = secondsSince(t2);
  stats.evaluations = counts.evaluations;
  stats.combinedVoxels = counts.combinedVoxels;
  stats.faceVoxels = counts.faceVoxels;
  stats.evaluatedLeaves = counts.evaluated;
  stats.insideLeaves = counts.inside;
  stats.outsideLeaves = counts.outside;
  stats.activeVoxels = activeVoxels();
}

std::uint64_t FrameSampler::activeVoxels() const {
  if (frame_.field) return frame_.field->activeVoxelCount();
  std::uint64_t n = 0;
  for (const openvdb::GridBase* grid :
       {static_cast<const openvdb::GridBase*>(frame_.surface.get()),
        static_cast<const openvdb::GridBase*>(frame_.density.get())}) {
    if (grid) n = std::max<std::uint64_t>(n, grid->activeVoxelCount());
  }
  return n;
}

bool FrameSampler::bandLimited(const Scene& scene) const {
  return options_.bandLimit && !options_.grids.field &&
         options_.rule == BlendingRule::Conditional && scene.contact.rule != ContactRule::Overlap &&
         !(scene.contact.smooth > 0.0);
}

void FrameSampler::pruneGrids() {
  // Leaves left without active voxels go, and internal nodes left without leaves become
  // background tiles, as in a fresh sample; constant ones become tiles.
  if (frame_.field) openvdb::tools::pruneInactive(frame_.field->tree());
  if (union_) openvdb::tools::pruneInactive(union_->tree());
  if (frame_.component) openvdb::tools::pruneInactive(frame_.component->tree());
  if (frame_.colour) openvdb::tools::pruneInactive(frame_.colour->tree());
  if (frame_.velocity) openvdb::tools::pruneInactive(frame_.velocity->tree());
  if (frame_.surface) openvdb::tools::pruneLevelSet(frame_.surface->tree());
  if (frame_.density) {
    openvdb::tools::pruneInactive(frame_.density->tree());
    openvdb::tools::prune(frame_.density->tree());
  }
}

}  // namespace clay::vdb
