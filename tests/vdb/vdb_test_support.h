// Shared helpers of the vdb tests: scenes assembled by code, and grid comparisons.
#pragma once

#include <gtest/gtest.h>
#include <openvdb/openvdb.h>

#include <cstring>
#include <string>
#include <vector>

#include "core/scene.h"
#include "vdb/frame_sampler.h"

namespace clay::test {

/// A scene of one object whose components own `prims` (world = local coordinates), with
/// the given blendable pairs.
inline Scene assembleScene(const std::vector<std::vector<Primitive>>& prims,
                           const std::vector<std::pair<int, int>>& blendable = {},
                           double iso = 0.5) {
  Scene s;
  s.iso = iso;
  SceneObject object;
  object.name = "Obj";
  for (size_t c = 0; c < prims.size(); ++c) {
    SceneComponent comp;
    comp.name = "Obj/c" + std::to_string(c);
    comp.definition = "c" + std::to_string(c);
    comp.colour = {0.1 + 0.1 * double(c % 8), 0.9 - 0.1 * double(c % 8), 0.5};
    object.components.push_back(s.addComponent(comp, prims[c]));
  }
  s.objects.push_back(object);
  for (auto [a, b] : blendable) s.blending.addPair(a, b);
  s.validate();
  return s;
}

/// Bitwise equality of two grids of the same type: same active voxels, same values (bit
/// patterns, so -0 differs from +0 and NaNs compare), same background.
template <class GridT>
::testing::AssertionResult sameGrid(const GridT& a, const GridT& b) {
  using ValueT = typename GridT::ValueType;
  if (a.activeVoxelCount() != b.activeVoxelCount()) {
    return ::testing::AssertionFailure()
           << "active voxels " << a.activeVoxelCount() << " vs " << b.activeVoxelCount();
  }
  if (a.tree().leafCount() != b.tree().leafCount()) {
    return ::testing::AssertionFailure()
           << "leaves " << a.tree().leafCount() << " vs " << b.tree().leafCount();
  }
  auto acc = b.getConstAccessor();
  for (auto it = a.cbeginValueOn(); it; ++it) {
    ValueT other;
    if (!acc.probeValue(it.getCoord(), other)) {
      return ::testing::AssertionFailure() << "voxel " << it.getCoord() << " inactive in b";
    }
    const ValueT mine = *it;
    if (std::memcmp(&mine, &other, sizeof(ValueT)) != 0) {
      return ::testing::AssertionFailure()
             << "voxel " << it.getCoord() << ": " << mine << " vs " << other;
    }
  }
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult sameFrame(const vdb::Frame& a, const vdb::Frame& b) {
  if (auto r = sameGrid(*a.density, *b.density); !r) return r << " (density)";
  if (auto r = sameGrid(*a.component, *b.component); !r) return r << " (component)";
  if (auto r = sameGrid(*a.colour, *b.colour); !r) return r << " (Cd)";
  return ::testing::AssertionSuccess();
}

}  // namespace clay::test
