// SPDX-License-Identifier: Apache-2.0
#include "anim/animation.h"

#include <fmt/format.h>

#include <Eigen/LU>

#include <algorithm>
#include <optional>

#include "anim/coherence.h"
#include "anim/dance.h"
#include "anim/derived_components.h"
#include "anim/flesh.h"
#include "anim/flesh_budget.h"
#include "anim/flesh_motion.h"
#include "anim/knobs.h"
#include "core/check.h"
#include "core/error.h"

namespace clay::anim {

struct AnimationSource::State {
  SimulationState sim;  // the frame simulated last (-1 before the first step)
  std::optional<CoherenceNetwork> network;
  std::optional<FleshLayer> restFlesh;    // the flesh as generated
  std::vector<Primitive> previousOutput;  // the last frame's primitives, for `changed`
  std::optional<VolumeKeeper> volume;     // under `preserve volume`
  // The last frame sceneAt returned and its primitives, so that stepping on to the next
  // frame does not correct its volume again.
  int outputFrame = -2;
  std::vector<Primitive> outputPrimitives;
  StateCheckpoints checkpoints;
  long framesSimulated = 0;
  AnimationTakeover takeover;
};

namespace {

bool hasMoves(const AnimScript& script) {
  return std::any_of(script.elements.begin(), script.elements.end(),
                     [](const MotionElement& e) { return !e.moves.empty(); });
}

bool samePrimitive(const Primitive& a, const Primitive& b) {
  return a.generator == b.generator && a.center == b.center && a.end == b.end &&
         a.potential.kind() == b.potential.kind() && a.radius() == b.radius() &&
         a.strength() == b.strength() && a.potential.blobbiness() == b.potential.blobbiness();
}

// One coat per component: a script `coat` replaces the model's `skin` for its component.
std::vector<CoatDef> coatsOf(const Scene& model, const AnimScript& script) {
  std::vector<CoatDef> coats;
  for (const SceneSkin& skin : model.skins) {
    for (int c : skin.components) {
      CoatDef coat;
      coat.component = c;
      coat.radius = skin.radius;
      coats.push_back(coat);
    }
  }
  for (const CoatDef& coat : script.coats) {
    const auto same = std::find_if(coats.begin(), coats.end(),
                                   [&](const CoatDef& c) { return c.component == coat.component; });
    if (same != coats.end())
      *same = coat;
    else
      coats.push_back(coat);
  }
  return coats;
}

// At most this many flesh primitives: each costs a migration through the field at setup
// and its neighbours' forces at every time step; a million would take hours a frame.
constexpr std::int64_t kMaxFleshPrimitives = 1'000'000;

// Refuses, before any sampling, a flesh layer that could not be animated in useful time
// (tiny coat steps on a large component).
void checkFleshBudget(const Scene& rest, const std::vector<CoatDef>& coats,
                      const std::vector<StrandDef>& strands) {
  std::int64_t most = 0;
  for (const CoatDef& c : coats) {
    most +=
        std::int64_t{coatSampleCount(c.dPhi, c.dPsi)} * rest.components[c.component].primitiveCount;
  }
  for (const StrandDef& s : strands) most += s.count;
  if (most > kMaxFleshPrimitives) {
    throw RefusedError(fmt::format(
        "the flesh would have up to {} primitives (coats sample {} points per primitive at "
        "the steps given), over the limit of {}; use larger coat steps",
        most, coats.empty() ? 0 : coatSampleCount(coats.front().dPhi, coats.front().dPsi),
        kMaxFleshPrimitives));
  }
}

}  // namespace

AnimationSource::AnimationSource(const Scene& model, AnimScript script,
                                 std::optional<FrameRange> range)
    : AnimationSource(model, std::move(script), range, nullptr) {}

AnimationSource::AnimationSource(const Scene& model, AnimScript script,
                                 std::optional<FrameRange> range, const AnimationSource& previous)
    : AnimationSource(model, std::move(script), range, &previous) {}

AnimationSource::AnimationSource(const Scene& model, AnimScript script,
                                 std::optional<FrameRange> range, const AnimationSource* previous)
    : rest_(model), script_(std::move(script)), state_(std::make_unique<State>()) {
  script_.parameters = applyKnobs(script_.parameters);
  const AnimParameters& p = script_.parameters;
  range_ =
      range ? *range : p.frames.value_or(FrameRange{0, std::max(0, script_.lastElementFrame())});
  if (range_.first < 0 || range_.last < range_.first) {
    throw ModelError(fmt::format("frames {} to {}: an animation runs from frame 0 onwards",
                                 range_.first, range_.last));
  }
  State& s = *state_;
  if (previous) {
    s.takeover.edit = previous->range_.first != range_.first
                          ? ScriptEdit{ScriptEdit::kSetUp, "the frame range's start changed"}
                          : compareScripts(previous->script_, script_);
  }
  const int edited = s.takeover.edit.firstFrame;
  const bool sameSetUp = previous && edited != ScriptEdit::kSetUp;
  setUp(previous, sameSetUp);
  if (sameSetUp) {
    s.checkpoints.adopt(previous->state_->checkpoints, edited);
    s.takeover.framesKept = std::max(0, s.checkpoints.lastFrame() + 1);
    restore(*s.checkpoints.latestBefore(0));
  } else {
    setUpRest();
  }
  if (!p.preserveVolume) return;
  // Frame 0's volumes, as the animation makes them.
  if (sameSetUp && edited > 0 && previous->state_->volume) {
    s.volume = previous->state_->volume;
    return;
  }
  // The rest volumes are frame 0's as the animation makes it, uncorrected: the rest pose
  // (unless an element covers frame 0) with the flesh after its first time steps, which
  // move it off the isosurface it is built on (the samba's Stickleg loses 16% there).
  simulateFrame(0);
  s.volume.emplace(frameScene(s.sim), p.preserveVolume->tolerance, p.preserveVolume->spacing);
  restore(*s.checkpoints.latestBefore(0));
}

AnimationSource::~AnimationSource() = default;

void AnimationSource::setUp(const AnimationSource* previous, bool sameSetUp) {
  State& s = *state_;
  const AnimParameters& p = script_.parameters;
  if (hasMoves(script_) || !script_.connections.empty()) {
    // The network depends on the set-up only (model, parameters, connections).
    if (sameSetUp && previous->state_->network) {
      s.network = previous->state_->network;
    } else {
      s.network.emplace(rest_, p, script_.connections);
    }
    for (const std::string& w : s.network->warnings()) warnings_.push_back(w);
  }
  if (sameSetUp) {
    s.restFlesh = previous->state_->restFlesh;
  } else {
    const std::vector<CoatDef> coats = coatsOf(rest_, script_);
    checkFleshBudget(rest_, coats, script_.strands);
    if (!coats.empty() || !script_.strands.empty()) {
      s.restFlesh =
          generateFlesh(rest_, coats, script_.strands, p.fleshFirmness, p.physics.massScale);
    }
  }
  if (s.restFlesh) {
    for (const std::string& w : s.restFlesh->warnings) warnings_.push_back(w);
  }
  // The flesh components, in the layer's group order (the order they first appear in
  // every frame line, hence the order MotionCache gives them).
  base_ = frameBaseScene(rest_);
  const int modelCount = static_cast<int>(rest_.components.size());
  std::vector<int> parents;
  if (s.restFlesh) {
    for (const FleshGroup& g : s.restFlesh->groups) {
      addDerivedComponent(base_, g.component, g.suffix);
      parents.push_back(g.component);
    }
  }
  blendDerivedComponents(base_, rest_.blending, modelCount, parents);
}

void AnimationSource::setUpRest() {
  State& s = *state_;
  s.sim.frame = -1;
  s.sim.scene = rest_;
  if (s.restFlesh) {
    const AnimParameters& p = script_.parameters;
    s.sim.flesh.emplace(*s.restFlesh, p.physics, p.fleshMotion, p.floor);
    checkFleshWork(*s.sim.flesh, p.physics.substeps, p.settleFrames);
    // `settle N`: the flesh finds its rest under gravity before the animation starts.
    for (int k = 0; k < p.settleFrames; ++k) {
      s.sim.flesh->step(rest_.primitives, rest_.primitives);
    }
  }
  s.checkpoints.offer(s.sim);
}

void AnimationSource::restore(const SimulationState& state) {
  State& s = *state_;
  s.sim = state;
  // The output of the frame restored, if sceneAt made it, stays valid (outputFrame).
  s.previousOutput.clear();
}

void AnimationSource::simulateFrame(int frame) {
  State& s = *state_;
  Scene& scene = s.sim.scene;
  const std::vector<Primitive> before = scene.primitives;
  report_ = AnimationFrameReport{};
  report_.frame = frame;

  // 1. Forward kinematics over the current local shapes.
  positionPosed(scene, poseAt(rest_, script_.elements, frame));

  // 2. Primitive-level moves with coherence, in world coordinates.
  bool moved = false;
  std::vector<Vec3> positions;
  for (const MotionElement& e : script_.elements) {
    if (frame < e.first || frame > e.last) continue;
    for (const PrimitiveMove& m : e.moves) {
      if (!moved) {
        positions = referencePoints(scene.primitives);
        moved = true;
      }
      const auto g =
          scene.components[m.component].firstPrimitive + static_cast<std::uint32_t>(m.index);
      const PropagationReport r = s.network->propagate(positions, g, m.perFrame);
      report_.coherenceMoved += r.moved;
    }
  }
  if (moved) {
    if (script_.parameters.floor) {
      report_.floorLifted =
          applyFloor(positions, isoRadii(scene.primitives, scene.iso), *script_.parameters.floor);
    }
    report_.breached = s.network->breachedCount(positions);
    // Keep the deformation in each component's local coordinates, so later poses carry it.
    for (const SceneComponent& c : scene.components) {
      const Mat4 toLocal = c.world.inverse();
      for (std::uint32_t k = c.firstPrimitive; k < c.firstPrimitive + c.primitiveCount; ++k) {
        const Vec3 delta = positions[k] - scene.primitives[k].referencePoint();
        if (delta == Vec3::Zero()) continue;
        Primitive& w = scene.primitives[k];
        w.center += delta;
        w.end += delta;
        scene.localPrimitives[k] = w.transformed(toLocal);
      }
    }
  }

  // 3. The flesh follows the components.
  if (s.sim.flesh) {
    s.sim.flesh->step(before, scene.primitives);
    report_.kineticEnergy = s.sim.flesh->kineticEnergy();
  }
  s.sim.frame = frame;
  s.sim.report = report_;
  ++s.framesSimulated;
  s.checkpoints.offer(s.sim);
}

void AnimationSource::stepTo(int frame) {
  State& s = *state_;
  if (frame == s.sim.frame) return;
  // The state to go on from: the frame's own if the previous frame's output (for `changed`)
  // is at hand, else the latest kept before it; used when going back or when it saves steps.
  std::shared_ptr<const SimulationState> previous;
  std::shared_ptr<const SimulationState> start = s.checkpoints.at(frame);
  if (start && s.outputFrame != frame - 1) {
    previous = s.checkpoints.at(frame - 1);
    if (!previous) start = nullptr;
  }
  if (!start) start = s.checkpoints.latestBefore(frame);
  if (frame < s.sim.frame || (start && start->frame > s.sim.frame)) {
    CLAY_CHECK(start);  // the state before frame 0 is always kept
    restore(*start);
    if (start->frame == frame) {
      report_ = start->report;
      s.previousOutput = previous ? outputScene(*previous).primitives : s.outputPrimitives;
      return;
    }
  }
  while (s.sim.frame < frame) {
    // The frame before the one asked for, as it is output, for `changed`.
    if (s.sim.frame + 1 == frame) {
      s.previousOutput =
          s.outputFrame == s.sim.frame ? s.outputPrimitives : outputScene(s.sim).primitives;
    }
    simulateFrame(s.sim.frame + 1);
  }
}

Scene AnimationSource::outputScene(const SimulationState& state,
                                   std::optional<VolumeCorrection>* correction) const {
  Scene scene = frameScene(state);
  if (state_->volume) {
    VolumeCorrection c = state_->volume->correct(scene);
    if (correction) *correction = std::move(c);
  }
  return scene;
}

const VolumeKeeper* AnimationSource::volumeKeeper() const {
  return state_->volume ? &*state_->volume : nullptr;
}

Scene AnimationSource::frameScene(const SimulationState& state) const {
  Scene scene = base_;
  const auto modelCount = rest_.components.size();
  const Scene& now = state.scene;
  scene.primitives.reserve(now.primitives.size() + static_cast<size_t>(fleshCount()));
  for (size_t c = 0; c < modelCount; ++c) {
    const SceneComponent& from = now.components[c];
    SceneComponent& to = scene.components[c];
    to.firstPrimitive = static_cast<std::uint32_t>(scene.primitives.size());
    to.primitiveCount = from.primitiveCount;
    scene.primitives.insert(scene.primitives.end(), now.primitives.begin() + from.firstPrimitive,
                            now.primitives.begin() + from.firstPrimitive + from.primitiveCount);
  }
  if (state.flesh) {
    const FleshLayer& layer = state.flesh->layer();
    size_t k = 0;
    for (size_t g = 0; g < layer.groups.size(); ++g) {
      SceneComponent& to = scene.components[modelCount + g];
      to.firstPrimitive = static_cast<std::uint32_t>(scene.primitives.size());
      for (; k < layer.primitives.size() && layer.primitives[k].group == static_cast<int>(g); ++k)
        scene.primitives.push_back(layer.primitives[k].primitive);
      to.primitiveCount = static_cast<std::uint32_t>(scene.primitives.size()) - to.firstPrimitive;
    }
  }
  scene.localPrimitives = scene.primitives;
  return scene;
}

Scene AnimationSource::sceneAt(int frame) {
  if (!range_.contains(frame)) {
    throw ModelError(fmt::format("frame {} is outside the animation's frames {} to {}", frame,
                                 range_.first, range_.last));
  }
  stepTo(frame);
  Scene scene = outputScene(state_->sim, &report_.volume);
  state_->outputFrame = frame;
  state_->outputPrimitives = scene.primitives;
  report_.changed.clear();
  for (size_t c = 0; c < scene.components.size(); ++c) {
    const SceneComponent& comp = scene.components[c];
    for (std::uint32_t k = 0; k < comp.primitiveCount; ++k) {
      const std::uint32_t i = comp.firstPrimitive + k;
      if (i >= state_->previousOutput.size() ||
          !samePrimitive(scene.primitives[i], state_->previousOutput[i]))
        report_.changed.emplace_back(static_cast<int>(c), static_cast<int>(k));
    }
  }
  scene.validate();
  return scene;
}

std::vector<MotionConnection> AnimationSource::connections() const {
  std::vector<MotionConnection> out;
  auto name = [&](std::uint32_t prim, std::string& comp, int& index) {
    const int c = rest_.componentOfPrimitive(prim);
    comp = rest_.components[c].name;
    index = static_cast<int>(prim - rest_.components[c].firstPrimitive);
  };
  if (state_->network) {
    for (const Connection& c : state_->network->connections()) {
      MotionConnection mc;
      name(c.a, mc.a, mc.aIndex);
      name(c.b, mc.b, mc.bIndex);
      mc.rMin = c.range.rMin;
      mc.rMax = c.range.rMax;
      out.push_back(std::move(mc));
    }
  }
  if (state_->restFlesh) {
    const FleshLayer& layer = *state_->restFlesh;
    const auto modelCount = rest_.components.size();
    std::vector<int> rank(layer.primitives.size());
    for (size_t i = 0, r = 0; i < layer.primitives.size(); ++i, ++r) {
      if (i > 0 && layer.primitives[i].group != layer.primitives[i - 1].group) r = 0;
      rank[i] = static_cast<int>(r);
    }
    for (size_t i = 0; i < layer.primitives.size(); ++i) {
      const FleshPrimitive& f = layer.primitives[i];
      MotionConnection mc;
      if (f.parentFlesh >= 0) {
        const auto& p = layer.primitives[f.parentFlesh];
        mc.a = base_.components[modelCount + static_cast<size_t>(p.group)].name;
        mc.aIndex = rank[f.parentFlesh];
      } else {
        name(static_cast<std::uint32_t>(f.parent), mc.a, mc.aIndex);
      }
      mc.b = base_.components[modelCount + static_cast<size_t>(f.group)].name;
      mc.bIndex = rank[i];
      mc.rMin = f.range.rMin;
      mc.rMax = f.range.rMax;
      out.push_back(std::move(mc));
    }
  }
  return out;
}

std::vector<FleshSample> AnimationSource::fleshSamples() const {
  std::vector<FleshSample> samples;
  const std::vector<CoatDef> coats = coatsOf(rest_, script_);
  if (coats.empty() && script_.strands.empty()) return samples;
  const AnimParameters& p = script_.parameters;
  generateFlesh(rest_, coats, script_.strands, p.fleshFirmness, p.physics.massScale, &samples);
  return samples;
}

long AnimationSource::framesSimulated() const {
  return state_->framesSimulated;
}

const AnimationTakeover& AnimationSource::takeover() const {
  return state_->takeover;
}

ScriptEdit AnimationSource::editTo(const AnimScript& script) const {
  AnimScript after = script;
  after.parameters = applyKnobs(after.parameters);
  return compareScripts(script_, after);
}

const StateCheckpoints& AnimationSource::checkpoints() const {
  return state_->checkpoints;
}

void AnimationSource::setCheckpointBudget(std::size_t bytes) {
  state_->checkpoints.setBudget(bytes);
}

int AnimationSource::fleshCount() const {
  return state_->restFlesh ? static_cast<int>(state_->restFlesh->primitives.size()) : 0;
}

}  // namespace clay::anim
