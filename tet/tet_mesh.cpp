// SPDX-License-Identifier: Apache-2.0
#include "tet/tet_mesh.h"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <tetgen.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <system_error>
#include <utility>

#include "core/check.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "tet/tetgen_process.h"

namespace clay::tet {
namespace {

// The surface with exactly coincident points merged and triangles that collapse to an edge
// dropped: extracted meshes may repeat a point per cell, and TetGen would otherwise report
// (and print) duplicate vertices. Merging does not move anything, so volumes are unchanged.
TriangleMesh weld(const TriangleMesh& surface) {
  const size_t n = surface.points.size();
  std::vector<std::uint32_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  const auto less = [&](std::uint32_t a, std::uint32_t b) {
    const Vec3& p = surface.points[a];
    const Vec3& q = surface.points[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  // Welded indices keep the first occurrence's place so that an already clean mesh keeps
  // its numbering: canonical[i] is the smallest original index with i's position.
  std::vector<std::uint32_t> canonical(n);
  for (size_t k = 0; k < n;) {
    size_t end = k + 1;
    while (end < n && surface.points[order[end]] == surface.points[order[k]]) ++end;
    for (size_t m = k; m < end; ++m) canonical[order[m]] = order[k];
    k = end;
  }
  TriangleMesh out;
  std::vector<std::uint32_t> renumber(n, std::numeric_limits<std::uint32_t>::max());
  for (size_t i = 0; i < n; ++i) {
    if (canonical[i] == i) {
      renumber[i] = static_cast<std::uint32_t>(out.points.size());
      out.points.push_back(surface.points[i]);
    }
  }
  out.triangles.reserve(surface.triangles.size());
  for (const auto& t : surface.triangles) {
    const std::array<std::uint32_t, 3> w = {renumber[canonical[t[0]]], renumber[canonical[t[1]]],
                                            renumber[canonical[t[2]]]};
    if (w[0] != w[1] && w[1] != w[2] && w[0] != w[2]) out.triangles.push_back(w);
  }
  return out;
}

void validate(const TriangleMesh& surface) {
  if (surface.empty()) throw ModelError("cannot tetrahedralise an empty surface mesh");
  if (surface.points.size() >= static_cast<size_t>(std::numeric_limits<int>::max()) / 4) {
    throw RefusedError(fmt::format("surface mesh has {} points, more than TetGen can index",
                                 surface.points.size()));
  }
  for (size_t i = 0; i < surface.points.size(); ++i) {
    if (!isFinite(surface.points[i])) {
      throw ModelError(fmt::format("surface mesh point {} is not finite", i));
    }
  }
  for (size_t i = 0; i < surface.triangles.size(); ++i) {
    for (std::uint32_t v : surface.triangles[i]) {
      if (v >= surface.points.size()) {
        throw ModelError(fmt::format("surface mesh triangle {} refers to point {} of {}", i, v,
                                     surface.points.size()));
      }
    }
  }
}

// A closed surface uses every edge an even number of times (2 for a manifold). An odd count
// is a hole's border (or a T-junction). Checked here because TetGen does not reject open
// surfaces reliably: it may mesh through the hole or carve everything away.
void requireClosed(const TriangleMesh& surface) {
  std::vector<std::uint64_t> edges;
  edges.reserve(surface.triangles.size() * 3);
  for (const auto& t : surface.triangles) {
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = t[k], b = t[(k + 1) % 3];
      edges.push_back(a < b ? (a << 32 | b) : (b << 32 | a));
    }
  }
  std::sort(edges.begin(), edges.end());
  size_t odd = 0;
  std::uint64_t example = 0;
  for (size_t k = 0; k < edges.size();) {
    size_t end = k + 1;
    while (end < edges.size() && edges[end] == edges[k]) ++end;
    if ((end - k) % 2 == 1) {
      if (odd++ == 0) example = edges[k];
    }
    k = end;
  }
  if (odd > 0) {
    const Vec3& p = surface.points[example >> 32];
    const Vec3& q = surface.points[example & 0xffffffffu];
    throw ModelError(fmt::format(
        "the surface mesh is not closed: {} edges border a hole (one is between ({}, {}, {}) "
        "and ({}, {}, {}))",
        odd, p.x(), p.y(), p.z(), q.x(), q.y(), q.z()));
  }
}

struct Accumulator {
  double volume = 0, minDihedral = std::numeric_limits<double>::infinity(), maxDihedral = 0;
  double maxRatio = 0, sumRatio = 0;
  size_t nonPositive = 0;

  void join(const Accumulator& o) {
    volume += o.volume;
    minDihedral = std::min(minDihedral, o.minDihedral);
    maxDihedral = std::max(maxDihedral, o.maxDihedral);
    maxRatio = std::max(maxRatio, o.maxRatio);
    sumRatio += o.sumRatio;
    nonPositive += o.nonPositive;
  }
};

void measure(const Vec3 (&p)[4], Accumulator& acc) {
  constexpr double kDegrees = 180.0 / 3.14159265358979323846;
  const Vec3 a = p[1] - p[0], b = p[2] - p[0], c = p[3] - p[0];
  const double six = a.dot(b.cross(c));  // 6 * signed volume
  acc.volume += std::abs(six) / 6.0;
  if (!(six > 0)) ++acc.nonPositive;
  // Radius-edge ratio: circumradius (relative to p0) over the shortest of the six edges.
  const Vec3 centre =
      (a.squaredNorm() * b.cross(c) + b.squaredNorm() * c.cross(a) + c.squaredNorm() * a.cross(b)) /
      (2.0 * six);
  double shortest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) shortest = std::min(shortest, (p[j] - p[i]).squaredNorm());
  }
  const double ratio =
      six == 0 ? std::numeric_limits<double>::infinity() : centre.norm() / std::sqrt(shortest);
  acc.maxRatio = std::max(acc.maxRatio, ratio);
  acc.sumRatio += ratio;
  // Dihedral angle along the edge shared by the faces opposite corners k and l: pi minus
  // the angle between their outward normals.
  static constexpr int kFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  Vec3 normal[4];
  for (int k = 0; k < 4; ++k) {
    const Vec3& u = p[kFace[k][0]];
    normal[k] = (p[kFace[k][1]] - u).cross(p[kFace[k][2]] - u);
    if (six < 0) normal[k] = -normal[k];
    const double len = normal[k].norm();
    if (len > 0) normal[k] /= len;
  }
  for (int k = 0; k < 4; ++k) {
    for (int l = k + 1; l < 4; ++l) {
      const double cosine = std::clamp(-normal[k].dot(normal[l]), -1.0, 1.0);
      const double angle = std::acos(cosine) * kDegrees;
      acc.minDihedral = std::min(acc.minDihedral, angle);
      acc.maxDihedral = std::max(acc.maxDihedral, angle);
    }
  }
}

void writeNodes(io::AtomicFile& file, const TetMesh& mesh) {
  std::ostreambuf_iterator<char> out(file.stream());
  fmt::format_to(out, "# clay tet mesh: node indices start at 0\n{} 3 0 0\n", mesh.points.size());
  for (size_t i = 0; i < mesh.points.size(); ++i) {
    const Vec3& p = mesh.points[i];
    fmt::format_to(out, "{} {:.17g} {:.17g} {:.17g}\n", i, p.x(), p.y(), p.z());
  }
}

void writeElements(io::AtomicFile& file, const TetMesh& mesh) {
  const bool regions = !mesh.tetRegion.empty();
  std::ostreambuf_iterator<char> out(file.stream());
  fmt::format_to(out,
                 "# clay tet mesh: tet and node indices start at 0\n"
                 "{} 4 {}\n",
                 mesh.tets.size(), regions ? 1 : 0);
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto& q = mesh.tets[t];
    fmt::format_to(out, "{} {} {} {} {}", t, q[0], q[1], q[2], q[3]);
    if (regions) fmt::format_to(out, " {}", mesh.tetRegion[t]);
    *out++ = '\n';
  }
}

}  // namespace

