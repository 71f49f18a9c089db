// SPDX-License-Identifier: Apache-2.0
#include "vdb/mesh.h"

#include <fmt/format.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/VolumeToMesh.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#include <Eigen/Geometry>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "core/check.h"
#include "core/error.h"
#include "core/memory_budget.h"

namespace clay::vdb {
namespace {

using openvdb::Vec3d;

// What a vertex gets when nothing tells its colour.
const Vec3 kGrey(0.5, 0.5, 0.5);

void checkAdaptivity(double adaptivity) {
  if (!(adaptivity >= 0.0 && adaptivity <= 1.0)) {
    throw ModelError(fmt::format("mesh adaptivity {} is outside [0, 1]", adaptivity));
  }
}

// Meshes `grid` at `iso` as if its class were `gridClass`: OpenVDB's mesher orients the
// surface from the class (values below the isovalue are inside a level set, above it in
// any other grid), so the class is set explicitly on a shallow copy sharing the tree.
// `keep`, if given, selects polygons by their centroid (index space of the grid).
TriangleMesh meshAs(const openvdb::FloatGrid& grid, openvdb::GridClass gridClass, double iso,
                    double adaptivity, const PolygonFilter* keep = nullptr) {
  checkMeshBudget(grid, defaultMemoryBudget());
  openvdb::MetaMap meta(grid);
  meta.removeMeta(openvdb::GridBase::META_GRID_CLASS);
  meta.insertMeta(openvdb::GridBase::META_GRID_CLASS,
                  openvdb::StringMetadata(openvdb::GridBase::gridClassToString(gridClass)));
  const openvdb::FloatGrid::ConstPtr view = grid.copyReplacingMetadata(meta);

  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  openvdb::tools::volumeToMesh(*view, points, triangles, quads, iso, adaptivity);

  auto kept = [&](const openvdb::Index32* v, int n) {
    if (!keep) return true;
    Vec3d c(0.0);
    for (int i = 0; i < n; ++i) c += Vec3d(points[v[i]]);
    return (*keep)(grid.transform().worldToIndex(c / double(n)));
  };
  // OpenVDB's polygons are clockwise seen from outside (checked by the enclosed-volume
  // tests), so every polygon is reversed.
  TriangleMesh mesh;
  mesh.triangles.reserve(triangles.size() + 2 * quads.size());
  auto add = [&](openvdb::Index32 a, openvdb::Index32 b, openvdb::Index32 c) {
    if (a == b || b == c || c == a) return;  // collapsed by adaptive merging
    mesh.triangles.push_back({a, c, b});
  };
  for (const auto& t : triangles) {
    if (kept(t.asPointer(), 3)) add(t[0], t[1], t[2]);
  }
  for (const auto& q : quads) {
    if (!kept(q.asPointer(), 4)) continue;
    add(q[0], q[1], q[2]);
    add(q[0], q[2], q[3]);
  }

  // Keep only the points the triangles use, in their original order.
  std::vector<std::uint32_t> remap(points.size(), 0);
  for (const auto& t : mesh.triangles) {
    for (std::uint32_t v : t) remap[v] = 1;
  }
  std::uint32_t next = 0;
  mesh.points.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    if (!remap[i]) continue;
    remap[i] = next++;
    const openvdb::Vec3s& p = points[i];
    mesh.points.emplace_back(double(p[0]), double(p[1]), double(p[2]));
  }
  for (auto& t : mesh.triangles) {
    for (std::uint32_t& v : t) v = remap[v];
  }
  return mesh;
}

// Area-weighted vertex normals from the triangles (|a×b| is twice the area).
std::vector<Vec3> faceNormalsPerVertex(const TriangleMesh& mesh) {
  std::vector<Vec3> sum(mesh.points.size(), Vec3::Zero());
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.points[t[0]];
    const Vec3 n = (mesh.points[t[1]] - a).cross(mesh.points[t[2]] - a);
    for (std::uint32_t v : t) sum[v] += n;
  }
  for (Vec3& n : sum) {
    const double len = n.norm();
    n = len > 0.0 ? Vec3(n / len) : Vec3::Zero();
  }
  return sum;
}

