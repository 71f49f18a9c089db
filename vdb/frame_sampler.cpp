#include "vdb/frame_sampler.h"

#include <fmt/format.h>
#include <openvdb/tools/Prune.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>

#include "core/spatial_index.h"
#include "vdb/surface.h"

namespace clay::vdb {
namespace {

using openvdb::Coord;

bool samePrimitive(const Primitive& a, const Primitive& b) {
  return a.generator == b.generator && a.center == b.center && a.end == b.end &&
         a.potential.kind() == b.potential.kind() && a.radius() == b.radius() &&
         a.strength() == b.strength() && a.potential.blobbiness() == b.potential.blobbiness();
}

template <class TreeT>
void removeLeaf(TreeT& tree, const Coord& origin) {
  delete tree.template stealNode<typename TreeT::LeafNodeType>(origin, tree.background(), false);
}

// The fixed-point scale of a scene's component sums (see ComponentSums::fractionBitsFor).
int fractionBitsOf(const Scene& scene) {
  std::vector<double> sums(scene.components.size(), 0.0);
  std::vector<std::uint32_t> counts(scene.components.size(), 0);
  for (size_t c = 0; c < scene.components.size(); ++c) {
    const auto& comp = scene.components[c];
    counts[c] = comp.primitiveCount;
    for (std::uint32_t k = 0; k < comp.primitiveCount; ++k) {
      sums[c] += std::abs(scene.primitives[comp.firstPrimitive + k].strength());
    }
  }
  return ComponentSums::fractionBitsFor(sums, counts);
}

}  // namespace

FrameSampler::FrameSampler(SamplerOptions options) : options_(options) {}

openvdb::math::Transform::Ptr FrameSampler::transform() const {
  return openvdb::math::Transform::createLinearTransform(options_.voxelSize);
}

SampleStats FrameSampler::sampleFull(const Scene& scene) {
  return resample(scene, "full resample requested");
}

std::optional<std::string> FrameSampler::structuralChange(const Scene& scene) const {
  if (!sampled_) return "first frame";
  if (scene.iso != iso_) return "the isovalue changed";
  if (scene.components.size() != names_.size()) return "the component list changed";
  for (size_t c = 0; c < names_.size(); ++c) {
    if (scene.components[c].name != names_[c]) return "the component list changed";
    const Colour& k = scene.components[c].colour;
    if (openvdb::Vec3s(float(k.r), float(k.g), float(k.b)) != colours_[c]) {
      return "a component's colour changed";
    }
  }
  if (!(scene.blending == blending_)) return "the blending graph changed";
  if (scene.contact != contact_) return "the contact rule changed";
  if (fractionBitsOf(scene) != sums_->fractionBits()) {
    return "strengths changed the fixed-point scale";
  }
  return std::nullopt;
}

void FrameSampler::remember(const Scene& scene) {
  sampled_ = true;
  iso_ = scene.iso;
  blending_ = scene.blending;
  contact_ = scene.contact;
  // The rim blend's range is a distance, so it needs the components' gradients, which the
  // sums do not hold: they come from the primitives, at the voxels that need them.
  gradientField_.reset();
  if (contact_.smooth > 0.0) gradientField_ = std::make_unique<SceneField>(scene);
  names_ = scene.componentNames();
  colours_.clear();
  colourValues_.clear();
  primitives_.assign(scene.components.size(), {});
  std::vector<Aabb> boxes(scene.components.size());
  for (size_t c = 0; c < scene.components.size(); ++c) {
    const auto& comp = scene.components[c];
    colours_.emplace_back(float(comp.colour.r), float(comp.colour.g), float(comp.colour.b));
    colourValues_.emplace_back(colours_.back()[0], colours_.back()[1], colours_.back()[2]);
    for (std::uint32_t k = 0; k < comp.primitiveCount; ++k) {
      const Primitive& p = scene.primitives[comp.firstPrimitive + k];
      primitives_[c].push_back(p);
      boxes[c].extend(p.bounds());
    }
  }
  componentIndex_.build(boxes);
  frame_.meta.iso = scene.iso;
  frame_.meta.components = names_;
  frame_.meta.blendable = scene.blending.pairs();
}

void FrameSampler::rebuildSurface() {
  if (options_.surface) frame_.surface = surfaceFromDensity(*frame_.density, iso_, options_.halfWidth);
}

SampleStats FrameSampler::resample(const Scene& scene, std::string reason) {
  std::vector<PrimitiveChange> changes;
  changes.reserve(scene.primitives.size());
  for (size_t c = 0; c < scene.components.size(); ++c) {
    const auto& comp = scene.components[c];
    for (std::uint32_t k = 0; k < comp.primitiveCount; ++k) {
      const Primitive& p = scene.primitives[comp.firstPrimitive + k];
      changes.push_back({static_cast<int>(c), nullptr, &p});
    }
  }
  sums_ = std::make_unique<ComponentSums>(options_.voxelSize, fractionBitsOf(scene),
                                          scene.components.size());
  const auto dirty = sums_->apply(changes);
  frame_.density = openvdb::FloatGrid::create(0.0f);
  frame_.component = openvdb::Int32Grid::create(-1);
  frame_.colour = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
  frame_.density->setTransform(transform());
  frame_.component->setTransform(transform());
  frame_.colour->setTransform(transform());
  remember(scene);

  SampleStats stats;
  stats.full = true;
  stats.fullReason = std::move(reason);
  stats.changedPrimitives = changes.size();
  stats.evaluations = sums_->lastEvaluations();
  stats.combinedVoxels = combine(dirty);
  stats.activeVoxels = frame_.density->activeVoxelCount();
  rebuildSurface();
  return stats;
}

SampleStats FrameSampler::update(const Scene& scene) {
  if (auto reason = structuralChange(scene)) return resample(scene, *reason);

  // Why this is exact: the value, winner and colour at a voxel are a function of the
  // component sums at that voxel (and of the blending graph, isovalue and colours, which
  // are unchanged here). A component's sum at a voxel is the sum of the contributions of
  // the primitives whose area of influence holds the voxel centre. A primitive that did not
  // change contributes the same everywhere, and a changed one contributes only inside its
  // old and new areas of influence. So outside the union of those areas no sum changes and
  // nothing needs evaluating; inside it the integer sums are updated exactly (see
  // component_sums.h) and every voxel of the touched leaves is recombined.
  std::vector<PrimitiveChange> changes;
  for (size_t c = 0; c < scene.components.size(); ++c) {
    const auto& comp = scene.components[c];
    const auto& old = primitives_[c];
    const size_t n = std::max<size_t>(old.size(), comp.primitiveCount);
    for (size_t k = 0; k < n; ++k) {
      const Primitive* before = k < old.size() ? &old[k] : nullptr;
      const Primitive* after =
          k < comp.primitiveCount ? &scene.primitives[comp.firstPrimitive + k] : nullptr;
      if (before && after && samePrimitive(*before, *after)) continue;
      changes.push_back({static_cast<int>(c), before, after});
    }
  }
  SampleStats stats;
  stats.changedPrimitives = changes.size();
  if (changes.empty()) {
    stats.activeVoxels = frame_.density->activeVoxelCount();
    return stats;
  }
  const auto dirty = sums_->apply(changes);  // reads the old primitives: before remember
  remember(scene);
  stats.evaluations = sums_->lastEvaluations();
  stats.combinedVoxels = combine(dirty);
  stats.activeVoxels = frame_.density->activeVoxelCount();
  rebuildSurface();
  return stats;
}

struct FrameSampler::LeafTargets {
  openvdb::FloatTree::LeafNodeType* density;
  openvdb::Int32Tree::LeafNodeType* component;
  openvdb::Vec3STree::LeafNodeType* colour;
};

// A thread's buffers for combineLeaf, kept between leaves.
struct FrameSampler::CombineScratch {
  std::vector<const SumLeaf*> sums;
  std::vector<int> owners;
  std::vector<ComponentTerm> terms;
  std::vector<std::uint32_t> start = std::vector<std::uint32_t>(SumLeaf::SIZE + 1);
};

std::uint64_t FrameSampler::combine(const std::vector<DirtyLeaf>& dirty) {
  auto& densityTree = frame_.density->tree();
  auto& componentTree = frame_.component->tree();
  auto& colourTree = frame_.colour->tree();
  // Tree topology changes only outside the parallel loop.
  std::vector<LeafTargets> targets;
  targets.reserve(dirty.size());
  for (const DirtyLeaf& d : dirty) {
    targets.push_back({densityTree.touchLeaf(d.origin), componentTree.touchLeaf(d.origin),
                       colourTree.touchLeaf(d.origin)});
  }
  std::atomic<std::uint64_t> combined{0};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, dirty.size()), [&](const auto& r) {
    CombineScratch scratch;
    std::uint64_t local = 0;
    for (size_t t = r.begin(); t != r.end(); ++t) local += combineLeaf(dirty[t], targets[t], scratch);
    combined += local;
  });
  for (size_t t = 0; t < dirty.size(); ++t) {
    if (targets[t].density->isEmpty()) {
      removeLeaf(densityTree, dirty[t].origin);
      removeLeaf(componentTree, dirty[t].origin);
      removeLeaf(colourTree, dirty[t].origin);
    }
  }
  // Internal nodes left without leaves become background tiles, as in a fresh sample.
  openvdb::tools::pruneInactive(densityTree);
  openvdb::tools::pruneInactive(componentTree);
  openvdb::tools::pruneInactive(colourTree);
  return combined;
}

