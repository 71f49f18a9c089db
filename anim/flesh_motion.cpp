// SPDX-License-Identifier: Apache-2.0
#include "anim/flesh_motion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "anim/distance_constraint.h"
#include "core/check.h"
#include "core/error.h"

namespace clay::anim {
namespace {

// Below kSoftening * r_ij the repulsion keeps its magnitude at that distance: the pure
// 1/D^(n-1) growth is far too stiff for a frame-sized time step (two primitives landing
// almost on each other after a clamp would be shot apart at any speed).
constexpr double kSoftening = 0.5;
// Flesh primitives closer at rest than this fraction of their mean r_iso are duplicates
// (a strand root on a coat sample, samples of overlapping parents meeting at one point):
// their LJ stiffness b1 (n - m) / r_ij^m would need a vanishing time step, so they do not
// interact.
constexpr double kDuplicateFraction = 0.25;

bool samePotential(const Potential& x, const Potential& y) {
  return x.kind() == y.kind() && x.radius() == y.radius() && x.strength() == y.strength() &&
         x.blobbiness() == y.blobbiness();
}

// x^k for a small integer k >= 0 (the Lennard-Jones exponents): std::pow was a third of
// the physical flesh's time.
double ipow(double x, int k) {
  double r = 1.0;
  for (; k > 0; --k) r *= x;
  return r;
}

// A cell list over points with cells of `size`: the points sorted by cell, so the
// neighbours of a cell are a binary search away. Built each time step (the points move).
class CellList {
 public:
  CellList(const std::vector<FleshPrimitive>& prims, double size) : inv_(1.0 / size) {
    entries_.reserve(prims.size());
    for (size_t i = 0; i < prims.size(); ++i) {
      entries_.push_back({key(cellOf(prims[i].primitive.center)), static_cast<std::uint32_t>(i)});
    }
    std::sort(entries_.begin(), entries_.end());
  }
  /// Calls f(j) for every point in the 27 cells around p: cells in a fixed order, points
  /// in increasing index within a cell, so sums over them are deterministic.
  template <class F>
  void forEachNear(const Vec3& p, F&& f) const {
    const std::array<std::int64_t, 3> c = cellOf(p);
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const std::uint64_t k = key({c[0] + dx, c[1] + dy, c[2] + dz});
          auto it = std::lower_bound(entries_.begin(), entries_.end(), Entry{k, 0});
          for (; it != entries_.end() && it->key == k; ++it) f(it->index);
        }
  }

 private:
  struct Entry {
    std::uint64_t key;
    std::uint32_t index;
    bool operator<(const Entry& o) const { return key != o.key ? key < o.key : index < o.index; }
  };
  std::array<std::int64_t, 3> cellOf(const Vec3& p) const {
    return {cellIndex(p.x() * inv_), cellIndex(p.y() * inv_), cellIndex(p.z() * inv_)};
  }
  // Clamped, so that the conversion and the neighbours' +-1 are defined for any position
  // (far cells merge through the key's wrap anyway); NaN goes to cell 0 and the step
  // reports the position.
  static std::int64_t cellIndex(double v) {
    constexpr double kLimit = 4503599627370496.0;  // 2^52
    const double f = std::floor(v);
    return static_cast<std::int64_t>(std::isnan(f) ? 0.0 : std::clamp(f, -kLimit, kLimit));
  }
  // 21 bits a coordinate: cells wrap after 2^21, which only merges far-apart cells (their
  // points are then tested and found out of reach, never missed).
  static std::uint64_t key(const std::array<std::int64_t, 3>& c) {
    const auto bits = [](std::int64_t v) { return static_cast<std::uint64_t>(v) & 0x1fffff; };
    return bits(c[0]) | (bits(c[1]) << 21) | (bits(c[2]) << 42);
  }
  double inv_;
  std::vector<Entry> entries_;
};

// (1 - w) a + w b, exactly b at w = 1 and exactly a at w = 0.
Vec3 lerp(const Vec3& a, const Vec3& b, double w) {
  return (1.0 - w) * a + w * b;
}

const Primitive& parentIn(const std::vector<Primitive>& prims, int index) {
  CLAY_CHECK(index >= 0 && static_cast<size_t>(index) < prims.size());
  return prims[index];
}

}  // namespace

Vec3 lennardJonesForce(const Vec3& gi, const Vec3& gj, double rij, const PhysicsParameters& p) {
  const Vec3 d = gj - gi;
  const double dist = d.norm();
  const double cutoff = p.ljCutoff * rij;
  if (!(rij > 0.0) || dist == 0.0 || !(dist < cutoff)) return Vec3::Zero();
  const double q = dist / cutoff;
  const double a = (1.0 - q * q) * (1.0 - q * q);
  // b1 / D^m - b2 / D^n = b1 / D^m (1 - (rij / D)^(n - m)): exactly 0 at D = rij.
  const double soft = kSoftening * rij;
  const double de = dist < soft ? soft : dist;
  const double lj = p.ljB1 / ipow(de, p.ljM) * (1.0 - ipow(rij / de, p.ljN - p.ljM));
  return (a * lj * de / dist) * d;
}

