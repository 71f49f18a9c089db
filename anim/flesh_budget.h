// SPDX-License-Identifier: Apache-2.0
// The work physical flesh would take, refused before it starts when it would run for hours:
// each time step evaluates the Lennard-Jones force of every pair of flesh primitives within
// the cut-off, so a fine coat (small `coat ... steps`) costs the square of its density.
#pragma once

#include <cstdint>

#include "anim/flesh_motion.h"

namespace clay::anim {

/// Pair forces one frame may evaluate: about 3 s of this machine's time (30 ns each); the
/// examples' flesh takes at most 0.6 million.
inline constexpr std::uint64_t kMaxFleshPairsPerFrame = 100'000'000;

/// Pair forces `settle` may evaluate before frame 0: about two minutes.
inline constexpr std::uint64_t kMaxSettlePairs = 4'000'000'000;

/// Throws RefusedError, saying what to change, when a frame of `flesh` (pairs in reach times
/// `substeps`) or its `settleFrames` frames of settling would evaluate more pair forces than
/// the limits above. Geometric flesh evaluates none.
void checkFleshWork(const FleshSimulator& flesh, int substeps, int settleFrames);

}  // namespace clay::anim
