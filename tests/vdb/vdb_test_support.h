// SPDX-License-Identifier: Apache-2.0
// Shared helpers of the vdb tests: scenes assembled by code, and grid comparisons.
#pragma once

#include <gtest/gtest.h>
#include <openvdb/openvdb.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "core/scene.h"
#include "tests/core/test_support.h"
#include "vdb/frame_sampler.h"

namespace clay::test {

/// Bitwise equality of two grids of the same type: the same tree (leaves, active tiles,
/// every value active or not, as bit patterns, so -0 differs from +0 and NaNs compare) and
/// the same background. Null grids are equal to null grids only.
template <class GridT>
::testing::AssertionResult sameGrid(const GridT* a, const GridT* b) {
  using ValueT = typename GridT::ValueType;
  if (!a || !b) {
    return a == b ? ::testing::AssertionSuccess()
                  : ::testing::AssertionFailure() << (a ? "second" : "first") << " grid missing";
  }
  const auto same = [](const ValueT& x, const ValueT& y) {
    return std::memcmp(&x, &y, sizeof(ValueT)) == 0;
  };
  if (!same(a->background(), b->background())) return ::testing::AssertionFailure() << "backgrounds";
  if (a->activeVoxelCount() != b->activeVoxelCount()) {
    return ::testing::AssertionFailure()
           << "active voxels " << a->activeVoxelCount() << " vs " << b->activeVoxelCount();
  }
  if (a->tree().leafCount() != b->tree().leafCount()) {
    return ::testing::AssertionFailure()
           << "leaves " << a->tree().leafCount() << " vs " << b->tree().leafCount();
  }
  if (a->tree().activeTileCount() != b->tree().activeTileCount()) {
    return ::testing::AssertionFailure() << "active tiles " << a->tree().activeTileCount()
                                         << " vs " << b->tree().activeTileCount();
  }
  auto acc = b->getConstAccessor();
  for (auto it = a->cbeginValueAll(); it; ++it) {
    const openvdb::Coord c = it.getCoord();
    if (it.isValueOn() != acc.isValueOn(c) || !same(*it, acc.getValue(c))) {
      return ::testing::AssertionFailure() << "value at " << c << " (level " << it.getLevel()
                                           << "): " << *it << (it.isValueOn() ? " on" : " off")
                                           << " vs " << acc.getValue(c)
                                           << (acc.isValueOn(c) ? " on" : " off");
    }
  }
  return ::testing::AssertionSuccess();
}

template <class GridT>
::testing::AssertionResult sameGrid(const std::shared_ptr<GridT>& a,
                                    const std::shared_ptr<GridT>& b) {
  return sameGrid<GridT>(a.get(), b.get());
}

/// Every grid of two frames is the same (sameGrid).
inline ::testing::AssertionResult sameFrame(const frames::Frame& a, const frames::Frame& b) {
  if (auto r = sameGrid(a.field, b.field); !r) return r << " (field)";
  if (auto r = sameGrid(a.density, b.density); !r) return r << " (density)";
  if (auto r = sameGrid(a.surface, b.surface); !r) return r << " (surface)";
  if (auto r = sameGrid(a.velocity, b.velocity); !r) return r << " (vel)";
  if (auto r = sameGrid(a.component, b.component); !r) return r << " (component)";
  if (auto r = sameGrid(a.colour, b.colour); !r) return r << " (Cd)";
  return ::testing::AssertionSuccess();
}

}  // namespace clay::test
