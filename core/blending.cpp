// SPDX-License-Identifier: Apache-2.0
#include "core/blending.h"

#include <algorithm>

#include "core/check.h"

namespace clay {
namespace {

void insertSorted(std::vector<int>& v, int x) {
  auto it = std::lower_bound(v.begin(), v.end(), x);
  if (it == v.end() || *it != x) v.insert(it, x);
}

}  // namespace

void BlendingGraph::addPair(int a, int b) {
  CLAY_CHECK(a >= 0 && b >= 0 && static_cast<size_t>(a) < size() && static_cast<size_t>(b) < size());
  if (a == b) return;
  insertSorted(blendable_[a], b);
  insertSorted(blendable_[b], a);
}

std::vector<std::pair<int, int>> BlendingGraph::pairs() const {
  std::vector<std::pair<int, int>> out;
  for (size_t a = 0; a < blendable_.size(); ++a) {
    for (int b : blendable_[a]) {
      if (static_cast<int>(a) < b) out.emplace_back(static_cast<int>(a), b);
    }
  }
  return out;
}

}  // namespace clay
