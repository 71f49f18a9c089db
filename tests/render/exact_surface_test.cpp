// SPDX-License-Identifier: Apache-2.0
// The exact method's first crossing against an independent reference: marching the ABC
// field (SceneField::value) in small steps with bisection. The exact tracer skips pieces
// by a field bound and settles others by Bernstein coefficients, so this checks that no
// crossing the march sees is ever skipped, on blended, colliding and mixed-potential
// scenes.
#include "render/exact_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/field.h"
#include "render/ray_cone.h"
#include "tests/core/test_support.h"
#include "tests/vdb/vdb_test_support.h"

namespace clay::render {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The first t in (0, tEnd] where "F >= iso" differs from its state at t = 0, found by
// steps of h and bisection; +inf if none is seen.
double marchedCrossing(const SceneField& field, const Ray& ray, double tEnd, double h) {
  auto inside = [&](double t) {
    return field.value(ray.origin + t * ray.direction) >= field.iso();
  };
  const bool start = inside(0);
  double lo = 0;
  for (double hi = h; hi <= tEnd; hi += h) {
    if (inside(hi) == start) {
      lo = hi;
      continue;
    }
    for (int i = 0; i < 80; ++i) {
      const double mid = 0.5 * (lo + hi);
      (inside(mid) == start ? lo : hi) = mid;
    }
    return hi;
  }
  return kInf;
}

// Rays from random points on a sphere around the scene towards random points inside it.
void expectAgreementWithMarching(const Scene& scene, int rays, unsigned seed) {
  const ExactSurface surface(scene);
  const SceneField& field = surface.field();
  const Aabb box = scene.influenceBounds();
  const Vec3 centre = 0.5 * (box.min + box.max);
  const double radius = 0.5 * (box.max - box.min).norm();
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  const double h = 2e-3 * radius;
  int hits = 0, earlier = 0;
  for (int i = 0; i < rays; ++i) {
    const Vec3 from = centre + 1.2 * radius * Vec3(n(rng), n(rng), n(rng)).normalized();
    const Vec3 to = centre + (box.max - box.min).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    Ray ray;
    ray.origin = from;
    ray.direction = (to - from).normalized();
    const double tEnd = 2.4 * radius;
    const double marched = marchedCrossing(field, ray, tEnd, h);
    const double exact = surface.firstCrossing(ray, tEnd);
    if (marched < kInf) {
      ++hits;
      // Never later than a crossing the march saw.
      ASSERT_LE(exact, marched + 1e-7 * radius) << "ray " << i;
    }
    if (exact < marched - 1e-7 * radius) {
      // An earlier crossing the march stepped over (a feature thinner than h): it must be
      // real, the field at iso there.
      ++earlier;
      EXPECT_NEAR(field.value(ray.origin + exact * ray.direction), scene.iso, 1e-6) << "ray " << i;
    } else if (marched < kInf) {
      EXPECT_NEAR(exact, marched, 1e-7 * radius) << "ray " << i;
    }
  }
  EXPECT_GT(hits, rays / 4);
  EXPECT_LT(earlier, rays / 50 + 1);
}

TEST(ExactSurface, FirstCrossingMatchesMarchingOnABlob) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-3, 3), r(0.8, 1.6);
  std::vector<Primitive> prims;
  for (int i = 0; i < 40; ++i) {
    prims.push_back(
        Primitive::point(Vec3(u(rng), u(rng), u(rng)), Potential(PotentialKind::Pov, r(rng), 1.0)));
  }
  expectAgreementWithMarching(test::assembleScene({prims}), 300, 11);
}

