#include "core/blending.h"

#include <algorithm>

namespace clay {
namespace {

void insertSorted(std::vector<std::uint32_t>& v, std::uint32_t x) {
  auto it = std::lower_bound(v.begin(), v.end(), x);
  if (it == v.end() || *it != x) v.insert(it, x);
}

}  // namespace

void BlendingGraph::addPair(int a, int b) {
  if (a == b) return;
  insertSorted(blendable_[static_cast<size_t>(a)], static_cast<std::uint32_t>(b));
  insertSorted(blendable_[static_cast<size_t>(b)], static_cast<std::uint32_t>(a));
}

bool BlendingGraph::blendable(int a, int b) const {
  const auto& v = blendable_[static_cast<size_t>(a)];
  return std::binary_search(v.begin(), v.end(), static_cast<std::uint32_t>(b));
}

std::vector<std::pair<int, int>> BlendingGraph::pairs() const {
  std::vector<std::pair<int, int>> out;
  for (size_t a = 0; a < blendable_.size(); ++a) {
    for (auto b : blendable_[a]) {
      if (a < b) out.emplace_back(static_cast<int>(a), static_cast<int>(b));
    }
  }
  return out;
}

}  // namespace clay
