// SPDX-License-Identifier: Apache-2.0
// Blending properties (thesis 3.3.2): which pairs of components blend. Every pair not
// recorded here is unblendable, within an object or across objects.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace clay {

class BlendingGraph {
 public:
  explicit BlendingGraph(size_t componentCount = 0) : blendable_(componentCount) {}

  size_t size() const { return blendable_.size(); }
  /// Grows the graph to `componentCount` components; new ones blend with nobody.
  void resize(size_t componentCount) { blendable_.resize(componentCount); }

  /// Makes a and b blendable (symmetric). A component always blends with itself, so
  /// a == b is ignored. Precondition: both indices < size().
  void addPair(int a, int b);
  /// Whether components a and b blend. False for a == b: a component is not in its own
  /// blendable set B(C). (Inline, and a scan of a's few sorted partners: it is asked in
  /// every evaluation of the field.)
  bool blendable(int a, int b) const {
    for (const int x : blendable_[static_cast<size_t>(a)]) {
      if (x >= b) return x == b;
    }
    return false;
  }
  /// B(C) as sorted component indices.
  const std::vector<int>& blendableWith(int c) const { return blendable_[c]; }
  /// All blendable pairs (a < b), sorted.
  std::vector<std::pair<int, int>> pairs() const;

  bool operator==(const BlendingGraph& o) const { return blendable_ == o.blendable_; }

 private:
  std::vector<std::vector<int>> blendable_;
};

}  // namespace clay