double enclosedVolume(const TriangleMesh& surface) {
  // Sum of signed volumes of the tets (origin, triangle); relative to the first point, which
  // keeps the terms small for meshes far from the origin.
  if (surface.points.empty()) return 0;
  const Vec3 origin = surface.points.front();
  double six = 0;
  for (const auto& t : surface.triangles) {
    const Vec3 a = surface.points[t[0]] - origin, b = surface.points[t[1]] - origin,
               c = surface.points[t[2]] - origin;
    six += a.dot(b.cross(c));
  }
  return six / 6.0;
}

TetMesh tetrahedralize(const TriangleMesh& surface, const TetOptions& options) {
  validate(surface);
  if (!(options.minRadiusEdgeRatio >= 0) || !std::isfinite(options.minRadiusEdgeRatio) ||
      !(options.maxVolume >= 0) || !std::isfinite(options.maxVolume)) {
    throw ModelError(fmt::format("tet options must be finite and >= 0 (ratio {}, volume {})",
                                 options.minRadiusEdgeRatio, options.maxVolume));
  }
  const TriangleMesh mesh = weld(surface);
  if (mesh.triangles.empty()) throw ModelError("the surface mesh has no non-degenerate triangle");
  requireClosed(mesh);
  const double volume = std::abs(enclosedVolume(mesh));
  if (options.maxVolume > 0 && volume / options.maxVolume > kMaxEstimatedTets) {
    throw RefusedError(fmt::format(
        "a maximum tet volume of {} would make about {:.3g} tets for an enclosed volume of {} "
        "(limit {:.0f} million): raise the maximum tet volume to at least {:.3g}",
        options.maxVolume, volume / options.maxVolume, volume, kMaxEstimatedTets / 1e6,
        volume / kMaxEstimatedTets));
  }

  tetgenio in;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(mesh.points.size());
  in.pointlist = new REAL[mesh.points.size() * 3];
  for (size_t i = 0; i < mesh.points.size(); ++i) {
    for (int k = 0; k < 3; ++k) in.pointlist[3 * i + k] = mesh.points[i][k];
  }
  // One facet of one triangle per input triangle; tetgenio's destructor frees them.
  in.numberoffacets = static_cast<int>(mesh.triangles.size());
  in.facetlist = new tetgenio::facet[mesh.triangles.size()];
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    tetgenio::facet& f = in.facetlist[i];
    tetgenio::init(&f);
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&f.polygonlist[0]);
    f.polygonlist[0].numberofvertices = 3;
    f.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k)
      f.polygonlist[0].vertexlist[k] = static_cast<int>(mesh.triangles[i][k]);
  }

  // No -Y (see the header). The numbers in the switch string are for TetGen's bookkeeping
  // only: the exact values are set on the parsed behaviour (its parser reads no exponent
  // after -q).
  std::string switches = options.quiet ? "pQ" : "p";
  if (options.minRadiusEdgeRatio > 0)
    switches += fmt::format("q{:.6f}", options.minRadiusEdgeRatio);
  if (options.maxVolume > 0) switches += fmt::format("a{:.17g}", options.maxVolume);
  tetgenbehavior behaviour;
  if (!behaviour.parse_commandline(switches.data())) {
    throw ModelError(fmt::format("TetGen rejected the switches \"{}\"", switches));
  }
  if (options.minRadiusEdgeRatio > 0) behaviour.minratio = options.minRadiusEdgeRatio;
  if (options.maxVolume > 0) behaviour.maxvolume = options.maxVolume;

  return runTetGen(in, behaviour, options.quiet);
}

