// SPDX-License-Identifier: Apache-2.0
#include "core/potential.h"

#include <fmt/format.h>

#include <cmath>

namespace clay {

std::string_view potentialName(PotentialKind kind) {
  switch (kind) {
    case PotentialKind::Pov:
      return "pov";
    case PotentialKind::Wyvill:
      return "wyvill";
    case PotentialKind::Nishimura:
      return "nishimura";
    case PotentialKind::Blinn:
      return "blinn";
  }
  return "pov";
}

std::optional<PotentialKind> potentialFromName(std::string_view name) {
  for (auto k : {PotentialKind::Pov, PotentialKind::Wyvill, PotentialKind::Nishimura,
                 PotentialKind::Blinn}) {
    if (potentialName(k) == name) return k;
  }
  return std::nullopt;
}

Potential::Potential(PotentialKind kind, double radius, double strength, double blobbiness)
    : kind_(kind),
      radius_(radius),
      strength_(strength),
      blobbiness_(blobbiness),
      invR2_(1.0 / (radius * radius)) {}

std::optional<PotentialProblem> Potential::problem() const {
  using P = PotentialProblem::Parameter;
  if (!std::isfinite(radius_))
    return PotentialProblem{P::Radius, "radius of influence is not a finite number"};
  if (radius_ <= 0.0) {
    return PotentialProblem{P::Radius,
                            fmt::format("radius of influence must be positive, got {}", radius_)};
  }
  if (!std::isfinite(invR2_) || !std::isfinite(radius_ * radius_)) {
    return PotentialProblem{P::Radius,
                            fmt::format("radius of influence {} is out of range", radius_)};
  }
  if (!std::isfinite(strength_))
    return PotentialProblem{P::Strength, "strength is not a finite number"};
  if (strength_ == 0.0) return PotentialProblem{P::Strength, "strength must be non-zero"};
  if (kind_ == PotentialKind::Blinn && (!std::isfinite(blobbiness_) || blobbiness_ <= 0.0)) {
    return PotentialProblem{P::Blobbiness,
                            fmt::format("Blinn blobbiness must be positive, got {}", blobbiness_)};
  }
  return std::nullopt;
}

double Potential::value(double r) const {
  return valueSquared(r * r);
}

double Potential::derivative(double r) const {
  if (r >= radius_) return 0.0;
  double f, slope;
  evaluateSquared(r * r, f, slope);
  return slope * r;
}

std::optional<double> Potential::isoRadius(double iso) const {
  if (kind_ != PotentialKind::Pov) return isoRadiusNumeric(iso);
  const double q = iso / strength_;
  if (!(q > 0.0) || q > 1.0) return std::nullopt;
  return radius_ * std::sqrt(1.0 - std::sqrt(q));
}

std::optional<double> Potential::isoRadiusNumeric(double iso) const {
  if (!(iso > 0.0) || strength_ < iso) return std::nullopt;
  // f is flat at r = 0, so near f(0) = s the root is ill-conditioned: give the exact one.
  if (strength_ == iso) return 0.0;
  // Blinn is truncated: below its value at R the level set is the truncation sphere.
  if (value(radius_ * (1.0 - 1e-15)) >= iso) return radius_;
  // f decreases strictly on [0, R] for every kind, so bisection converges to the root.
  double lo = 0.0, hi = radius_;
  for (int i = 0; i < 200 && hi - lo > 0.0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (value(mid) >= iso ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace clay
