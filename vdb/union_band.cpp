// SPDX-License-Identifier: Apache-2.0
#include "vdb/union_band.h"

#include <algorithm>
#include <cmath>

namespace clay::vdb {
namespace {

using openvdb::Coord;

// The caller's face for a border voxel (exactly one coordinate outside [0, 7]), or null.
const float* faceOf(const NeighbourFaces& f, int i, int j, int k) {
  if (i < 0) return f.face[0];
  if (i > 7) return f.face[1];
  if (j < 0) return f.face[2];
  if (j > 7) return f.face[3];
  return k < 0 ? f.face[4] : f.face[5];
}

// The union field on the leaf's voxels and a one-voxel border: index (i+1, j+1, k+1) for
// local coordinates i, j, k in [-1, 8].
struct Neighbourhood {
  float u[10][10][10];

  Neighbourhood(const openvdb::FloatTree& tree, const Coord& o, const NeighbourFaces& faces) {
    const FloatLeaf* leaf = tree.probeConstLeaf(o);
    openvdb::tree::ValueAccessor<const openvdb::FloatTree> acc(tree);
    for (int i = -1; i <= 8; ++i) {
      for (int j = -1; j <= 8; ++j) {
        for (int k = -1; k <= 8; ++k) {
          const bool inside = i >= 0 && i < 8 && j >= 0 && j < 8 && k >= 0 && k < 8;
          // Of the border only the faces are read.
          const int outside = (i < 0 || i > 7) + (j < 0 || j > 7) + (k < 0 || k > 7);
          if (outside > 1) continue;
          const Coord c = o + Coord(i, j, k);
          if (const float* face = outside == 1 ? faceOf(faces, i, j, k) : nullptr) {
            const int axis = (i < 0 || i > 7) ? 0 : (j < 0 || j > 7) ? 1 : 2;
            u[i + 1][j + 1][k + 1] = face[faceIndex(axis, Coord(i, j, k))];
            continue;
          }
          u[i + 1][j + 1][k + 1] =
              inside && leaf ? leaf->getValue(FloatLeaf::coordToOffset(c)) : acc.getValue(c);
        }
      }
    }
  }
};

}  // namespace

double bandDistance(double u, double g, double iso, double w) {
  if (!(g > 0.0)) return u >= iso ? -w : w;
  return std::clamp((iso - u) / g, -w, w);
}

void bandLeaf(const BandContext& c, const Coord& o, const VoxelMask& mask, const BandLeaves& out,
              const NeighbourFaces& faces) {
  const Neighbourhood nb(c.unionTree, o, faces);
  const FloatLeaf* unionLeaf = c.unionTree.probeConstLeaf(o);
  const double h = c.voxelSize, w = c.halfWidth * h, inv2h = 0.5 / h;
  for (auto it = mask.beginOn(); it; ++it) {
    const openvdb::Index n = it.pos();
    const Coord l = FloatLeaf::offsetToLocalCoord(n);
    const int i = l.x() + 1, j = l.y() + 1, k = l.z() + 1;
    const double u = double(nb.u[i][j][k]);
    const double gx = (double(nb.u[i + 1][j][k]) - double(nb.u[i - 1][j][k])) * inv2h;
    const double gy = (double(nb.u[i][j + 1][k]) - double(nb.u[i][j - 1][k])) * inv2h;
    const double gz = (double(nb.u[i][j][k + 1]) - double(nb.u[i][j][k - 1])) * inv2h;
    const double phi = bandDistance(u, std::sqrt(gx * gx + gy * gy + gz * gz), c.iso, w);
    if (out.surface) {
      out.surface->buffer().data()[n] = static_cast<float>(phi);
      out.surface->setActiveState(n, std::abs(phi) < w);
    }
    if (out.density) {
      const double fog = std::clamp(0.5 - phi * inv2h, 0.0, 1.0);
      out.density->buffer().data()[n] = static_cast<float>(fog);
      out.density->setActiveState(n, fog > 0.0);
    }
    if (out.velocity) {
      const bool active = phi < w;
      if (!active) out.velocity->buffer().data()[n] = openvdb::Vec3s(0.0f);
      out.velocity->setActiveState(n, active);
    }
    const bool stored = phi < w && unionLeaf && unionLeaf->isValueOn(n);
    if (out.component) {
      if (!stored) out.component->buffer().data()[n] = -1;
      out.component->setActiveState(n, stored);
    }
    if (out.colour) {
      if (!stored) out.colour->buffer().data()[n] = openvdb::Vec3s(0.0f);
      out.colour->setActiveState(n, stored);
    }
  }
}

}  // namespace clay::vdb
