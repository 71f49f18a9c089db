// SPDX-License-Identifier: Apache-2.0
#include "anim/flesh.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/field.h"

namespace clay::anim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSearchSteps = 64;  // linear search step = R / 64
constexpr int kBisections = 30;
constexpr double kAngleSlack = 1e-9;  // degrees: 180 / 30 must count as 6 steps

// v rotated by m's linear part (row-vector convention), without the translation.
Vec3 rotateVector(const Vec3& v, const Mat4& m) {
  return transformPoint(v, m) - transformPoint(Vec3::Zero(), m);
}

// Bisects the segment from `out` (field < iso) to `in` (field >= iso) down to the
// isosurface crossing; returns the midpoint of the last bracket.
Vec3 bisect(const SceneField& field, Vec3 out, Vec3 in, double iso) {
  for (int i = 0; i < kBisections; ++i) {
    const Vec3 mid = 0.5 * (out + in);
    if (field.value(mid) >= iso)
      in = mid;
    else
      out = mid;
  }
  return 0.5 * (out + in);
}

// maxCoherenceDistance per potential pair; the pairs in one layer are few, so a linear
// list in insertion order keeps it simple and deterministic.
class MaxDistanceCache {
 public:
  explicit MaxDistanceCache(double iso) : iso_(iso) {}
  double get(const Potential& a, const Potential& b) {
    for (const Entry& e : entries_) {
      if (same(e.a, a) && same(e.b, b)) return e.dMax;
    }
    entries_.push_back({a, b, maxCoherenceDistance(a, b, iso_)});
    return entries_.back().dMax;
  }

 private:
  static bool same(const Potential& x, const Potential& y) {
    return x.kind() == y.kind() && x.radius() == y.radius() && x.strength() == y.strength() &&
           x.blobbiness() == y.blobbiness();
  }
  struct Entry {
    Potential a, b;
    double dMax;
  };
  double iso_;
  std::vector<Entry> entries_;
};

struct Context {
  const Scene& scene;
  const SceneField& field;
  Firmness firmness;
  double massScale;
  MaxDistanceCache dMax;
  FleshLayer& layer;
  std::vector<FleshSample>* trace;

  void record(const Vec3& start, const Vec3& end, int parent, bool strand, SampleOutcome o) {
    if (trace) trace->push_back({start, end, parent, strand, o});
  }
};

// The flesh potential for a parent: its kind and blobbiness, the given or default
// (half the parent's) radius and the given or default (the parent's) strength.
Potential fleshPotential(const Primitive& parent, const std::optional<double>& radius,
                         const std::optional<double>& strength, const std::string& what) {
  const Potential& pp = parent.potential;
  const Potential p(pp.kind(), radius.value_or(0.5 * pp.radius()), strength.value_or(pp.strength()),
                    pp.blobbiness());
  if (auto problem = p.problem()) throw ModelError(what + ": " + problem->message);
  return p;
}

FleshPrimitive makeFlesh(Context& ctx, const Vec3& position, const Potential& potential,
                         double rIso, int group) {
  FleshPrimitive f;
  f.primitive = Primitive::point(position, potential);
  f.group = group;
  f.isoRadius = rIso;
  f.mass = ctx.massScale * 4.0 / 3.0 * kPi * rIso * rIso * rIso;
  f.restPosition = position;
  return f;
}

void attachToComponent(Context& ctx, FleshPrimitive& f, int parentIndex) {
  const Primitive& parent = ctx.scene.primitives[parentIndex];
  f.parent = parentIndex;
  f.anchor = parent.closestParameter(f.restPosition);
  const double dInit = (f.restPosition - parentAnchor(parent, f.anchor)).norm();
  f.range =
      firmnessRange(dInit, ctx.dMax.get(parent.potential, f.primitive.potential), ctx.firmness);
}

const SceneComponent& componentAt(const Scene& scene, int c, const std::string& what) {
  if (c < 0 || static_cast<size_t>(c) >= scene.components.size()) {
    throw ModelError(what + ": component index " + std::to_string(c) + " out of range");
  }
  return scene.components[c];
}

// The radius of a flesh primitive's own isosurface, which gives its mass, or nullopt when it
// has none: a strength below iso, or equal to it (r_iso = 0, so no mass, and the physics'
// accelerations would be infinite).
std::optional<double> fleshIsoRadius(const Potential& pot, double iso) {
  const std::optional<double> r = pot.isoRadius(iso);
  if (!r || !(*r > 0.0)) return std::nullopt;
  return r;
}

