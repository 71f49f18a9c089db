#include "core/field.h"

#include <algorithm>

namespace clay {
namespace {

// Per-query accumulator: a point is influenced by few components, so they live on the
// stack; the heap takes over only for pathological scenes.
class Entries {
 public:
  size_t size() const { return size_; }
  ComponentTerm& operator[](size_t i) { return data()[i]; }
  const ComponentTerm* begin() { return data(); }
  ComponentTerm& back() { return data()[size_ - 1]; }
  bool empty() const { return size_ == 0; }
  void push(int component) {
    if (size_ == kInline && heap_.empty()) heap_.assign(inline_, inline_ + kInline);
    if (size_ >= kInline) {
      heap_.push_back({component, 0.0, Vec3::Zero()});
    } else {
      inline_[size_] = {component, 0.0, Vec3::Zero()};
    }
    ++size_;
  }

 private:
  ComponentTerm* data() { return size_ > kInline || !heap_.empty() ? heap_.data() : inline_; }
  static constexpr size_t kInline = 32;
  ComponentTerm inline_[kInline];
  std::vector<ComponentTerm> heap_;
  size_t size_ = 0;
};

// Strict order "a's field beats b's": larger field, ties to the lower index.
inline bool beats(const ComponentTerm& a, const ComponentTerm& b) {
  return a.f > b.f || (a.f == b.f && a.component < b.component);
}

}  // namespace

template <bool WithGradient>
FieldSample combineTerms(const ComponentTerm* terms, size_t n, const BlendingGraph& blending,
                         double iso, BlendingRule rule, TermGroup* group) {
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
  const ComponentTerm& win = terms[w];
  if (!(win.f > 0.0)) return out;
  if (group && group->members) group->members[w] = 1;
  const int wc = win.component;
  out.component = wc;
  out.value = win.f;
  if constexpr (WithGradient) out.gradient = win.g;

  double collisionTerm = 0.0;
  Vec3 collisionGradient = Vec3::Zero();
  bool collides = false;
  for (size_t b = 0; b < n; ++b) {
    if (b == w) continue;
    const int bc = terms[b].component;
    if (!blending.blendable(wc, bc)) {
      collisionTerm += terms[b].f;
      if constexpr (WithGradient) collisionGradient += terms[b].g;
      if (terms[b].f >= iso) collides = true;
      continue;
    }
    bool counts = true;
    if (rule == BlendingRule::Conditional) {
      for (size_t u = 0; u < n && counts; ++u) {
        if (u == b || blending.blendable(bc, terms[u].component)) continue;
        if (!beats(terms[b], terms[u])) counts = false;
      }
    }
    if (counts) {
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
  return out;
}

template FieldSample combineTerms<false>(const ComponentTerm*, size_t, const BlendingGraph&, double,
                                         BlendingRule, TermGroup*);
template FieldSample combineTerms<true>(const ComponentTerm*, size_t, const BlendingGraph&, double,
                                        BlendingRule, TermGroup*);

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
    : iso_(scene.iso), options_(options), blending_(scene.blending) {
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
  // Cell lists are in increasing primitive order and primitives are grouped by component,
  // so each component's primitives arrive consecutively.
  forEachInfluence(p, [&](const PackedPrimitive& q, double r2, const Vec3& delta) {
    double f, slope;
    q.potential.evaluateSquared(r2, f, slope);
    if (e.empty() || e.back().component != q.component) e.push(q.component);
    ComponentTerm& cur = e.back();
    cur.f += f;
    if constexpr (WithGradient) cur.g += slope * delta;
  });

  return combineTerms<WithGradient>(e.begin(), e.size(), blending_, iso_, options_.rule);
}

double SceneField::value(const Vec3& p) const {
  return evaluate<false>(p).value;
}

FieldSample SceneField::sample(const Vec3& p) const {
  return evaluate<true>(p);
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
  combineTerms<false>(terms.data(), terms.size(), blending_, iso_, options_.rule, &group);
  size_t kept = 0;
  for (size_t k = 0; k < terms.size(); ++k) {
    if (members[k]) terms[kept++] = terms[k];
  }
  terms.resize(kept);
  return terms;
}

}  // namespace clay
