// SPDX-License-Identifier: Apache-2.0
#include "anim/knobs.h"

#include <algorithm>
#include <array>

#include "core/error.h"

namespace clay::anim {
namespace {

constexpr std::array<std::string_view, 3> kKnobNames{"squash_stretch", "follow_through",
                                                     "exaggeration"};

void requireKnob(double k) {
  if (!(k >= -1.0 && k <= 1.0)) {
    throw ModelError("knob value " + std::to_string(k) + " is outside [-1, 1]");
  }
}

/// Limits widened to hold the current value, so k = 0 keeps it (see knobs.h).
double increasing(double k, double lo, double init, double hi) {
  return knobValue(k, std::min(lo, init), init, std::max(hi, init));
}
double decreasing(double k, double lo, double init, double hi) {
  return knobValueDecreasing(k, std::min(lo, init), init, std::max(hi, init));
}

Firmness looser(double k, const Firmness& f) {
  return Firmness{decreasing(k, 0.0, f.fMin, 1.0), decreasing(k, 0.0, f.fMax, 1.0)};
}

void squashStretch(double k, AnimParameters& p) {
  p.firmness = looser(k, p.firmness);
  for (auto& cf : p.componentFirmness) cf.second = looser(k, cf.second);
}

void followThrough(double k, AnimParameters& p) {
  p.fleshFirmness = looser(k, p.fleshFirmness);
  PhysicsParameters& ph = p.physics;
  for (double& d : ph.damping) d = increasing(k, 0.0, d, 1.0);
  const double g = ph.gravity.norm();
  // Zero gravity has no direction to keep; its limits [0, 0] leave it at 0 anyway.
  if (g > 0.0) ph.gravity *= increasing(k, 0.0, g, 2.0 * g) / g;
  ph.massScale = increasing(k, 0.25 * ph.massScale, ph.massScale, 4.0 * ph.massScale);
}

}  // namespace

double knobValue(double k, double pMin, double pInit, double pMax) {
  requireKnob(k);
  if (k == 0.0) return pInit;
  const double p =
      0.5 * k * (k - 1.0) * pMin - (k - 1.0) * (k + 1.0) * pInit + 0.5 * k * (k + 1.0) * pMax;
  const double lo = std::min({pMin, pInit, pMax}), hi = std::max({pMin, pInit, pMax});
  return std::clamp(p, lo, hi);
}

double knobValueDecreasing(double k, double pMin, double pInit, double pMax) {
  return -knobValue(k, -pMax, -pInit, -pMin);
}

AnimParameters applyKnobs(const AnimParameters& p) {
  for (double k : p.knobs) requireKnob(k);
  AnimParameters out = p;
  const auto knob = [&](Knob which) { return p.knobs[static_cast<size_t>(which)]; };
  if (const double k = knob(Knob::SquashStretch); k != 0.0) squashStretch(k, out);
  if (const double k = knob(Knob::FollowThrough); k != 0.0) followThrough(k, out);
  if (const double k = knob(Knob::Exaggeration); k != 0.0) {
    squashStretch(k, out);
    followThrough(k, out);
  }
  out.knobs = {0.0, 0.0, 0.0};
  return out;
}

std::optional<Knob> knobFromName(std::string_view name) {
  for (size_t i = 0; i < kKnobNames.size(); ++i) {
    if (kKnobNames[i] == name) return static_cast<Knob>(i);
  }
  return std::nullopt;
}

}  // namespace clay::anim
