// SPDX-License-Identifier: Apache-2.0
// A uniform grid over boxes, so that the primitives that may influence a point are found
// without looking at all of them. Each cell lists, in increasing order, the items whose
// box overlaps it; a point's query touches one cell.
#pragma once

#include <cstdint>
#include <vector>

#include "core/math.h"

namespace clay {

class UniformGrid {
 public:
  UniformGrid() = default;

  /// Indexes `boxes` (world units). `cellSize` <= 0 picks one from the boxes' sizes (about
  /// the median half-extent, grown until the grid has at most `maxCells` cells and
  /// `maxEntries` cell entries). Empty boxes are not indexed.
  void build(const std::vector<Aabb>& boxes, double cellSize = 0.0,
             std::int64_t maxCells = std::int64_t{1} << 22,
             std::int64_t maxEntries = std::int64_t{1} << 25);

  /// Calls f(i) for every item i whose box may contain p, in increasing i. Items whose box
  /// contains p are always visited.
  template <class F>
  void forEachCandidate(const Vec3& p, F&& f) const {
    const std::int64_t cell = cellOf(p);
    if (cell < 0) return;
    const auto c = static_cast<size_t>(cell);
    for (std::uint32_t k = cellStart_[c]; k < cellStart_[c + 1]; ++k) f(items_[k]);
  }

  /// Sorted, unique items whose boxes overlap `box`.
  std::vector<std::uint32_t> query(const Aabb& box) const;

  double cellSize() const { return cellSize_; }
  std::int64_t cellCount() const {
    return static_cast<std::int64_t>(dims_[0]) * dims_[1] * dims_[2];
  }
  size_t entryCount() const { return items_.size(); }

 private:
  /// Index of the cell holding p, or -1 if p is outside the grid.
  std::int64_t cellOf(const Vec3& p) const {
    if (items_.empty()) return -1;
    std::int64_t idx[3];
    for (int a = 0; a < 3; ++a) {
      const double t = (p[a] - origin_[a]) * invCellSize_;
      if (!(t >= 0.0) || t >= static_cast<double>(dims_[a])) return -1;
      idx[a] = static_cast<std::int64_t>(t);
    }
    return (idx[2] * dims_[1] + idx[1]) * dims_[0] + idx[0];
  }

  Vec3 origin_ = Vec3::Zero();
  double cellSize_ = 1.0;
  double invCellSize_ = 1.0;
  int dims_[3] = {0, 0, 0};
  std::vector<std::uint32_t> cellStart_;  // CSR offsets, cellCount() + 1 entries
  std::vector<std::uint32_t> items_;
  std::vector<Aabb> boxes_;
};

}  // namespace clay