// Replaces the zero normals (marked by `missing`) with the triangles' normals.
void fillMissingNormals(TriangleMesh& mesh, bool missing) {
  if (!missing) return;
  const std::vector<Vec3> fallback = faceNormalsPerVertex(mesh);
  for (size_t i = 0; i < mesh.normals.size(); ++i) {
    if (mesh.normals[i].isZero(0.0)) mesh.normals[i] = fallback[i];
  }
}

Vec3 toVec3(const Vec3d& v) {
  return Vec3(v[0], v[1], v[2]);
}

// World-space gradient of a trilinearly interpolated scalar grid at index point `ip`:
// central differences one voxel apart along the index axes, mapped to world by the
// transform's inverse Jacobian transpose.
template <class AccessorT>
Vec3 gradientAt(const AccessorT& acc, const openvdb::math::Transform& transform, const Vec3d& ip) {
  Vec3d g;
  for (int a = 0; a < 3; ++a) {
    Vec3d step(0.0);
    step[a] = 1.0;
    g[a] = 0.5 * double(openvdb::tools::BoxSampler::sample(acc, ip + step) -
                        openvdb::tools::BoxSampler::sample(acc, ip - step));
  }
  return toVec3(transform.baseMap()->applyIJT(g, ip));
}

// Trilinear vector (colour, velocity) from the active voxels of the cell around `ip`,
// renormalised over them; `fallback` where none is active.
template <class AccessorT>
Vec3 activeMeanAt(const AccessorT& acc, const Vec3d& ip, const Vec3& fallback) {
  const openvdb::Coord base = openvdb::Coord::floor(ip);
  const Vec3d f = ip - base.asVec3d();
  Vec3 sum = Vec3::Zero();
  double weight = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const openvdb::Coord c = base.offsetBy(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
    openvdb::Vec3s value;
    if (!acc.probeValue(c, value)) continue;
    const double w = (corner & 1 ? f[0] : 1.0 - f[0]) * (corner & 2 ? f[1] : 1.0 - f[1]) *
                     (corner & 4 ? f[2] : 1.0 - f[2]);
    sum += w * Vec3(double(value[0]), double(value[1]), double(value[2]));
    weight += w;
  }
  return weight > 0.0 ? Vec3(sum / weight) : fallback;
}

// Union-find root with path halving.
std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

}  // namespace

std::uint64_t meshMemoryEstimate(const openvdb::FloatGrid& grid) {
  // Measured (docs/reliability.md): OpenVDB's mesher and the mesh take about 6.5 KB per
  // leaf it visits and 43 bytes per active voxel (a Dancer frame at voxel 0.05: 16k leaves,
  // 3.1M voxels, 300 MB; 125k leaves of one voxel each: 880 MB); rendering adds its BVH
  // (a quarter more). With margin: 8 KB a leaf, 64 bytes a voxel, times 1.5. Active tiles
  // count as the leaves they span.
  constexpr double kBytesPerLeaf = 8192.0, kBytesPerVoxel = 64.0, kMargin = 1.5;
  const double voxels = double(grid.activeVoxelCount());
  const double tileVoxels = voxels - double(grid.tree().activeLeafVoxelCount());
  const double leaves = double(grid.tree().leafCount()) + tileVoxels / 512.0;
  const double bytes = kMargin * (kBytesPerLeaf * leaves + kBytesPerVoxel * voxels);
  return bytes >= 1.8e19 ? UINT64_MAX : static_cast<std::uint64_t>(bytes);
}

void checkMeshBudget(const openvdb::FloatGrid& grid, std::uint64_t budget) {
  const std::uint64_t need = meshMemoryEstimate(grid);
  if (need <= budget) return;
  throw RefusedError(fmt::format(
      "meshing grid '{}' would take about {:.1f} GB ({} leaves, {} active voxels), more than "
      "the {:.1f} GB budget (half the memory this process may use): mesh a coarser frame",
      grid.getName(), double(need) / 1e9, grid.tree().leafCount(), grid.activeVoxelCount(),
      double(budget) / 1e9));
}

