// SPDX-License-Identifier: Apache-2.0
#include "anim/coherence.h"

#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

#include "core/check.h"
#include "core/error.h"

namespace clay::anim {
namespace {

using PotentialKey = std::tuple<int, double, double, double>;

PotentialKey keyOf(const Potential& p) {
  return {static_cast<int>(p.kind()), p.radius(), p.strength(), p.blobbiness()};
}

// d_max depends only on the two potentials and iso; models repeat a few potentials many
// times, and each d_max costs ~40k evaluations.
class DMaxCache {
 public:
  explicit DMaxCache(double iso) : iso_(iso) {}
  double get(const Potential& a, const Potential& b) {
    PotentialKey ka = keyOf(a), kb = keyOf(b);
    const bool swap = kb < ka;
    if (swap) std::swap(ka, kb);
    const auto key = std::make_pair(ka, kb);
    auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
    const double d = swap ? maxCoherenceDistance(b, a, iso_) : maxCoherenceDistance(a, b, iso_);
    cache_.emplace(key, d);
    return d;
  }

 private:
  double iso_;
  std::map<std::pair<PotentialKey, PotentialKey>, double> cache_;
};

// Union-find over a component's local indices, for the connectivity checks.
struct Components {
  std::vector<std::uint32_t> parent;
  explicit Components(std::uint32_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(std::uint32_t x, std::uint32_t y) { parent[find(x)] = find(y); }
  std::uint32_t groups() {
    std::uint32_t g = 0;
    for (std::uint32_t i = 0; i < parent.size(); ++i) g += find(i) == i ? 1u : 0u;
    return g;
  }
};

template <class T>
T lastSetting(const std::vector<std::pair<int, T>>& settings, int component, T fallback) {
  for (const auto& s : settings)
    if (s.first == component) fallback = s.second;
  return fallback;
}

std::uint64_t pairKey(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

}  // namespace

std::vector<Vec3> referencePoints(const std::vector<Primitive>& prims) {
  std::vector<Vec3> out;
  out.reserve(prims.size());
  for (const auto& p : prims) out.push_back(p.referencePoint());
  return out;
}

std::vector<double> isoRadii(const std::vector<Primitive>& prims, double iso) {
  std::vector<double> out;
  out.reserve(prims.size());
  for (const auto& p : prims) out.push_back(p.potential.isoRadius(iso).value_or(0.0));
  return out;
}

namespace {

// Builds a network's connections in the documented order (coherence.h): one method a step.
class NetworkBuilder {
 public:
  NetworkBuilder(const Scene& scene, const AnimParameters& params,
                 std::vector<Connection>& connections)
      : scene_(scene),
        params_(params),
        rest_(referencePoints(scene.primitives)),
        dmax_(scene.iso),
        connections_(connections) {
    for (size_t c = 0; c < scene.components.size(); ++c) {
      firmness_.push_back(lastSetting(params.componentFirmness, static_cast<int>(c), params.firmness));
    }
  }

  // 1. Automatic networks within components.
  void addComponentNetworks() {
    for (size_t c = 0; c < scene_.components.size(); ++c) {
      const SceneComponent& sc = scene_.components[c];
      const std::uint32_t first = sc.firstPrimitive, n = sc.primitiveCount;
      const NetworkKind kind = lastSetting(params_.componentNetwork, static_cast<int>(c), params_.network);
      bool chain = kind == NetworkKind::Chain;
      if (kind == NetworkKind::Neighbours) {
        Components groups(n);
        for (std::uint32_t i = 0; i < n; ++i)
          for (std::uint32_t j = i + 1; j < n; ++j) {
            const double d = dMax(first + i, first + j);
            if ((rest_[first + i] - rest_[first + j]).norm() <= d) {
              add(first + i, first + j, d, firmness_[c]);
              groups.join(i, j);
            }
          }
        chain = n > 1 && groups.groups() > 1;
      }
      if (chain)
        for (std::uint32_t k = 0; k + 1 < n; ++k)
          add(first + k, first + k + 1, dMax(first + k, first + k + 1), firmness_[c]);
    }
  }

  // 2. Explicit connects; remembers which component pairs they join for step 3.
  void addConnects(const std::vector<ConnectDef>& connects) {
    for (const ConnectDef& def : connects) {
      const std::uint32_t a = primitiveOf(def.a, def.aIndex, def);
      const std::uint32_t b = primitiveOf(def.b, def.bIndex, def);
      if (a == b) continue;
      const Firmness f = def.firmness ? *def.firmness : firmnessFor(a, b);
      auto it = index_.find(pairKey(a, b));
      if (it != index_.end()) {
        if (def.firmness) {
          Connection& c = connections_[it->second];
          c.firmness = f;
          c.range = firmnessRange(c.dInit, c.dMax, f);
        }
      } else {
        add(a, b, dMax(a, b), f);
      }
      if (def.a != def.b) {
        joined_.insert(pairKey(static_cast<std::uint32_t>(def.a), static_cast<std::uint32_t>(def.b)));
      }
    }
  }

