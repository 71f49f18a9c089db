// SPDX-License-Identifier: Apache-2.0
#include "render/exact_surface.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "render/polynomial.h"
#include "render/ray_cone.h"
#include "render/ray_influence.h"

namespace clay::render {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Non-polynomial potentials are sampled at this fraction of the smallest active R: their
// fields vary on the scale of R, so a feature thinner than R / 64 is what can be missed.
constexpr double kSamplesPerRadius = 64;

[[noreturn]] void throwEmbree(RTCError code, const std::string& what) {
  const std::string message =
      std::string("Embree: ") + what + ": error code " + std::to_string(static_cast<int>(code));
  if (code == RTC_ERROR_OUT_OF_MEMORY) throw RefusedError(message);
  throw ModelError(message);
}

void check(RTCDevice device, const char* what) {
  const RTCError code = rtcGetDeviceError(device);
  if (code != RTC_ERROR_NONE) throwEmbree(code, what);
}

// A thread's buffers for one ray, kept between rays so that tracing allocates nothing once
// they have grown.
struct Scratch {
  std::vector<std::uint32_t> ids, open;
  std::vector<RayInfluence> influences, active;
  std::vector<double> cuts, pieceCuts;
  std::vector<ComponentTerm> terms;
  std::vector<Polynomial> polys;
};

Scratch& threadScratch() {
  thread_local Scratch scratch;
  return scratch;
}

// The ray's context for the gathering callback: Embree passes it back to the callback,
// which casts it from its first member (standard layout).
struct GatherContext {
  RTCIntersectContext base;
  std::vector<std::uint32_t>* ids;
};

void boundsCallback(const RTCBoundsFunctionArguments* args) {
  const RayPrimitive& p = static_cast<const RayPrimitive*>(args->geometryUserPtr)[args->primID];
  // Float rounding must never shrink a box: pad far above float's relative 6e-8.
  const double r = p.boundRadius + 1e-5 * (p.centre.cwiseAbs().maxCoeff() + p.boundRadius);
  RTCBounds* b = args->bounds_o;
  b->lower_x = float(p.centre.x() - r);
  b->lower_y = float(p.centre.y() - r);
  b->lower_z = float(p.centre.z() - r);
  b->upper_x = float(p.centre.x() + r);
  b->upper_y = float(p.centre.y() + r);
  b->upper_z = float(p.centre.z() + r);
}

// Records the candidate and reports no hit, so traversal goes on to every other box.
void gatherCallback(const RTCIntersectFunctionNArguments* args) {
  if (args->N != 1 || !args->valid[0]) return;
  reinterpret_cast<GatherContext*>(args->context)->ids->push_back(args->primID);
}

// Where each component's field plus those of every component it blends with, F_C + B_C,
// crosses iso on [ua, ub]: all blendable fields are summed, and where the conditional rule
// drops one from B_C the pieces are already cut (F_A = F_B).
void addOwnFieldCuts(const std::vector<Polynomial>& polys, const std::vector<ComponentTerm>& terms,
                     const BlendingGraph& blending, double iso, double ua, double ub,
                     std::vector<double>& cuts) {
  for (size_t a = 0; a < polys.size(); ++a) {
    Polynomial own = polys[a];
    for (size_t b = 0; b < polys.size(); ++b) {
      if (b != a && blending.blendable(terms[a].component, terms[b].component)) {
        own.addScaled(polys[b], 1.0);
      }
    }
    own.c[0] -= iso;
    signChanges(own, ua, ub, cuts);
  }
}

}  // namespace

