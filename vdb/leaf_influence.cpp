// SPDX-License-Identifier: Apache-2.0
#include "vdb/leaf_influence.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>

#include "vdb/leaf_sums.h"

namespace clay::vdb {
namespace {

using openvdb::Coord;
using openvdb::CoordBBox;

constexpr int kLeafDim = static_cast<int>(SumLeaf::DIM);

// The leaf origins of a voxel box, as lo and hi corners (inclusive, multiples of 8).
void leafRange(const CoordBBox& box, Coord& lo, Coord& hi) {
  lo = box.min() & ~(kLeafDim - 1);
  hi = box.max() & ~(kLeafDim - 1);
}

std::size_t leafCountOf(const CoordBBox& box) {
  Coord lo, hi;
  leafRange(box, lo, hi);
  std::size_t n = 1;
  for (int a = 0; a < 3; ++a) n *= static_cast<std::size_t>((hi[a] - lo[a]) / kLeafDim + 1);
  return n;
}

// Calls f(origin) for each leaf origin of a voxel box, x then y then z.
template <class F>
void forEachLeafOrigin(const CoordBBox& box, F&& f) {
  Coord lo, hi;
  leafRange(box, lo, hi);
  for (int x = lo.x(); x <= hi.x(); x += kLeafDim) {
    for (int y = lo.y(); y <= hi.y(); y += kLeafDim) {
      for (int z = lo.z(); z <= hi.z(); z += kLeafDim) f(Coord(x, y, z));
    }
  }
}

struct Entry {
  Coord origin;
  std::uint32_t prim;
  bool operator<(const Entry& o) const {
    return origin != o.origin ? origin < o.origin : prim < o.prim;
  }
};

}  // namespace

void appendLeafOrigins(const Primitive& p, double voxelSize, std::vector<Coord>& out) {
  forEachLeafOrigin(voxelBounds(p, voxelSize), [&](const Coord& o) { out.push_back(o); });
}

LeafInfluence::LeafInfluence(const Scene& scene, double voxelSize) {
  const std::size_t n = scene.primitives.size();
  std::vector<CoordBBox> boxes(n);
  std::vector<std::size_t> offsets(n + 1, 0);
  // Boxes first, serially: voxelBounds throws for primitives beyond index space.
  for (std::size_t i = 0; i < n; ++i) {
    boxes[i] = voxelBounds(scene.primitives[i], voxelSize);
    offsets[i + 1] = offsets[i] + leafCountOf(boxes[i]);
  }
  std::vector<Entry> entries(offsets[n]);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      std::size_t k = offsets[i];
      forEachLeafOrigin(boxes[i], [&](const Coord& o) {
        entries[k++] = {o, static_cast<std::uint32_t>(i)};
      });
    }
  });
  tbb::parallel_sort(entries.begin(), entries.end());
  prims_.resize(entries.size());
  starts_.reserve(entries.size() / 4 + 2);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    if (k == 0 || entries[k].origin != entries[k - 1].origin) {
      origins_.push_back(entries[k].origin);
      starts_.push_back(k);
    }
    prims_[k] = entries[k].prim;
  }
  starts_.push_back(entries.size());
}

LeafInfluence::LeafInfluence(const Scene& scene, double voxelSize, const std::vector<Coord>& only) {
  const std::size_t n = scene.primitives.size();
  std::vector<Coord> lows(n), highs(n);
  for (std::size_t i = 0; i < n; ++i) {
    leafRange(voxelBounds(scene.primitives[i], voxelSize), lows[i], highs[i]);
  }
  // Each leaf's primitives: those whose leaf range holds it, as forEachLeafOrigin lists.
  std::vector<std::vector<std::uint32_t>> lists(only.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, only.size()), [&](const auto& r) {
    for (std::size_t k = r.begin(); k != r.end(); ++k) {
      const Coord& o = only[k];
      for (std::size_t i = 0; i < n; ++i) {
        if (lows[i].x() <= o.x() && o.x() <= highs[i].x() && lows[i].y() <= o.y() &&
            o.y() <= highs[i].y() && lows[i].z() <= o.z() && o.z() <= highs[i].z()) {
          lists[k].push_back(static_cast<std::uint32_t>(i));
        }
      }
    }
  });
  for (std::size_t k = 0; k < only.size(); ++k) {
    if (lists[k].empty()) continue;
    origins_.push_back(only[k]);
    starts_.push_back(prims_.size());
    prims_.insert(prims_.end(), lists[k].begin(), lists[k].end());
  }
  starts_.push_back(prims_.size());
}

std::uint64_t influencePairs(const Scene& scene, double voxelSize) {
  std::uint64_t pairs = 0;
  for (const Primitive& p : scene.primitives) pairs += leafCountOf(voxelBounds(p, voxelSize));
  return pairs;
}

std::size_t LeafInfluence::find(const Coord& origin) const {
  const auto it = std::lower_bound(origins_.begin(), origins_.end(), origin);
  return it != origins_.end() && *it == origin ? static_cast<std::size_t>(it - origins_.begin())
                                               : npos;
}

}  // namespace clay::vdb
