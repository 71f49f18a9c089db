// SPDX-License-Identifier: Apache-2.0
#include "anim/volume_keeper.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "anim/volume_estimate.h"
#include "core/check.h"

namespace clay::anim {
namespace {

// How close to its target an object's estimate must come (relative to its rest volume).
constexpr double kSolved = 1e-4;
constexpr int kSecantSteps = 8;
constexpr int kSweeps = 3;  // over objects that need a correction, for those in contact
// Passes of the linearised solve, each from a fresh estimate of the frame it corrected,
// until every object's estimate is within kRecheck dead bands of its target.
constexpr int kPasses = 3;
constexpr double kRecheck = 0.2;
// The band's volumes are trusted, with no fresh estimate, when the points the correction
// brings within the partial volumes' ramp lay at most this many cells from the surface
// before it: half a cell inside the band (two cells each side).
constexpr double kTrustedReach = 1.5;
// A pass amplitude's range (weights in [-1, 1]; at least kLambdaMin on the first pass),
// and every strength's, kMinScale to 1 + kLambdaMax times the animator's.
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

// One linearised solve from estimate e of `frame`: lambdas d (per object) that bring each
// needy object's volume, recomputed from e's band with frame's strengths scaled by
// 1 + d w_i, to its target; the secant method on each object in turn, the others' fixed.
struct BandSolve {
  BandSolve(const Scene& f, const VolumeEstimate& est, const std::vector<double>& r,
            const std::vector<double>& t, const std::vector<int>& of, std::vector<double> weights,
            double deadBand, int* count)
      : frame(f),
        e(est),
        rest(r),
        target(t),
        objectOf(of),
        w(std::move(weights)),
        band(deadBand),
        estimates(count),
        linear(linearBand(f, est, w)),
        volumes(est.objects) {}

  const Scene& frame;
  const VolumeEstimate& e;
  const std::vector<double>& rest;
  const std::vector<double>& target;
  const std::vector<int>& objectOf;
  std::vector<double> w;               // per primitive, relative to frame's strengths
  std::pair<double, double> d0{0, 0};  // d's range for the object being solved
  double band;                         // the dead band (relative)
  int* estimates;
  LinearBand linear;
  std::vector<double> volumes;

  std::vector<double> volumesAt(const std::vector<double>& d) {
    ++*estimates;
    return linearBandVolumes(frame, e, linear, d);
  }