// The coat's sample directions (world), from the component's local axes, ring by ring,
// the pole last.
std::vector<Vec3> coatDirections(const CoatDef& coat, const SceneComponent& comp) {
  const int nPhi = static_cast<int>(std::floor(180.0 / coat.dPhi + kAngleSlack));
  const bool pole = std::abs(nPhi * coat.dPhi - 180.0) <= kAngleSlack * coat.dPhi;
  const int rings = pole ? nPhi - 1 : nPhi;
  const int nPsi = static_cast<int>(std::floor(360.0 / coat.dPsi + kAngleSlack));
  std::vector<Vec3> dirs;
  for (int k = 1; k <= rings; ++k) {
    const double phi = radians(k * coat.dPhi);
    for (int l = 1; l <= nPsi; ++l) {
      const double psi = radians(l * coat.dPsi);
      dirs.emplace_back(std::sin(phi) * std::cos(psi), std::sin(phi) * std::sin(psi),
                        std::cos(phi));
    }
  }
  if (pole) dirs.emplace_back(0.0, 0.0, -1.0);
  for (Vec3& d : dirs) d = rotateVector(d, comp.world).normalized();
  return dirs;
}

// One coat sample's linear search from `start` along -u towards the parent's reference
// point g (at distance R = kSearchSteps h): the isosurface crossing, or nullopt when it
// reaches g without one.
std::optional<Vec3> coatCrossing(const Context& ctx, const Vec3& start, const Vec3& u, double h,
                                 const Vec3& g) {
  const double iso = ctx.scene.iso;
  Vec3 prev = start;
  for (int s = 1; s <= kSearchSteps; ++s) {
    const Vec3 x = s == kSearchSteps ? g : Vec3(start - (s * h) * u);
    if (ctx.field.value(x) >= iso) return bisect(ctx.field, prev, x, iso);
    prev = x;
  }
  return std::nullopt;
}

void generateCoat(Context& ctx, const CoatDef& coat) {
  const std::string what = "coat of " + componentAt(ctx.scene, coat.component, "coat").name;
  const SceneComponent& comp = ctx.scene.components[coat.component];
  if (!(coat.dPhi > 0.0) || !(coat.dPsi > 0.0) || !std::isfinite(coat.dPhi) ||
      !std::isfinite(coat.dPsi)) {
    throw ModelError(what + ": sampling steps must be positive");
  }
  const double iso = ctx.scene.iso;
  const int group = static_cast<int>(ctx.layer.groups.size());
  const size_t before = ctx.layer.primitives.size();
  const std::vector<Vec3> dirs = coatDirections(coat, comp);

  bool warned = false;
  for (std::uint32_t k = 0; k < comp.primitiveCount; ++k) {
    const int pi = static_cast<int>(comp.firstPrimitive + k);
    const Primitive& parent = ctx.scene.primitives[pi];
    const Potential pot = fleshPotential(parent, coat.radius, coat.strength, what);
    const std::optional<double> rIso = fleshIsoRadius(pot, iso);
    if (!rIso) {
      // A flesh primitive with no surface of its own has no r_iso, hence no mass.
      if (!warned) {
        ctx.layer.warnings.push_back(what + ": flesh strength " + std::to_string(pot.strength()) +
                                     " not above iso; primitives with it get no flesh");
      }
      warned = true;
      continue;
    }
    const Vec3 g = parent.referencePoint();
    const double r = parent.radius();
    const double h = r / kSearchSteps;
    for (const Vec3& u : dirs) {
      const Vec3 start = g + r * u;
      if (ctx.field.value(start) >= iso) {
        ctx.record(start, start, pi, false, SampleOutcome::StartsInside);
        continue;
      }
      const std::optional<Vec3> crossing = coatCrossing(ctx, start, u, h, g);
      if (!crossing) {
        ctx.record(start, g, pi, false, SampleOutcome::NoCrossing);
        continue;
      }
      if (ctx.field.sample(*crossing).component != coat.component) {
        ctx.record(start, *crossing, pi, false, SampleOutcome::OtherComponent);
        continue;
      }
      ctx.record(start, *crossing, pi, false, SampleOutcome::Kept);
      FleshPrimitive f = makeFlesh(ctx, *crossing, pot, *rIso, group);
      attachToComponent(ctx, f, pi);
      ctx.layer.primitives.push_back(f);
    }
  }
  if (ctx.layer.primitives.size() == before) {
    if (warned) return;  // said above: the strength, not the surface
    ctx.layer.warnings.push_back(what +
                                 ": no sample reached the component's own isosurface "
                                 "(hidden inside another component?); no coat");
    return;
  }
  ctx.layer.groups.push_back({coat.component, "flesh"});
}