  // 3. The closest pair of each appearance-graph edge (3.4.4).
  void addAdjacentPairs() {
    for (const SceneObject& obj : scene_.objects) {
      for (const AppearanceEdge& e : obj.edges) {
        const auto key = pairKey(static_cast<std::uint32_t>(e.joint), static_cast<std::uint32_t>(e.link));
        if (e.joint == e.link || joined_.count(key)) continue;
        const SceneComponent& cj = scene_.components[e.joint];
        const SceneComponent& cl = scene_.components[e.link];
        double best = -1.0;
        std::uint32_t ba = 0, bb = 0;
        for (std::uint32_t i = cj.firstPrimitive; i < cj.firstPrimitive + cj.primitiveCount; ++i)
          for (std::uint32_t j = cl.firstPrimitive; j < cl.firstPrimitive + cl.primitiveCount; ++j) {
            const double d = (rest_[i] - rest_[j]).squaredNorm();
            if (best < 0.0 || d < best) {
              best = d;
              ba = i;
              bb = j;
            }
          }
        if (best >= 0.0) add(ba, bb, dMax(ba, bb), firmnessFor(ba, bb));
      }
    }
  }

 private:
  // A connection's firmness between components: the mean of the two components' bounds.
  Firmness firmnessFor(std::uint32_t a, std::uint32_t b) const {
    const Firmness fa = firmness_[scene_.componentOfPrimitive(a)];
    const Firmness fb = firmness_[scene_.componentOfPrimitive(b)];
    if (fa == fb) return fa;
    return Firmness{0.5 * (fa.fMin + fb.fMin), 0.5 * (fa.fMax + fb.fMax)};
  }
  double dMax(std::uint32_t a, std::uint32_t b) {
    return dmax_.get(scene_.primitives[a].potential, scene_.primitives[b].potential);
  }
  // Adds (a, b) unless it is a self pair or already connected.
  void add(std::uint32_t a, std::uint32_t b, double dMax, const Firmness& f) {
    if (a == b || index_.count(pairKey(a, b))) return;
    Connection c;
    c.a = a;
    c.b = b;
    c.dInit = (rest_[a] - rest_[b]).norm();
    c.dMax = dMax;
    c.firmness = f;
    c.range = firmnessRange(c.dInit, c.dMax, f);
    c.betweenComponents = scene_.componentOfPrimitive(a) != scene_.componentOfPrimitive(b);
    index_.emplace(pairKey(a, b), connections_.size());
    connections_.push_back(c);
  }
  // The scene primitive a connect names; ModelError when it does not exist.
  std::uint32_t primitiveOf(int comp, int k, const ConnectDef& def) const {
    const int nComp = static_cast<int>(scene_.components.size());
    if (comp < 0 || comp >= nComp)
      throw ModelError(fmt::format("{}: connect names component {} of a scene with {}",
                                   def.location.str(), comp, nComp));
    const SceneComponent& sc = scene_.components[comp];
    if (k < 0 || static_cast<std::uint32_t>(k) >= sc.primitiveCount)
      throw ModelError(fmt::format("{}: {} has no primitive {} (it has {}, counted from 0)",
                                   def.location.str(), sc.name, k, sc.primitiveCount));
    return sc.firstPrimitive + static_cast<std::uint32_t>(k);
  }