TriangleMesh meshFromDensity(const openvdb::FloatGrid& density, double iso, double adaptivity) {
  if (!(iso > 0.0) || !std::isfinite(iso)) {
    throw ModelError(fmt::format("mesh isovalue {} must be a positive number", iso));
  }
  checkAdaptivity(adaptivity);
  return meshAs(density, openvdb::GRID_FOG_VOLUME, iso, adaptivity);
}

TriangleMesh meshFromLevelSet(const openvdb::FloatGrid& surface, double adaptivity) {
  checkAdaptivity(adaptivity);
  return meshAs(surface, openvdb::GRID_LEVEL_SET, 0.0, adaptivity);
}

TriangleMesh meshFromLevelSetWhere(const openvdb::FloatGrid& surface, const PolygonFilter& keep) {
  return meshAs(surface, openvdb::GRID_LEVEL_SET, 0.0, 0.0, &keep);
}

void addFieldAttributes(TriangleMesh& mesh, const SceneField& field, const Scene& scene) {
  CLAY_CHECK(field.componentCount() == scene.components.size());
  const std::vector<Vec3> colours = scene.componentColours();
  const size_t n = mesh.points.size();
  mesh.normals.assign(n, Vec3::Zero());
  mesh.colours.assign(n, kGrey);
  mesh.components.assign(n, -1);
  std::atomic<bool> missing{false};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n), [&](const auto& r) {
    for (size_t i = r.begin(); i != r.end(); ++i) {
      const Vec3& p = mesh.points[i];
      const FieldSample s = field.sample(p);
      const double len = s.gradient.norm();
      if (len > 0.0) {
        mesh.normals[i] = -s.gradient / len;
      } else {
        missing = true;
      }
      mesh.components[i] = s.component;
      // Weighted over the winner's members: colours change crisply across a contact.
      const auto group = field.winnerGroup(p);
      if (auto c = blendColours(group.data(), group.size(), colours.data())) mesh.colours[i] = *c;
    }
  });
  fillMissingNormals(mesh, missing);
}

void addGridAttributes(TriangleMesh& mesh, const frames::Frame& grids, MeshSource from) {
  const size_t n = mesh.points.size();
  const openvdb::FloatGrid* scalar = from == MeshSource::Surface   ? grids.surface.get()
                                     : from == MeshSource::Density ? grids.density.get()
                                                                   : grids.field.get();
  // A level set grows outwards, a fog or a field inwards.
  const double sign = from == MeshSource::Surface ? 1.0 : -1.0;
  if (scalar) mesh.normals.assign(n, Vec3::Zero());
  if (grids.colour) mesh.colours.assign(n, kGrey);
  if (grids.component) mesh.components.assign(n, -1);
  std::atomic<bool> missing{false};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n), [&](const auto& r) {
    // Accessors cache tree paths and are not thread-safe: one per task.
    if (scalar) {
      const auto acc = scalar->getConstAccessor();
      const auto& transform = scalar->transform();
      for (size_t i = r.begin(); i != r.end(); ++i) {
        const Vec3& p = mesh.points[i];
        const Vec3d ip = transform.worldToIndex(Vec3d(p[0], p[1], p[2]));
        const Vec3 g = sign * gradientAt(acc, transform, ip);
        const double len = g.norm();
        if (len > 0.0) {
          mesh.normals[i] = g / len;
        } else {
          missing = true;
        }
      }
    }
    if (grids.colour) {
      const auto acc = grids.colour->getConstAccessor();
      for (size_t i = r.begin(); i != r.end(); ++i) {
        const Vec3& p = mesh.points[i];
        mesh.colours[i] =
            activeMeanAt(acc, grids.colour->worldToIndex(Vec3d(p[0], p[1], p[2])), kGrey);
      }
    }
    if (grids.component) {
      const auto acc = grids.component->getConstAccessor();
      for (size_t i = r.begin(); i != r.end(); ++i) {
        const Vec3& p = mesh.points[i];
        const Vec3d ip = grids.component->worldToIndex(Vec3d(p[0], p[1], p[2]));
        mesh.components[i] = acc.getValue(openvdb::Coord::round(ip));
      }
    }
  });
  if (grids.velocity) addVelocities(mesh, *grids.velocity);
  if (!scalar) {
    addFaceNormals(mesh);
  } else {
    fillMissingNormals(mesh, missing);
  }
}

