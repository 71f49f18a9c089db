// SPDX-License-Identifier: Apache-2.0
#include "anim/volume_keeper.h"

#include <algorithm>
#include <cmath>

#include "anim/volume_estimate.h"
#include "core/check.h"

namespace clay::anim {
namespace {

// How close to its target an object's estimate must come (relative to its rest volume).
constexpr double kSolved = 1e-4;
constexpr int kSecantSteps = 8;
constexpr int kSweeps = 3;  // over objects that need a correction, for those in contact
// lambda's range (with weights in [-1, 1]), and the smallest strength scaling.
constexpr double kLambdaMin = 0.0, kLambdaMax = 3.0, kMinScale = 0.2;

std::vector<int> objectOfPrimitives(const Scene& s) {
  std::vector<int> out(s.primitives.size(), -1);
  for (const SceneComponent& c : s.components) {
    for (std::uint32_t i = c.firstPrimitive; i < c.firstPrimitive + c.primitiveCount; ++i) {
      out[i] = c.object;
    }
  }
  return out;
}

// The weights w_i of object o's positive primitives, in [0, 1] to grow the object and in
// [-1, 0] to shrink it: the relative share of volume each lost since the rest pose (or
// gained), so that lambda = 1 restores each one's own share, to first order where volume
// follows strength. The correction acts where the shape changed, each primitive as much as
// it changed; those that moved the other way are left alone (scaling them back too can
// undo the correction). `uniform` gives every positive primitive the weight 1 (-1).
void weigh(const Scene& frame, const VolumeEstimate& e, const std::vector<double>& restShares,
           const std::vector<int>& objectOf, int o, bool uniform, bool grow,
           std::vector<double>& w) {
  for (size_t i = 0; i < w.size(); ++i) {
    if (objectOf[i] != o) continue;
    w[i] = 0;
    if (!(frame.primitives[i].strength() > 0)) continue;
    const double larger = std::max(restShares[i], e.primitives[i]);
    const double lost = uniform ? 1.0 : larger > 0 ? (restShares[i] - e.primitives[i]) / larger : 0;
    w[i] = grow ? std::max(0.0, lost) : std::min(0.0, uniform ? -1.0 : lost);
  }
}

void scaleStrengths(std::vector<Primitive>& prims, const std::vector<double>& scale) {
  for (size_t i = 0; i < prims.size(); ++i) {
    if (scale[i] == 1.0) continue;
    Primitive& p = prims[i];
    p.potential = Potential(p.potential.kind(), p.radius(), p.strength() * scale[i],
                            p.potential.blobbiness());
  }
}

}  // namespace

VolumeKeeper::VolumeKeeper(const Scene& rest, double tolerance, double spacing)
    : tolerance_(tolerance), spacing_(spacing > 0 ? spacing : volumeSpacing(rest)) {
  CLAY_CHECK(tolerance > 0 && tolerance < 1 && spacing >= 0);
  const VolumeEstimate e = estimateVolumes(rest, spacing_);
  rest_ = e.objects;
  restPrimitives_ = e.primitives;
}

VolumeCorrection VolumeKeeper::correct(Scene& frame) const {
  CLAY_CHECK(frame.primitives.size() == restPrimitives_.size() &&
             frame.objects.size() == rest_.size());
  const VolumeEstimate e = estimateVolumes(frame, spacing_, true);
  const size_t objects = rest_.size();
  VolumeCorrection out;
  out.lambda.assign(objects, 0.0);
  auto relative = [&](const std::vector<double>& v) {
    std::vector<double> r(objects, 0.0);
    for (size_t o = 0; o < objects; ++o) r[o] = rest_[o] > 0 ? v[o] / rest_[o] - 1 : 0.0;
    return r;
  };
  out.before = relative(e.objects);
  out.after = out.before;
  // The dead band, and each object's target: the band's nearer edge.
  const double band = 0.25 * tolerance_;
  std::vector<double> target(objects, 0.0);
  std::vector<size_t> needy;
  for (size_t o = 0; o < objects; ++o) {
    if (!(rest_[o] > 0) || std::abs(out.before[o]) <= band) continue;
    target[o] = rest_[o] * (1 + std::clamp(out.before[o], -band, band));
    needy.push_back(o);
  }
  if (needy.empty()) return out;
  const std::vector<int> objectOf = objectOfPrimitives(frame);
  std::vector<double> w(frame.primitives.size(), 0.0);
  for (const size_t o : needy) {
    weigh(frame, e, restPrimitives_, objectOf, static_cast<int>(o), false, out.before[o] < 0, w);
  }
  // The band split by the weights: each volume evaluation is then linear in lambda.
  LinearBand linear = linearBand(frame, e, w);
  auto volumesAt = [&](const std::vector<double>& lambda) {
    ++out.estimates;
    return linearBandVolumes(frame, e, linear, lambda);
  };
  // lambda's upper bound for object o: no strength scaled below kMinScale.
  auto lambdaMax = [&](size_t o) {
    double most = 0;
    for (size_t i = 0; i < w.size(); ++i) {
      if (objectOf[i] == static_cast<int>(o)) most = std::max(most, -w[i]);
    }
    return most > 0 ? std::min(kLambdaMax, (1 - kMinScale) / most) : kLambdaMax;
  };
  std::vector<double> volumes = e.objects;
  // The secant method on lambda_o, the other objects' lambdas fixed; false if it cannot
  // reach the target within lambda's range.
  auto solve = [&](size_t o) {
    double ga = volumes[o] - target[o];
    if (std::abs(ga) <= kSolved * rest_[o]) return true;
    // A first step from the weighted volume: volume grows about 1.5 times as fast as
    // strength for these potentials near their iso radius.
    double weighted = 0;
    for (size_t i = 0; i < w.size(); ++i) {
      if (objectOf[i] == static_cast<int>(o)) weighted += w[i] * std::max(0.0, e.primitives[i]);
    }
    if (!(std::abs(weighted) > 1e-6 * rest_[o])) return false;
    const double top = lambdaMax(o);
    double la = out.lambda[o];
    double lb = std::clamp(la - ga / (1.5 * weighted), kLambdaMin, top);
    for (int step = 0; step < kSecantSteps; ++step) {
      out.lambda[o] = lb;
      volumes = volumesAt(out.lambda);
      const double gb = volumes[o] - target[o];
      if (std::abs(gb) <= kSolved * rest_[o]) return true;
      if (gb == ga) break;
      const double next = std::clamp(lb - gb * (lb - la) / (gb - ga), kLambdaMin, top);
      la = lb;
      ga = gb;
      lb = next;
    }
    return std::abs(volumes[o] - target[o]) <= 0.1 * band * rest_[o];
  };
  for (int sweep = 0; sweep < (needy.size() > 1 ? kSweeps : 1); ++sweep) {
    for (const size_t o : needy) {
      if (solve(o)) continue;
      // The primitives whose shares moved cannot carry it: every primitive helps.
      weigh(frame, e, restPrimitives_, objectOf, static_cast<int>(o), true, out.before[o] < 0, w);
      linear = linearBand(frame, e, w);
      out.lambda[o] = 0;
      volumes = volumesAt(out.lambda);
      solve(o);
    }
  }
  std::vector<double> scale(w.size(), 1.0);
  for (size_t i = 0; i < w.size(); ++i) {
    if (objectOf[i] >= 0) scale[i] = 1 + out.lambda[static_cast<size_t>(objectOf[i])] * w[i];
  }
  scaleStrengths(frame.primitives, scale);
  scaleStrengths(frame.localPrimitives, scale);
  out.after = relative(volumes);
  return out;
}

}  // namespace clay::anim