std::uint64_t FrameSampler::combineLeaf(const DirtyLeaf& dirty, const LeafTargets& target,
                                        CombineScratch& scratch) const {
  using Mask = SumLeaf::NodeMaskType;
  const double h = options_.voxelSize;
  const Coord& o = dirty.origin;
  // 1. The components with sums here: each has a primitive box holding a voxel centre here.
  Aabb box;
  box.extend(Vec3((o.x() - 1) * h, (o.y() - 1) * h, (o.z() - 1) * h));
  box.extend(Vec3((o.x() + 8) * h, (o.y() + 8) * h, (o.z() + 8) * h));
  scratch.sums.clear();
  scratch.owners.clear();
  Mask influenced;
  for (std::uint32_t c : componentIndex_.query(box)) {
    if (const SumLeaf* leaf = sums_->tree(c).probeConstLeaf(o)) {
      scratch.sums.push_back(leaf);
      scratch.owners.push_back(static_cast<int>(c));
      influenced |= leaf->getValueMask();
    }
  }
  // 2. Outside the dirty voxels nothing changed, values nor activity; dirty voxels no
  // component influences any more go back to the background.
  Mask todo = influenced, gone = dirty.voxels;
  todo &= dirty.voxels;
  gone -= influenced;
  float* density = target.density->buffer().data();
  std::int32_t* component = target.component->buffer().data();
  openvdb::Vec3s* colour = target.colour->buffer().data();
  for (auto it = gone.beginOn(); it; ++it) {
    density[it.pos()] = 0.0f;
    component[it.pos()] = -1;
    colour[it.pos()] = openvdb::Vec3s(0.0f);
  }
  // 3. Each voxel's terms, in component order, gathered leaf by leaf over the voxels each
  // component influences (a voxel sees few of the components whose leaves are here).
  auto& start = scratch.start;
  std::fill(start.begin(), start.end(), 0u);
  for (const SumLeaf* leaf : scratch.sums) {
    Mask mine = leaf->getValueMask();
    mine &= todo;
    for (auto it = mine.beginOn(); it; ++it) ++start[it.pos() + 1];
  }
  for (size_t n = 0; n < SumLeaf::SIZE; ++n) start[n + 1] += start[n];
  scratch.terms.resize(start[SumLeaf::SIZE]);
  for (size_t k = 0; k < scratch.sums.size(); ++k) {
    Mask mine = scratch.sums[k]->getValueMask();
    mine &= todo;
    const std::int64_t* acc = scratch.sums[k]->buffer().data();
    for (auto it = mine.beginOn(); it; ++it) {
      ComponentTerm& term = scratch.terms[start[it.pos()]++];
      term.component = scratch.owners[k];
      term.f = sums_->toField(fixedSum(acc[it.pos()]));
      if (gradientField_) term.g = term.rimGradient = Vec3::Zero();
    }
  }
  // 4. The ABC value, winner and colour of each voxel; start[n] now ends voxel n's terms,
  // which begin where voxel n - 1's end.
  for (auto it = todo.beginOn(); it; ++it) {
    const openvdb::Index n = it.pos();
    ComponentTerm* first = scratch.terms.data() + (n == 0 ? 0 : start[n - 1]);
    const size_t count = start[n] - (n == 0 ? 0 : start[n - 1]);
    if (gradientField_ && count > 1) {
      const Coord c = o + SumLeaf::offsetToLocalCoord(n);
      gradientField_->addGradients(Vec3(c.x() * h, c.y() * h, c.z() * h), first, count);
    }
    const FieldSample s =
        combineTerms<false>(first, count, blending_, iso_, options_.rule, contact_);
    density[n] = static_cast<float>(s.value);
    component[n] = s.component;
    const auto mix = blendColours(first, count, colourValues_.data());
    colour[n] = mix ? openvdb::Vec3s(float(mix->x()), float(mix->y()), float(mix->z()))
                    : openvdb::Vec3s(0.0f);
  }
  target.density->setValueMask(influenced);
  target.component->setValueMask(influenced);
  target.colour->setValueMask(influenced);
  return todo.countOn();
}

}  // namespace clay::vdb