  const Scene& scene_;
  const AnimParameters& params_;
  const std::vector<Vec3> rest_;
  DMaxCache dmax_;
  std::vector<Connection>& connections_;
  std::vector<Firmness> firmness_;               // per component
  std::map<std::uint64_t, std::size_t> index_;  // unordered pair -> connection
  std::set<std::uint64_t> joined_;               // component pairs joined by connects
};

}  // namespace

CoherenceNetwork::CoherenceNetwork(const Scene& scene, const AnimParameters& params,
                                   const std::vector<ConnectDef>& connects)
    : adjacency_(scene.primitives.size()), iterations_(std::max(0, params.iterations)) {
  NetworkBuilder builder(scene, params, connections_);
  builder.addComponentNetworks();
  builder.addConnects(connects);
  if (params.connectAdjacent) builder.addAdjacentPairs();
  for (std::uint32_t k = 0; k < connections_.size(); ++k) {
    adjacency_[connections_[k].a].push_back({connections_[k].b, k});
    adjacency_[connections_[k].b].push_back({connections_[k].a, k});
  }
  warnRestPose(scene);
}

void CoherenceNetwork::warnRestPose(const Scene& scene) {
  auto primName = [&](std::uint32_t i) {
    const SceneComponent& sc = scene.components[scene.componentOfPrimitive(i)];
    return fmt::format("{} primitive {}", sc.name, i - sc.firstPrimitive);
  };
  for (const Connection& c : connections_) {
    if (c.dInit > c.dMax)
      warnings_.push_back(
          fmt::format("{} - {}: rest distance {:.4g} exceeds the maximum coherence distance {:.4g}",
                      primName(c.a), primName(c.b), c.dInit, c.dMax));
  }
  for (size_t comp = 0; comp < scene.components.size(); ++comp) {
    const SceneComponent& sc = scene.components[comp];
    if (sc.primitiveCount < 2) continue;
    Components groups(sc.primitiveCount);
    for (const Connection& c : connections_)
      if (!c.betweenComponents && scene.componentOfPrimitive(c.a) == static_cast<int>(comp))
        groups.join(c.a - sc.firstPrimitive, c.b - sc.firstPrimitive);
    const std::uint32_t g = groups.groups();
    if (g > 1)
      warnings_.push_back(fmt::format(
          "{}: its connections split its {} primitives into {} unconnected groups; motion "
          "does not reach all of them through the component",
          sc.name, sc.primitiveCount, g));
  }
}

int CoherenceNetwork::breachedCount(const std::vector<Vec3>& positions) const {
  int n = 0;
  for (const Connection& c : connections_)
    n += c.range.contains((positions[c.a] - positions[c.b]).norm()) ? 0 : 1;
  return n;
}

PropagationReport CoherenceNetwork::propagate(std::vector<Vec3>& positions, std::uint32_t moved,
                                              const Vec3& delta) const {
  const std::size_t n = adjacency_.size();
  CLAY_CHECK_MSG(positions.size() == n && moved < n,
                 fmt::format("{} positions and primitive {} for a network of {}", positions.size(),
                             moved, n));
  std::vector<int> depth(n, -1);
  std::vector<Vec3> old(positions);  // positions before this propagation
  std::vector<std::uint32_t> queue;
  queue.reserve(n);

  positions[moved] += delta;
  depth[moved] = 0;
  queue.push_back(moved);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t m = queue[head];
    // A primitive that did not move passes nothing on: followMotion with zero motion
    // would still resolve an old breach sideways, which is not motion following.
    const bool moving = positions[m] != old[m];
    for (const auto& [f, k] : adjacency_[m]) {
      if (depth[f] >= 0) continue;
      depth[f] = depth[m] + 1;
      queue.push_back(f);
      if (!moving) continue;
      const FollowResult r =
          followMotion(old[m], positions[m], positions[f], connections_[k].range);
      if (r.action != FollowAction::None) positions[f] = r.position;
    }
  }

  PropagationReport report;
  report.iterations = relax(positions, moved, depth);
  report.breached = breachedCount(positions);
  for (std::size_t i = 0; i < n; ++i) report.moved += positions[i] != old[i] ? 1 : 0;
  return report;
}

// Clay's extension: the thesis leaves breaches on cycles (3.4.3). Each sweep visits every
// breached connection in build order and projects it back into its range (Gauss-Seidel,
// as position-based dynamics does): both endpoints move half the correction along their
// line, except the driven primitive, which stays where the animator put it (the other
// endpoint takes the whole correction). The target is a hair (0.1% of the range) inside
// the range, so that a sweep can leave every connection strictly satisfied instead of
// converging to the boundary from outside forever. The rest pose translated with the
// driven primitive satisfies everything, so the sweeps converge; `depth` (BFS order) is
// not needed any more but kept for the report.
int CoherenceNetwork::relax(std::vector<Vec3>& positions, std::uint32_t moved,
                            const std::vector<int>& /*depth*/) const {
  int sweeps = 0;
  while (sweeps < iterations_ && breachedCount(positions) > 0) {
    ++sweeps;
    for (const Connection& c : connections_) {
      const Vec3 ab = positions[c.b] - positions[c.a];
      const double d = ab.norm();
      if (c.range.contains(d)) continue;
      const double margin = 1e-3 * (c.range.rMax - c.range.rMin);
      const double target = std::clamp(d, c.range.rMin + margin, c.range.rMax - margin);
      const Vec3 dir = d > 0.0 ? Vec3(ab / d) : Vec3(Vec3::UnitY());
      const double correction = target - d;  // > 0 pushes apart
      const double wa = c.a == moved ? 0.0 : (c.b == moved ? 1.0 : 0.5);
      positions[c.a] -= wa * correction * dir;
      positions[c.b] += (1.0 - wa) * correction * dir;
    }
  }
  return sweeps;
}

int applyFloor(std::vector<Vec3>& positions, const std::vector<double>& isoRadius,
               const FloorPlane& floor) {
  int lifted = 0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const double lowest = floor.offset + isoRadius[i];
    const double height = floor.normal.dot(positions[i]);
    if (height < lowest) {
      positions[i] += (lowest - height) * floor.normal;
      ++lifted;
    }
  }
  return lifted;
}

}  // namespace clay::anim