struct ExactSurface::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<RayPrimitive> prims;
  std::vector<Vec3> colours;
  SceneField field;
  Aabb box;

  Impl(const Scene& s, FieldOptions options) : field(s, options) {}
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  /// The first crossing: candidates from the BVH, then sweep.
  double gatherAndSweep(const Ray& ray, double tMax, ExactWork& work) const;
  /// The first crossing among the influences of `ids` (ascending, without repeats), which
  /// hold every primitive whose area of influence the ray meets.
  double sweep(const Ray& ray, double tMax, const std::vector<std::uint32_t>& ids,
               ExactWork& work) const;
  double polynomialPiece(const Ray& ray, Scratch& scratch, double ta, double tb, bool inside) const;
  double sampledPiece(const Ray& ray, const std::vector<RayInfluence>& active, double ta, double tb,
                      bool inside, ExactWork& work) const;
  /// Whether two of the open influences' components are unblendable.
  bool unblendablePair(const std::vector<std::uint32_t>& open,
                       const std::vector<RayInfluence>& influences) const {
    for (size_t a = 0; a < open.size(); ++a) {
      const int ca = prims[influences[open[a]].prim].component;
      for (size_t b = a + 1; b < open.size(); ++b) {
        const int cb = prims[influences[open[b]].prim].component;
        if (ca != cb && !field.blending().blendable(ca, cb)) return true;
      }
    }
    return false;
  }
  /// The hit at t (+inf: none) with its shading; adds `local` and shading's work to `work`.
  SurfaceHit hitAt(const Ray& ray, double t, ExactWork& local, ExactWork* work) const;
  bool insideAt(const Ray& ray, double t) const {
    return field.value(ray.origin + t * ray.direction) >= field.iso();
  }
};

double ExactSurface::Impl::gatherAndSweep(const Ray& ray, double tMax, ExactWork& work) const {
  ++work.rays;
  if (prims.empty() || !(tMax > ray.tMin)) return kInf;
  std::vector<std::uint32_t>& ids = threadScratch().ids;
  ids.clear();
  GatherContext context;
  rtcInitIntersectContext(&context.base);
  context.ids = &ids;
  RTCRayHit rh;
  rh.ray.org_x = float(ray.origin.x());
  rh.ray.org_y = float(ray.origin.y());
  rh.ray.org_z = float(ray.origin.z());
  rh.ray.dir_x = float(ray.direction.x());
  rh.ray.dir_y = float(ray.direction.y());
  rh.ray.dir_z = float(ray.direction.z());
  // Widened: the exact intervals are clipped in double below.
  rh.ray.tnear = float(std::max(0.0, ray.tMin - 1e-5 * (1 + std::abs(ray.tMin))));
  rh.ray.tfar = std::isinf(tMax) ? std::numeric_limits<float>::infinity()
                                 : float(tMax + 1e-5 * (1 + std::abs(tMax)));
  rh.ray.time = 0;
  rh.ray.mask = 0xffffffffu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &context.base, &rh);
  if (ids.empty()) return kInf;
  // Primitive order is component order, which combineTerms and determinism rely on.
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return sweep(ray, tMax, ids, work);
}

