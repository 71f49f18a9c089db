#include "vdb/frame_sampler.h"

#include <fmt/format.h>
#include <openvdb/tools/Prune.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>

#include "core/spatial_index.h"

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
  if (fractionBitsOf(scene) != sums_->fractionBits()) {
    return "strengths changed the fixed-point scale";
  }
  return std::nullopt;
}

void FrameSampler::remember(const Scene& scene) {
  sampled_ = true;
  iso_ = scene.iso;
  blending_ = scene.blending;
  names_ = scene.componentNames();
  colours_.clear();
  primitives_.assign(scene.components.size(), {});
  std::vector<Aabb> boxes(scene.components.size());
  for (size_t c = 0; c < scene.components.size(); ++c) {
    const auto& comp = scene.components[c];
    colours_.emplace_back(float(comp.colour.r), float(comp.colour.g), float(comp.colour.b));
    for (std::uint32_t k = 0; k < comp.primitiveCount; ++k) {
      const Primitive& p = scene.primitives[comp.firstPrimitive + k];
      primitives_[c].push_back(p);
      boxes[c].extend(p.bounds());
    }
  }
  componentIndex_.build(boxes);
}

SampleStats FrameSampler::resample(const Scene& scene, std::string reason) {
  std::vector<PrimitiveChange> changes;
  changes.reserve(scene.primitives.size());
  for (size_t c = 0; c < scene.components.size(); ++c) {
    const auto& comp = scene.components[c];
    for (std::uint32_t k = 0; k < comp.primitiveCount; ++k) {
      const Primitive& p = scene.primitives[comp.firstPrimitive + k];
      changes.push_back({static_cast<std::uint32_t>(c), nullptr, &p});
    }
  }
  sums_ = std::make_unique<ComponentSums>(options_.voxelSize, fractionBitsOf(scene),
                                          scene.components.size());
  const auto dirty = sums_->apply(changes);
  grids_.density = openvdb::FloatGrid::create(0.0f);
  grids_.component = openvdb::Int32Grid::create(-1);
  grids_.colour = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
  grids_.density->setTransform(transform());
  grids_.component->setTransform(transform());
  grids_.colour->setTransform(transform());
  remember(scene);

  SampleStats stats;
  stats.full = true;
  stats.fullReason = std::move(reason);
  stats.changedPrimitives = changes.size();
  stats.evaluations = sums_->lastEvaluations();
  stats.combinedVoxels = combine(dirty);
  stats.activeVoxels = grids_.density->activeVoxelCount();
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
      changes.push_back({static_cast<std::uint32_t>(c), before, after});
    }
  }
  SampleStats stats;
  stats.changedPrimitives = changes.size();
  if (changes.empty()) {
    stats.activeVoxels = grids_.density->activeVoxelCount();
    return stats;
  }
  const auto dirty = sums_->apply(changes);  // reads the old primitives: before remember
  remember(scene);
  stats.evaluations = sums_->lastEvaluations();
  stats.combinedVoxels = combine(dirty);
  stats.activeVoxels = grids_.density->activeVoxelCount();
  return stats;
}

