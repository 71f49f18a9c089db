// SPDX-License-Identifier: Apache-2.0
// Real polynomials of low degree in one variable and their sign changes in an interval:
// the root finder of the `exact` ray tracer (thesis A.3.2 solves a quartic per interval;
// the Wyvill potential gives degree 6). signChanges isolates every root by recursion on the
// derivative (between consecutive critical points a polynomial is monotone);
// firstSignChange, the tracer's common case, isolates only the first by halving the
// interval's Bernstein coefficients until a half has none or exactly one sign change
// (Descartes' rule of signs in the Bernstein basis), falling back on the recursion where
// rounding leaves it undecided. Each isolated change is refined by Newton's method kept
// inside its bracket until Newton stops moving, a few units in the last place from the
// crossing whatever the conditioning of the coefficients. A root is never missed unless the
// polynomial only touches zero (an even-multiplicity root: a grazing ray).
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
/// "negative" (p < 0) and "non-negative" (p >= 0): for each change, the x (to a few units
/// in the last place) where the state starts to differ from the state at a. Monotone pieces between
/// critical points hold at most one change each. Precondition: a <= b, both finite.
void signChanges(const Polynomial& p, double a, double b, std::vector<double>& out);

/// The first of signChanges's points (to a few units in the last place), +inf when there
/// is none; allocates nothing. Pieces whose Bernstein coefficients on [a, b] all share a
/// sign with a margin above rounding are answered without any root isolation.
double firstSignChange(const Polynomial& p, double a, double b);

}  // namespace clay::render