double ExactSurface::Impl::sweep(const Ray& ray, double tMax, const std::vector<std::uint32_t>& ids,
                                 ExactWork& work) const {
  Scratch& scratch = threadScratch();
  std::vector<RayInfluence>& influences = scratch.influences;
  std::vector<double>& cuts = scratch.cuts;
  influences.clear();
  cuts.clear();
  work.candidates += ids.size();
  for (const std::uint32_t id : ids) {
    const RayPrimitive& p = prims[id];
    // Written in place: a copy of the whole struct after its fields were stored one by one
    // stalled on store forwarding.
    RayInfluence& in = influences.emplace_back();
    if (rayInfluence(p, ray, id, in)) {
      in.t0 = std::max(in.t0, ray.tMin);
      in.t1 = std::min(in.t1, tMax);
    }
    const double t0 = in.t0, t1 = in.t1;
    if (!(t0 < t1)) {  // also when the ray misses: in stays zero
      influences.pop_back();
      continue;
    }
    cuts.push_back(t0);
    cuts.push_back(t1);
    const double ds = ray.direction.dot(p.d);
    if (p.length2 > 0 && ds != 0) {
      const double es = (ray.origin - p.a).dot(p.d);
      for (const double t : {-es / ds, (p.length2 - es) / ds}) {
        if (t > t0 && t < t1) cuts.push_back(t);
      }
    }
  }
  if (influences.empty()) return kInf;
  work.influences += influences.size();
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());

  // Outside every influence the field is 0, below a positive iso: a ray starting there (as
  // primary rays do) needs no evaluation to know it starts outside.
  const bool outsideAll = cuts.front() > ray.tMin;
  const bool evaluateStart = !(outsideAll && field.iso() > 0);
  work.fieldEvaluations += evaluateStart;
  bool inside = evaluateStart && insideAt(ray, ray.tMin);
  if (inside && outsideAll) return ray.tMin;
  // Sweep the pieces with the open influences (entered, not yet left) in primitive order,
  // which is component order.
  std::sort(influences.begin(), influences.end(),
            [](const RayInfluence& x, const RayInfluence& y) { return x.t0 < y.t0; });
  std::vector<std::uint32_t>& open = scratch.open;
  open.clear();
  std::vector<RayInfluence>& active = scratch.active;
  const double iso = field.iso();
  size_t next = 0;
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double ta = cuts[k], tb = cuts[k + 1], tm = 0.5 * (ta + tb);
    ++work.pieces;
    for (; next < influences.size() && influences[next].t0 < tm; ++next) {
      const auto at = std::upper_bound(
          open.begin(), open.end(), influences[next].prim,
          [&](std::uint32_t prim, std::uint32_t i) { return prim < influences[i].prim; });
      open.insert(at, std::uint32_t(next));
    }
    open.erase(std::remove_if(open.begin(), open.end(),
                              [&](std::uint32_t i) { return !(tm < influences[i].t1); }),
               open.end());
    // The rim blend of `contact ... smooth R` is neither bounded by the terms nor
    // polynomial: pieces where two unblendable components act are sampled.
    const bool blended = field.contact().smooth > 0 && unblendablePair(open, influences);
    double bound = 0;
    for (const std::uint32_t i : open) {
      bound += fieldBound(influences[i], prims[influences[i].prim], ta, tb);
    }
    // The ABC field is at most the sum of its positive terms (combineTerms: the collision
    // term only lowers it), so a piece bounded below iso holds no surface: most of a ray's
    // pieces are settled here, before any polynomial is built. The margin covers rounding.
    if (open.empty() || (!blended && bound < iso * (1 - 1e-12))) {
      if (inside) return ta;
      continue;
    }
    active.clear();
    bool polynomial = !blended;
    for (const std::uint32_t i : open) {
      active.push_back(influences[i]);
      polynomial = polynomial && prims[influences[i].prim].polynomial;
    }
    ++work.solvedPieces;
    const double t = polynomial ? polynomialPiece(ray, scratch, ta, tb, inside)
                                : sampledPiece(ray, active, ta, tb, inside, work);
    if (t < kInf) return t;
  }
  return inside && cuts.back() < tMax ? cuts.back() : kInf;
}

