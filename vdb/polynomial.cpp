#include "vdb/polynomial.h"

#include <algorithm>

namespace clay::vdb {

double Polynomial::operator()(double x) const {
  double v = c[static_cast<size_t>(degree)];
  for (int i = degree - 1; i >= 0; --i) v = v * x + c[static_cast<size_t>(i)];
  return v;
}

Polynomial Polynomial::derivative() const {
  Polynomial d;
  if (degree == 0) return d;
  d.degree = degree - 1;
  for (int i = 1; i <= degree; ++i) {
    d.c[static_cast<size_t>(i - 1)] = double(i) * c[static_cast<size_t>(i)];
  }
  return d;
}

void Polynomial::addScaled(const Polynomial& q, double k) {
  for (int i = 0; i <= q.degree; ++i) c[static_cast<size_t>(i)] += k * q.c[static_cast<size_t>(i)];
  degree = std::max(degree, q.degree);
}

Polynomial Polynomial::times(const Polynomial& q) const {
  Polynomial r;
  r.degree = degree + q.degree;
  for (int i = 0; i <= degree; ++i) {
    for (int j = 0; j <= q.degree; ++j) {
      r.c[static_cast<size_t>(i + j)] += c[static_cast<size_t>(i)] * q.c[static_cast<size_t>(j)];
    }
  }
  return r;
}

namespace {

// A point of (lo, hi] where the state (p < 0) differs from `negativeAtLo`, given that it
// differs at hi and p is monotone in between: safeguarded Newton (a Newton step that
// leaves the bracket is replaced by bisection), which converges in a few steps where pure
// bisection needs ~60; it stops when the bracket is narrower than `tolerance` or Newton no
// longer moves, or when lo and hi are adjacent doubles.
double refine(const Polynomial& p, const Polynomial& dp, double lo, double hi, bool negativeAtLo,
              double tolerance) {
  double x = lo + 0.5 * (hi - lo);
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

void signChangesWithin(const Polynomial& p, double a, double b, std::vector<double>& out,
                       double tolerance) {
  if (p.degree == 0 || !(a < b)) return;
  if (p.degree == 1) {
    // Closed form; the sign test keeps the "first point whose state differs" meaning.
    const bool negA = p(a) < 0, negB = p(b) < 0;
    if (negA != negB) {
      const double x = -p.c[0] / p.c[1];
      out.push_back(x > a && x <= b ? x : b);
    }
    return;
  }
  // Critical points: where p' changes sign. Where it only touches zero, p stays monotone.
  // They only bracket monotone pieces, so a coarse tolerance is enough for them.
  double critical[8];
  int count = 0;
  {
    std::vector<double> c;
    c.reserve(8);
    signChangesWithin(p.derivative(), a, b, c, 1e-12 * (b - a));
    for (double x : c) critical[count++] = x;
  }
  critical[count++] = b;
  const Polynomial dp = p.derivative();
  double x0 = a;
  bool negative = p(a) < 0;
  for (int k = 0; k < count; ++k) {
    const double x1 = critical[k];
    if (!(x1 > x0)) continue;
    const bool negative1 = p(x1) < 0;
    if (negative1 != negative) {
      out.push_back(refine(p, dp, x0, x1, negative, tolerance));
      negative = negative1;
    }
    x0 = x1;
  }
}

}  // namespace

void signChanges(const Polynomial& p, double a, double b, std::vector<double>& out) {
  signChangesWithin(p, a, b, out, 0.0);
}

}  // namespace clay::vdb
