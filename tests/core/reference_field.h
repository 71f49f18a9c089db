// SPDX-License-Identifier: Apache-2.0
// A deliberately plain evaluation of the ABC field straight from thesis 3.3.2's formal
// definition: every primitive of the scene is visited (no spatial index) and the sets
// M(C), B(C), U(C) are built explicitly. The library's SceneField must agree with it.
// `contact max` (core/contact.h) takes the largest field of U(C) for the collision term;
// `contact overlap` has none and paints the later component over the earlier.
#pragma once

#include <set>
#include <vector>

#include "core/field.h"
#include "core/scene.h"

namespace clay::test {

inline FieldSample referenceSample(const Scene& scene, const Vec3& p,
                                   BlendingRule rule = BlendingRule::Conditional,
                                   ContactRule contact = ContactRule::Sum) {
  const size_t n = scene.components.size();
  std::vector<double> F(n, 0.0);
  std::vector<Vec3> G(n, Vec3::Zero());
  std::set<int> influencing;
  for (size_t c = 0; c < n; ++c) {
    const SceneComponent& comp = scene.components[c];
    for (std::uint32_t k = 0; k < comp.primitiveCount; ++k) {
      const Primitive& prim = scene.primitives[comp.firstPrimitive + k];
      if (prim.distanceSquared(p) >= prim.radius() * prim.radius()) continue;
      influencing.insert(static_cast<int>(c));
      Vec3 g;
      F[c] += prim.valueAndGradient(p, g);
      G[c] += g;
    }
  }
  // "a beats b": larger field; ties to the lower index (the project's tie rule).
  auto beats = [&](int a, int b) { return F[a] > F[b] || (F[a] == F[b] && a < b); };
  FieldSample out;
  int winner = -1;
  for (int c : influencing) {
    if (winner < 0 || beats(c, winner)) winner = c;
  }
  if (winner < 0 || !(F[winner] > 0.0)) return out;  // P outside every M(C)
  // "b counts in the blending term of the components it blends with" (3.3.2).
  auto counts = [&](int b) {
    if (rule == BlendingRule::Naive) return true;
    for (int u : influencing) {
      if (u != b && !scene.blending.blendable(b, u) && !beats(b, u)) return false;
    }
    return true;
  };
  if (contact == ContactRule::Overlap) {
    // Superimposed objects: the last component whose own blended field reaches iso is
    // painted over the others (core/contact.h); no collision term.
    for (int c : influencing) {
      double own = F[c];
      for (int b : influencing) {
        if (b != c && scene.blending.blendable(c, b) && counts(b)) own += F[b];
      }
      if (own >= scene.iso) winner = c;
    }
  }
  std::set<int> B, U;
  for (int c : influencing) {
    if (c == winner) continue;
    (scene.blending.blendable(winner, c) ? B : U).insert(c);
  }
  double blendTerm = 0.0, collisionTerm = 0.0;
  Vec3 blendGrad = Vec3::Zero(), collisionGrad = Vec3::Zero();
  for (int b : B) {
    if (counts(b)) {
      blendTerm += F[b];
      blendGrad += G[b];
    }
  }
  bool someUnblendableAboveIso = false;
  int largest = -1;
  for (int u : U) {
    if (largest < 0 || beats(u, largest)) largest = u;
    collisionTerm += F[u];
    collisionGrad += G[u];
    someUnblendableAboveIso = someUnblendableAboveIso || F[u] >= scene.iso;
  }
  if (contact == ContactRule::Max && largest >= 0) {
    collisionTerm = F[largest];
    collisionGrad = G[largest];
  }
  out.component = winner;
  if (someUnblendableAboveIso && F[winner] >= scene.iso && contact != ContactRule::Overlap) {
    out.value = F[winner] + blendTerm - collisionTerm + scene.iso;
    out.gradient = G[winner] + blendGrad - collisionGrad;
  } else {
    out.value = F[winner] + blendTerm;
    out.gradient = G[winner] + blendGrad;
  }
  return out;
}

}  // namespace clay::test
