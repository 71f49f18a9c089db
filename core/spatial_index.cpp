// SPDX-License-Identifier: Apache-2.0
#include "core/spatial_index.h"

#include <algorithm>
#include <cmath>

namespace clay {
namespace {

struct CellRange {
  std::int64_t lo[3], hi[3];
  std::int64_t count() const {
    return (hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1);
  }
};

}  // namespace

void UniformGrid::build(const std::vector<Aabb>& boxes, double cellSize, std::int64_t maxCells,
                        std::int64_t maxEntries) {
  boxes_ = boxes;
  items_.clear();
  cellStart_.clear();
  Aabb all;
  std::vector<double> halfExtents;
  for (const auto& b : boxes) {
    if (b.empty()) continue;
    all.extend(b);
    halfExtents.push_back(0.5 * (b.max - b.min).maxCoeff());
  }
  if (halfExtents.empty()) {
    dims_[0] = dims_[1] = dims_[2] = 0;
    return;
  }
  if (!(cellSize > 0.0)) {
    std::nth_element(halfExtents.begin(), halfExtents.begin() + halfExtents.size() / 2,
                     halfExtents.end());
    cellSize = halfExtents[halfExtents.size() / 2];
  }
  const Vec3 extent = all.max - all.min;
  cellSize = std::max({cellSize, extent.maxCoeff() * 1e-6, 1e-12});

  // Same arithmetic as cellOf ((x - origin) * inverse): rounding is monotonic, so a point
  // inside a box always falls in a cell the box is listed in.
  auto rangeOf = [&](const Aabb& b, double h) {
    const double inv = 1.0 / h;
    CellRange r;
    for (int a = 0; a < 3; ++a) {
      r.lo[a] = static_cast<std::int64_t>(std::floor((b.min[a] - all.min[a]) * inv));
      r.hi[a] = static_cast<std::int64_t>(std::floor((b.max[a] - all.min[a]) * inv));
    }
    return r;
  };
  // Grow the cells until both the grid and its entry lists fit the budget.
  while (true) {
    std::int64_t cells = 1;
    for (int a = 0; a < 3; ++a) {
      cells *= static_cast<std::int64_t>(std::floor(extent[a] * (1.0 / cellSize))) + 1;
    }
    std::int64_t entries = 0;
    if (cells <= maxCells) {
      for (const auto& b : boxes) {
        if (!b.empty()) entries += rangeOf(b, cellSize).count();
      }
    }
    if (cells == 1 || (cells <= maxCells && entries <= maxEntries)) break;
    cellSize *= 1.5;
  }

  cellSize_ = cellSize;
  invCellSize_ = 1.0 / cellSize;
  origin_ = all.min;
  for (int a = 0; a < 3; ++a) {
    dims_[a] = static_cast<int>(std::floor(extent[a] * invCellSize_)) + 1;
  }
  const auto nCells = static_cast<size_t>(cellCount());
  std::vector<std::uint32_t> counts(nCells + 1, 0);
  auto forCells = [&](const Aabb& b, auto&& f) {
    const CellRange r = rangeOf(b, cellSize_);
    for (std::int64_t z = r.lo[2]; z <= std::min<std::int64_t>(r.hi[2], dims_[2] - 1); ++z) {
      for (std::int64_t y = r.lo[1]; y <= std::min<std::int64_t>(r.hi[1], dims_[1] - 1); ++y) {
        for (std::int64_t x = r.lo[0]; x <= std::min<std::int64_t>(r.hi[0], dims_[0] - 1); ++x) {
          f(static_cast<size_t>((z * dims_[1] + y) * dims_[0] + x));
        }
      }
    }
  };
  for (const auto& b : boxes) {
    if (!b.empty()) forCells(b, [&](size_t c) { ++counts[c + 1]; });
  }
  for (size_t c = 0; c < nCells; ++c) counts[c + 1] += counts[c];
  cellStart_ = counts;
  items_.resize(counts[nCells]);
  std::vector<std::uint32_t> fill(counts.begin(), counts.end() - 1);
  for (size_t i = 0; i < boxes.size(); ++i) {
    if (!boxes[i].empty()) {
      forCells(boxes[i], [&](size_t c) { items_[fill[c]++] = static_cast<std::uint32_t>(i); });
    }
  }
}

std::vector<std::uint32_t> UniformGrid::query(const Aabb& box) const {
  std::vector<std::uint32_t> out;
  if (items_.empty() || box.empty()) return out;
  std::int64_t lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max<std::int64_t>(
        0, static_cast<std::int64_t>(std::floor((box.min[a] - origin_[a]) * invCellSize_)));
    hi[a] = std::min<std::int64_t>(
        dims_[a] - 1,
        static_cast<std::int64_t>(std::floor((box.max[a] - origin_[a]) * invCellSize_)));
    if (lo[a] > hi[a]) return out;
  }
  for (std::int64_t z = lo[2]; z <= hi[2]; ++z) {
    for (std::int64_t y = lo[1]; y <= hi[1]; ++y) {
      for (std::int64_t x = lo[0]; x <= hi[0]; ++x) {
        const auto c = static_cast<size_t>((z * dims_[1] + y) * dims_[0] + x);
        for (std::uint32_t k = cellStart_[c]; k < cellStart_[c + 1]; ++k) {
          if (boxes_[items_[k]].overlaps(box)) out.push_back(items_[k]);
        }
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace clay
