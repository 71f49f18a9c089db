// SPDX-License-Identifier: Apache-2.0
#include "anim/script_edit.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <set>
#include <type_traits>
#include <vector>

namespace clay::anim {
namespace {

// Numbers bit for bit: -0 and 0 differ, as they might in the arithmetic that follows.
bool same(double a, double b) {
  std::uint64_t x = 0, y = 0;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}
bool same(const Vec3& a, const Vec3& b) {
  return same(a.x(), b.x()) && same(a.y(), b.y()) && same(a.z(), b.z());
}
bool same(const Firmness& a, const Firmness& b) {
  return same(a.fMin, b.fMin) && same(a.fMax, b.fMax);
}
bool same(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || same(*a, *b));
}
template <class T, class Same>
bool sameVector(const std::vector<T>& a, const std::vector<T>& b, Same sameItem) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), sameItem);
}

bool sameMovement(const Movement& a, const Movement& b) {
  return a.kind == b.kind && a.component == b.component && same(a.angles[0], b.angles[0]) &&
         same(a.angles[1], b.angles[1]) && same(a.angles[2], b.angles[2]) &&
         same(a.angles[3], b.angles[3]) && same(a.translation, b.translation);
}

bool sameMove(const PrimitiveMove& a, const PrimitiveMove& b) {
  return a.component == b.component && a.index == b.index && same(a.perFrame, b.perFrame);
}

bool sameElement(const MotionElement& a, const MotionElement& b) {
  return a.first == b.first && a.last == b.last &&
         sameVector(a.movements, b.movements, sameMovement) &&
         sameVector(a.moves, b.moves, sameMove);
}

bool sameConnect(const ConnectDef& a, const ConnectDef& b) {
  return a.a == b.a && a.aIndex == b.aIndex && a.b == b.b && a.bIndex == b.bIndex &&
         a.firmness.has_value() == b.firmness.has_value() &&
         (!a.firmness || same(*a.firmness, *b.firmness));
}

bool sameCoat(const CoatDef& a, const CoatDef& b) {
  return a.component == b.component && same(a.radius, b.radius) && same(a.strength, b.strength) &&
         same(a.dPhi, b.dPhi) && same(a.dPsi, b.dPsi);
}

bool sameStrand(const StrandDef& a, const StrandDef& b) {
  return a.component == b.component && a.index == b.index && same(a.attachment, b.attachment) &&
         same(a.direction, b.direction) && a.count == b.count && same(a.radius, b.radius) &&
         same(a.strength, b.strength) && same(a.tipRadius, b.tipRadius) &&
         same(a.tipStrength, b.tipStrength);
}

bool samePhysics(const PhysicsParameters& a, const PhysicsParameters& b) {
  return same(a.gravity, b.gravity) &&
         sameVector(a.damping, b.damping, [](double x, double y) { return same(x, y); }) &&
         same(a.timeStep, b.timeStep) && a.substeps == b.substeps && same(a.drag, b.drag) &&
         a.radialBounce == b.radialBounce && same(a.massScale, b.massScale) &&
         same(a.ljB1, b.ljB1) && a.ljN == b.ljN && a.ljM == b.ljM && same(a.ljCutoff, b.ljCutoff) &&
         same(a.velocityAdjust, b.velocityAdjust);
}

template <class T>
bool samePairs(const std::vector<std::pair<int, T>>& a, const std::vector<std::pair<int, T>>& b) {
  return sameVector(a, b, [](const std::pair<int, T>& x, const std::pair<int, T>& y) {
    if constexpr (std::is_same_v<T, Firmness>) {
      return x.first == y.first && same(x.second, y.second);
    } else {
      return x == y;
    }
  });
}

// Every field of AnimParameters (a new one must be compared here) but `frames`, whose end
// changes no frame's simulation (compareScripts compares its start).
bool sameParameters(const AnimParameters& a, const AnimParameters& b) {
  const auto sameFloor = [](const std::optional<FloorPlane>& x,
                            const std::optional<FloorPlane>& y) {
    return x.has_value() == y.has_value() &&
           (!x || (same(x->normal, y->normal) && same(x->offset, y->offset)));
  };
  const auto sameVolume = [](const std::optional<VolumePreservation>& x,
                             const std::optional<VolumePreservation>& y) {
    return x.has_value() == y.has_value() &&
           (!x || (same(x->tolerance, y->tolerance) && same(x->spacing, y->spacing)));
  };
  return same(a.firmness, b.firmness) && samePairs(a.componentFirmness, b.componentFirmness) &&
         same(a.fleshFirmness, b.fleshFirmness) && a.fleshMotion == b.fleshMotion &&
         samePhysics(a.physics, b.physics) && a.network == b.network &&
         samePairs(a.componentNetwork, b.componentNetwork) &&
         a.connectAdjacent == b.connectAdjacent && a.iterations == b.iterations &&
         sameFloor(a.floor, b.floor) && same(a.knobs[0], b.knobs[0]) &&
         same(a.knobs[1], b.knobs[1]) && same(a.knobs[2], b.knobs[2]) &&
         a.settleFrames == b.settleFrames && sameVolume(a.preserveVolume, b.preserveVolume);
}

// The elements with first <= t, in script order.
std::vector<const MotionElement*> startedBy(const std::vector<MotionElement>& elements, int t) {
  std::vector<const MotionElement*> out;
  for (const MotionElement& e : elements) {
    if (e.first <= t) out.push_back(&e);
  }
  return out;
}

}  // namespace

ScriptEdit compareScripts(const AnimScript& before, const AnimScript& after) {
  const auto setUp = [](const char* what) { return ScriptEdit{ScriptEdit::kSetUp, what}; };
  if (!sameParameters(before.parameters, after.parameters)) {
    return setUp("the parameters changed");
  }
  // The range's end only says which frames may be asked for.
  if (before.parameters.frames.value_or(FrameRange{0, 0}).first !=
      after.parameters.frames.value_or(FrameRange{0, 0}).first) {
    return setUp("the frame range's start changed");
  }
  if (!sameVector(before.connections, after.connections, sameConnect)) {
    return setUp("the connections changed");
  }
  if (!sameVector(before.coats, after.coats, sameCoat)) return setUp("the coats changed");
  if (!sameVector(before.strands, after.strands, sameStrand)) {
    return setUp("the strands changed");
  }
  // The frames at which the sequence of started elements can change, in increasing order.
  std::set<int> starts;
  for (const MotionElement& e : before.elements) starts.insert(e.first);
  for (const MotionElement& e : after.elements) starts.insert(e.first);
  for (const int t : starts) {
    const std::vector<const MotionElement*> a = startedBy(before.elements, t);
    const std::vector<const MotionElement*> b = startedBy(after.elements, t);
    const bool equal = sameVector(
        a, b, [](const MotionElement* x, const MotionElement* y) { return sameElement(*x, *y); });
    if (!equal) {
      // An element starting before frame 0 acts from frame 0 on; the state before it stays.
      const int first = std::max(0, t);
      return ScriptEdit{first, fmt::format("the elements from frame {} on changed", first)};
    }
  }
  return ScriptEdit{ScriptEdit::kNothing, "nothing changed"};
}

}  // namespace clay::anim
