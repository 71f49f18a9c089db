// SPDX-License-Identifier: Apache-2.0
// The crease at contact rims and what `contact ... smooth R` does to it (issue 18, part 3;
// docs/benchmarks/rim-angle.md). For each model and each range R (0 = the thesis's field):
//   - rim points: points of the surface F = iso where the winner switches between two
//     unblendable components X and Y (F_X = F_Y), found by Newton steps on the two equations
//     from every lattice point near such a switch;
//   - the angle between the surface normals just either side of the switch at each rim
//     point (at +-delta along the switch surface's normal, projected back onto the
//     surface): the largest and the mean, in degrees;
//   - the reach of the blend: the largest distance from the nearest rim point at which the
//     field differs from R = 0 on the contact surface inside the solid, and on the
//     thesis's surface outside it; and the largest outward shift of that surface.
//
//   build/bench/clay_rim_angle [--quick] [MODEL...] [--ranges R1,R2,...]
//
// Without models it measures examples/collision-two.model (two balls),
// self-collision.model (Fig 3.16) and arm.model (the elbow of Fig 3.8).
#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "core/field.h"
#include "core/scene.h"
#include "core/scene_builder.h"

namespace {

using clay::ComponentTerm;
using clay::Scene;
using clay::SceneField;
using clay::Vec3;

constexpr double kPi = 3.14159265358979323846;

Vec3 gradientOf(const SceneField& f, const Vec3& p, double step) {
  Vec3 g;
  for (int a = 0; a < 3; ++a) {
    Vec3 d = Vec3::Zero();
    d[a] = step;
    g[a] = (f.value(p + d) - f.value(p - d)) / (2 * step);
  }
  return g;
}

// F_X - F_Y at p and its gradient (zero fields for components not influencing p).
double difference(const SceneField& f, const Vec3& p, int x, int y, Vec3& gradient) {
  auto terms = f.componentValues(p);
  f.addGradients(p, terms.data(), terms.size());
  double e = 0;
  gradient = Vec3::Zero();
  for (const ComponentTerm& t : terms) {
    if (t.component == x) {
      e += t.f;
      gradient += t.g;
    } else if (t.component == y) {
      e -= t.f;
      gradient -= t.g;
    }
  }
  return e;
}

// The pair of unblendable components whose switch F_X = F_Y creases the field near p: of
// the unblendable pairs with positive fields that no third component competing with either
// beats (as the rim blend's gate), the one with the largest fields. X wins over Y at p.
// (The winner itself may be a joint both blend with: the field is then F_J + max(F_X, F_Y).)
bool topPair(const SceneField& f, const Vec3& p, int& x, int& y) {
  const auto terms = f.componentValues(p);
  const clay::BlendingGraph& bg = f.blending();
  double best = -1;
  for (size_t a = 0; a < terms.size(); ++a) {
    for (size_t b = a + 1; b < terms.size(); ++b) {
      const int ca = terms[a].component, cb = terms[b].component;
      if (!(terms[a].f > 0 && terms[b].f > 0) || bg.blendable(ca, cb)) continue;
      const double low = std::min(terms[a].f, terms[b].f);
      bool beaten = false;
      for (size_t z = 0; z < terms.size() && !beaten; ++z) {
        const int cz = terms[z].component;
        if (z == a || z == b || (bg.blendable(cz, ca) && bg.blendable(cz, cb))) continue;
        beaten = terms[z].f > low;
      }
      if (beaten || low <= best) continue;
      best = low;
      const bool aWins = terms[a].f >= terms[b].f;
      x = aWins ? ca : cb;
      y = aWins ? cb : ca;
    }
  }
  return best > 0;
}

struct RimPoint {
  Vec3 p;
  int x, y;
};

// Whether p, on F = iso, is on the outer surface: the field drops below iso next to it. (On
// the thesis's contact surfaces F = iso + |F_X - F_Y| is iso too, but >= iso all round.)
bool outerSurface(const SceneField& f, const Vec3& p, double scale) {
  const double d = 1e-4 * scale;
  for (int a = 0; a < 3; ++a) {
    for (const double s : {-d, d}) {
      Vec3 q = p;
      q[a] += s;
      if (f.value(q) < f.iso() - 1e-9) return true;
    }
  }
  return false;
}

// Newton on (F - iso, F_X - F_Y) with the minimum-norm step, from lattice points near a
// switch between unblendable components and near the surface.
std::vector<RimPoint> rimPoints(const SceneField& f, const Scene& scene, double h, double scale) {
  const clay::Aabb box = scene.influenceBounds();
  std::vector<RimPoint> out;
  const double iso = scene.iso;
  for (double px = box.min.x(); px <= box.max.x(); px += h) {
    for (double py = box.min.y(); py <= box.max.y(); py += h) {
      for (double pz = box.min.z(); pz <= box.max.z(); pz += h) {
        Vec3 p(px, py, pz);
        int x, y;
        if (!topPair(f, p, x, y)) continue;
        Vec3 ge;
        const double e0 = difference(f, p, x, y, ge);
        const double r0 = f.value(p) - iso;
        const Vec3 gf0 = gradientOf(f, p, 1e-7 * scale);
        // Only within about a lattice step of both equations' zero sets.
        if (std::abs(e0) > 1.5 * h * ge.norm() || std::abs(r0) > 1.5 * h * gf0.norm()) continue;
        bool converged = false;
        for (int it = 0; it < 40 && !converged; ++it) {
          Vec3 gx;
          const double e = difference(f, p, x, y, gx);
          const double r = f.value(p) - iso;
          const Vec3 gf = gradientOf(f, p, 1e-7 * scale);
          Eigen::Matrix<double, 2, 3> J;
          J.row(0) = gf.transpose();
          J.row(1) = gx.transpose();
          const Eigen::Vector2d res(r, e);
          const Eigen::Matrix2d JJ = J * J.transpose();
          if (std::abs(JJ.determinant()) < 1e-30) break;
          const Vec3 step = J.transpose() * JJ.inverse() * res;
          p -= step;
          converged = step.norm() < 1e-11 * scale;
        }
        int x2, y2;
        if (!converged || !topPair(f, p, x2, y2) || std::minmax(x, y) != std::minmax(x2, y2) ||
            !outerSurface(f, p, scale)) {
          continue;
        }
        out.push_back({p, x, y});
      }
    }
  }
  return out;
}

// The angle (degrees) between the normals of the surface just either side of the switch.
double creaseAngle(const SceneField& f, const RimPoint& rim, double scale) {
  Vec3 ge;
  difference(f, rim.p, rim.x, rim.y, ge);
  const Vec3 m = ge.normalized();
  const double delta = 1e-5 * scale, fd = 1e-8 * scale;
  Vec3 normals[2];
  for (int s = 0; s < 2; ++s) {
    Vec3 p = rim.p + (s ? delta : -delta) * m;
    for (int it = 0; it < 8; ++it) {
      const Vec3 g = gradientOf(f, p, fd);
      p -= (f.value(p) - f.iso()) * g / g.squaredNorm();
    }
    normals[s] = gradientOf(f, p, fd).normalized();
  }
  return std::acos(std::clamp(normals[0].dot(normals[1]), -1.0, 1.0)) * 180 / kPi;
}

double distanceToRim(const Vec3& p, const std::vector<RimPoint>& rim) {
  double d = INFINITY;
  for (const RimPoint& r : rim) d = std::min(d, (p - r.p).norm());
  return d;
}

// How far out along the thesis's outward normal at q (on its surface) the blended surface
// lies: bisection on the blended field from q to where it is outside.
double outwardShift(const SceneField& plain, const SceneField& blended, const Vec3& q,
                    double scale) {
  const Vec3 g = gradientOf(plain, q, 1e-7 * scale);
  if (!(g.norm() > 1e-6)) return 0;  // on a contact surface's edge, F is flat there
  const Vec3 n = -g.normalized();
  double lo = 0, hi = 1e-3 * scale;
  while (blended.value(q + hi * n) >= blended.iso() && hi < scale) {
    lo = hi;
    hi *= 2;
  }
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (blended.value(q + mid * n) >= blended.iso() ? lo : hi) = mid;
  }
  return lo;
}