TetStats tetStats(const TetMesh& mesh) {
  TetStats stats;
  stats.tets = mesh.tets.size();
  stats.points = mesh.points.size();
  if (mesh.tets.empty()) return stats;
  // Deterministic reduction: fixed chunks joined in a fixed order, so sums do not depend on
  // the thread count.
  const Accumulator acc = tbb::parallel_deterministic_reduce(
      tbb::blocked_range<size_t>(0, mesh.tets.size(), 4096), Accumulator{},
      [&](const tbb::blocked_range<size_t>& range, Accumulator a) {
        for (size_t t = range.begin(); t != range.end(); ++t) {
          const auto& tet = mesh.tets[t];
          const Vec3 p[4] = {mesh.points.at(tet[0]), mesh.points.at(tet[1]), mesh.points.at(tet[2]),
                             mesh.points.at(tet[3])};
          measure(p, a);
        }
        return a;
      },
      [](Accumulator a, const Accumulator& b) {
        a.join(b);
        return a;
      });
  stats.volume = acc.volume;
  stats.minDihedralDeg = acc.minDihedral;
  stats.maxDihedralDeg = acc.maxDihedral;
  stats.maxRadiusEdgeRatio = acc.maxRatio;
  stats.meanRadiusEdgeRatio = acc.sumRatio / static_cast<double>(mesh.tets.size());
  stats.nonPositiveTets = acc.nonPositive;
  return stats;
}

void writeTetGenFiles(const std::string& basePath, const TetMesh& mesh) {
  CLAY_CHECK(mesh.tetRegion.empty() || mesh.tetRegion.size() == mesh.tets.size());
  // Both files are written whole before either replaces its old version.
  io::AtomicFile nodes(basePath + ".node"), elements(basePath + ".ele");
  writeNodes(nodes, mesh);
  writeElements(elements, mesh);
  nodes.commit();
  elements.commit();
}

}  // namespace clay::tet