FleshSimulator::FleshSimulator(FleshLayer layer, PhysicsParameters physics, FleshMotion motion,
                               std::optional<FloorPlane> floor)
    : flesh_(std::move(layer)), physics_(std::move(physics)), motion_(motion), floor_(floor) {
  if (physics_.damping.empty()) throw ModelError("flesh physics: damping needs a value");
  if (!(physics_.timeStep > 0.0)) throw ModelError("flesh physics: time step must be > 0");
  if (physics_.substeps < 1) throw ModelError("flesh physics: substeps must be >= 1");
  if (physics_.ljN <= physics_.ljM) {
    throw ModelError("flesh physics: Lennard-Jones n must exceed m");
  }
  if (!(physics_.ljCutoff > 0.0)) throw ModelError("flesh physics: cut-off must be > 0");
  if (!(physics_.drag >= 0.0)) throw ModelError("flesh physics: drag must be >= 0");
  if (floor_) {
    const double len = floor_->normal.norm();
    if (!(len > 0.0) || !std::isfinite(len)) throw ModelError("floor normal must be non-zero");
    floor_->normal /= len;
  }
  // Distinct potentials in order of first appearance, then d_max per pair of them.
  std::vector<Potential> distinct;
  for (const FleshPrimitive& f : flesh_.primitives) {
    const Potential& pot = f.primitive.potential;
    size_t c = 0;
    while (c < distinct.size() && !samePotential(distinct[c], pot)) ++c;
    if (c == distinct.size()) distinct.push_back(pot);
    potentialClass_.push_back(static_cast<int>(c));
  }
  classes_ = distinct.size();
  dMax_.assign(classes_ * classes_, 0.0);
  double largest = 0.0;
  for (size_t a = 0; a < classes_; ++a) {
    for (size_t b = a; b < classes_; ++b) {
      const double d = maxCoherenceDistance(distinct[a], distinct[b], flesh_.iso);
      dMax_[a * classes_ + b] = dMax_[b * classes_ + a] = d;
      largest = std::max(largest, d);
    }
  }
  searchRadius_ = physics_.ljCutoff * largest;
}

double FleshSimulator::equilibriumDistance(size_t i, size_t j) const {
  const auto& p = flesh_.primitives;
  const double rest = (p[i].restPosition - p[j].restPosition).norm();
  const auto ci = static_cast<size_t>(potentialClass_[i]);
  const auto cj = static_cast<size_t>(potentialClass_[j]);
  if (rest < kDuplicateFraction * 0.5 * (p[i].isoRadius + p[j].isoRadius)) return 0.0;
  return std::min(rest, dMax_[ci * classes_ + cj]);
}

std::uint64_t FleshSimulator::pairsInReach(std::uint64_t cap) const {
  const auto& prims = flesh_.primitives;
  if (motion_ != FleshMotion::Physical || prims.size() < 2 || !(searchRadius_ > 0.0)) return 0;
  const CellList cells(prims, searchRadius_);
  const double reach2 = searchRadius_ * searchRadius_;
  std::uint64_t pairs = 0;
  for (size_t i = 0; i < prims.size() && pairs <= cap; ++i) {
    const Vec3& gi = prims[i].primitive.center;
    cells.forEachNear(gi, [&](std::uint32_t j) {
      if (j > i && (prims[j].primitive.center - gi).squaredNorm() < reach2) ++pairs;
    });
  }
  return pairs;
}

std::vector<Vec3> FleshSimulator::forces() const {
  const auto& prims = flesh_.primitives;
  std::vector<Vec3> force(prims.size());
  for (size_t i = 0; i < prims.size(); ++i) force[i] = prims[i].mass * physics_.gravity;
  if (prims.size() < 2 || !(searchRadius_ > 0.0)) return force;
  // Pairs within the largest cut-off, found through a cell list of the generators; each
  // pair is visited once (i < j), in a fixed order, so the sums are deterministic.
  const CellList cells(prims, searchRadius_);
  const double reach2 = searchRadius_ * searchRadius_;
  for (size_t i = 0; i < prims.size(); ++i) {
    const Vec3& gi = prims[i].primitive.center;
    cells.forEachNear(gi, [&](std::uint32_t j) {
      if (j <= i || (prims[j].primitive.center - gi).squaredNorm() >= reach2) return;
      const Vec3 l =
          lennardJonesForce(gi, prims[j].primitive.center, equilibriumDistance(i, j), physics_);
      force[i] += l;
      force[j] -= l;
    });
  }
  return force;
}