struct Reach {
  double contact = 0;  // farthest from the rim that the contact surface's field changed
  double surface = 0;  // farthest from the rim that the thesis's surface moved
  double shift = 0;    // largest outward shift of the thesis's surface
  int contactSamples = 0, surfaceSamples = 0;
};

// Samples the thesis's contact surfaces (switches inside the solid) and surface (F = iso)
// on a lattice, projected by Newton steps, and compares the blended field there.
Reach reach(const SceneField& plain, const SceneField& blended, const Scene& scene,
            const std::vector<RimPoint>& rim, double h, double scale) {
  Reach out;
  const clay::Aabb box = scene.influenceBounds();
  const double iso = scene.iso;
  for (double px = box.min.x(); px <= box.max.x(); px += h) {
    for (double py = box.min.y(); py <= box.max.y(); py += h) {
      for (double pz = box.min.z(); pz <= box.max.z(); pz += h) {
        Vec3 p(px, py, pz);
        int x, y;
        const double v = plain.value(p);
        if (topPair(plain, p, x, y) && v > iso) {
          // Onto the switch F_X = F_Y.
          Vec3 q = p, g;
          for (int it = 0; it < 20; ++it) {
            const double e = difference(plain, q, x, y, g);
            q -= e * g / g.squaredNorm();
          }
          int x2, y2;
          if (topPair(plain, q, x2, y2) && plain.value(q) > iso &&
              std::abs(difference(plain, q, x, y, g)) < 1e-12) {
            ++out.contactSamples;
            if (std::abs(blended.value(q) - plain.value(q)) > 1e-12) {
              out.contact = std::max(out.contact, distanceToRim(q, rim));
            }
          }
        }
        if (std::abs(v - iso) < h * 2) {
          Vec3 q = p;
          for (int it = 0; it < 12; ++it) {
            const Vec3 g = gradientOf(plain, q, 1e-7 * scale);
            q -= (plain.value(q) - iso) * g / g.squaredNorm();
          }
          if (std::abs(plain.value(q) - iso) > 1e-10 || !outerSurface(plain, q, scale)) continue;
          ++out.surfaceSamples;
          const double dv = blended.value(q) - iso;
          if (std::abs(dv) > 1e-12) {
            out.surface = std::max(out.surface, distanceToRim(q, rim));
            out.shift = std::max(out.shift, outwardShift(plain, blended, q, scale));
          }
        }
      }
    }
  }
  return out;
}

