// SPDX-License-Identifier: Apache-2.0
#include "anim/flesh_budget.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"

namespace clay::anim {

void checkFleshWork(const FleshSimulator& flesh, int substeps, int settleFrames) {
  const std::uint64_t steps = static_cast<std::uint64_t>(std::max(1, substeps));
  const std::uint64_t pairs = flesh.pairsInReach(kMaxFleshPairsPerFrame / steps);
  if (pairs == 0) return;
  const std::uint64_t frame = pairs * steps;
  const std::size_t n = flesh.primitives().size();
  if (frame > kMaxFleshPairsPerFrame) {
    throw RefusedError(fmt::format(
        "the physical flesh ({} primitives, over {} pairs within the Lennard-Jones cut-off) "
        "would evaluate over {} pair forces a frame ({} substeps), over the limit of {} (a few "
        "seconds); "
        "use larger coat steps, fewer substeps or `flesh motion geometric`",
        n, pairs, frame, substeps, kMaxFleshPairsPerFrame));
  }
  if (frame * static_cast<std::uint64_t>(settleFrames) > kMaxSettlePairs) {
    throw RefusedError(fmt::format(
        "settling the flesh for {} frames would evaluate {} pair forces, over the limit of {} "
        "(about a minute); settle for at most {} frames",
        settleFrames, frame * static_cast<std::uint64_t>(settleFrames), kMaxSettlePairs,
        kMaxSettlePairs / frame));
  }
}

}  // namespace clay::anim
