#include "core/field.h"

#include <algorithm>

namespace clay {
namespace {

struct Entry {
  std::uint32_t component;
  double f;
  Vec3 g;
};

// Per-query accumulator: a point is influenced by few components, so they live on the
// stack; the heap takes over only for pathological scenes.
class Entries {
 public:
  size_t size() const { return size_; }
  Entry& operator[](size_t i) { return data()[i]; }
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

  FieldSample out;
  if (e.empty()) return out;
  size_t w = 0;
  for (size_t k = 1; k < e.size(); ++k) {
    if (beats(e[k], e[w])) w = k;
  }
  const Entry& win = e[w];
  if (!(win.f > 0.0)) return out;
  const int wc = static_cast<int>(win.component);
  out.component = wc;
  out.value = win.f;
  if constexpr (WithGradient) out.gradient = win.g;

  double collisionTerm = 0.0;
  Vec3 collisionGradient = Vec3::Zero();
  bool collides = false;
  for (size_t b = 0; b < e.size(); ++b) {
    if (b == w) continue;
    const int bc = static_cast<int>(e[b].component);
    if (!blending_.blendable(wc, bc)) {
      collisionTerm += e[b].f;
      if constexpr (WithGradient) collisionGradient += e[b].g;
      if (e[b].f >= iso_) collides = true;
      continue;
    }
    bool counts = true;
    if (options_.rule == BlendingRule::Conditional) {
      for (size_t u = 0; u < e.size() && counts; ++u) {
        if (u == b || blending_.blendable(bc, static_cast<int>(e[u].component))) continue;
        if (!beats(e[b], e[u])) counts = false;
      }
    }
    if (counts) {
      out.value += e[b].f;
      if constexpr (WithGradient) out.gradient += e[b].g;
    }
  }
  if (collides && win.f >= iso_) {
    out.value += iso_ - collisionTerm;
    if constexpr (WithGradient) out.gradient -= collisionGradient;
  }
  return out;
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