  // False if the target cannot be reached within d0.
  bool solve(size_t o, std::vector<double>& d) {
    double ga = volumes[o] - target[o];
    if (std::abs(ga) <= kSolved * rest[o]) return true;
    // A first step from the weighted volume: volume grows about 1.5 times as fast as
    // strength for these potentials near their iso radius.
    double weighted = 0;
    for (size_t i = 0; i < w.size(); ++i) {
      if (objectOf[i] == static_cast<int>(o)) weighted += w[i] * std::max(0.0, e.primitives[i]);
    }
    if (!(std::abs(weighted) > 1e-6 * rest[o])) return false;
    double la = d[o];
    double lb = std::clamp(la - ga / (1.5 * weighted), d0.first, d0.second);
    for (int step = 0; step < kSecantSteps; ++step) {
      d[o] = lb;
      volumes = volumesAt(d);
      const double gb = volumes[o] - target[o];
      if (std::abs(gb) <= kSolved * rest[o]) return true;
      if (gb == ga) break;
      const double next = std::clamp(lb - gb * (lb - la) / (gb - ga), d0.first, d0.second);
      la = lb;
      ga = gb;
      lb = next;
    }
    return std::abs(volumes[o] - target[o]) <= 0.1 * band * rest[o];
  }
};

// The range of pass amplitudes d for object o that keep every strength of it, the
// animator's times scale_i (1 + d w_i), between kMinScale and 1 + kLambdaMax of the
// animator's; d >= kLambdaMin on the first pass (the direction the weights give).
std::pair<double, double> amplitudeRange(const std::vector<double>& w,
                                         const std::vector<double>& scale,
                                         const std::vector<int>& objectOf, size_t o, bool first) {
  double low = first ? kLambdaMin : -kLambdaMax, high = kLambdaMax;
  for (size_t i = 0; i < w.size(); ++i) {
    if (objectOf[i] != static_cast<int>(o) || w[i] == 0) continue;
    const double a = (kMinScale / scale[i] - 1) / w[i],
                 b = ((1 + kLambdaMax) / scale[i] - 1) / w[i];
    low = std::max(low, std::min(a, b));
    high = std::min(high, std::max(a, b));
  }
  return {low, std::max(low, high)};
}

// What one pass needs besides the frame and its estimate.
struct PassInput {
  const std::vector<double>& rest;
  const std::vector<double>& restShares;
  const std::vector<double>& target;
  const std::vector<size_t>& needy;
  const std::vector<int>& objectOf;
  double band;
};

// What a pass found: the band's volumes at the new lambdas, and the band's reach
// (bandReach, cells).
struct PassResult {
  std::vector<double> volumes;
  double reach = 0;
};

// One pass on `frame`, whose strengths are the animator's times `scale`: the amplitudes d
// (per object) of the scaling 1 + d w_i of frame's strengths that bring the band's volumes
// to the targets, added to out.lambda and multiplied into `scale`. An object whose
// weights cannot get there is given uniform ones (`w` changes).
PassResult solvePass(const Scene& frame, const VolumeEstimate& e, const PassInput& in, bool first,
                     std::vector<double>& w, std::vector<double>& scale, VolumeCorrection& out) {
  BandSolve b(frame, e, in.rest, in.target, in.objectOf, w, in.band, &out.estimates);
  std::vector<double> d(in.rest.size(), 0.0);
  for (int sweep = 0; sweep < (in.needy.size() > 1 ? kSweeps : 1); ++sweep) {
    for (const size_t o : in.needy) {
      b.d0 = amplitudeRange(w, scale, in.objectOf, o, first);
      if (b.solve(o, d)) continue;
      // The primitives whose shares moved cannot carry it: every primitive helps.
      weigh(frame, e, in.restShares, in.objectOf, static_cast<int>(o), true, out.before[o] < 0, w);
      b.w = w;
      b.linear = linearBand(frame, e, b.w);
      b.d0 = amplitudeRange(w, scale, in.objectOf, o, first);
      d[o] = 0;
      b.volumes = b.volumesAt(d);
      b.solve(o, d);
    }
  }
  for (size_t o = 0; o < d.size(); ++o) out.lambda[o] += d[o];
  for (size_t i = 0; i < w.size(); ++i) {
    if (in.objectOf[i] >= 0) scale[i] *= 1 + d[static_cast<size_t>(in.objectOf[i])] * w[i];
  }
  return {b.volumes, bandReach(frame, e, b.linear, d)};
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
  VolumeEstimate e = estimateVolumes(frame, spacing_, true);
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
  const PassInput in{rest_, restPrimitives_, target, needy, objectOf, band};
  const std::vector<Primitive> world = frame.primitives, local = frame.localPrimitives;
  std::vector<double> scale(w.size(), 1.0);
  for (int pass = 0; pass < kPasses; ++pass) {
    const PassResult r = solvePass(frame, e, in, pass == 0, w, scale, out);
    frame.primitives = world;
    frame.localPrimitives = local;
    scaleStrengths(frame.primitives, scale);
    scaleStrengths(frame.localPrimitives, scale);
    // The band holds the points within two cells of the surface estimated: a correction of
    // several percent, concentrated on the primitives that lost volume, can move parts of
    // the surface farther (in Stickleg's stretched samba frames the band said +0.25% where
    // the corrected frame's estimate said +1.4%). Where it did, the corrected frame's own
    // estimate is the check, and the next pass's start.
    if (r.reach <= kTrustedReach) {
      out.after = relative(r.volumes);
      break;
    }
    const bool last = pass + 1 == kPasses;
    e = estimateVolumes(frame, spacing_, !last);
    ++out.estimates;
    out.after = relative(e.objects);
    bool solved = true;
    for (const size_t o : needy) {
      solved = solved && std::abs(e.objects[o] - target[o]) <= kRecheck * band * rest_[o];
    }
    if (solved || last) break;
  }
  return out;
}

}  // namespace clay::anim
