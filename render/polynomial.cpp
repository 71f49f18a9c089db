// SPDX-License-Identifier: Apache-2.0
#include "render/polynomial.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace clay::render {

double Polynomial::operator()(double x) const {
  double v = c[degree];
  for (int i = degree - 1; i >= 0; --i) v = v * x + c[i];
  return v;
}

Polynomial Polynomial::derivative() const {
  Polynomial d;
  if (degree == 0) return d;
  d.degree = degree - 1;
  for (int i = 1; i <= degree; ++i) {
    d.c[static_cast<size_t>(i - 1)] = double(i) * c[i];
  }
  return d;
}

void Polynomial::addScaled(const Polynomial& q, double k) {
  for (int i = 0; i <= q.degree; ++i) c[i] += k * q.c[i];
  degree = std::max(degree, q.degree);
}

Polynomial Polynomial::times(const Polynomial& q) const {
  Polynomial r;
  r.degree = degree + q.degree;
  for (int i = 0; i <= degree; ++i) {
    for (int j = 0; j <= q.degree; ++j) {
      r.c[static_cast<size_t>(i + j)] += c[i] * q.c[j];
    }
  }
  return r;
}

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A point of (lo, hi] where the state (p < 0) differs from `negativeAtLo`, given that it
// differs at hi and p changes state once in between: safeguarded Newton (a Newton step that
// leaves the bracket is replaced by bisection), which converges in a few steps where pure
// bisection needs ~60; it stops when the bracket is narrower than `tolerance`, when lo and
// hi are adjacent doubles, or when Newton no longer moves: then x is within a few units in
// the last place of the crossing, on either side of it.
double refine(const Polynomial& p, const Polynomial& dp, double lo, double hi, bool negativeAtLo,
              double tolerance) {
  // Started where the chord crosses zero, which for a root of a smooth piece is already
  // close: Newton then needs about half the steps it needs from the middle.
  const double vlo = p(lo), vhi = p(hi);
  double x = vhi != vlo ? lo - vlo * (hi - lo) / (vhi - vlo) : lo + 0.5 * (hi - lo);
  if (!(x > lo && x < hi)) x = lo + 0.5 * (hi - lo);
  for (int i = 0; i < 200; ++i) {
    if (!(x > lo && x < hi)) return hi;
    const double v = p(x);
    if (v == 0.0) return x;
    if ((v < 0) == negativeAtLo)
      lo = x;
    else
      hi = x;
    if (hi - lo <= tolerance) return hi;
    const double d = dp(x);
    double next = d != 0.0 ? x - v / d : lo + 0.5 * (hi - lo);
    if (!(next > lo && next < hi)) next = lo + 0.5 * (hi - lo);
    if (next == x) return x;
    x = next;
  }
  return hi;
}

// kBernstein[n][k][i] = C(k, i) / C(n, i): the power-to-Bernstein conversion of degree n,
// b_k = sum_{i <= k} kBernstein[n][k][i] q_i. A table, because its divisions were most of
// the sign test's time.
struct BernsteinTable {
  double w[kMaxPolynomialDegree + 1][kMaxPolynomialDegree + 1][kMaxPolynomialDegree + 1]{};
  constexpr BernsteinTable() {
    for (int n = 0; n <= kMaxPolynomialDegree; ++n) {
      for (int k = 0; k <= n; ++k) {
        for (int i = 0; i <= k; ++i) w[n][k][i] = binomial(k, i) / binomial(n, i);
      }
    }
  }
  static constexpr double binomial(int n, int k) {
    double b = 1;
    for (int j = 1; j <= k; ++j) b = b * double(n - k + j) / double(j);
    return b;
  }
};
constexpr BernsteinTable kBernstein;

// The Bernstein coefficients of p on [a, b] into bern[0..p.degree], returning the margin
// below which one is within rounding of zero (1e-13 of p's scale there).
double bernsteinOn(const Polynomial& p, double a, double b, double* bern) {
  const int n = p.degree;
  // q(s) = p(a + h s) by a Taylor shift (repeated synthetic division), then scaled.
  double q[kMaxPolynomialDegree + 1];
  double scale = 0, m = std::max(std::abs(a), std::abs(b)), power = 1;
  for (int i = 0; i <= n; ++i) {
    q[i] = p.c[i];
    scale += std::abs(q[i]) * power;
    power *= m;
  }
  for (int k = 0; k < n; ++k) {
    for (int i = n - 1; i >= k; --i) q[i] += a * q[i + 1];
  }
  const double h = b - a;
  double hp = h;
  for (int i = 1; i <= n; ++i, hp *= h) q[i] *= hp;
  for (int k = 0; k <= n; ++k) {
    const double* w = kBernstein.w[n][k];
    double bk = 0;
    for (int i = 0; i <= k; ++i) bk += w[i] * q[i];
    bern[k] = bk;
  }
  return 1e-13 * scale;
}

// Proves that p keeps one strict sign on [a, b] from its Bernstein coefficients there
// (the convex hull property: p lies between the smallest and the largest). A coefficient
// within rounding of zero proves nothing, so the answer is "no" whenever the computed
// coefficients could be wrong about a sign: callers then take the exact path.
bool provablySignConstant(const Polynomial& p, double a, double b) {
  double bern[kMaxPolynomialDegree + 1];
  const double tolerance = bernsteinOn(p, a, b, bern);
  bool allPositive = true, allNegative = true;
  for (int k = 0; k <= p.degree; ++k) {
    allPositive = allPositive && bern[k] > tolerance;
    allNegative = allNegative && bern[k] < -tolerance;
    if (!allPositive && !allNegative) return false;
  }
  return true;
}