void FleshSimulator::geometricStep(const std::vector<Primitive>& before,
                                   const std::vector<Primitive>& after) {
  auto& prims = flesh_.primitives;
  std::vector<Vec3> old(prims.size());
  for (size_t i = 0; i < prims.size(); ++i) old[i] = prims[i].primitive.center;
  for (size_t i = 0; i < prims.size(); ++i) {
    FleshPrimitive& f = prims[i];
    Vec3 pm0, pm1;
    if (f.parentFlesh >= 0) {
      pm0 = old[f.parentFlesh];
      pm1 = prims[f.parentFlesh].primitive.center;
    } else {
      pm0 = parentAnchor(parentIn(before, f.parent), f.anchor);
      pm1 = parentAnchor(parentIn(after, f.parent), f.anchor);
    }
    f.primitive.center = f.primitive.end = followMotion(pm0, pm1, old[i], f.range).position;
  }
}

void FleshSimulator::physicalStep(const std::vector<Primitive>& before,
                                  const std::vector<Primitive>& after, double fraction,
                                  double damping) {
  const std::vector<Vec3> force = forces();
  const double dt = physics_.timeStep;
  const double keep = std::max(0.0, 1.0 - physics_.drag * dt);
  auto& prims = flesh_.primitives;
  // In order, so a strand's parent already has its new position when its child is clamped.
  for (size_t i = 0; i < prims.size(); ++i) {
    FleshPrimitive& f = prims[i];
    const Vec3 accel = force[i] / f.mass;
    const Vec3 p0 = f.primitive.center + f.velocity * dt + accel * (dt * dt);
    f.velocity += accel * dt;
    f.velocity *= keep;
    Vec3 centre;
    if (f.parentFlesh >= 0) {
      centre = prims[f.parentFlesh].primitive.center;
    } else {
      centre = lerp(parentAnchor(parentIn(before, f.parent), f.anchor),
                    parentAnchor(parentIn(after, f.parent), f.anchor), fraction);
    }
    bool clamped = false;
    const Vec3 p1 = clampToShell(centre, p0, f.range, &clamped);
    if (clamped) {
      const Vec3 adjust = p1 - p0;
      const double len = adjust.norm();
      if (len > 0.0) f.velocity += physics_.velocityAdjust * (adjust / len);
      const Vec3 out = p1 - centre;
      if (physics_.radialBounce && out.squaredNorm() > 0.0) {
        const Vec3 radial = out.normalized();
        const double vr = f.velocity.dot(radial);
        f.velocity += (-damping - 1.0) * vr * radial;
      } else {
        f.velocity = -damping * f.velocity;
      }
    }
    f.primitive.center = f.primitive.end = p1;
  }
}

void FleshSimulator::applyFloor(double damping) {
  if (!floor_) return;
  const Vec3& n = floor_->normal;
  for (FleshPrimitive& f : flesh_.primitives) {
    const double below = floor_->offset + f.isoRadius - n.dot(f.primitive.center);
    if (below > 0.0) {
      f.primitive.center += below * n;
      f.primitive.end = f.primitive.center;
      const double vn = f.velocity.dot(n);
      if (vn < 0.0) f.velocity -= (1.0 + damping) * vn * n;
    }
  }
}

void FleshSimulator::step(const std::vector<Primitive>& componentsBefore,
                          const std::vector<Primitive>& componentsAfter) {
  const auto& damping = physics_.damping;
  if (motion_ == FleshMotion::Geometric) {
    geometricStep(componentsBefore, componentsAfter);
    applyFloor(damping[static_cast<size_t>(steps_) % damping.size()]);
    ++steps_;
    return;
  }
  const int n = physics_.substeps;
  for (int s = 1; s <= n; ++s) {
    const double d = damping[static_cast<size_t>(steps_) % damping.size()];
    physicalStep(componentsBefore, componentsAfter, s == n ? 1.0 : static_cast<double>(s) / n, d);
    applyFloor(d);
    ++steps_;
  }
}

std::size_t FleshSimulator::stateBytes() const {
  return sizeof(*this) + flesh_.primitives.size() * sizeof(FleshPrimitive) +
         potentialClass_.size() * sizeof(int) + dMax_.size() * sizeof(double);
}

double FleshSimulator::kineticEnergy() const {
  double e = 0.0;
  for (const FleshPrimitive& f : flesh_.primitives) e += 0.5 * f.mass * f.velocity.squaredNorm();
  return e;
}

}  // namespace clay::anim
