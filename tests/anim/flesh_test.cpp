// SPDX-License-Identifier: Apache-2.0
#include "anim/flesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/field.h"
#include "tests/anim/flesh_test_support.h"
#include "tests/core/test_support.h"

namespace clay::anim {
namespace {

using test::loneSphere;

constexpr double kPi = 3.14159265358979323846;

// r_iso of POV R s at iso (A.2.2).
double povIso(double r, double s, double iso) {
  return r * std::sqrt(1.0 - std::sqrt(iso / s));
}


// A big sphere with a small one at its centre: the small one's surface is hidden.
Scene hiddenInside() {
  return test::sceneFromText(
      "iso 0.5\n"
      "object Ball\n"
      "  component big r (0,0,0)\n"
      "    point (0,0,0) POV 20 1\n"
      "    blend SUM\n"
      "  component small r (0,0,0)\n"
      "    point (0,0,0) POV 2 1\n"
      "    blend SUM\n"
      "  joint small attachedto big (0,0,0)\n"
      "  anchor big (0,0,0)\n"
      "end\n");
}

Vec3 reference(const Primitive& p) {
  return p.generator == GeneratorKind::Segment ? Vec3(0.5 * (p.center + p.end)) : p.center;
}

// Every flesh primitive sits within its range at rest.
void expectRestInRange(const FleshLayer& layer, const Scene& scene) {
  for (size_t i = 0; i < layer.primitives.size(); ++i) {
    const FleshPrimitive& f = layer.primitives[i];
    const Vec3 parent =
        f.parentFlesh >= 0
            ? layer.primitives[static_cast<size_t>(f.parentFlesh)].restPosition
            : parentAnchor(scene.primitives[static_cast<size_t>(f.parent)], f.anchor);
    const double d = (f.restPosition - parent).norm();
    EXPECT_GE(d, f.range.rMin) << i;
    EXPECT_LE(d, f.range.rMax) << i;
    EXPECT_LT(f.range.rMin, f.range.rMax) << i;
  }
}

TEST(Flesh, SampleCountFollowsTheSteps) {
  EXPECT_EQ(coatSampleCount(30, 30), 5 * 12 + 1);
  EXPECT_EQ(coatSampleCount(45, 90), 3 * 4 + 1);
  EXPECT_EQ(coatSampleCount(50, 120), 3 * 3);  // 50 does not divide 180: no pole
}

TEST(Flesh, CoatOfALoneSphereTakesEverySampleOntoItsIsosphere) {
  const Scene scene = loneSphere("(1,2,3)");
  const FleshLayer layer = generateFlesh(scene, {CoatDef{}}, {}, Firmness{0.5, 0.9}, 1.0);
  ASSERT_EQ(layer.groups.size(), 1u);
  EXPECT_EQ(layer.groups[0].component, 0);
  EXPECT_EQ(layer.groups[0].suffix, "flesh");
  ASSERT_EQ(layer.primitives.size(), 61u);  // 5 rings of 12 and the pole phi = 180
  const double rIso = povIso(4, 1, 0.5);
  const double fleshIso = povIso(2, 1, 0.5);  // default: half the radius, same strength
  int south = 0;
  for (const FleshPrimitive& f : layer.primitives) {
    EXPECT_EQ(f.parent, 0);
    EXPECT_EQ(f.parentFlesh, -1);
    EXPECT_EQ(f.group, 0);
    EXPECT_NEAR((f.restPosition - Vec3(1, 2, 3)).norm(), rIso, 1e-8);
    EXPECT_EQ(f.primitive.center, f.restPosition);
    EXPECT_EQ(f.primitive.potential.radius(), 2.0);
    EXPECT_EQ(f.primitive.potential.strength(), 1.0);
    EXPECT_NEAR(f.isoRadius, fleshIso, 1e-12);
    EXPECT_NEAR(f.mass, 4.0 / 3.0 * kPi * std::pow(fleshIso, 3), 1e-12);
    EXPECT_EQ(f.velocity, Vec3::Zero());
    if ((f.restPosition - Vec3(1, 2, 3 - rIso)).norm() < 1e-8) ++south;
    // No sample at the north pole phi = 0.
    EXPECT_GT((f.restPosition - Vec3(1, 2, 3 + rIso)).norm(), 1.0);
  }
  EXPECT_EQ(south, 1);
  expectRestInRange(layer, scene);
  // Mass scales linearly.
  const FleshLayer heavy = generateFlesh(scene, {CoatDef{}}, {}, Firmness{0.5, 0.9}, 3.0);
  EXPECT_NEAR(heavy.primitives[0].mass, 3.0 * layer.primitives[0].mass, 1e-12);
}

TEST(Flesh, CoatPrimitivesSitOnTheirComponentsIsosurface) {
  for (const char* example : {"dancer.model", "segments.model"}) {
    const Scene scene = test::loadExample(example);
    const SceneField field(scene);
    std::vector<CoatDef> coats;
    for (const char* name : {"Dancer/head", "Dancer/torso", "Dancer/l_thigh", "Bench/seat"}) {
      const int c = scene.findComponent(name);
      if (c < 0) continue;
      CoatDef def;
      def.component = c;
      def.radius = 2.0;
      def.strength = 1.0;
      coats.push_back(def);
    }
    ASSERT_FALSE(coats.empty());
    const FleshLayer layer = generateFlesh(scene, coats, {}, Firmness{0.5, 0.9}, 1.0);
    ASSERT_EQ(layer.groups.size(), coats.size()) << example;
    size_t checked = 0, jumps = 0;
    for (const FleshPrimitive& f : layer.primitives) {
      const int comp = layer.groups[static_cast<size_t>(f.group)].component;
      const Primitive& parent = scene.primitives[static_cast<size_t>(f.parent)];
      EXPECT_EQ(scene.componentOfPrimitive(static_cast<std::uint32_t>(f.parent)), comp);
      const Vec3 p = f.restPosition;
      const Vec3 u = (p - reference(parent)).normalized();  // the migration ray, outwards
      const double step = parent.radius() / 64;
      EXPECT_LT(field.value(p + step * u), scene.iso) << example;
      EXPECT_GE(field.value(p - step * u), scene.iso) << example;
      // On the isosurface, or where the field jumps across iso: the conditional blending
      // term drops a blendable component (a joint) where an unblendable one outvalues it,
      // a step in F (the Dancer's top_spine against the torso, decision 65). There the
      // crossing is the step itself, bracketed to a billionth of the radius.
      const double e = 1e-9 * parent.radius();
      const bool jump = field.value(p - e * u) >= scene.iso && field.value(p + e * u) < scene.iso &&
                        std::abs(field.value(p) - scene.iso) > 1e-6;
      jumps += jump;
      if (!jump) {
        EXPECT_NEAR(field.value(p), scene.iso, 1e-6) << example;
      }
      EXPECT_EQ(field.sample(p).component, comp) << example;
      ++checked;
    }
    EXPECT_GT(checked, 30u) << example;
    EXPECT_LE(jumps, checked / 20) << example;
    expectRestInRange(layer, scene);
  }
}

TEST(Flesh, HiddenComponentGetsNoCoat) {
  const Scene scene = hiddenInside();
  CoatDef big, small;
  big.component = scene.findComponent("Ball/big");
  small.component = scene.findComponent("Ball/small");
  const FleshLayer layer = generateFlesh(scene, {small, big}, {}, Firmness{0.5, 0.9}, 1.0);
  ASSERT_EQ(layer.groups.size(), 1u);
  EXPECT_EQ(layer.groups[0].component, big.component);
  EXPECT_EQ(layer.primitives.size(), 61u);
  ASSERT_EQ(layer.warnings.size(), 1u);
  EXPECT_NE(layer.warnings[0].find("Ball/small"), std::string::npos) << layer.warnings[0];
}

StrandDef strandOn(int component, Vec3 at, Vec3 direction, int count) {
  StrandDef s;
  s.component = component;
  s.index = 0;
  s.attachment = at;
  s.direction = direction;
  s.count = count;
  return s;
}

// A flesh strength equal to iso has r_iso = 0, hence no mass: such flesh is refused like a
// strength below iso (a Dino's `coat trunk strength 0.5` at iso 0.5 once gave flesh of
// zero mass, whose infinite accelerations made positions NaN at the first frame).
TEST(Flesh, FleshOfStrengthEqualToIsoIsNotMade) {
  const Scene scene = loneSphere("(0,0,0)");
  CoatDef coat;
  coat.strength = 0.5;
  const FleshLayer coated = generateFlesh(scene, {coat}, {}, Firmness{0.5, 0.9}, 1.0);
  EXPECT_TRUE(coated.primitives.empty());
  ASSERT_EQ(coated.warnings.size(), 1u);
  EXPECT_NE(coated.warnings[0].find("not above iso"), std::string::npos) << coated.warnings[0];
  StrandDef strand = strandOn(0, Vec3(0, 5, 0), Vec3(0, 1, 0), 3);
  strand.strength = 0.5;
  const FleshLayer stranded = generateFlesh(scene, {}, {strand}, Firmness{0.5, 0.9}, 1.0);
  EXPECT_TRUE(stranded.primitives.empty());
  strand.strength.reset();
  strand.tipStrength = 0.5;  // the tip falls back to the strand's own potential
  const FleshLayer tipped = generateFlesh(scene, {}, {strand}, Firmness{0.5, 0.9}, 1.0);
  ASSERT_EQ(tipped.primitives.size(), 3u);
  for (const FleshPrimitive& f : tipped.primitives) EXPECT_GT(f.mass, 0.0);
}

TEST(Flesh, StrandGrowsFromTheIsosurfaceOneIsoRadiusApart) {
  const Scene scene = loneSphere("(0,10,0)");
  const double rIso = povIso(4, 1, 0.5);
  const double r0 = povIso(2, 1, 0.5);
  // From outside (migrating inwards) and from inside (migrating outwards).
  for (double start : {5.0, 3.9, 1.0, 0.0}) {
    StrandDef def = strandOn(0, Vec3(0, start, 0), Vec3(0, 2, 0), 5);
    def.tipRadius = 3.0;
    const FleshLayer layer = generateFlesh(scene, {}, {def, def}, Firmness{0.2, 0.7}, 1.0);
    ASSERT_EQ(layer.groups.size(), 2u) << start;
    EXPECT_EQ(layer.groups[0].suffix, "strand#1");
    EXPECT_EQ(layer.groups[1].suffix, "strand#2");
    ASSERT_EQ(layer.primitives.size(), 10u);
    EXPECT_TRUE(layer.warnings.empty());
    const auto& p = layer.primitives;
    EXPECT_NEAR(p[0].restPosition.y(), 10 + rIso, 1e-8) << start;
    EXPECT_NEAR(p[0].restPosition.x(), 0.0, 1e-12);
    EXPECT_EQ(p[0].parent, 0);
    EXPECT_EQ(p[0].parentFlesh, -1);
    for (int i = 1; i < 5; ++i) {
      EXPECT_EQ(p[static_cast<size_t>(i)].parentFlesh, i - 1);
      EXPECT_EQ(p[static_cast<size_t>(i)].parent, -1);
      EXPECT_NEAR(
          (p[static_cast<size_t>(i)].restPosition - p[static_cast<size_t>(i) - 1].restPosition)
              .norm(),
          r0, 1e-12);
      EXPECT_EQ(p[static_cast<size_t>(5 + i)].parentFlesh, 5 + i - 1);
    }
    EXPECT_EQ(p[3].primitive.radius(), 2.0);
    EXPECT_EQ(p[4].primitive.radius(), 3.0);  // the tip
    EXPECT_NEAR(p[4].isoRadius, povIso(3, 1, 0.5), 1e-12);
    EXPECT_GT(p[4].mass, p[3].mass);
    expectRestInRange(layer, scene);
  }
}

TEST(Flesh, StrandAttachmentUsesTheComponentsLocalFrame) {
  const Scene scene = test::sceneFromText(
      "iso 0.5\n"
      "object Ball\n"
      "  component ball r (0,0,90)\n"
      "    point (0,0,0) POV 4 1\n"
      "    blend SUM\n"
      "  joint ball\n"
      "  anchor ball (0,0,0)\n"
      "end\n");
  const Vec3 localUp = transformPoint(Vec3::UnitY(), scene.components[0].world) -
                       transformPoint(Vec3::Zero(), scene.components[0].world);
  ASSERT_GT((localUp - Vec3::UnitY()).norm(), 0.5);  // the rotation does something
  const FleshLayer layer =
      generateFlesh(scene, {}, {strandOn(0, Vec3(0, 5, 0), Vec3(0, 1, 0), 3)}, {}, 1.0);
  ASSERT_EQ(layer.primitives.size(), 3u);
  const Vec3 along = (layer.primitives[2].restPosition - layer.primitives[0].restPosition);
  EXPECT_NEAR((along.normalized() - localUp).norm(), 0.0, 1e-12);
  EXPECT_NEAR((layer.primitives[0].restPosition.normalized() - localUp).norm(), 0.0, 1e-12);
}

TEST(Flesh, StrandPointingIntoTheBodyIsShortened) {
  const Scene scene = loneSphere();
  const FleshLayer layer =
      generateFlesh(scene, {}, {strandOn(0, Vec3(0, 5, 0), Vec3(0, -1, 0), 5)}, {}, 1.0);
  ASSERT_EQ(layer.groups.size(), 1u);
  // The root at r_iso = 2.165 above the centre, the next one 1.082 lower is inside.
  ASSERT_EQ(layer.primitives.size(), 1u);
  ASSERT_EQ(layer.warnings.size(), 1u);
  EXPECT_NE(layer.warnings[0].find("4 of 5"), std::string::npos) << layer.warnings[0];
}

TEST(Flesh, StrandThatNeverCrossesIsInvalid) {
  // Outside, on a primitive too weak to make a surface: the root reaches the parent.
  const Scene weak = test::sceneFromText(
      "iso 0.5\nobject W\n  component w r (0,0,0)\n    point (0,0,0) POV 4 0.4\n"
      "    blend SUM\n  joint w\n  anchor w (0,0,0)\nend\n");
  StrandDef def = strandOn(0, Vec3(0, 5, 0), Vec3(0, 1, 0), 4);
  def.strength = 1.0;
  FleshLayer layer = generateFlesh(weak, {}, {def}, {}, 1.0);
  EXPECT_TRUE(layer.groups.empty());
  EXPECT_TRUE(layer.primitives.empty());
  ASSERT_EQ(layer.warnings.size(), 1u);
  EXPECT_NE(layer.warnings[0].find("invalid"), std::string::npos) << layer.warnings[0];

  // Inside another component's isovolume beyond the parent's reach.
  const Scene hidden = hiddenInside();
  const int small = hidden.findComponent("Ball/small");
  StrandDef second = strandOn(small, Vec3(0, 1, 0), Vec3(0, 1, 0), 4);
  layer =
      generateFlesh(hidden, {}, {second, strandOn(0, Vec3(0, 30, 0), Vec3(0, 1, 0), 2)}, {}, 1.0);
  ASSERT_EQ(layer.groups.size(), 1u);  // the big one's strand, still numbered per component
  EXPECT_EQ(layer.groups[0].suffix, "strand#1");
  EXPECT_EQ(layer.groups[0].component, 0);
  ASSERT_EQ(layer.warnings.size(), 1u);
  EXPECT_NE(layer.warnings[0].find("Ball/small"), std::string::npos) << layer.warnings[0];
}

// The trace of Figs 4.2-4.3's top rows: every coat sample starts at its parent's radius of
// influence (coatSampleCount of them per primitive), the kept ones end where the layer's
// primitives are, in the layer's order, and the others say why; a strand pointing into
// the body records its root and its suppressed primitives.
TEST(Flesh, TheTraceRecordsEverySampleAndTheKeptOnesAreTheLayer) {
  const Scene scene = test::loadExample("dancer.model");
  CoatDef coat;
  coat.component = scene.findComponent("Dancer/torso");
  const SceneComponent& torso = scene.components[static_cast<size_t>(coat.component)];
  std::vector<FleshSample> trace;
  const FleshLayer layer = generateFlesh(scene, {coat}, {}, Firmness{0.5, 0.9}, 1.0, &trace);
  ASSERT_EQ(trace.size(), torso.primitiveCount * size_t(coatSampleCount(coat.dPhi, coat.dPsi)));
  size_t kept = 0, dropped = 0;
  for (const FleshSample& t : trace) {
    const Primitive& parent = scene.primitives[static_cast<size_t>(t.parent)];
    EXPECT_NEAR((t.start - reference(parent)).norm(), parent.radius(), 1e-9);
    EXPECT_FALSE(t.strand);
    if (t.outcome != SampleOutcome::Kept) {
      ++dropped;
      continue;
    }
    ASSERT_LT(kept, layer.primitives.size());
    EXPECT_EQ(t.end, layer.primitives[kept].restPosition);
    EXPECT_EQ(t.parent, layer.primitives[kept].parent);
    ++kept;
  }
  EXPECT_EQ(kept, layer.primitives.size());
  EXPECT_GT(dropped, 0u);  // samples starting inside the neighbours or hidden by them
  const FleshLayer untraced = generateFlesh(scene, {coat}, {}, Firmness{0.5, 0.9}, 1.0);
  EXPECT_EQ(untraced.primitives.size(), layer.primitives.size());

  trace.clear();
  generateFlesh(loneSphere(), {}, {strandOn(0, Vec3(0, 5, 0), Vec3(0, -1, 0), 5)}, {}, 1.0,
                &trace);
  ASSERT_EQ(trace.size(), 5u);  // the root, then 4 suppressed
  EXPECT_TRUE(trace[0].strand);
  EXPECT_EQ(trace[0].outcome, SampleOutcome::Kept);
  EXPECT_EQ(trace[0].start, Vec3(0, 5, 0));
  for (size_t i = 1; i < 5; ++i) EXPECT_EQ(trace[i].outcome, SampleOutcome::Suppressed);
}

TEST(Flesh, BadIndicesThrow) {
  const Scene scene = loneSphere();
  StrandDef def = strandOn(0, Vec3(0, 5, 0), Vec3(0, 1, 0), 3);
  def.index = 1;
  EXPECT_THROW(generateFlesh(scene, {}, {def}, {}, 1.0), ModelError);
  CoatDef coat;
  coat.component = 4;
  EXPECT_THROW(generateFlesh(scene, {coat}, {}, {}, 1.0), ModelError);
  EXPECT_THROW(generateFlesh(scene, {CoatDef{}}, {}, {}, 0.0), ModelError);
}

TEST(Flesh, GenerationIsDeterministic) {
  const Scene scene = test::loadExample("dancer.model");
  CoatDef coat;
  coat.component = scene.findComponent("Dancer/torso");
  const StrandDef strand =
      strandOn(scene.findComponent("Dancer/head"), Vec3(0, 8, 0), Vec3(0, 1, 0.3), 6);
  const FleshLayer a = generateFlesh(scene, {coat}, {strand}, {}, 1.0);
  const FleshLayer b = generateFlesh(scene, {coat}, {strand}, {}, 1.0);
  ASSERT_EQ(a.primitives.size(), b.primitives.size());
  ASSERT_GT(a.primitives.size(), 20u);
  for (size_t i = 0; i < a.primitives.size(); ++i) {
    EXPECT_EQ(a.primitives[i].restPosition, b.primitives[i].restPosition);
    EXPECT_EQ(a.primitives[i].range.rMin, b.primitives[i].range.rMin);
    EXPECT_EQ(a.primitives[i].range.rMax, b.primitives[i].range.rMax);
  }
}

}  // namespace
}  // namespace clay::anim