std::uint64_t FrameSampler::combine(const std::vector<DirtyLeaf>& dirty) {
  using FloatLeaf = openvdb::FloatTree::LeafNodeType;
  using IntLeaf = openvdb::Int32Tree::LeafNodeType;
  using ColourLeaf = openvdb::Vec3STree::LeafNodeType;
  auto& densityTree = grids_.density->tree();
  auto& componentTree = grids_.component->tree();
  auto& colourTree = grids_.colour->tree();
  struct Target {
    FloatLeaf* density;
    IntLeaf* component;
    ColourLeaf* colour;
  };
  std::vector<Target> targets;
  targets.reserve(dirty.size());
  for (const DirtyLeaf& d : dirty) {
    targets.push_back({densityTree.touchLeaf(d.origin), componentTree.touchLeaf(d.origin),
                       colourTree.touchLeaf(d.origin)});
  }

  const double h = options_.voxelSize;
  const double iso = iso_;
  const BlendingRule rule = options_.rule;
  std::atomic<std::uint64_t> combined{0};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, dirty.size()), [&](const auto& r) {
    std::vector<const SumLeaf*> sums;
    std::vector<std::uint32_t> owners;
    std::vector<ComponentTerm> terms;
    std::vector<std::uint32_t> start(FloatLeaf::SIZE + 1);
    for (size_t t = r.begin(); t != r.end(); ++t) {
      const Coord& o = dirty[t].origin;
      // A component with a voxel here has a primitive box holding that voxel's centre.
      Aabb box;
      box.extend(Vec3((o.x() - 1) * h, (o.y() - 1) * h, (o.z() - 1) * h));
      box.extend(Vec3((o.x() + 8) * h, (o.y() + 8) * h, (o.z() + 8) * h));
      sums.clear();
      owners.clear();
      FloatLeaf::NodeMaskType influenced;
      for (std::uint32_t c : componentIndex_.query(box)) {
        if (const SumLeaf* leaf = sums_->tree(c).probeConstLeaf(o)) {
          sums.push_back(leaf);
          owners.push_back(c);
          influenced |= leaf->getValueMask();
        }
      }
      // Outside the dirty voxels nothing changed, values nor activity.
      FloatLeaf::NodeMaskType todo = influenced, gone = dirty[t].voxels;
      todo &= dirty[t].voxels;
      gone -= influenced;
      combined += todo.countOn();
      Target& target = targets[t];
      float* density = target.density->buffer().data();
      std::int32_t* component = target.component->buffer().data();
      openvdb::Vec3s* colour = target.colour->buffer().data();
      for (auto it = gone.beginOn(); it; ++it) {
        density[it.pos()] = 0.0f;
        component[it.pos()] = -1;
        colour[it.pos()] = openvdb::Vec3s(0.0f);
      }
      // Each voxel's terms, in component order, gathered leaf by leaf over the voxels each
      // component influences (a voxel sees few of the components whose leaves are here).
      std::fill(start.begin(), start.end(), 0u);
      for (const SumLeaf* leaf : sums) {
        FloatLeaf::NodeMaskType mine = leaf->getValueMask();
        mine &= todo;
        for (auto it = mine.beginOn(); it; ++it) ++start[it.pos() + 1];
      }
      for (size_t n = 0; n < FloatLeaf::SIZE; ++n) start[n + 1] += start[n];
      terms.resize(start[FloatLeaf::SIZE]);
      for (size_t k = 0; k < sums.size(); ++k) {
        FloatLeaf::NodeMaskType mine = sums[k]->getValueMask();
        mine &= todo;
        const std::int64_t* acc = sums[k]->buffer().data();
        for (auto it = mine.beginOn(); it; ++it) {
          ComponentTerm& term = terms[start[it.pos()]++];
          term.component = owners[k];
          term.f = sums_->toField(fixedSum(acc[it.pos()]));
        }
      }
      // start[n] now ends voxel n's terms; they begin where voxel n - 1's end.
      for (auto it = todo.beginOn(); it; ++it) {
        const openvdb::Index n = it.pos();
        const ComponentTerm* first = terms.data() + (n == 0 ? 0 : start[n - 1]);
        const size_t count = start[n] - (n == 0 ? 0 : start[n - 1]);
        if (count == 1) {
          // A lone component: its own field, winner and colour (what combineTerms and the
          // weighted mean give, without their rounding).
          const bool positive = first[0].f > 0.0;
          density[n] = positive ? static_cast<float>(first[0].f) : 0.0f;
          component[n] = positive ? static_cast<std::int32_t>(first[0].component) : -1;
          colour[n] = positive ? colours_[first[0].component] : openvdb::Vec3s(0.0f);
          continue;
        }
        const FieldSample s = combineTerms<false>(first, count, blending_, iso, rule);
        double weight = 0.0;
        openvdb::Vec3d mix(0.0);
        for (const ComponentTerm* term = first; term != first + count; ++term) {
          if (term->f > 0.0) {
            weight += term->f;
            mix += term->f * openvdb::Vec3d(colours_[term->component]);
          }
        }
        density[n] = static_cast<float>(s.value);
        component[n] = s.component;
        colour[n] = weight > 0.0 ? openvdb::Vec3s(mix / weight) : openvdb::Vec3s(0.0f);
      }
      target.density->setValueMask(influenced);
      target.component->setValueMask(influenced);
      target.colour->setValueMask(influenced);
    }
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

}  // namespace clay::vdb
