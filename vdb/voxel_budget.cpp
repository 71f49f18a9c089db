// SPDX-License-Identifier: Apache-2.0
#include "vdb/voxel_budget.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "core/saturating.h"
#include "vdb/leaf_sums.h"
#include "vdb/node_overhead.h"

namespace clay::vdb {
namespace {

using LeafKey = std::array<int, 3>;

// Beyond this many (primitive, leaf) pairs the leaves are bounded, not counted.
constexpr std::uint64_t kCountLimit = std::uint64_t{1} << 22;

struct LeafBox {
  int lo[3], hi[3];
  std::uint64_t count() const {  // saturating: a huge primitive must not wrap to few
    std::uint64_t n = 1;
    for (int a = 0; a < 3; ++a) {
      n = saturatingMul(n, static_cast<std::uint64_t>(hi[a] - lo[a] + 1));
    }
    return n;
  }
};

LeafBox leafBox(const Primitive& p, double h) {
  const openvdb::CoordBBox b = voxelBounds(p, h);
  LeafBox out;
  for (int a = 0; a < 3; ++a) {
    out.lo[a] = b.min()[a] >> 3;
    out.hi[a] = b.max()[a] >> 3;
  }
  return out;
}

std::uint64_t uniqueCount(std::vector<LeafKey>& keys) {
  std::sort(keys.begin(), keys.end());
  return static_cast<std::uint64_t>(std::unique(keys.begin(), keys.end()) - keys.begin());
}

// Precondition: boxes not empty.
LeafBox unionBox(const std::vector<LeafBox>& boxes) {
  LeafBox u = boxes.front();
  for (const auto& b : boxes) {
    for (int a = 0; a < 3; ++a) {
      u.lo[a] = std::min(u.lo[a], b.lo[a]);
      u.hi[a] = std::max(u.hi[a], b.hi[a]);
    }
  }
  return u;
}

// Adds at most the voxels of the boxes' leaves to `voxels` and of the internal nodes above
// them to `nodes`.
void addBounded(const std::vector<LeafBox>& boxes, const NodeCost& cost, std::uint64_t& voxels,
                std::uint64_t& nodes) {
  if (boxes.empty()) return;
  std::uint64_t sum = 0;
  for (const auto& b : boxes) sum = saturatingAdd(sum, b.count());
  const LeafBox u = unionBox(boxes);
  const std::uint64_t leaves = std::min(sum, u.count());
  voxels = saturatingAdd(voxels, saturatingMul(leaves, 512));
  nodes = saturatingAdd(nodes, internalNodeVoxelsBound(leaves, u.lo, u.hi, cost));
}

// Each primitive's leaf box, by component.
std::vector<std::vector<LeafBox>> componentBoxes(const Scene& scene, double voxelSize) {
  std::vector<std::vector<LeafBox>> perComponent(scene.components.size());
  for (size_t c = 0; c < scene.components.size(); ++c) {
    const auto& comp = scene.components[c];
    for (std::uint32_t k = 0; k < comp.primitiveCount; ++k) {
      perComponent[c].push_back(leafBox(scene.primitives[comp.firstPrimitive + k], voxelSize));
    }
  }
  return perComponent;
}

VoxelEstimate bounded(const std::vector<std::vector<LeafBox>>& perComponent) {
  VoxelEstimate out;
  out.exact = false;
  std::vector<LeafBox> all;
  for (const auto& boxes : perComponent) {
    addBounded(boxes, accumulatorNodeCost(), out.componentVoxels, out.nodeVoxels);
    all.insert(all.end(), boxes.begin(), boxes.end());
  }
  addBounded(all, frameNodeCost(), out.densityVoxels, out.nodeVoxels);
  return out;
}

}  // namespace

VoxelEstimate estimateVoxels(const Scene& scene, double voxelSize) {
  constexpr std::uint64_t kLeafVoxels = 512;
  const auto perComponent = componentBoxes(scene, voxelSize);
  std::uint64_t pairs = 0;
  for (const auto& boxes : perComponent) {
    for (const auto& b : boxes) pairs = saturatingAdd(pairs, b.count());
  }
  if (pairs > kCountLimit) return bounded(perComponent);
  VoxelEstimate out;
  std::vector<LeafKey> everything, mine;
  for (const auto& boxes : perComponent) {
    mine.clear();
    for (const auto& b : boxes) {
      for (int x = b.lo[0]; x <= b.hi[0]; ++x) {
        for (int y = b.lo[1]; y <= b.hi[1]; ++y) {
          for (int z = b.lo[2]; z <= b.hi[2]; ++z) mine.push_back({x, y, z});
        }
      }
    }
    everything.insert(everything.end(), mine.begin(), mine.end());
    // Each accumulator tree's own internal nodes too: most of the memory for many
    // components (vdb/node_overhead.h).
    const std::size_t n = uniqueCount(mine);
    out.componentVoxels += n * kLeafVoxels;
    out.nodeVoxels += internalNodeVoxels(mine.data(), n, accumulatorNodeCost());
  }
  const std::size_t n = uniqueCount(everything);
  out.densityVoxels = n * kLeafVoxels;
  out.nodeVoxels += internalNodeVoxels(everything.data(), n, frameNodeCost());
  return out;
}

VoxelEstimate boundVoxels(const Scene& scene, double voxelSize) {
  return bounded(componentBoxes(scene, voxelSize));
}

std::uint64_t VoxelEstimate::total() const {
  return saturatingAdd(saturatingAdd(densityVoxels, componentVoxels), nodeVoxels);
}

double voxelSizeToFit(const Scene& scene, double voxelSize, std::uint64_t maxVoxels) {
  const auto twoDigits = [](double h) {
    const double scale = std::pow(10.0, std::floor(std::log10(h)) - 1.0);
    return std::ceil(h / scale) * scale;
  };
  const std::uint64_t first = estimateVoxels(scene, voxelSize).total();
  if (first <= maxVoxels) return voxelSize;
  // Each tree's internal nodes do not shrink with the voxels: at a voxel as large as the
  // scene they are all that is left, and if they do not fit, nothing does.
  const Aabb box = scene.influenceBounds();
  const double extent = (box.max - box.min).maxCoeff();
  if (std::isfinite(extent) &&
      estimateVoxels(scene, std::max(voxelSize, extent)).total() > maxVoxels) {
    return 0.0;
  }
  // From the 1/h³ guess, double until a size fits, then bisect (geometrically) to within
  // 5%: a few estimates, each listing leaves, rather than one per 5% step.
  const auto fits = [&](double h) { return estimateVoxels(scene, h).total() <= maxVoxels; };
  const double ratio = static_cast<double>(first) / static_cast<double>(maxVoxels);
  double lo = twoDigits(voxelSize * std::cbrt(ratio));
  if (fits(lo)) return lo;
  double hi = twoDigits(2.0 * lo);
  for (int i = 0; i < 64 && !fits(hi); ++i) {
    lo = hi;
    hi = twoDigits(2.0 * hi);
  }
  while (hi > 1.05 * lo) {
    const double mid = twoDigits(std::sqrt(lo * hi));
    if (mid <= lo || mid >= hi) break;
    (fits(mid) ? hi : lo) = mid;
  }
  return hi;
}

void checkVoxelBudget(const Scene& scene, double voxelSize, std::uint64_t maxVoxels, int frame) {
  // The bound from the boxes alone settles most frames without listing their leaves (a
  // tenth of a second a frame for the Dancer at voxel 0.05).
  if (boundVoxels(scene, voxelSize).total() <= maxVoxels) return;
  const VoxelEstimate estimate = estimateVoxels(scene, voxelSize);
  if (estimate.total() <= maxVoxels) return;
  const double fits = voxelSizeToFit(scene, voxelSize, maxVoxels);
  const std::string advice =
      fits > 0.0 ? fmt::format("a voxel size of {:g} would fit (or raise --max-voxels)", fits)
                 : fmt::format(
                       "no voxel size fits: the trees of its {} components take more at "
                       "any voxel size; raise --max-voxels",
                       scene.components.size());
  throw RefusedError(
      fmt::format("frame {} would need up to {} voxels at voxel size {:g}, over "
                  "--max-voxels {}; {}",
                  frame, estimate.total(), voxelSize, maxVoxels, advice));
}

}  // namespace clay::vdb
