#include "core/field.h"

#include <algorithm>

namespace clay {
namespace {

using Entry = ComponentTerm;

// Per-query accumulator: a point is influenced by few components, so they live on the
// stack; the heap takes over only for pathological scenes.
class Entries {
 public:
  size_t size() const { return size_; }
  Entry& operator[](size_t i) { return data()[i]; }
  const Entry* begin() { return data(); }
  Entry& back() { return data()[size_ - 1]; }
  bool empty() const { return size_ == 0; }
  void push(std::uint32_t component) {
    if (size_ == kInline && heap_.empty()) heap_.assign(inline_, inline_ + kInline);
    if (size_ >= kInline) {
      heap_.push_back({component, 0.0, Vec3::Zero()});
    } else {
      inline_[size_] = {component, 0.0, Vec3::Zero()};
    }
    ++size_;
  }

 private:
  Entry* data() { return size_ > kInline || !heap_.empty() ? heap_.data() : inline_; }
  static constexpr size_t kInline = 32;
  Entry inline_[kInline];
  std::vector<Entry> heap_;
  size_t size_ = 0;
};

// Strict order "a's field beats b's": larger field, ties to the lower index.
inline bool beats(const Entry& a, const Entry& b) {
  return a.f > b.f || (a.f == b.f && a.component < b.component);
}

}  // namespace

template <bool WithGradient>
FieldSample combineTerms(const ComponentTerm* terms, size_t n, const BlendingGraph& blending,
                         double iso, BlendingRule rule) {
  FieldSample out;
  if (n == 0) return out;
  size_t w = 0;
  for (size_t k = 1; k < n; ++k) {
    if (beats(terms[k], terms[w])) w = k;
  }
  const Entry& win = terms[w];
  if (!(win.f > 0.0)) return out;
  const int wc = static_cast<int>(win.component);
  out.component = wc;
  out.value = win.f;
  if constexpr (WithGradient) out.gradient = win.g;

  double collisionTerm = 0.0;
  Vec3 collisionGradient = Vec3::Zero();
  bool collides = false;
  for (size_t b = 0; b < n; ++b) {
    if (b == w) continue;
    const int bc = static_cast<int>(terms[b].component);
    if (!blending.blendable(wc, bc)) {
      collisionTerm += terms[b].f;
      if constexpr (WithGradient) collisionGradient += terms[b].g;
      if (terms[b].f >= iso) collides = true;
      continue;
    }
    bool counts = true;
    if (rule == BlendingRule::Conditional) {
      for (size_t u = 0; u < n && counts; ++u) {
        if (u == b || blending.blendable(bc, static_cast<int>(terms[u].component))) continue;
        if (!beats(terms[b], terms[u])) counts = false;
      }
    }
    if (counts) {
      out.value += terms[b].f;
      if constexpr (WithGradient) out.gradient += terms[b].g;
    }
  }
  if (collides && win.f >= iso) {
    out.value += iso - collisionTerm;
    if constexpr (WithGradient) out.gradient -= collisionGradient;
  }
  return out;
}

template FieldSample combineTerms<false>(const ComponentTerm*, size_t, const BlendingGraph&, double,
                                         BlendingRule);
template FieldSample combineTerms<true>(const ComponentTerm*, size_t, const BlendingGraph&, double,
                                        BlendingRule);

SceneField::SceneField(const Scene& scene, FieldOptions options)
    : iso_(scene.iso), options_(options), blending_(scene.blending) {
  prims_.reserve(scene.primitives.size());
  std::vector<Aabb> boxes;
  boxes.reserve(scene.primitives.size());
  for (const auto& c : scene.components) {
    for (std::uint32_t k = c.firstPrimitive; k < c.firstPrimitive + c.primitiveCount; ++k) {
      const Primitive& p = scene.primitives[k];
      Packed q;
      q.a = p.center;
      q.d = p.generator == GeneratorKind::Segment ? Vec3(p.end - p.center) : Vec3::Zero();
      const double len2 = q.d.squaredNorm();
      q.invLength2 = len2 > 0.0 ? 1.0 / len2 : 0.0;
      q.radius2 = p.radius() * p.radius();
      q.potential = p.potential;
      q.component = static_cast<std::uint32_t>(&c - scene.components.data());
      prims_.push_back(q);
      boxes.push_back(p.bounds());
    }
  }
  index_.build(boxes);
}

template <class F>
void SceneField::forEachInfluence(const Vec3& p, F&& f) const {
  index_.forEachCandidate(p, [&](std::uint32_t i) {
    const Packed& q = prims_[i];
    Vec3 delta = p - q.a;
    if (q.invLength2 > 0.0) {
      const double t = std::clamp(delta.dot(q.d) * q.invLength2, 0.0, 1.0);
      delta -= t * q.d;
    }
    const double r2 = delta.squaredNorm();
    if (r2 < q.radius2) f(q, r2, delta);
  });
}

template <bool WithGradient>
FieldSample SceneField::evaluate(const Vec3& p) const {
  Entries e;
  // Cell lists are in increasing primitive order and primitives are grouped by component,
  // so each component's primitives arrive consecutively.
  forEachInfluence(p, [&](const Packed& q, double r2, const Vec3& delta) {
    double f, slope;
    q.potential.evaluateSquared(r2, f, slope);
    if (e.empty() || e.back().component != q.component) e.push(q.component);
    Entry& cur = e.back();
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

std::vector<ComponentValue> SceneField::componentValues(const Vec3& p) const {
  std::vector<ComponentValue> out;
  forEachInfluence(p, [&](const Packed& q, double r2, const Vec3&) {
    if (out.empty() || out.back().component != static_cast<int>(q.component)) {
      out.push_back({static_cast<int>(q.component), 0.0});
    }
    out.back().value += q.potential.valueSquared(r2);
  });
  return out;
}

}  // namespace clay
