// SPDX-License-Identifier: Apache-2.0
#include "vdb/voxel_combine.h"

#include <algorithm>

namespace clay::vdb {
namespace {

using openvdb::Coord;

// Each voxel's terms, in component order, gathered leaf by leaf over the voxels each
// component influences (a voxel sees few of the components whose leaves are here). On
// return start[n] ends voxel n's terms, which begin where voxel n - 1's end.
void gatherTerms(const CombineContext& c, const VoxelMask& todo, CombineScratch& s) {
  auto& start = s.start;
  std::fill(start.begin(), start.end(), 0u);
  for (const SumLeaf* leaf : s.sums) {
    VoxelMask mine = leaf->getValueMask();
    mine &= todo;
    for (auto it = mine.beginOn(); it; ++it) ++start[it.pos() + 1];
  }
  for (size_t n = 0; n < SumLeaf::SIZE; ++n) start[n + 1] += start[n];
  s.terms.resize(start[SumLeaf::SIZE]);
  s.members.resize(s.terms.size());
  for (size_t k = 0; k < s.sums.size(); ++k) {
    VoxelMask mine = s.sums[k]->getValueMask();
    mine &= todo;
    const std::int64_t* acc = s.sums[k]->buffer().data();
    for (auto it = mine.beginOn(); it; ++it) {
      ComponentTerm& term = s.terms[start[it.pos()]++];
      term.component = s.owners[k];
      term.f = c.fixed.toField(fixedSum(acc[it.pos()]));
      if (c.gradients) term.g = term.rimGradient = Vec3::Zero();
    }
  }
}

// The velocity at voxel n (centre p) weighted over the winner's members with F_C > 0.
openvdb::Vec3s velocityAt(const CombineContext& c, const CombineScratch& s, size_t first,
                          size_t count, openvdb::Index n, const Vec3& p) {
  Vec3 sum = Vec3::Zero();
  double weight = 0.0;
  for (size_t t = first; t < first + count; ++t) {
    const ComponentTerm& term = s.terms[t];
    if (!s.members[t] || !(term.f > 0.0)) continue;
    const int comp = term.component;
    // The term's index among this leaf's components (terms come in component order).
    const size_t k = static_cast<size_t>(std::lower_bound(s.owners.begin(), s.owners.end(), comp) -
                                         s.owners.begin());
    if (const VelocityLeaf* v = s.velocities[k]) {
      sum += Vec3(c.fixed.toVelocity(v->v[0][n]), c.fixed.toVelocity(v->v[1][n]),
                  c.fixed.toVelocity(v->v[2][n]));
    }
    sum += term.f * (c.motion->linear[comp] * (p - c.motion->centre[comp]));
    weight += term.f;
  }
  if (!(weight > 0.0)) return openvdb::Vec3s(0.0f);
  const Vec3 v = sum / weight;
  return openvdb::Vec3s(float(v.x()), float(v.y()), float(v.z()));
}

}  // namespace

std::uint64_t gatherSums(const CombineContext& c, const Coord& o, const openvdb::CoordBBox& within,
                         const std::uint32_t* begin, const std::uint32_t* end, CombineScratch& s) {
  s.sums.clear();
  s.velocities.clear();
  s.owners.clear();
  s.influenced.setOff();
  std::uint64_t evaluated = 0;
  SumLeaf* leaf = nullptr;
  VelocityLeaf* velocity = nullptr;
  std::size_t velocitiesUsed = 0;
  const auto finish = [&] {
    if (!leaf) return;
    const std::int64_t* data = leaf->buffer().data();
    for (openvdb::Index n = 0; n < SumLeaf::SIZE; ++n) {
      leaf->setActiveState(n, contributionCount(data[n]) != 0);
    }
    s.influenced |= leaf->getValueMask();
  };
  for (const std::uint32_t* it = begin; it != end; ++it) {
    const int comp = c.componentOf[*it];
    if (s.owners.empty() || s.owners.back() != comp) {
      finish();
      const std::size_t k = s.sums.size();
      if (s.sumPool.size() <= k) s.sumPool.push_back(std::make_unique<SumLeaf>(o, 0));
      leaf = s.sumPool[k].get();
      leaf->setOrigin(o);
      leaf->fill(0, false);
      velocity = nullptr;
      // Velocity sums where one of the component's primitives here moves.
      if (c.motion) {
        for (const std::uint32_t* m = it; m != end && c.componentOf[*m] == comp; ++m) {
          if (c.motion->offset[*m].isZero(0.0)) continue;
          const std::size_t v = velocitiesUsed++;
          if (s.velocityPool.size() <= v)
            s.velocityPool.push_back(std::make_unique<VelocityLeaf>());
          velocity = s.velocityPool[v].get();
          *velocity = VelocityLeaf{};
          break;
        }
      }
      s.sums.push_back(leaf);
      s.velocities.push_back(velocity);
      s.owners.push_back(comp);
    }
    const Vec3 w = c.motion ? c.motion->offset[*it] : Vec3::Zero();
    evaluated +=
        accumulatePrimitive(*leaf, velocity, c.primitives[*it], w, c.fixed, within, c.voxelSize);
  }
  finish();
  return evaluated;
}

std::uint64_t combineLeaf(const CombineContext& c, const Coord& o, const VoxelMask& mask,
                          const CombineLeaves& out, CombineScratch& s) {
  const VoxelMask influenced = s.influenced;
  // Outside `mask` nothing changed; masked voxels no component influences any more go back
  // to the backgrounds.
  VoxelMask todo = influenced, gone = mask;
  todo &= mask;
  gone -= influenced;
  for (auto it = gone.beginOn(); it; ++it) {
    const openvdb::Index n = it.pos();
    if (out.field) out.field->buffer().data()[n] = 0.0f;
    if (out.unionField) out.unionField->buffer().data()[n] = 0.0f;
    if (out.component) out.component->buffer().data()[n] = -1;
    if (out.colour) out.colour->buffer().data()[n] = openvdb::Vec3s(0.0f);
    if (out.velocity) out.velocity->buffer().data()[n] = openvdb::Vec3s(0.0f);
  }
  gatherTerms(c, todo, s);
  const double h = c.voxelSize;
  for (auto it = todo.beginOn(); it; ++it) {
    const openvdb::Index n = it.pos();
    const size_t first = n == 0 ? 0 : s.start[n - 1];
    const size_t count = s.start[n] - first;
    if (c.gradients && count > 1) {
      const Coord ijk = FloatLeaf::offsetToLocalCoord(n) + o;
      c.gradients->addGradients(Vec3(ijk.x() * h, ijk.y() * h, ijk.z() * h), s.terms.data() + first,
                                count);
    }
    TermGroup group;
    group.members = s.members.data() + first;
    const FieldSample v = combineTerms<false>(s.terms.data() + first, count, c.blending, c.iso,
                                              c.rule, c.contact, &group);
    if (out.field) out.field->buffer().data()[n] = static_cast<float>(v.value);
    if (out.unionField) out.unionField->buffer().data()[n] = static_cast<float>(group.unionValue);
    if (out.component) out.component->buffer().data()[n] = v.component;
    if (out.colour) {
      const auto mix = blendColours(s.terms.data() + first, count, c.colours.data(), group.members);
      out.colour->buffer().data()[n] =
          mix ? openvdb::Vec3s(float(mix->x()), float(mix->y()), float(mix->z()))
              : openvdb::Vec3s(0.0f);
    }
    if (out.velocity) {
      const Coord ijk = FloatLeaf::offsetToLocalCoord(n) + o;
      const Vec3 p(ijk.x() * h, ijk.y() * h, ijk.z() * h);
      out.velocity->buffer().data()[n] =
          c.motion ? velocityAt(c, s, first, count, n, p) : openvdb::Vec3s(0.0f);
    }
  }
  // Only the masked voxels' states: a face layer recombined leaves the others as they are.
  for (FloatLeaf* leaf : {out.field, out.unionField}) {
    if (!leaf) continue;
    VoxelMask states = leaf->getValueMask();
    states -= mask;
    states |= todo;
    leaf->setValueMask(states);
  }
  return todo.countOn();
}

}  // namespace clay::vdb