TEST(ExactSurface, FirstCrossingMatchesMarchingWithSegmentsWyvillAndNegativeStrength) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  std::vector<std::vector<Primitive>> components(3);
  for (int i = 0; i < 24; ++i) {
    const Vec3 a(u(rng), u(rng), u(rng));
    const Potential pov(PotentialKind::Pov, 1.4, 1.0), wyvill(PotentialKind::Wyvill, 1.5, 1.0);
    if (i % 3 == 0) {
      components[size_t(i % 3)].push_back(
          Primitive::segment(a, a + Vec3(u(rng), u(rng), u(rng)) * 0.6, pov));
    } else {
      components[size_t(i % 3)].push_back(Primitive::point(a, i % 3 == 1 ? wyvill : pov));
    }
  }
  // A carving primitive of negative strength inside the first component.
  components[0].push_back(
      Primitive::point(Vec3(0.3, 0.2, 0.1), Potential(PotentialKind::Pov, 1.2, -0.8)));
  // All blend: one polynomial per piece.
  expectAgreementWithMarching(test::assembleScene(components, {{0, 1}, {0, 2}, {1, 2}}), 250, 12);
  // None blend: contact surfaces, the combination cut by comparisons.
  expectAgreementWithMarching(test::assembleScene(components), 250, 13);
}

TEST(ExactSurface, FirstCrossingMatchesMarchingOnTheExampleCollisions) {
  for (const char* name :
       {"collision-two.model", "collision-three.model", "self-collision.model"}) {
    SCOPED_TRACE(name);
    expectAgreementWithMarching(test::loadExample(name), 150, 21);
  }
}

// Under `contact max` the polynomial pieces take the largest unblendable field (cut at the
// same comparisons); the rim blend of `smooth R` is sampled where unblendable components act.
TEST(ExactSurface, FirstCrossingMatchesMarchingUnderMaxAndTheRimBlend) {
  for (const char* name :
       {"collision-three.model", "collision-four.model", "self-collision.model"}) {
    for (const double smooth : {0.0, 0.4}) {
      SCOPED_TRACE(std::string(name) + " smooth " + std::to_string(smooth));
      Scene scene = test::loadExample(name);
      scene.contact = {ContactRule::Max, smooth};
      expectAgreementWithMarching(scene, 120, 22);
    }
  }
}

// Under `contact overlap` the pieces are also cut where a component's own blended field
// crosses iso, where the painter's winner changes hands.
TEST(ExactSurface, FirstCrossingMatchesMarchingUnderOverlap) {
  for (const char* name :
       {"collision-three.model", "self-collision.model", "two-objects-self-collision.model"}) {
    SCOPED_TRACE(name);
    Scene scene = test::loadExample(name);
    scene.contact = {ContactRule::Overlap, 0.0};
    expectAgreementWithMarching(scene, 120, 23);
  }
}

// The candidate form (a tile's cone gathered once) against the BVH form, ray for ray: the
// same hit, bit for bit, and every candidate list holds what the BVH finds.
TEST(ExactSurface, TileCandidatesGiveTheBvhHitsBitForBit) {
  for (const char* name : {"dancer.model", "collision-three.model"}) {
    SCOPED_TRACE(name);
    const Scene scene = test::loadExample(name);
    const ExactSurface surface(scene);
    const Camera camera = framing(scene.influenceBounds(), 96, 72, 40.0);
    const CameraBasis b = camera.basis();
    int hits = 0;
    CandidateList block, tile;
    for (int y0 = 0; y0 < camera.height; y0 += 8) {
      for (int x0 = 0; x0 < camera.width; x0 += 8) {
        surface.candidates(tileCone(camera, b, 0, 0, camera.width, camera.height), nullptr, block);
        surface.candidates(tileCone(camera, b, x0, y0, x0 + 8, y0 + 8), &block, tile);
        EXPECT_LE(tile.size(), block.size());
        for (int k = 0; k < 16; ++k) {
          const Ray ray = camera.primaryRay(b, x0 + 0.5 * (k % 4) + 0.25 + (k / 4) % 2 * 4,
                                            y0 + 0.5 * (k / 4) + 0.25 + k % 2 * 4);
          const SurfaceHit viaBvh = surface.intersect(ray);
          const SurfaceHit viaTile = surface.intersect(ray, tile, kInf);
          ASSERT_EQ(viaBvh.hit, viaTile.hit);
          if (!viaBvh.hit) continue;
          ++hits;
          EXPECT_EQ(viaBvh.t, viaTile.t);
          EXPECT_EQ(viaBvh.normal, viaTile.normal);
          EXPECT_EQ(viaBvh.component, viaTile.component);
        }
      }
    }
    EXPECT_GT(hits, 100);
  }
}

}  // namespace
}  // namespace clay::render