double ExactSurface::Impl::polynomialPiece(const Ray& ray, Scratch& scratch, double ta, double tb,
                                           bool inside) const {
  const double tm = 0.5 * (ta + tb), ua = ta - tm, ub = tb - tm, iso = field.iso();
  // Undeformed component fields F_C(u); `active` is in component order.
  const std::vector<RayInfluence>& active = scratch.active;
  std::vector<ComponentTerm>& terms = scratch.terms;
  std::vector<Polynomial>& polys = scratch.polys;
  terms.clear();
  polys.clear();
  int degree = 0;
  for (const RayInfluence& in : active) {
    const RayPrimitive& p = prims[in.prim];
    if (terms.empty() || terms.back().component != p.component) {
      terms.push_back({p.component, 0.0, Vec3::Zero()});
      polys.emplace_back();
    }
    polys.back().addScaled(primitivePolynomial(p, ray, tm), 1.0);
    degree = std::max(degree, polys.back().degree);
  }
  const size_t n = polys.size();
  // Components that all blend with each other add up (combineTerms: no collision term, and
  // the winner is positive wherever the sum reaches a positive iso), so F - iso is one
  // polynomial over the whole piece: the usual case, and every undeformed scene.
  bool blendable = iso > 0;
  for (size_t a = 0; a < n && blendable; ++a) {
    for (size_t b = a + 1; b < n && blendable; ++b) {
      blendable = field.blending().blendable(terms[a].component, terms[b].component);
    }
  }
  if (blendable) {
    Polynomial sum = polys[0];
    for (size_t c = 1; c < n; ++c) sum.addScaled(polys[c], 1.0);
    sum.c[0] -= iso;
    if ((sum(ua) >= 0) != inside) return ta;
    const double u = firstSignChange(sum, ua, ub);
    return u < kInf ? tm + u : kInf;
  }
  // Where the combination may change: F_C crossing iso or 0, F_A crossing F_B.
  std::vector<double>& cuts = scratch.pieceCuts;
  cuts.assign({ua, ub});
  for (size_t a = 0; a < n; ++a) {
    Polynomial q = polys[a];
    signChanges(q, ua, ub, cuts);
    q.c[0] -= iso;
    signChanges(q, ua, ub, cuts);
    for (size_t b = a + 1; b < n; ++b) {
      Polynomial diff = polys[a];
      diff.addScaled(polys[b], -1.0);
      signChanges(diff, ua, ub, cuts);
    }
  }
  // Under `contact overlap` the painter's winner changes where a component's own blended
  // field F_C + B_C crosses iso (core/field.cpp paintersWinner).
  if (field.contact().rule == ContactRule::Overlap) {
    addOwnFieldCuts(polys, terms, field.blending(), iso, ua, ub, cuts);
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());

  auto coefficient = [](const Polynomial& q, int i) {
    return i <= kMaxPolynomialDegree ? q.c[i] : 0.0;
  };
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double u0 = cuts[k], u1 = cuts[k + 1], um = 0.5 * (u0 + u1);
    for (size_t c = 0; c < n; ++c) terms[c].f = polys[c](um);
    // combineTerms is linear in (f, g) once its comparisons (made on f) are fixed: carry
    // three coefficients at a time in g to get the combined polynomial.
    Polynomial g;
    g.degree = degree;
    double value = 0;
    for (int chunk = 0; 3 * chunk <= degree; ++chunk) {
      for (size_t c = 0; c < n; ++c) {
        terms[c].g = Vec3(coefficient(polys[c], 3 * chunk), coefficient(polys[c], 3 * chunk + 1),
                          coefficient(polys[c], 3 * chunk + 2));
      }
      const FieldSample s = combineTerms<true>(terms.data(), n, field.blending(), iso,
                                               field.options().rule, field.contact());
      for (int j = 0; j < 3 && 3 * chunk + j <= kMaxPolynomialDegree; ++j) {
        g.c[static_cast<size_t>(3 * chunk + j)] = s.gradient[j];
      }
      if (chunk == 0) value = s.value;
    }
    // The value also holds the collision term's constant iso, or not.
    const double constant = value - g(um);
    g.c[0] += (std::abs(constant - iso) < std::abs(constant) ? iso : 0.0) - iso;
    if ((g(u0) >= 0) != inside) return tm + u0;
    const double u = firstSignChange(g, u0, u1);
    if (u < kInf) return tm + u;
  }
  return kInf;
}

double ExactSurface::Impl::sampledPiece(const Ray& ray, const std::vector<RayInfluence>& active,
                                        double ta, double tb, bool inside, ExactWork& work) const {
  double rMin = kInf;
  for (const RayInfluence& in : active) rMin = std::min(rMin, prims[in.prim].potential.radius());
  const double step = rMin / kSamplesPerRadius / ray.direction.norm();
  const auto n = static_cast<long>(std::ceil((tb - ta) / step));
  double lo = ta;
  for (long i = 1; i <= n; ++i) {
    double hi = i == n ? tb : ta + (tb - ta) * double(i) / double(n);
    ++work.fieldEvaluations;
    if (insideAt(ray, hi) == inside) {
      lo = hi;
      continue;
    }
    for (;;) {
      const double mid = lo + 0.5 * (hi - lo);
      if (!(mid > lo && mid < hi)) return hi;
      ++work.fieldEvaluations;
      (insideAt(ray, mid) == inside ? lo : hi) = mid;
    }
  }
  return kInf;
}

