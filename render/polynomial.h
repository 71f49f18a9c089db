// SPDX-License-Identifier: Apache-2.0
// Real polynomials of low degree in one variable and their sign changes in an interval:
// the root finder of the `exact` ray tracer (thesis A.3.2 solves a quartic per interval;
// the Wyvill potential gives degree 6). Roots are isolated by recursion on the derivative
// (between consecutive critical points a polynomial is monotone) and refined by bisection
// on the sign alone, so the result is exact to the last bit of the argument whatever the
// conditioning of the coefficients, and a root is never missed unless the polynomial only
// touches zero (an even-multiplicity root: a grazing ray). Before isolating, a polynomial
// (and each derivative) is tested for a constant sign on the interval by its Bernstein
// coefficients, which settles most of a ray's pieces at the cost of one Taylor shift.
#pragma once

#include <array>
#include <vector>

namespace clay::render {

inline constexpr int kMaxPolynomialDegree = 6;

struct Polynomial {
  /// Coefficients in ascending powers: p(x) = sum c[i] x^i for i <= degree.
  std::array<double, kMaxPolynomialDegree + 1> c{};
  int degree = 0;  ///< In [0, kMaxPolynomialDegree]; c[i] for i > degree are 0.

  /// p(x) by Horner's rule.
  double operator()(double x) const;
  /// p'(x) (degree - 1, or a zero constant).
  Polynomial derivative() const;
  /// this += k * q (the degree becomes the larger of the two).
  void addScaled(const Polynomial& q, double k);
  /// this * q. Precondition: degree + q.degree <= kMaxPolynomialDegree.
  Polynomial times(const Polynomial& q) const;
};

/// Appends to `out`, in increasing order, every point of [a, b] where p changes between
/// "negative" (p < 0) and "non-negative" (p >= 0): for each change, the first x (to the
/// last bit) whose state differs from the state at a. Monotone pieces between critical
/// points hold at most one change each. Precondition: a <= b, both finite.
void signChanges(const Polynomial& p, double a, double b, std::vector<double>& out);

/// The first of signChanges's points, +inf when there is none; allocates nothing. Pieces
/// whose Bernstein coefficients on [a, b] all share a sign with a margin above rounding
/// are answered without root isolation.
double firstSignChange(const Polynomial& p, double a, double b);

}  // namespace clay::render