// signChanges's work, writing at most p.degree changes into out[] and returning how many.
int signChangesWithin(const Polynomial& p, double a, double b, double* out, double tolerance) {
  if (p.degree == 0 || !(a < b)) return 0;
  const bool negA = p(a) < 0;
  if (p.degree == 1) {
    // Closed form; the sign test keeps the "first point whose state differs" meaning.
    if (negA != (p(b) < 0)) {
      const double x = -p.c[0] / p.c[1];
      out[0] = x > a && x <= b ? x : b;
      return 1;
    }
    return 0;
  }
  // Most pieces a ray crosses hold no change at all: prove it cheaply first.
  if (provablySignConstant(p, a, b)) return 0;
  const Polynomial dp = p.derivative();
  // Critical points: where p' changes sign (where it only touches zero p stays monotone).
  // They only bracket monotone pieces, so a coarse tolerance is enough for them.
  double critical[kMaxPolynomialDegree + 1];
  int count = 0;
  count = signChangesWithin(dp, a, b, critical, 1e-12 * (b - a));
  critical[count++] = b;
  int found = 0;
  double x0 = a;
  bool negative = negA;
  for (int k = 0; k < count; ++k) {
    const double x1 = critical[k];
    if (!(x1 > x0)) continue;
    const bool negative1 = p(x1) < 0;
    if (negative1 != negative) {
      out[found++] = refine(p, dp, x0, x1, negative, tolerance);
      negative = negative1;
    }
    x0 = x1;
  }
  return found;
}

// How deep firstChange halves an interval before it leaves the rest to signChangesWithin.
constexpr int kMaxSubdivisions = 16;

// The first of signChangesWithin's points on [a, b] (+inf for none), given bern, p's
// Bernstein coefficients there, and their rounding margin. Halved by de Casteljau, left
// half first: a half whose coefficients all share one sign beyond the margin holds no
// change, and one whose coefficients change sign exactly once (each beyond the margin)
// holds exactly one simple root (Descartes' rule of signs in the Bernstein basis), which
// the safeguarded Newton refines. Whatever rounding leaves undecided at
// the depth limit is solved exactly by signChangesWithin.
double firstChange(const Polynomial& p, const Polynomial& dp, const double* bern, double a,
                   double b, double tolerance, int depth) {
  const int n = p.degree;
  int positive = 0, negative = 0, variations = 0;
  for (int k = 0; k <= n; ++k) {
    positive += bern[k] > tolerance;
    negative += bern[k] < -tolerance;
    if (k > 0 && (bern[k] < 0) != (bern[k - 1] < 0)) ++variations;
  }
  if (positive == n + 1 || negative == n + 1) return kInfinity;
  if (positive + negative == n + 1 && variations == 1) {
    return refine(p, dp, a, b, bern[0] < 0, 0.0);
  }
  // Only an end coefficient within rounding of zero (the piece starts or ends on a root,
  // as pieces cut at F_C = iso do): halving keeps that end undecided down to the depth
  // limit, so solve it now.
  bool interiorClear = true;
  for (int k = 1; k < n; ++k) interiorClear = interiorClear && std::abs(bern[k]) > tolerance;
  const bool endUndecided = std::abs(bern[0]) <= tolerance || std::abs(bern[n]) <= tolerance;
  if (depth == kMaxSubdivisions || (interiorClear && endUndecided)) {
    double roots[kMaxPolynomialDegree + 1];
    return signChangesWithin(p, a, b, roots, 0.0) > 0 ? roots[0] : kInfinity;
  }
  // de Casteljau at the middle: the left half's coefficients are the first of each row,
  // the right half's the last.
  double row[kMaxPolynomialDegree + 1], left[kMaxPolynomialDegree + 1],
      right[kMaxPolynomialDegree + 1];
  std::copy(bern, bern + n + 1, row);
  left[0] = row[0];
  right[n] = row[n];
  for (int r = 1; r <= n; ++r) {
    for (int k = 0; k <= n - r; ++k) row[k] = 0.5 * (row[k] + row[k + 1]);
    left[r] = row[0];
    right[n - r] = row[n - r];
  }
  const double m = a + 0.5 * (b - a);
  if (!(m > a && m < b)) {
    double roots[kMaxPolynomialDegree + 1];
    return signChangesWithin(p, a, b, roots, 0.0) > 0 ? roots[0] : kInfinity;
  }
  const double x = firstChange(p, dp, left, a, m, tolerance, depth + 1);
  return x < kInfinity ? x : firstChange(p, dp, right, m, b, tolerance, depth + 1);
}

}  // namespace

void signChanges(const Polynomial& p, double a, double b, std::vector<double>& out) {
  double roots[kMaxPolynomialDegree + 1];
  const int n = signChangesWithin(p, a, b, roots, 0.0);
  out.insert(out.end(), roots, roots + n);
}

double firstSignChange(const Polynomial& p, double a, double b) {
  if (p.degree <= 1 || !(a < b)) {
    double roots[kMaxPolynomialDegree + 1];
    return signChangesWithin(p, a, b, roots, 0.0) > 0 ? roots[0] : kInfinity;
  }
  double bern[kMaxPolynomialDegree + 1];
  const double tolerance = bernsteinOn(p, a, b, bern);
  return firstChange(p, p.derivative(), bern, a, b, tolerance, 0);
}

}  // namespace clay::render