std::vector<double> parseRanges(const std::string& s) {
  std::vector<double> out;
  size_t at = 0;
  while (at <= s.size()) {
    const size_t comma = s.find(',', at);
    out.push_back(std::stod(s.substr(at, comma - at)));
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) try {
  bool quick = false;
  std::vector<std::string> models;
  std::vector<double> ranges = {0, 0.1, 0.25, 0.5, 1.0};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      quick = true;
    } else if (a == "--ranges" && i + 1 < argc) {
      ranges = parseRanges(argv[++i]);
    } else {
      models.push_back(a);
    }
  }
  if (models.empty()) {
    for (const char* m : {"collision-two.model", "self-collision.model", "arm.model"}) {
      models.push_back(std::string(CLAY_SOURCE_DIR) + "/examples/" + m);
    }
  }
  if (quick) {
    models.resize(1);
    ranges = {0, 0.5};
  }
  std::printf("%-28s %6s %10s %10s %6s %13s %13s %9s\n", "model", "R", "max angle",
              "mean angle", "rims", "contact reach", "surface reach", "max shift");
  for (const std::string& path : models) {
    Scene scene = clay::loadScene(path);
    const clay::Aabb box = scene.influenceBounds();
    const double scale = (box.max - box.min).maxCoeff();
    const double h = scale / (quick ? 20 : 60);
    const SceneField plain(scene);
    for (const double r : ranges) {
      scene.contact.smooth = r;
      const SceneField field(scene);
      const std::vector<RimPoint> rim = rimPoints(field, scene, h, scale);
      double largest = 0, sum = 0;
      for (const RimPoint& p : rim) {
        const double a = creaseAngle(field, p, scale);
        if (a > 1 && std::getenv("CLAY_RIM_DEBUG")) {
          std::fprintf(stderr, "%g deg at %g %g %g between %s and %s\n", a, p.p.x(), p.p.y(),
                       p.p.z(), scene.components[p.x].name.c_str(),
                       scene.components[p.y].name.c_str());
        }
        largest = std::max(largest, a);
        sum += a;
      }
      const std::vector<RimPoint> plainRim = r > 0 ? rimPoints(plain, scene, h, scale) : rim;
      const Reach reached = r > 0 ? reach(plain, field, scene, plainRim, h, scale) : Reach{};
      const std::string name = path.substr(path.find_last_of('/') + 1);
      std::printf("%-28s %6g %9.3f° %9.3f° %6zu %13.4g %13.4g %9.4g\n", name.c_str(), r, largest,
                  rim.empty() ? 0.0 : sum / double(rim.size()), rim.size(), reached.contact,
                  reached.surface, reached.shift);
      std::fflush(stdout);
    }
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "clay_rim_angle: %s\n", e.what());
  return 1;
}
