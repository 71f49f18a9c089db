// SPDX-License-Identifier: Apache-2.0
#include "vdb/leaf_pass.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>

namespace clay::vdb {
namespace {

using openvdb::Coord;
using openvdb::CoordBBox;

constexpr int kDim = 8;
// The six face neighbours, in NeighbourFaces order: -x, +x, -y, +y, -z, +z.
const std::array<Coord, 6> kStep = {Coord(-kDim, 0, 0), Coord(kDim, 0, 0),  Coord(0, -kDim, 0),
                                    Coord(0, kDim, 0),  Coord(0, 0, -kDim), Coord(0, 0, kDim)};

// The voxels of a leaf's layer on side f (0: local x = 0, 1: x = 7, 2: y = 0, ...).
CoordBBox layerBox(const Coord& o, int f) {
  Coord lo = o, hi = o + Coord(kDim - 1);
  const int axis = f / 2;
  if (f % 2 == 0) {
    hi[axis] = lo[axis];
  } else {
    lo[axis] = hi[axis];
  }
  return CoordBBox(lo, hi);
}

VoxelMask layerMask(int f) {
  VoxelMask m;
  const CoordBBox b = layerBox(Coord(0), f);
  for (auto it = b.begin(); it; ++it) m.setOn(FloatLeaf::coordToOffset(*it));
  return m;
}

const std::array<VoxelMask, 6>& layers() {
  static const std::array<VoxelMask, 6> masks = {layerMask(0), layerMask(1), layerMask(2),
                                                 layerMask(3), layerMask(4), layerMask(5)};
  return masks;
}

// One leaf the pass writes: wholly (dirty) or only the layers `faces` next to dirty leaves.
struct Task {
  Coord origin;
  std::size_t leaf = LeafInfluence::npos;
  LeafVerdict verdict;
  bool dirty = true;
  VoxelMask faces;
  CombineLeaves combine;
  BandLeaves band;
};

// The leaves of `grid` at `origins` (unique), made where there are none as touchLeaf
// makes them (filled with the tile's value and state) but in parallel: only linking them
// into the tree is serial. All null when there is no grid.
template <class GridT>
std::vector<typename GridT::TreeType::LeafNodeType*> leavesAt(GridT* grid,
                                                              const std::vector<Coord>& origins) {
  using LeafT = typename GridT::TreeType::LeafNodeType;
  std::vector<LeafT*> leaves(origins.size(), nullptr);
  if (!grid) return leaves;
  auto& tree = grid->tree();
  std::vector<char> made(origins.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, origins.size()), [&](const auto& r) {
    for (std::size_t k = r.begin(); k != r.end(); ++k) {
      const Coord& o = origins[k];
      leaves[k] = tree.probeLeaf(o);
      if (leaves[k]) continue;
      leaves[k] = new LeafT(o, tree.getValue(o), tree.isValueOn(o));
      made[k] = 1;
    }
  });
  for (std::size_t k = 0; k < origins.size(); ++k) {
    if (made[k]) tree.addLeaf(leaves[k]);
  }
  return leaves;
}

template <class GridT, class ValueT>
void tile(GridT* grid, const Coord& o, const ValueT& value, bool active) {
  if (grid) grid->tree().addTile(1, o, value, active);
}

// The grids' values at a leaf the bounds settled: backgrounds outside, tiles inside.
void writeTiles(const Task& t, const PassGrids& g, const CombineContext& c) {
  frames::Frame& f = g.frame;
  const Coord& o = t.origin;
  const bool inside = t.verdict.kind == LeafClass::Inside;
  tile(f.field.get(), o, 0.0f, false);
  tile(g.unionField, o, 0.0f, false);
  tile(f.surface.get(), o, inside ? -g.halfWidth : g.halfWidth, false);
  tile(f.density.get(), o, inside ? 1.0f : 0.0f, inside);
  tile(f.velocity.get(), o, openvdb::Vec3s(0.0f), inside);
  const int w = t.verdict.winner;
  tile(f.component.get(), o, inside ? w : -1, inside);
  if (f.colour) {
    const Vec3 k = inside ? c.colours[static_cast<std::size_t>(w)] : Vec3::Zero();
    tile(f.colour.get(), o, openvdb::Vec3s(float(k.x()), float(k.y()), float(k.z())), inside);
  }
}

void attachLeaves(std::vector<Task>& tasks, PassGrids& g, const CombineContext& c);

// The tasks, with their leaves made (or tiles written) in every grid.
std::vector<Task> makeTasks(const LeafInfluence& influence,
                            const std::vector<LeafVerdict>& verdicts,
                            const std::vector<Coord>& dirty, PassGrids& g,
                            const CombineContext& c) {
  const auto verdictAt = [&](const Coord& o) -> std::pair<std::size_t, LeafVerdict> {
    const std::size_t k = influence.find(o);
    return {k, k == LeafInfluence::npos ? LeafVerdict{LeafClass::Outside} : verdicts[k]};
  };
  std::vector<Task> tasks;
  std::vector<std::pair<Coord, VoxelMask>> faces;
  for (const Coord& o : dirty) {
    Task t;
    t.origin = o;
    std::tie(t.leaf, t.verdict) = verdictAt(o);
    tasks.push_back(t);
    for (int f = 0; f < 6; ++f) {
      const Coord n = o + kStep[f];
      if (std::binary_search(dirty.begin(), dirty.end(), n)) continue;
      if (verdictAt(n).second.kind == LeafClass::Evaluate) faces.emplace_back(n, layers()[f ^ 1]);
    }
  }
  std::sort(faces.begin(), faces.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t k = 0; k < faces.size(); ++k) {
    if (!tasks.back().dirty && tasks.back().origin == faces[k].first) {
      tasks.back().faces |= faces[k].second;
      continue;
    }
    Task t;
    t.origin = faces[k].first;
    std::tie(t.leaf, t.verdict) = verdictAt(t.origin);
    t.dirty = false;
    t.faces = faces[k].second;
    tasks.push_back(t);
  }
  attachLeaves(tasks, g, c);
  return tasks;
}

// Serial tiles for the leaves the bounds settled; every grid's leaves for the others.
void attachLeaves(std::vector<Task>& tasks, PassGrids& g, const CombineContext& c) {
  std::vector<Coord> evaluated, dirtyEvaluated;
  std::vector<Task*> toEvaluate, toEvaluateDirty;
  for (Task& t : tasks) {
    if (t.verdict.kind != LeafClass::Evaluate) {
      writeTiles(t, g, c);
      continue;
    }
    evaluated.push_back(t.origin);
    toEvaluate.push_back(&t);
    if (!t.dirty) continue;
    dirtyEvaluated.push_back(t.origin);
    toEvaluateDirty.push_back(&t);
  }
  frames::Frame& f = g.frame;
  const auto field = leavesAt(f.field.get(), dirtyEvaluated);
  const auto unionField = leavesAt(g.unionField, dirtyEvaluated);
  for (std::size_t k = 0; k < toEvaluateDirty.size(); ++k) {
    toEvaluateDirty[k]->combine.field = field[k];
    toEvaluateDirty[k]->combine.unionField = unionField[k];
  }
  const auto component = leavesAt(f.component.get(), evaluated);
  const auto colour = leavesAt(f.colour.get(), evaluated);
  const auto velocity = leavesAt(f.velocity.get(), evaluated);
  const auto surface = leavesAt(f.surface.get(), evaluated);
  const auto density = leavesAt(f.density.get(), evaluated);
  for (std::size_t k = 0; k < toEvaluate.size(); ++k) {
    Task& t = *toEvaluate[k];
    t.combine.component = t.band.component = component[k];
    t.combine.colour = t.band.colour = colour[k];
    t.combine.velocity = t.band.velocity = velocity[k];
    t.band.surface = surface[k];
    t.band.density = density[k];
  }
}

CoordBBox maskBounds(const Coord& o, const VoxelMask& mask) {
  CoordBBox b;
  for (auto it = mask.beginOn(); it; ++it) b.expand(o + FloatLeaf::offsetToLocalCoord(it.pos()));
  return b;
}

}  // namespace