// The root's crossing from the attachment point `a` along the line to (or, from inside,
// away from) its parent's generator, or nullopt with the reason in *why.
std::optional<Vec3> strandRoot(const Context& ctx, const Primitive& parent, const Vec3& a,
                               const Vec3& growth, std::string* why) {
  const double iso = ctx.scene.iso;
  const Vec3 g = parentAnchor(parent, parent.closestParameter(a));
  const double h = parent.radius() / kSearchSteps;
  const double dist = (a - g).norm();
  if (ctx.field.value(a) < iso) {
    if (dist == 0.0) {
      *why = "its parent's generator lies outside the isovolume";
      return std::nullopt;
    }
    const Vec3 u = (g - a) / dist;
    Vec3 prev = a;
    for (int s = 1;; ++s) {
      const bool last = s * h >= dist;
      const Vec3 x = last ? g : Vec3(a + (s * h) * u);
      if (ctx.field.value(x) >= iso) return bisect(ctx.field, prev, x, iso);
      if (last) break;
      prev = x;
    }
    *why = "the root reaches its parent without crossing the isosurface";
    return std::nullopt;
  }
  const Vec3 u = dist > 0.0 ? Vec3((a - g) / dist) : growth;
  Vec3 prev = a;
  for (int s = 1;; ++s) {
    const Vec3 x = a + (s * h) * u;
    if ((x - g).norm() > parent.radius()) break;
    if (ctx.field.value(x) < iso) return bisect(ctx.field, x, prev, iso);
    prev = x;
  }
  *why = "the root does not leave the isovolume within its parent's radius of influence";
  return std::nullopt;
}

// The centres of a strand's count primitives r0 apart from the root along d, cut at the
// first one inside the isovolume (4.5.2's suppressed primitives, with those after it).
std::vector<Vec3> strandCentres(Context& ctx, const Vec3& root, const Vec3& d, double r0,
                                int count, int parentIndex, const std::string& what) {
  std::vector<Vec3> centres{root};
  for (int i = 1; i < count; ++i) {
    const Vec3 p = root + (i * r0) * d;
    if (ctx.field.value(p) >= ctx.scene.iso) {
      for (int j = i; j < count; ++j) {
        const Vec3 q = root + (j * r0) * d;
        ctx.record(q, q, parentIndex, true, SampleOutcome::Suppressed);
      }
      ctx.layer.warnings.push_back(what + ": " + std::to_string(count - i) + " of " +
                                   std::to_string(count) +
                                   " primitives suppressed (inside the isovolume)");
      break;
    }
    ctx.record(p, p, parentIndex, true, SampleOutcome::Kept);
    centres.push_back(p);
  }
  return centres;
}

