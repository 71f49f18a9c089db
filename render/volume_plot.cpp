// SPDX-License-Identifier: Apache-2.0
#include "render/volume_plot.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "render/image_plugin.h"

namespace clay::render {
namespace {

struct Rgb {
  float r, g, b;
};

// Tableau's first colours: distinct for the usual handful of objects.
constexpr std::array<Rgb, 6> kColours{{{0.12f, 0.47f, 0.71f},
                                       {1.0f, 0.5f, 0.05f},
                                       {0.17f, 0.63f, 0.17f},
                                       {0.84f, 0.15f, 0.16f},
                                       {0.58f, 0.4f, 0.74f},
                                       {0.55f, 0.34f, 0.29f}}};
constexpr std::array<const char*, 6> kColourNames{
    {"blue", "orange", "green", "red", "purple", "brown"}};

class Canvas {
 public:
  Canvas(int w, int h) : w_(w), h_(h), rgba_(size_t(w) * size_t(h) * 4, 1.0f) {}
  void dot(int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
    float* p = &rgba_[(size_t(y) * size_t(w_) + size_t(x)) * 4];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
    p[3] = 1.0f;
  }
  // A line `thickness` pixels wide (a square brush along a DDA walk).
  void line(double x0, double y0, double x1, double y1, Rgb c, int thickness) {
    const double n = std::max({std::abs(x1 - x0), std::abs(y1 - y0), 1.0});
    for (int k = 0; k <= int(n); ++k) {
      const double t = k / n;
      const int x = int(std::lround(x0 + t * (x1 - x0)));
      const int y = int(std::lround(y0 + t * (y1 - y0)));
      for (int dy = -thickness / 2; dy <= thickness / 2; ++dy)
        for (int dx = -thickness / 2; dx <= thickness / 2; ++dx) dot(x + dx, y + dy, c);
    }
  }
  RenderedImage image() && {
    RenderedImage out;
    out.width = w_;
    out.height = h_;
    out.rgba = std::move(rgba_);
    out.background = {1.0f, 1.0f, 1.0f};
    return out;
  }

 private:
  int w_, h_;
  std::vector<float> rgba_;
};

// A round step (1, 2 or 5 times a power of ten) giving about `ticks` intervals over span.
double niceStep(double span, int ticks) {
  const double raw = span / ticks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

RenderedImage volumePlot(const std::vector<int>& frames, const std::vector<PlotSeries>& series,
                         int width, int height) {
  Canvas c(width, height);
  const int left = 60, right = 20, top = 20, bottom = 40;
  const double plotW = width - left - right, plotH = height - top - bottom;
  double maxValue = 0.0;
  for (const PlotSeries& s : series)
    for (double v : s.values) maxValue = std::max(maxValue, v);
  if (!(maxValue > 0.0)) maxValue = 1.0;
  const double step = niceStep(maxValue, 5);
  const double top_ = std::ceil(maxValue / step) * step;
  const int n = static_cast<int>(frames.size());
  auto px = [&](int i) { return left + (n > 1 ? plotW * i / (n - 1) : plotW / 2); };
  auto py = [&](double v) { return top + plotH * (1.0 - v / top_); };
  const Rgb grid{0.88f, 0.88f, 0.88f}, axis{0.2f, 0.2f, 0.2f};
  for (double v = 0.0; v <= top_ + 1e-9 * top_; v += step)
    c.line(left, py(v), left + plotW, py(v), grid, 1);
  const int every = std::max(1, n / 20);
  for (int i = 0; i < n; i += every) c.line(px(i), top + plotH, px(i), top + plotH + 6, axis, 1);
  c.line(left, top, left, top + plotH, axis, 2);
  c.line(left, top + plotH, left + plotW, top + plotH, axis, 2);
  for (size_t s = 0; s < series.size(); ++s) {
    const Rgb col = kColours[s % kColours.size()];
    const auto& v = series[s].values;
    for (int i = 0; i + 1 < n && size_t(i + 1) < v.size(); ++i)
      c.line(px(i), py(v[size_t(i)]), px(i + 1), py(v[size_t(i) + 1]), col, 3);
    if (n == 1 && !v.empty()) c.line(px(0) - 3, py(v[0]), px(0) + 3, py(v[0]), col, 5);
  }
  return std::move(c).image();
}

}  // namespace

void writeVolumePlot(const std::string& path, const std::vector<int>& frames,
                     const std::vector<PlotSeries>& series) {
  ImageWriteOptions options;
  options.opaque = true;
  writeImage(path, volumePlot(frames, series, 800, 450), options);
}

std::string plotColourName(size_t i) {
  return kColourNames[i % kColourNames.size()];
}

}  // namespace clay::render