PassCounts runPass(const CombineContext& c, const BandContext& band, const LeafInfluence& influence,
                   const LeafBounds& bounds, const std::vector<Coord>& dirty, PassGrids g) {
  PassCounts counts;
  std::vector<LeafVerdict> verdicts(influence.leafCount());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, verdicts.size()), [&](const auto& r) {
    for (std::size_t k = r.begin(); k != r.end(); ++k) {
      verdicts[k] = bounds.classify(influence.origin(k), influence.begin(k), influence.end(k));
    }
  });
  std::vector<Task> tasks = makeTasks(influence, verdicts, dirty, g, c);
  std::atomic<std::uint64_t> evaluations{0}, combined{0}, faceVoxels{0};
  // Stages 1 and 2: dirty leaves whole, the others' layers next to dirty leaves.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tasks.size()), [&](const auto& r) {
    CombineScratch scratch;
    std::uint64_t e = 0, n = 0;
    for (std::size_t k = r.begin(); k != r.end(); ++k) {
      const Task& t = tasks[k];
      if (t.verdict.kind != LeafClass::Evaluate) continue;
      const VoxelMask mask = t.dirty ? VoxelMask(true) : t.faces;
      const CoordBBox within =
          t.dirty ? CoordBBox::createCube(t.origin, kDim) : maskBounds(t.origin, t.faces);
      e += gatherSums(c, t.origin, within, influence.begin(t.leaf), influence.end(t.leaf), scratch);
      n += combineLeaf(c, t.origin, mask, t.combine, scratch);
    }
    evaluations += e;
    combined += n;
  });
  // Stage 3, with the union field of the layers next to the leaf in neighbours that hold
  // none (tiles) evaluated here.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tasks.size()), [&](const auto& r) {
    CombineScratch scratch;
    FloatLeaf halo;
    std::array<std::array<float, 64>, 6> values;
    std::uint64_t e = 0, n = 0;
    for (std::size_t k = r.begin(); k != r.end(); ++k) {
      const Task& t = tasks[k];
      if (t.verdict.kind != LeafClass::Evaluate) continue;
      NeighbourFaces faces;
      for (int f = 0; f < 6; ++f) {
        const Coord o = t.origin + kStep[f];
        const std::size_t leaf = influence.find(o);
        if (leaf == LeafInfluence::npos || verdicts[leaf].kind == LeafClass::Evaluate) continue;
        halo.setOrigin(o);
        const CoordBBox box = layerBox(o, f ^ 1);
        e += gatherSums(c, o, box, influence.begin(leaf), influence.end(leaf), scratch);
        CombineLeaves only;
        only.unionField = &halo;
        combineLeaf(c, o, layers()[f ^ 1], only, scratch);
        for (auto it = box.begin(); it; ++it) {
          values[f][static_cast<std::size_t>(faceIndex(f / 2, *it - o))] = halo.getValue(*it);
        }
        faces.face[f] = values[f].data();
        n += 64;
      }
      bandLeaf(band, t.origin, t.dirty ? VoxelMask(true) : t.faces, t.band, faces);
    }
    evaluations += e;
    faceVoxels += n;
  });
  counts.evaluations = evaluations;
  counts.combinedVoxels = combined;
  counts.faceVoxels = faceVoxels;
  for (const Task& t : tasks) {
    if (!t.dirty) continue;
    counts.evaluated += t.verdict.kind == LeafClass::Evaluate;
    counts.inside += t.verdict.kind == LeafClass::Inside;
    counts.outside += t.verdict.kind == LeafClass::Outside;
  }
  return counts;
}

}  // namespace clay::vdb