void generateStrand(Context& ctx, const StrandDef& def, int number) {
  const SceneComponent& comp = componentAt(ctx.scene, def.component, "strand");
  const std::string what = "strand#" + std::to_string(number) + " of " + comp.name;
  if (def.index < 0 || static_cast<std::uint32_t>(def.index) >= comp.primitiveCount) {
    throw ModelError(what + ": primitive index " + std::to_string(def.index) +
                     " out of range (the component has " + std::to_string(comp.primitiveCount) +
                     ")");
  }
  if (def.count < 1) throw ModelError(what + ": count must be at least 1");
  const int parentIndex = static_cast<int>(comp.firstPrimitive) + def.index;
  const Primitive& parent = ctx.scene.primitives[parentIndex];
  const double iso = ctx.scene.iso;
  const Potential pot = fleshPotential(parent, def.radius, def.strength, what);
  const std::optional<double> r0 = fleshIsoRadius(pot, iso);
  if (!r0) {
    ctx.layer.warnings.push_back(what + ": flesh strength not above iso (no surface); no strand");
    return;
  }
  Potential tip = pot;
  std::optional<double> tipIso = r0;
  if (def.tipRadius || def.tipStrength) {
    tip = Potential(pot.kind(), def.tipRadius.value_or(pot.radius()),
                    def.tipStrength.value_or(pot.strength()), pot.blobbiness());
    if (auto problem = tip.problem()) throw ModelError(what + " tip: " + problem->message);
    tipIso = fleshIsoRadius(tip, iso);
    if (!tipIso) {
      ctx.layer.warnings.push_back(what + ": tip strength not above iso; tip ignored");
      tip = pot;
      tipIso = r0;
    }
  }
  const Vec3 growth = rotateVector(def.direction, comp.world);
  if (!(growth.norm() > 0.0) || !isFinite(growth)) {
    ctx.layer.warnings.push_back(what + ": zero direction; no strand");
    return;
  }
  const Vec3 d = growth.normalized();
  std::string why;
  const Vec3 attachment = transformPoint(def.attachment, comp.world);
  const std::optional<Vec3> root = strandRoot(ctx, parent, attachment, d, &why);
  if (!root) {
    ctx.record(attachment, parentAnchor(parent, parent.closestParameter(attachment)), parentIndex,
               true, SampleOutcome::NoCrossing);
    ctx.layer.warnings.push_back(what + ": invalid, " + why + "; no strand");
    return;
  }
  ctx.record(attachment, *root, parentIndex, true, SampleOutcome::Kept);
  const std::vector<Vec3> centres = strandCentres(ctx, *root, d, *r0, def.count, parentIndex, what);
  const int group = static_cast<int>(ctx.layer.groups.size());
  ctx.layer.groups.push_back({def.component, "strand#" + std::to_string(number)});
  const int rootIndex = static_cast<int>(ctx.layer.primitives.size());
  for (size_t i = 0; i < centres.size(); ++i) {
    const bool last = i + 1 == centres.size();
    FleshPrimitive f = makeFlesh(ctx, centres[i], last ? tip : pot, last ? *tipIso : *r0, group);
    if (i == 0) {
      attachToComponent(ctx, f, parentIndex);
    } else {
      const FleshPrimitive& up = ctx.layer.primitives.back();
      f.parentFlesh = rootIndex + static_cast<int>(i) - 1;
      f.range =
          firmnessRange((f.restPosition - up.restPosition).norm(),
                        ctx.dMax.get(up.primitive.potential, f.primitive.potential), ctx.firmness);
    }
    ctx.layer.primitives.push_back(f);
  }
}

}  // namespace

Vec3 parentAnchor(const Primitive& parent, double anchor) {
  if (parent.generator != GeneratorKind::Segment) return parent.center;
  return parent.center + anchor * (parent.end - parent.center);
}

int coatSampleCount(double dPhi, double dPsi) {
  const int nPhi = static_cast<int>(std::floor(180.0 / dPhi + kAngleSlack));
  const bool pole = std::abs(nPhi * dPhi - 180.0) <= kAngleSlack * dPhi;
  const int nPsi = static_cast<int>(std::floor(360.0 / dPsi + kAngleSlack));
  return (pole ? nPhi - 1 : nPhi) * nPsi + (pole ? 1 : 0);
}

FleshLayer generateFlesh(const Scene& rest, const std::vector<CoatDef>& coats,
                         const std::vector<StrandDef>& strands, Firmness fleshFirmness,
                         double massScale, std::vector<FleshSample>* trace) {
  if (!(massScale > 0.0) || !std::isfinite(massScale)) {
    throw ModelError("flesh mass scale must be positive, got " + std::to_string(massScale));
  }
  FleshLayer layer;
  layer.iso = rest.iso;
  const SceneField field(rest);
  Context ctx{rest, field, fleshFirmness, massScale, MaxDistanceCache(rest.iso), layer, trace};

  // A component coated twice keeps its last coat (the script's "last setting wins").
  std::vector<const CoatDef*> chosen;
  for (const CoatDef& c : coats) {
    auto same = [&](const CoatDef* o) { return o->component == c.component; };
    auto it = std::find_if(chosen.begin(), chosen.end(), same);
    if (it == chosen.end()) {
      chosen.push_back(&c);
    } else {
      layer.warnings.push_back("coat of " + componentAt(rest, c.component, "coat").name +
                               " given twice; the last one is used");
      *it = &c;
    }
  }
  for (const CoatDef* c : chosen) generateCoat(ctx, *c);

  std::vector<int> perComponent(rest.components.size(), 0);
  for (const StrandDef& s : strands) {
    componentAt(rest, s.component, "strand");
    generateStrand(ctx, s, ++perComponent[s.component]);
  }
  return layer;
}

}  // namespace clay::anim
