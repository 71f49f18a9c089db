// SPDX-License-Identifier: Apache-2.0
#include "core/field.h"

#include <algorithm>
#include <new>
#include <type_traits>

#include "core/rim_blend.h"

namespace clay {
namespace {

// Per-query accumulator: a point is influenced by few components, so they live on the
// stack; the heap takes over only for pathological scenes. The stack slots are raw
// storage, constructed as terms are pushed rather than all of them on every query.
class Entries {
 public:
  size_t size() const { return size_; }
  ComponentTerm& operator[](size_t i) { return data()[i]; }
  const ComponentTerm* begin() { return data(); }
  ComponentTerm& back() { return data()[size_ - 1]; }
  bool empty() const { return size_ == 0; }
  void push(int component) {
    if (size_ == kInline && heap_.empty()) heap_.assign(inlineData(), inlineData() + kInline);
    if (size_ >= kInline) {
      heap_.push_back({component, 0.0, Vec3::Zero()});
    } else {
      new (inlineData() + size_) ComponentTerm{component, 0.0, Vec3::Zero()};
    }
    ++size_;
  }

 private:
  ComponentTerm* inlineData() { return reinterpret_cast<ComponentTerm*>(inline_); }
  ComponentTerm* data() {
    return size_ > kInline || !heap_.empty() ? heap_.data() : inlineData();
  }
  static constexpr size_t kInline = 32;
  static_assert(std::is_trivially_destructible_v<ComponentTerm>);
  std::aligned_storage_t<sizeof(ComponentTerm), alignof(ComponentTerm)> inline_[kInline];
  std::vector<ComponentTerm> heap_;
  size_t size_ = 0;
};

// Strict order "a's field beats b's": larger field, ties to the lower index.
inline bool beats(const ComponentTerm& a, const ComponentTerm& b) {
  return a.f > b.f || (a.f == b.f && a.component < b.component);
}

// Whether terms[b] counts in the blending term of the components it blends with: always
// under the naive rule; under the conditional rule of 3.3.2 when it beats every influencing
// component unblendable with it. (It does not depend on which component wins.)
bool countsInBlendingTerm(const ComponentTerm* terms, size_t n, size_t b,
                          const BlendingGraph& blending, BlendingRule rule) {
  if (rule != BlendingRule::Conditional) return true;
  const int bc = terms[b].component;
  for (size_t u = 0; u < n; ++u) {
    if (u == b || blending.blendable(bc, terms[u].component)) continue;
    if (!beats(terms[b], terms[u])) return false;
  }
  return true;
}

// Adds the rim blend of `contact ... smooth R` (core/rim_blend.h) to `out`: each term's
// deformed field outside collisions, Phi = F_C + its blending term, feeds it.
template <bool WithGradient>
void addRimBlend(FieldSample& out, const ComponentTerm* terms, size_t n,
                 const BlendingGraph& blending, double iso, BlendingRule rule, double range) {
  constexpr size_t kInline = 16;
  RimSide inlineSides[kInline];
  char inlineCounts[kInline];
  std::vector<RimSide> heapSides;
  std::vector<char> heapCounts;
  RimSide* sides = inlineSides;
  char* counts = inlineCounts;
  if (n > kInline) {
    heapSides.resize(n);
    heapCounts.resize(n);
    sides = heapSides.data();
    counts = heapCounts.data();
  }
  for (size_t b = 0; b < n; ++b) counts[b] = countsInBlendingTerm(terms, n, b, blending, rule);
  for (size_t k = 0; k < n; ++k) {
    sides[k] = {terms[k].f, terms[k].rimGradient};
    for (size_t b = 0; b < n; ++b) {
      if (b == k || !counts[b] || !blending.blendable(terms[k].component, terms[b].component)) {
        continue;
      }
      sides[k].phi += terms[b].f;
      sides[k].gradient += terms[b].rimGradient;
    }
  }
  const RimBlend r = rimBlend(terms, sides, n, blending, iso, range);
  out.value += r.value;
  out.rimBlend = r.value;
  if constexpr (WithGradient) out.gradient += r.gradient;
}

// Under `contact overlap` (core/contact.h): the last component, in component order, whose
// own blended field F_C + B_C reaches iso covers the others; where none does, the
// largest field `fallback` wins as under the other rules.
size_t paintersWinner(const ComponentTerm* terms, size_t n, const BlendingGraph& blending,
                      double iso, BlendingRule rule, size_t fallback) {
  for (size_t k = n; k-- > 0;) {
    double own = terms[k].f;
    for (size_t b = 0; b < n; ++b) {
      if (b != k && blending.blendable(terms[k].component, terms[b].component) &&
          countsInBlendingTerm(terms, n, b, blending, rule)) {
        own += terms[b].f;
      }
    }
    if (own >= iso) return k;
  }
  return fallback;
}

}  // namespace

template <bool WithGradient>
FieldSample combineTerms(const ComponentTerm* terms, size_t n, const BlendingGraph& blending,
                         double iso, BlendingRule rule, const ContactOptions& contact,
                         TermGroup* group) {
  FieldSample out;
  if (group) {
    group->unionValue = 0.0;
    if (group->members) std::fill(group->members, group->members + n, std::uint8_t{0});
  }
  if (n == 0) return out;
  size_t w = 0;
  for (size_t k = 1; k < n; ++k) {
    if (beats(terms[k], terms[w])) w = k;
  }
  if (!(terms[w].f > 0.0)) return out;
  const bool overlap = contact.rule == ContactRule::Overlap;
  if (overlap) w = paintersWinner(terms, n, blending, iso, rule, w);
  const ComponentTerm& win = terms[w];
  if (group && group->members) group->members[w] = 1;
  const int wc = win.component;
  out.component = wc;
  out.value = win.f;
  if constexpr (WithGradient) out.gradient = win.g;

  double collisionTerm = 0.0;
  Vec3 collisionGradient = Vec3::Zero();
  bool collides = false;
  const bool largestOnly = contact.rule == ContactRule::Max;
  const ComponentTerm* largest = nullptr;
  for (size_t b = 0; b < n; ++b) {
    if (b == w) continue;
    const int bc = terms[b].component;
    if (!blending.blendable(wc, bc)) {
      if (overlap) continue;  // superimposed: no collision term
      // The collision term: the sum of the unblendable fields (3.3.2), or under `contact
      // max` only the largest (ties to the lower index, as for the winner).
      if (!largestOnly) {
        collisionTerm += terms[b].f;
        if constexpr (WithGradient) collisionGradient += terms[b].g;
      } else if (!largest || beats(terms[b], *largest)) {
        largest = &terms[b];
        collisionTerm = terms[b].f;
        if constexpr (WithGradient) collisionGradient = terms[b].g;
      }
      if (terms[b].f >= iso) collides = true;
      continue;
    }
    if (countsInBlendingTerm(terms, n, b, blending, rule)) {
      out.value += terms[b].f;
      if constexpr (WithGradient) out.gradient += terms[b].g;
      if (group && group->members) group->members[b] = 1;
    }
  }
  if (group) group->unionValue = out.value;
  if (collides && win.f >= iso) {
    out.value += iso - collisionTerm;
    if constexpr (WithGradient) out.gradient -= collisionGradient;
  }
  if (contact.smooth > 0.0 && n > 1) {
    addRimBlend<WithGradient>(out, terms, n, blending, iso, rule, contact.smooth);
    // The union's outer surface meets the rim too: the same fillet fills its crease.
    if (group) group->unionValue += out.rimBlend;
  }
  return out;
}

template FieldSample combineTerms<false>(const ComponentTerm*, size_t, const BlendingGraph&, double,
                                         BlendingRule, const ContactOptions&, TermGroup*);
template FieldSample combineTerms<true>(const ComponentTerm*, size_t, const BlendingGraph&, double,
                                        BlendingRule, const ContactOptions&, TermGroup*);

std::optional<Vec3> blendColours(const ComponentTerm* terms, size_t n, const Vec3* colours,
                                 const std::uint8_t* members) {
  double weight = 0.0;
  Vec3 mix = Vec3::Zero();
  int positive = 0;
  const ComponentTerm* last = nullptr;
  for (const ComponentTerm* t = terms; t != terms + n; ++t) {
    if (!(t->f > 0.0) || (members && !members[t - terms])) continue;
    weight += t->f;
    mix += t->f * colours[t->component];
    ++positive;
    last = t;
  }
  if (positive == 0) return std::nullopt;
  // A lone component keeps its colour exactly, without the mean's rounding.
  if (positive == 1) return colours[last->component];
  return Vec3(mix / weight);
}

SceneField::SceneField(const Scene& scene, FieldOptions options)
    : iso_(scene.iso), options_(options), contact_(scene.contact), blending_(scene.blending) {
  prims_.reserve(scene.primitives.size());
  std::vector<Aabb> boxes;
  boxes.reserve(scene.primitives.size());
  for (const auto& c : scene.components) {
    for (std::uint32_t k = c.firstPrimitive; k < c.firstPrimitive + c.primitiveCount; ++k) {
      const Primitive& p = scene.primitives[k];
      prims_.emplace_back(p, static_cast<int>(&c - scene.components.data()));
      boxes.push_back(p.bounds());
    }
  }
  index_.build(boxes);
  if (contact_.smooth > 0.0) {
    rimTaper_.reserve(prims_.size());
    for (const auto& p : scene.primitives) rimTaper_.push_back(rimTaper(p, iso_));
  }
}

template <class F>
void SceneField::forEachInfluence(const Vec3& p, F&& f) const {
  index_.forEachCandidate(p, [&](std::uint32_t i) {
    const PackedPrimitive& q = prims_[i];
    const Vec3 delta = q.offset(p);
    const double r2 = delta.squaredNorm();
    if (r2 < q.radius2) f(q, r2, delta);
  });
}

template <bool WithGradient>
FieldSample SceneField::evaluate(const Vec3& p) const {
  Entries e;
  // The rim blend needs the components' gradients even for a value.
  const bool gradients = WithGradient || contact_.smooth > 0.0;
  // Cell lists are in increasing primitive order and primitives are grouped by component,
  // so each component's primitives arrive consecutively.
  forEachInfluence(p, [&](const PackedPrimitive& q, double r2, const Vec3& delta) {
    double f, slope;
    q.potential.evaluateSquared(r2, f, slope);
    if (e.empty() || e.back().component != q.component) e.push(q.component);
    ComponentTerm& cur = e.back();
    cur.f += f;
    if (gradients) {
      cur.g += slope * delta;
      if (!rimTaper_.empty()) cur.rimGradient += rimTapered(q, r2, slope) * delta;
    }
  });

  return combineTerms<WithGradient>(e.begin(), e.size(), blending_, iso_, options_.rule, contact_);
}

double SceneField::value(const Vec3& p) const {
  return evaluate<false>(p).value;
}

FieldSample SceneField::sample(const Vec3& p) const {
  FieldSample s = evaluate<true>(p);
  if (s.rimBlend > 0.0) {
    // The blend's range k = R |grad Phi| varies, and its derivative needs second derivatives
    // of F: differentiate the blended field itself. At a step of 1e-6 R rounding (1e-16 F
    // over the step) and truncation (the step squared times third derivatives) both stay
    // far below 1e-8 of the gradient.
    const double step = 1e-6 * contact_.smooth;
    for (int a = 0; a < 3; ++a) {
      Vec3 d = Vec3::Zero();
      d[a] = step;
      s.gradient[a] = (value(p + d) - value(p - d)) / (2.0 * step);
    }
  }
  return s;
}

void SceneField::addGradients(const Vec3& p, ComponentTerm* terms, size_t n) const {
  size_t k = 0;
  forEachInfluence(p, [&](const PackedPrimitive& q, double r2, const Vec3& delta) {
    while (k < n && terms[k].component < q.component) ++k;
    if (k == n || terms[k].component != q.component) return;
    double f, slope;
    q.potential.evaluateSquared(r2, f, slope);
    terms[k].g += slope * delta;
    if (!rimTaper_.empty()) terms[k].rimGradient += rimTapered(q, r2, slope) * delta;
  });
}

std::vector<ComponentTerm> SceneField::componentValues(const Vec3& p) const {
  std::vector<ComponentTerm> out;
  forEachInfluence(p, [&](const PackedPrimitive& q, double r2, const Vec3&) {
    if (out.empty() || out.back().component != q.component) out.push_back({q.component, 0.0});
    out.back().f += q.potential.valueSquared(r2);
  });
  return out;
}

std::vector<ComponentTerm> SceneField::winnerGroup(const Vec3& p) const {
  std::vector<ComponentTerm> terms = componentValues(p);
  std::vector<std::uint8_t> members(terms.size());
  TermGroup group;
  group.members = members.data();
  combineTerms<false>(terms.data(), terms.size(), blending_, iso_, options_.rule, contact_,
                      &group);
  size_t kept = 0;
  for (size_t k = 0; k < terms.size(); ++k) {
    if (members[k]) terms[kept++] = terms[k];
  }
  terms.resize(kept);
  return terms;
}

}  // namespace clay
