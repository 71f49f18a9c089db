// SPDX-License-Identifier: Apache-2.0
// Potential functions of thesis 2.3.1: the field of a primitive as a function of the
// distance r from its generator. Every potential here has the form s * g(r / R) with
// g(0) = 1 and is zero from the radius of influence R outwards.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace clay {

enum class PotentialKind : std::uint8_t {
  Pov,        ///< s (1 - r²/R²)², POV-Ray's blob and the thesis's default (A.2.1).
  Wyvill,     ///< soft objects: s (1 - 4/9 a⁶ + 17/9 a⁴ - 22/9 a²), a = r/R.
  Nishimura,  ///< metaballs: s (1 - 3a²) for a <= 1/3, 3s/2 (1 - a)² for a <= 1.
  Blinn,      ///< s exp(-k a²), truncated at R (so it jumps there by s exp(-k)).
};

/// The blobbiness k of the Blinn potential when a script does not give one; with it the
/// truncation jump at R is s * 6.1e-6.
inline constexpr double kDefaultBlinnBlobbiness = 12.0;

/// Lower-case name used in JSON and diagnostics: "pov", "wyvill", "nishimura", "blinn".
std::string_view potentialName(PotentialKind kind);

/// Parses a name as `potentialName` prints it. Returns nullopt if unknown.
std::optional<PotentialKind> potentialFromName(std::string_view name);

/// What is wrong with a potential's parameters, and which parameter it is.
struct PotentialProblem {
  enum class Parameter { Radius, Strength, Blobbiness };
  Parameter parameter;
  std::string message;
};

/// A potential function with its radius of influence R (world units) and strength s.
class Potential {
 public:
  Potential() = default;
  /// `blobbiness` is used by Blinn only (dimensionless, in units of (r/R)²).
  Potential(PotentialKind kind, double radius, double strength,
            double blobbiness = kDefaultBlinnBlobbiness);

  PotentialKind kind() const { return kind_; }
  double radius() const { return radius_; }
  double strength() const { return strength_; }
  double blobbiness() const { return blobbiness_; }
  /// 1 / R² (world units⁻²), the factor every evaluation applies to r².
  double invRadius2() const { return invR2_; }

  /// Why these parameters cannot form a primitive (R <= 0 or so small that R² underflows,
  /// s = 0, non-finite values), or nullopt if they can.
  std::optional<PotentialProblem> problem() const;

  /// f(r) for a distance r >= 0 (world units); zero for r >= R.
  double value(double r) const;
  /// df/dr; zero for r >= R. At r = R it is the inner limit, which is 0 for POV, Wyvill
  /// and Nishimura (the thesis's C1 argument of 3.3.3 relies on that).
  double derivative(double r) const;

  /// f and (df/dr)/r from the squared distance r², both zero for r² >= R². The gradient of
  /// f(|P - G|) with respect to P is then `slope * (P - G)`; slope stays finite at r = 0.
  void evaluateSquared(double r2, double& f, double& slope) const;
  /// evaluateSquared for a potential of kind K, without the dispatch on the kind (loops
  /// over the voxels of one primitive). Precondition: kind() == K.
  template <PotentialKind K>
  void evaluateSquaredAs(double r2, double& f, double& slope) const;
  /// valueSquared for a potential of kind K: the same bits. Precondition: kind() == K.
  template <PotentialKind K>
  double valueSquaredAs(double r2) const;
  /// f from the squared distance; zero for r² >= R².
  double valueSquared(double r2) const;

  /// The radius in isolation r_iso = f⁻¹(iso) (thesis A.2.2): the distance at which a lone
  /// primitive's field equals `iso`. Analytic for POV, numeric otherwise. nullopt when no
  /// such distance exists (s < iso, or s < 0). Precondition: iso > 0.
  std::optional<double> isoRadius(double iso) const;
  /// f⁻¹(iso) by bisection on the monotone g, for every kind (tests compare it with the
  /// analytic POV inverse). Same contract as `isoRadius`.
  std::optional<double> isoRadiusNumeric(double iso) const;

 private:
  PotentialKind kind_ = PotentialKind::Pov;
  double radius_ = 1.0;
  double strength_ = 1.0;
  double blobbiness_ = kDefaultBlinnBlobbiness;
  double invR2_ = 1.0;  // 1 / R², cached: every evaluation needs it.
};

template <PotentialKind K>
inline void Potential::evaluateSquaredAs(double r2, double& f, double& slope) const {
  const double x = r2 * invR2_;  // (r/R)²
  if (x >= 1.0) {
    f = 0.0;
    slope = 0.0;
    return;
  }
  const double s = strength_;
  if constexpr (K == PotentialKind::Pov) {
    const double t = 1.0 - x;
    f = s * t * t;
    slope = -4.0 * s * invR2_ * t;
  } else if constexpr (K == PotentialKind::Wyvill) {
    f = s * (1.0 + x * (-22.0 / 9.0 + x * (17.0 / 9.0 - x * (4.0 / 9.0))));
    slope = s * invR2_ * (-44.0 / 9.0 + x * (68.0 / 9.0 - x * (24.0 / 9.0)));
  } else if constexpr (K == PotentialKind::Nishimura) {
    if (x <= 1.0 / 9.0) {
      f = s * (1.0 - 3.0 * x);
      slope = -6.0 * s * invR2_;
    } else {
      const double a = std::sqrt(x);
      const double t = 1.0 - a;
      f = 1.5 * s * t * t;
      slope = -3.0 * s * invR2_ * t / a;
    }
  } else {
    f = s * std::exp(-blobbiness_ * x);
    slope = -2.0 * blobbiness_ * invR2_ * f;
  }
}

inline void Potential::evaluateSquared(double r2, double& f, double& slope) const {
  switch (kind_) {
    case PotentialKind::Pov: return evaluateSquaredAs<PotentialKind::Pov>(r2, f, slope);
    case PotentialKind::Wyvill: return evaluateSquaredAs<PotentialKind::Wyvill>(r2, f, slope);
    case PotentialKind::Nishimura:
      return evaluateSquaredAs<PotentialKind::Nishimura>(r2, f, slope);
    case PotentialKind::Blinn: return evaluateSquaredAs<PotentialKind::Blinn>(r2, f, slope);
  }
  f = slope = 0.0;
}

template <PotentialKind K>
inline double Potential::valueSquaredAs(double r2) const {
  double f, slope;
  evaluateSquaredAs<K>(r2, f, slope);
  return f;
}

// Inline: the field and the grid sampler evaluate it once per primitive and point.
inline double Potential::valueSquared(double r2) const {
  double f, slope;
  evaluateSquared(r2, f, slope);
  return f;
}

}  // namespace clay