void addVelocities(TriangleMesh& mesh, const openvdb::Vec3SGrid& velocity) {
  mesh.velocities.assign(mesh.points.size(), Vec3::Zero());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, mesh.points.size()), [&](const auto& r) {
    const auto acc = velocity.getConstAccessor();
    for (size_t i = r.begin(); i != r.end(); ++i) {
      const Vec3& p = mesh.points[i];
      mesh.velocities[i] =
          activeMeanAt(acc, velocity.worldToIndex(Vec3d(p[0], p[1], p[2])), Vec3::Zero());
    }
  });
}

TriangleMesh meshFromFrame(const frames::Frame& frame, MeshSource from, double adaptivity) {
  switch (from) {
    case MeshSource::Surface:
      CLAY_CHECK(frame.surface);
      return meshFromLevelSet(*frame.surface, adaptivity);
    case MeshSource::Density:
      CLAY_CHECK(frame.density);
      return meshFromDensity(*frame.density, frames::kFogIso, adaptivity);
    case MeshSource::Field:
      CLAY_CHECK(frame.field);
      return meshFromDensity(*frame.field, frame.meta.iso, adaptivity);
  }
  return {};
}

void addFaceNormals(TriangleMesh& mesh) {
  mesh.normals = faceNormalsPerVertex(mesh);
}

MeshStats meshStats(const TriangleMesh& mesh) {
  MeshStats stats;
  stats.vertices = mesh.points.size();
  stats.triangles = mesh.triangles.size();

  // Edges as 64-bit keys (from << 32 | to); sorting makes equal edges adjacent.
  const size_t m = 3 * mesh.triangles.size();
  std::vector<std::uint64_t> directed(m), undirected(m);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, mesh.triangles.size()), [&](const auto& r) {
    for (size_t t = r.begin(); t != r.end(); ++t) {
      const auto& tri = mesh.triangles[t];
      for (int e = 0; e < 3; ++e) {
        const std::uint64_t a = tri[e];
        const std::uint64_t b = tri[static_cast<size_t>((e + 1) % 3)];
        directed[3 * t + static_cast<size_t>(e)] = a << 32 | b;
        undirected[3 * t + static_cast<size_t>(e)] = std::min(a, b) << 32 | std::max(a, b);
      }
    }
  });
  tbb::parallel_sort(directed.begin(), directed.end());
  tbb::parallel_sort(undirected.begin(), undirected.end());
  stats.consistentlyOriented =
      std::adjacent_find(directed.begin(), directed.end()) == directed.end();
  stats.closed = true;
  long edges = 0;
  for (size_t i = 0; i < m;) {
    size_t j = i;
    while (j < m && undirected[j] == undirected[i]) ++j;
    if (j - i != 2) stats.closed = false;
    ++edges;
    i = j;
  }
  stats.eulerCharacteristic =
      static_cast<long>(stats.vertices) - edges + static_cast<long>(stats.triangles);

  // Serial sums, so the result does not depend on the task split.
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.points[t[0]];
    const Vec3& b = mesh.points[t[1]];
    const Vec3& c = mesh.points[t[2]];
    stats.area += 0.5 * (b - a).cross(c - a).norm();
    stats.enclosedVolume += a.dot(b.cross(c)) / 6.0;
  }

  std::vector<std::uint32_t> parent(mesh.points.size());
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<char> used(mesh.points.size(), 0);
  for (const auto& t : mesh.triangles) {
    for (std::uint32_t v : t) used[v] = 1;
    const std::uint32_t a = findRoot(parent, t[0]);
    for (int k = 1; k < 3; ++k) {
      const std::uint32_t b = findRoot(parent, t[k]);
      if (a != b) parent[b] = a;
    }
  }
  for (size_t v = 0; v < parent.size(); ++v) {
    if (used[v] && findRoot(parent, static_cast<std::uint32_t>(v)) == v) ++stats.components;
  }
  return stats;
}

}  // namespace clay::vdb
