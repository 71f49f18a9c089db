// SPDX-License-Identifier: Apache-2.0
#include "vdb/union_band.h"

#include <algorithm>
#include <cmath>

namespace clay::vdb {
namespace {

using openvdb::Coord;

// The union field on the leaf's voxels and a one-voxel border: index (i+1, j+1, k+1) for
// local coordinates i, j, k in [-1, 8]. Of the border only the faces are filled (the
// central differences read no edge or corner).
struct Neighbourhood {
  float u[10][10][10];

  Neighbourhood(const openvdb::FloatTree& tree, const Coord& o, const NeighbourFaces& faces) {
    openvdb::tree::ValueAccessor<const openvdb::FloatTree> acc(tree);
    if (const FloatLeaf* leaf = acc.probeConstLeaf(o)) {
      const float* v = leaf->buffer().data();
      for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j) std::copy_n(v + i * 64 + j * 8, 8, &u[i + 1][j + 1][1]);
    } else {
      const float t = acc.getValue(o);  // a leaf-sized block with no leaf: one value
      for (int i = 1; i < 9; ++i)
        for (int j = 1; j < 9; ++j) std::fill_n(&u[i][j][1], 8, t);
    }
    for (int f = 0; f < 6; ++f) fillFace(acc, o, f, faces.face[f]);
  }

 private:
  // Face f (-x, +x, -y, +y, -z, +z): from the caller's values, the neighbour leaf's layer
  // next to this leaf, or the one value of a block without a leaf. A face voxel's other two
  // local coordinates (a, b), in order, index the caller's values as a * 8 + b (faceIndex); the
  // strides below place it in u and in the neighbour's buffer without building coordinates.
  void fillFace(openvdb::tree::ValueAccessor<const openvdb::FloatTree>& acc, const Coord& o, int f,
                const float* given) {
    const int axis = f / 2;
    const bool low = f % 2 == 0;
    Coord step(0);
    step[axis] = low ? -8 : 8;
    const FloatLeaf* leaf = given ? nullptr : acc.probeConstLeaf(o + step);
    const float tile = given || leaf ? 0.0f : acc.getValue(o + step);
    const float* values = leaf ? leaf->buffer().data() : nullptr;
    const int layer = low ? 0 : 9;   // this face's index along `axis` in u
    const int across = low ? 7 : 0;  // the neighbour's own layer next to this leaf
    static constexpr int kU[3][3] = {{100, 10, 1}, {10, 100, 1}, {1, 100, 10}};  // axis, a, b
    static constexpr int kLeaf[3][3] = {{64, 8, 1}, {8, 64, 1}, {1, 64, 8}};
    float* base = &u[0][0][0] + layer * kU[axis][0];
    const float* from = values ? values + across * kLeaf[axis][0] : nullptr;
    for (int a = 0; a < 8; ++a) {
      for (int b = 0; b < 8; ++b) {
        const float value = given  ? given[a * 8 + b]
                            : from ? from[a * kLeaf[axis][1] + b * kLeaf[axis][2]]
                                   : tile;
        base[(a + 1) * kU[axis][1] + (b + 1) * kU[axis][2]] = value;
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
