// SPDX-License-Identifier: Apache-2.0
#include "anim/state_checkpoints.h"

#include <limits>

namespace clay::anim {

std::size_t stateBytes(const SimulationState& state) {
  const Scene& s = state.scene;
  std::size_t bytes = sizeof(SimulationState);
  bytes += (s.primitives.size() + s.localPrimitives.size()) * sizeof(Primitive);
  bytes += s.components.size() * sizeof(SceneComponent) + s.objects.size() * sizeof(SceneObject);
  if (state.flesh) bytes += state.flesh->stateBytes();
  return bytes;
}

StateCheckpoints::StateCheckpoints(std::size_t budgetBytes) : budget_(budgetBytes) {}

void StateCheckpoints::offer(const SimulationState& state) {
  if (!named(state.frame) || kept_.count(state.frame) != 0) return;
  const std::size_t bytes = stateBytes(state);
  if (bytes_ + bytes > budget_) thin(bytes, state.frame);
  if (!named(state.frame)) return;
  kept_[state.frame] = Kept{std::make_shared<const SimulationState>(state), bytes};
  bytes_ += bytes;
}

std::shared_ptr<const SimulationState> StateCheckpoints::at(int frame) const {
  const auto it = kept_.find(frame);
  return it == kept_.end() ? nullptr : it->second.state;
}

std::shared_ptr<const SimulationState> StateCheckpoints::latestBefore(int frame) const {
  auto it = kept_.lower_bound(frame);
  if (it == kept_.begin()) return nullptr;
  return std::prev(it)->second.state;
}

void StateCheckpoints::adopt(const StateCheckpoints& older, int frame) {
  kept_.clear();
  bytes_ = 0;
  spacing_ = older.spacing_;
  for (auto it = older.kept_.begin(); it != older.kept_.end() && it->first < frame; ++it) {
    kept_.insert(*it);
    bytes_ += it->second.bytes;
  }
  if (bytes_ > budget_) thin(0, -2);
}

void StateCheckpoints::setBudget(std::size_t budgetBytes) {
  budget_ = budgetBytes;
  if (bytes_ > budget_) thin(0, -2);
}

void StateCheckpoints::thin(std::size_t extra, int incoming) {
  const auto others = [&] { return kept_.size() > kept_.count(-1); };
  // The incoming state counts while the spacing still names its frame.
  while (bytes_ + (incoming >= -1 && named(incoming) ? extra : 0) > budget_ &&
         (others() || (incoming >= 0 && named(incoming)))) {
    if (spacing_ > std::numeric_limits<int>::max() / 2) break;
    spacing_ *= 2;
    for (auto it = kept_.begin(); it != kept_.end();) {
      if (named(it->first)) {
        ++it;
      } else {
        bytes_ -= it->second.bytes;
        it = kept_.erase(it);
      }
    }
  }
}

}  // namespace clay::anim
