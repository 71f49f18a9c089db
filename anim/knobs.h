// SPDX-License-Identifier: Apache-2.0
// "Knob" control of thesis 4.10: an abstract quality k in [-1, 1] (0 = the animator's
// "normal" parameters) mapped onto the low-level parameters of coherence and flesh.
//
// The mapping (READING-NOTES 8) is the quadratic through (-1, p_min), (0, p_init) and
// (1, p_max); the printed formula's first term has the wrong sign. Which parameters each
// knob turns, and their limits (Clay's table; docs/decisions.md):
//
//   knob            parameter                                   mapping     limits
//   squash_stretch  component firmness f_min, f_max (default    decreasing  [0, 1]
//                   and every per-component value)
//   follow_through  flesh firmness f_min, f_max                 decreasing  [0, 1]
//                   damping (every value of the list)           increasing  [0, 1]
//                   gravity magnitude (direction kept)          increasing  [0, 2|g|]
//                   massScale                                   increasing  [m/4, 4m]
//   exaggeration    every parameter above, same directions
//
// "More" of a quality (k > 0) thus means a looser character, looser, livelier and heavier
// flesh. Knobs apply in the order squash_stretch, follow_through, exaggeration, each
// starting from the values the previous one left (its p_init); relative limits (gravity,
// mass) are taken from those values. Limits are widened to include p_init, so a value the
// animator set outside them (damping 1.2) is still p_init at k = 0.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "anim/anim_script.h"

namespace clay::anim {

/// The increasing knob mapping: the quadratic
/// p(k) = 0.5 k (k-1) pMin - (k-1)(k+1) pInit + 0.5 k (k+1) pMax
/// through (-1, pMin), (0, pInit), (1, pMax), clamped to the smallest interval holding
/// pMin, pInit and pMax (the quadratic overshoots when pInit is far from the middle, e.g.
/// pInit = 0.9 in [0, 1] peaks at 1.056). With pInit between the limits the clamped
/// mapping is monotonic in k. k = 0 returns pInit exactly.
/// Precondition: k in [-1, 1] (throws ModelError otherwise, NaN included).
double knobValue(double k, double pMin, double pInit, double pMax);

/// The decreasing mapping of 4.10: -p'(k) for p' in [-pMax, -pMin] with initial value
/// -pInit, so k = 1 gives pMin, k = 0 pInit and k = -1 pMax. Same precondition.
double knobValueDecreasing(double k, double pMin, double pInit, double pMax);

/// `p` with the knobs p.knobs (indexed by Knob, each in [-1, 1]) applied by the table
/// above. The result's knobs are reset to 0, so applying it again changes nothing.
/// With every knob 0 the result equals `p` bit for bit.
/// Throws ModelError if a knob is outside [-1, 1].
AnimParameters applyKnobs(const AnimParameters& p);

/// The knob named `name` (squash_stretch, follow_through, exaggeration), or nullopt.
std::optional<Knob> knobFromName(std::string_view name);

}  // namespace clay::anim
