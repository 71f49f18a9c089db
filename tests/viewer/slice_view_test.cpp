// SPDX-License-Identifier: Apache-2.0
// Drawing slices (viewer/slice_view.h): the contact line's points lie where F1 = F2 within
// a pixel, and the rendered picture (under Xvfb) fills each ball's region in its colour
// with the dashed contact line between them.
#include "viewer/slice_view.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/field.h"
#include "tests/core/test_support.h"

namespace clay::viewer {
namespace {

TEST(SliceView, ContactLinePointsLieWhereTheTwoFieldsAreEqual) {
  for (const char* name :
       {"collision-two.model", "collision-three.model", "self-collision.model"}) {
    SCOPED_TRACE(name);
    const Scene scene = test::loadExample(name);
    const SlicePlane plane = axisPlane(2, 0.2);
    const vdb::SliceRaster r =
        vdb::sliceScene(scene, {}, plane, vdb::fitWindow(scene.influenceBounds(), plane, 300, 240));
    const SceneField field(scene);
    ASSERT_FALSE(r.contactPairs.empty());
    for (std::size_t q = 0; q < r.contactPairs.size(); ++q) {
      const auto [a, b] = r.contactPairs[q];
      const auto segments = contactSegments(r, q);
      EXPECT_FALSE(segments.empty());
      for (const auto& s : segments) {
        const Vec3 p = plane.point(s[0].x(), s[0].y());
        double fa = 0, fb = 0;
        for (const ComponentTerm& v : field.componentValues(p)) {
          if (v.component == a) fa = v.f;
          if (v.component == b) fb = v.f;
        }
        // Within a pixel: |F_a - F_b| at most the difference's change over one pixel.
        const double h = r.window.pixel;
        double slope = 0;
        for (const Vec3& d : {plane.u, plane.v}) {
          double ga = 0, gb = 0;
          for (const ComponentTerm& v : field.componentValues(p + h * d)) {
            if (v.component == a) ga = v.f;
            if (v.component == b) gb = v.f;
          }
          slope = std::max(slope, std::abs((ga - gb) - (fa - fb)));
        }
        EXPECT_LE(std::abs(fa - fb), slope + 1e-9);
      }
    }
  }
}

// Issue 17 (Figs 3.8, 3.21): an object's components share its colour, so their regions and
// legend swatches looked alike. Each present component now has a fill of its own; the
// first of each colour keeps it exactly.
TEST(SliceView, ComponentsOfOneColourGetDistinctFills) {
  const Scene scene = test::loadExample("two-objects-self-collision.model");
  const SlicePlane plane = axisPlane(2, 0);
  const vdb::SliceRaster r =
      vdb::sliceScene(scene, {}, plane, vdb::fitWindow(scene.influenceBounds(), plane, 200, 150));
  const std::vector<Vec3> fills = fillColours(r);
  ASSERT_EQ(fills.size(), r.colours.size());
  std::vector<int> present;
  for (std::size_t c = 0; c < fills.size(); ++c) {
    if (std::find(r.winner.begin(), r.winner.end(), int(c)) != r.winner.end()) {
      present.push_back(int(c));
    }
  }
  ASSERT_GE(present.size(), 4u);
  for (std::size_t i = 0; i < present.size(); ++i) {
    for (std::size_t j = i + 1; j < present.size(); ++j) {
      const auto a = std::size_t(present[i]), b = std::size_t(present[j]);
      EXPECT_GT((fills[a] - fills[b]).norm(), 0.15) << r.names[a] << " " << r.names[b];
    }
  }
  EXPECT_EQ(fills[std::size_t(present[0])], r.colours[std::size_t(present[0])]);
}

TEST(SliceView, PictureFillsEachBallInItsColour) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no X display: run under xvfb-run -a";
  const Scene scene = test::loadExample("collision-two.model");
  SliceStyle style;
  style.width = 500;
  style.height = 400;
  const auto plot = plotSize(style);
  const SlicePlane plane = axisPlane(2, 0);
  const vdb::SliceRaster r = vdb::sliceScene(
      scene, {}, plane, vdb::fitWindow(scene.influenceBounds(), plane, plot[0], plot[1]));
  const render::RenderedImage image = renderSlice(r, style);
  ASSERT_EQ(image.width, 500);
  ASSERT_EQ(image.height, 400);
  // The image pixel of a world point: the plot starts 80 px from the left, 40 from the top.
  auto pixel = [&](double x, double y) {
    const int i = 80 + int((x - r.window.aMin) / r.window.pixel);
    const int j = 40 + int((r.window.bMax - y) / r.window.pixel);
    const float* p = image.rgba.data() + 4 * (std::size_t(j) * 500 + std::size_t(i));
    return Vec3(p[0], p[1], p[2]);
  };
  for (const auto& [x, c] : {std::pair<double, int>{-2.0, 0}, {2.0, 1}}) {
    const Vec3 expected = r.colours[std::size_t(c)];
    EXPECT_LT((pixel(x, 0.3) - expected).norm(), 0.02) << x;
  }
  EXPECT_LT((pixel(-9.5, 7) - Vec3(1, 1, 1)).norm(), 0.01);  // background: white
  // Along the bisector the dashed line is black or white, neither ball's colour.
  int line = 0;
  for (double y = -1.5; y <= 1.5; y += 0.1) {
    const Vec3 c = pixel(0.0, y);
    line += (c - Vec3(0, 0, 0)).norm() < 0.1 || (c - Vec3(1, 1, 1)).norm() < 0.1;
  }
  EXPECT_GT(line, 15);  // of 31 samples
}

}  // namespace
}  // namespace clay::viewer