ExactSurface::ExactSurface(const Scene& scene, FieldOptions options)
    : impl_(std::make_unique<Impl>(scene, options)) {
  Impl& m = *impl_;
  if (scene.primitives.size() >= 0xffffffffu) {
    throw RefusedError("exact surface: more than 2^32 - 1 primitives");
  }
  m.colours = scene.componentColours();
  for (const SceneComponent& c : scene.components) {
    for (std::uint32_t k = c.firstPrimitive; k < c.firstPrimitive + c.primitiveCount; ++k) {
      const Primitive& q = scene.primitives[k];
      m.prims.emplace_back(q, static_cast<int>(&c - scene.components.data()));
      m.box.extend(q.bounds());
    }
  }
  m.device = rtcNewDevice(nullptr);
  if (!m.device) check(nullptr, "creating the device");
  m.scene = rtcNewScene(m.device);
  check(m.device, "creating the scene");
  rtcSetSceneFlags(m.scene, RTC_SCENE_FLAG_ROBUST);
  if (!m.prims.empty()) {
    RTCGeometry geometry = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_USER);
    check(m.device, "creating the influence geometry");
    rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned>(m.prims.size()));
    rtcSetGeometryUserData(geometry, m.prims.data());
    rtcSetGeometryBoundsFunction(geometry, boundsCallback, nullptr);
    rtcSetGeometryIntersectFunction(geometry, gatherCallback);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(m.scene, geometry);
    rtcReleaseGeometry(geometry);
    check(m.device, "setting up the influence geometry");
  }
  rtcCommitScene(m.scene);
  check(m.device, "building the influence BVH");
}

ExactSurface::~ExactSurface() = default;
ExactSurface::ExactSurface(ExactSurface&&) noexcept = default;
ExactSurface& ExactSurface::operator=(ExactSurface&&) noexcept = default;

const SceneField& ExactSurface::field() const {
  return impl_->field;
}
const Aabb& ExactSurface::bounds() const {
  return impl_->box;
}

double ExactSurface::firstCrossing(const Ray& ray, double tMax, ExactWork* work) const {
  ExactWork local;
  const double t = impl_->gatherAndSweep(ray, tMax, local);
  if (work) *work += local;
  return t;
}

void ExactSurface::candidates(const RayCone& cone, const CandidateList* within,
                              CandidateList& out) const {
  out.ids_.clear();
  const auto& prims = impl_->prims;
  auto test = [&](std::uint32_t id) {
    if (coneMeetsBall(cone, prims[id].centre, prims[id].boundRadius)) out.ids_.push_back(id);
  };
  if (within) {
    for (const std::uint32_t id : within->ids_) test(id);
  } else {
    for (std::uint32_t id = 0; id < prims.size(); ++id) test(id);
  }
}

bool ExactSurface::occluded(const Ray& ray, double tMax, ExactWork* work) const {
  return firstCrossing(ray, tMax, work) < kInf;
}

SurfaceHit ExactSurface::intersect(const Ray& ray, double tMax, ExactWork* work) const {
  ExactWork local;
  return impl_->hitAt(ray, impl_->gatherAndSweep(ray, tMax, local), local, work);
}

SurfaceHit ExactSurface::intersect(const Ray& ray, const CandidateList& candidates, double tMax,
                                   ExactWork* work) const {
  ExactWork local;
  ++local.rays;
  const double t = impl_->prims.empty() || !(tMax > ray.tMin)
                       ? kInf
                       : impl_->sweep(ray, tMax, candidates.ids(), local);
  return impl_->hitAt(ray, t, local, work);
}

SurfaceHit ExactSurface::Impl::hitAt(const Ray& ray, double t, ExactWork& local,
                                     ExactWork* work) const {
  SurfaceHit hit;
  // Shading's: the sample (normal, component) and the winner's group (colour).
  if (t < kInf) local.fieldEvaluations += 2;
  if (work) *work += local;
  if (!(t < kInf)) return hit;
  hit.hit = true;
  hit.t = t;
  hit.point = ray.origin + t * ray.direction;
  const FieldSample s = field.sample(hit.point);
  const double len = s.gradient.norm();
  if (len > 0) hit.normal = -s.gradient / len;
  hit.component = s.component;
  // Over the winner's blending group only, as the Cd grid and meshes: the colour changes
  // crisply across a contact surface.
  const auto group = field.winnerGroup(hit.point);
  if (auto c = blendColours(group.data(), group.size(), colours.data())) hit.colour = *c;
  return hit;
}

}  // namespace clay::render
