// SPDX-License-Identifier: Apache-2.0
#include "viewer/slice_view.h"
#include "viewer/slice_props.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkAxisActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkContourFilter.h>
#include <vtkCoordinate.h>
#include <vtkFloatArray.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageMapper3D.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProp3D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStripper.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/check.h"
#include "core/colour.h"
#include "core/error.h"

namespace clay::viewer {

namespace {

constexpr int kLeft = 80, kBottom = 60, kTop = 40, kRightPlain = 30, kLegend = 230;
// Font sizes in pixels of the axes' numbers and names (the legend's is 14): at least 11,
// as every text of the figures (decision 88), and fixed like the margins they sit in, not
// scaled with the window as vtkAxisActor2D would (about 7 pixels at 640x480).
constexpr int kAxisLabelPx = 14, kAxisTitlePx = 16;

// The legend takes at most a quarter of a small picture.
int rightMargin(const SliceStyle& s) {
  return s.legend ? std::min(kLegend, s.width / 4) : kRightPlain;
}

// The raster's image geometry in VTK: point data at pixel centres, row 0 at the bottom.
vtkSmartPointer<vtkImageData> imageGeometry(const vdb::SliceRaster& r) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  const auto& w = r.window;
  image->SetDimensions(w.width, w.height, 1);
  image->SetSpacing(w.pixel, w.pixel, 1);
  image->SetOrigin(w.aMin + 0.5 * w.pixel, w.bMax - (w.height - 0.5) * w.pixel, 0);
  return image;
}

// A float field of the raster (row 0 at the top) as VTK point scalars.
vtkSmartPointer<vtkImageData> scalarImage(const vdb::SliceRaster& r, const std::vector<float>& f) {
  auto image = imageGeometry(r);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(vtkIdType(f.size()));
  const auto& w = r.window;
  for (int j = 0; j < w.height; ++j) {
    for (int i = 0; i < w.width; ++i) {
      values->SetValue(vtkIdType(w.height - 1 - j) * w.width + i, f[r.index(i, j)]);
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

vtkSmartPointer<vtkActor> lineActor(vtkPolyData* lines, const Vec3& colour, double width,
                                    double z) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(lines);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour.x(), colour.y(), colour.z());
  actor->GetProperty()->SetLineWidth(float(width));
  actor->GetProperty()->LightingOff();
  actor->SetPosition(0, 0, z);
  return actor;
}

vtkSmartPointer<vtkPolyData> contour(vtkImageData* image, const std::vector<double>& values) {
  vtkNew<vtkContourFilter> filter;
  filter->SetInputData(image);
  for (std::size_t k = 0; k < values.size(); ++k) filter->SetValue(int(k), values[k]);
  // Joined into polylines: separate 2-point segments draw with gaps at their joints.
  vtkNew<vtkStripper> strip;
  strip->SetInputConnection(filter->GetOutputPort());
  strip->JoinContiguousSegmentsOn();
  strip->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(strip->GetOutput());
  return out;
}

unsigned char byte(double v) {
  return static_cast<unsigned char>(std::clamp(v, 0.0, 1.0) * 255 + 0.5);
}

// A "nice" length (1, 2 or 5 times a power of ten) near a fifth of `span`.
double niceLength(double span) {
  const double target = span / 5, p = std::pow(10.0, std::floor(std::log10(target)));
  for (const double m : {5.0, 2.0, 1.0}) {
    if (m * p <= target) return m * p;
  }
  return p;
}

vtkSmartPointer<vtkTextActor> text(const std::string& s, int size, double x, double y, bool world,
                                   int justification = 0) {
  auto t = vtkSmartPointer<vtkTextActor>::New();
  t->SetInput(s.c_str());
  t->GetTextProperty()->SetFontSize(size);
  t->GetTextProperty()->SetColor(0, 0, 0);
  t->GetTextProperty()->SetJustification(justification);
  if (world) t->GetPositionCoordinate()->SetCoordinateSystemToWorld();
  t->GetPositionCoordinate()->SetValue(x, y, 0);
  return t;
}

}  // namespace

std::vector<Vec3> fillColours(const vdb::SliceRaster& r) {
  std::vector<Vec3> out = r.colours;
  std::vector<bool> present(out.size(), false);
  for (const std::int32_t w : r.winner) {
    if (w >= 0 && std::size_t(w) < present.size()) present[std::size_t(w)] = true;
  }
  // Lightness steps for the second, third, ... present component of one colour: darker,
  // lighter, darker still, ... (linear RGB: towards black, or towards white).
  constexpr double kSteps[] = {0.4, 0.45, 0.65, 0.7, 0.8, 0.85};
  std::vector<std::pair<Vec3, int>> seen;  // colour, how many present components have it
  for (std::size_t c = 0; c < out.size(); ++c) {
    if (!present[c]) continue;
    auto it = std::find_if(seen.begin(), seen.end(),
                           [&](const auto& s) { return s.first == r.colours[c]; });
    if (it == seen.end()) {
      seen.emplace_back(r.colours[c], 1);
      continue;
    }
    const int k = it->second++ - 1;  // 0 for the second one
    const double a = kSteps[k % 6];
    out[c] = k % 2 == 0 ? Vec3((1 - a) * r.colours[c])
                        : Vec3(r.colours[c] + a * (Vec3::Ones() - r.colours[c]));
  }
  return out;
}

render::RenderedImage windowImage(vtkRenderWindow* window) {
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* shot = grab->GetOutput();
  int dims[3];
  shot->GetDimensions(dims);
  render::RenderedImage out;
  out.width = dims[0];
  out.height = dims[1];
  out.rgba.assign(4 * std::size_t(out.width) * std::size_t(out.height), 1.0f);
  const auto* data = static_cast<const unsigned char*>(shot->GetScalarPointer());
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      // VTK's rows start at the bottom.
      const unsigned char* p =
          data + 3 * (std::size_t(out.height - 1 - y) * std::size_t(out.width) + std::size_t(x));
      float* q = out.rgba.data() + 4 * (std::size_t(y) * std::size_t(out.width) + std::size_t(x));
      for (int c = 0; c < 3; ++c) {
        const double v = p[c] / 255.0;
        q[c] = float(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
      }
    }
  }
  return out;
}

std::array<int, 2> plotSize(const SliceStyle& style) {
  return {std::max(16, style.width - kLeft - rightMargin(style)),
          std::max(16, style.height - kBottom - kTop)};
}

std::vector<std::array<Eigen::Vector2d, 2>> contactSegments(const vdb::SliceRaster& r,
                                                            std::size_t pair) {
  const auto [a, b] = r.contactPairs[pair];
  auto image = scalarImage(r, r.contactFields[pair]);
  vtkSmartPointer<vtkPolyData> lines = contour(image, {0.0});
  std::vector<std::array<Eigen::Vector2d, 2>> out;
  const auto& w = r.window;
  auto winnerNear = [&](const Eigen::Vector2d& m, int c) {
    const int i0 = int(std::floor((m.x() - w.aMin) / w.pixel));
    const int j0 = int(std::floor((w.bMax - m.y()) / w.pixel));
    for (int j = j0 - 1; j <= j0 + 1; ++j) {
      for (int i = i0 - 1; i <= i0 + 1; ++i) {
        if (i >= 0 && j >= 0 && i < w.width && j < w.height && r.winner[r.index(i, j)] == c) {
          return true;
        }
      }
    }
    return false;
  };
  vtkCellArray* cells = lines->GetLines();
  vtkNew<vtkIdList> ids;
  cells->InitTraversal();
  while (cells->GetNextCell(ids)) {
    for (vtkIdType k = 0; k + 1 < ids->GetNumberOfIds(); ++k) {
      double p[3], q[3];
      lines->GetPoint(ids->GetId(k), p);
      lines->GetPoint(ids->GetId(k + 1), q);
      const Eigen::Vector2d P(p[0], p[1]), Q(q[0], q[1]), m = 0.5 * (P + Q);
      if (winnerNear(m, a) && winnerNear(m, b)) out.push_back({P, Q});
    }
  }
  return out;
}

std::vector<vtkSmartPointer<vtkProp3D>> sliceProps(const vdb::SliceRaster& r,
                                                   const SliceStyle& style) {
  std::vector<vtkSmartPointer<vtkProp3D>> props;
  const auto& w = r.window;
  const std::size_t n = r.value.size();
  // Fills (or the field's colour map), as an unsmoothed image so regions stay pixel-exact.
  auto fill = imageGeometry(r);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(4);
  rgb->SetNumberOfTuples(vtkIdType(n));
  vtkNew<vtkLookupTable> lut;
  float top = 0;
  for (const float v : r.value) top = std::max(top, v);
  lut->SetRange(0, std::max(double(top), r.iso * 1.01));
  lut->SetHueRange(0.667, 0.0);
  lut->Build();
  const std::vector<Vec3> colours = fillColours(r);
  for (int j = 0; j < w.height; ++j) {
    for (int i = 0; i < w.width; ++i) {
      const std::size_t k = r.index(i, j);
      Vec3 c(1, 1, 1);
      bool empty = false;  // no field here: transparent (the 2D picture's white background)
      if (style.fieldMap) {
        double m[3];
        lut->GetColor(double(r.value[k]), m);
        empty = !(r.value[k] > 0);
        if (!empty) c = Vec3(m[0], m[1], m[2]);
      } else if (r.winner[k] >= 0 && std::size_t(r.winner[k]) < colours.size()) {
        const Vec3& lin = colours[std::size_t(r.winner[k])];
        c = Vec3(linearToSrgb(lin.x()), linearToSrgb(lin.y()), linearToSrgb(lin.z()));
      } else {
        empty = true;
      }
      const vtkIdType t = vtkIdType(w.height - 1 - j) * w.width + i;
      rgb->SetTuple4(t, byte(c.x()), byte(c.y()), byte(c.z()), empty ? 0 : 255);
    }
  }
  fill->GetPointData()->SetScalars(rgb);
  auto image = vtkSmartPointer<vtkImageActor>::New();
  image->GetMapper()->SetInputData(fill);
  image->InterpolateOff();
  image->ForceTranslucentOn();
  props.push_back(image);

  auto field = scalarImage(r, r.value);
  if (!style.contours.empty()) {
    props.push_back(lineActor(contour(field, style.contours), Vec3(0.35, 0.35, 0.35), 1, 0.01));
  }
  props.push_back(lineActor(contour(field, {r.iso}), Vec3(0, 0, 0), 2, 0.02));
  // Contact lines dashed black and white, distinct on any fill: the dash is chosen by the
  // segment's position along a diagonal, so it needs no ordering of the segments.
  for (const int dash : {0, 1}) {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> cells;
    for (std::size_t q = 0; q < r.contactPairs.size(); ++q) {
      for (const auto& s : contactSegments(r, q)) {
        const Eigen::Vector2d m = 0.5 * (s[0] + s[1]);
        if (int(std::floor((m.x() + m.y()) / (5 * w.pixel))) % 2 != dash) continue;
        const vtkIdType ids[2] = {points->InsertNextPoint(s[0].x(), s[0].y(), 0),
                                  points->InsertNextPoint(s[1].x(), s[1].y(), 0)};
        cells->InsertNextCell(2, ids);
      }
    }
    vtkNew<vtkPolyData> lines;
    lines->SetPoints(points);
    lines->SetLines(cells);
    props.push_back(lineActor(lines, dash ? Vec3(1, 1, 1) : Vec3(0, 0, 0), 3, 0.03));
  }
  if (style.primitives) {
    for (const bool positive : {true, false}) {
      vtkNew<vtkPoints> points;
      vtkNew<vtkCellArray> cells;
      for (const vdb::PrimitiveSection& s : r.sections) {
        if (s.positive != positive) continue;
        // Edge by edge, keeping those inside the window (a --region may cut outlines).
        const double aMax = w.aMin + w.width * w.pixel, bMin = w.bMax - w.height * w.pixel;
        auto inside = [&](const Eigen::Vector2d& p) {
          return p.x() >= w.aMin && p.x() <= aMax && p.y() >= bMin && p.y() <= w.bMax;
        };
        for (std::size_t e = 0; e < s.outline.size(); ++e) {
          const auto& p = s.outline[e];
          const auto& q = s.outline[(e + 1) % s.outline.size()];
          if (!inside(p) || !inside(q)) continue;
          const vtkIdType ids[2] = {points->InsertNextPoint(p.x(), p.y(), 0),
                                    points->InsertNextPoint(q.x(), q.y(), 0)};
          cells->InsertNextCell(2, ids);
        }
      }
      vtkNew<vtkPolyData> lines;
      lines->SetPoints(points);
      lines->SetLines(cells);
      props.push_back(
          lineActor(lines, positive ? Vec3(0.62, 0.62, 0.62) : Vec3(0.12, 0.12, 0.12), 1, 0.015));
    }
  }
  return props;
}

namespace {

// The plane-coordinate box the plot shows: [aMin, aMax] x [bMin, bMax] (world units).
struct PlotBox {
  double aMin, aMax, bMin, bMax, px;
  explicit PlotBox(const vdb::SliceWindow& w)
      : aMin(w.aMin),
        aMax(w.aMin + w.width * w.pixel),
        bMin(w.bMax - w.height * w.pixel),
        bMax(w.bMax),
        px(w.pixel) {}
};

// A parallel camera mapping plane coordinates onto the image so that the raster covers the
// plot rectangle pixel for pixel.
void placeCamera(vtkRenderer* renderer, const PlotBox& b, const SliceStyle& style) {
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  // A quarter pixel off the raster's grid. The contours' vertices lie on the lines through
  // the raster's pixel centres; on the screen's pixel centres exactly, Mesa's rasteriser
  // drops the fragments of every other segment on one side (outlines and contours broken
  // into dots on the +x side, issue 17). A quarter pixel keeps each screen pixel inside its
  // own fill texel.
  const double cx = b.aMin - kLeft * b.px + 0.5 * style.width * b.px + 0.25 * b.px;
  const double cy = b.bMin - kBottom * b.px + 0.5 * style.height * b.px + 0.25 * b.px;
  camera->SetFocalPoint(cx, cy, 0);
  camera->SetPosition(cx, cy, 10);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(0.5 * style.height * b.px);
  camera->SetClippingRange(1, 100);
}

// An axis from the first to the last "nice" tick inside [lo, hi], so that every label
// stands where its value is (VTK's label adjustment would relabel the same line).
void addAxis(vtkRenderer* renderer, const PlotBox& b, bool horizontal, double lo, double hi,
             const std::string& title) {
  const double step = niceLength(hi - lo);
  const double first = std::ceil(lo / step - 1e-9) * step;
  const double last = std::floor(hi / step + 1e-9) * step;
  const int labels = int(std::lround((last - first) / step)) + 1;
  vtkNew<vtkAxisActor2D> a;
  a->GetPositionCoordinate()->SetCoordinateSystemToWorld();
  a->GetPosition2Coordinate()->SetCoordinateSystemToWorld();
  if (horizontal) {
    a->GetPositionCoordinate()->SetValue(first, b.bMin, 0);
    a->GetPosition2Coordinate()->SetValue(last, b.bMin, 0);
    a->SetRange(first, last);
  } else {  // downwards, so that the ticks face outwards
    a->GetPositionCoordinate()->SetValue(b.aMin, last, 0);
    a->GetPosition2Coordinate()->SetValue(b.aMin, first, 0);
    a->SetRange(last, first);
  }
  a->SetTitle(title.c_str());
  a->SetNumberOfLabels(std::max(2, labels));
  a->AdjustLabelsOff();
  a->SetLabelFormat("%g");
  a->UseFontSizeFromPropertyOn();
  a->GetLabelTextProperty()->SetFontSize(kAxisLabelPx);
  a->GetTitleTextProperty()->SetFontSize(kAxisTitlePx);
  a->GetProperty()->SetColor(0, 0, 0);
  a->GetLabelTextProperty()->SetColor(0, 0, 0);
  a->GetTitleTextProperty()->SetColor(0, 0, 0);
  a->GetLabelTextProperty()->ShadowOff();
  a->GetTitleTextProperty()->ShadowOff();
  renderer->AddViewProp(a);
}

// Both axes, a thin frame round the plot and a scale bar in its lower right corner.
void addAxes(vtkRenderer* renderer, const PlotBox& b, const SliceStyle& style) {
  addAxis(renderer, b, true, b.aMin, b.aMax, style.horizontalLabel);
  addAxis(renderer, b, false, b.bMin, b.bMax, style.verticalLabel);
  {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> cells;
    const double c[5][2] = {
        {b.aMin, b.bMin}, {b.aMax, b.bMin}, {b.aMax, b.bMax}, {b.aMin, b.bMax}, {b.aMin, b.bMin}};
    vtkIdType ids[5];
    for (int k = 0; k < 5; ++k) ids[k] = points->InsertNextPoint(c[k][0], c[k][1], 0);
    cells->InsertNextCell(5, ids);
    vtkNew<vtkPolyData> frame;
    frame->SetPoints(points);
    frame->SetLines(cells);
    renderer->AddActor(lineActor(frame, Vec3(0.55, 0.55, 0.55), 1, 0.04));
  }
  const double px = b.px;
  const double len = niceLength(b.aMax - b.aMin);
  const double x1 = b.aMax - 12 * px, x0 = x1 - len, y = b.bMin + 14 * px;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  const vtkIdType bar[2] = {points->InsertNextPoint(x0, y, 0), points->InsertNextPoint(x1, y, 0)};
  cells->InsertNextCell(2, bar);
  for (const double x : {x0, x1}) {
    const vtkIdType tick[2] = {points->InsertNextPoint(x, y - 4 * px, 0),
                               points->InsertNextPoint(x, y + 4 * px, 0)};
    cells->InsertNextCell(2, tick);
  }
  vtkNew<vtkPolyData> lines;
  lines->SetPoints(points);
  lines->SetLines(cells);
  renderer->AddActor(lineActor(lines, Vec3(0, 0, 0), 2, 0.05));
  renderer->AddViewProp(text(fmt::format("{:g}", len), 14, 0.5 * (x0 + x1), y + 6 * px, true, 1));
}

// Swatches and names of the components present in the slice, in component order, in display
// coordinates down the right margin (vtkLegendBoxActor writes each name in its swatch's
// colour, unreadable for light components). At most 24 lines.
void addLegend(vtkRenderer* renderer, const vdb::SliceRaster& r, const SliceStyle& style) {
  std::vector<int> present;
  for (std::size_t c = 0; c < r.names.size(); ++c) {
    if (std::find(r.winner.begin(), r.winner.end(), int(c)) != r.winner.end()) {
      present.push_back(int(c));
    }
  }
  const int shown = std::min<int>(int(present.size()), 24);
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  const int x0 = style.width - rightMargin(style) + 12;
  const std::vector<Vec3> fills = fillColours(r);
  for (int e = 0; e < shown; ++e) {
    const int y = style.height - kTop - 20 * (e + 1);
    const Vec3& lin = fills[std::size_t(present[std::size_t(e)])];
    vtkIdType ids[4];
    const int corners[4][2] = {{0, 0}, {14, 0}, {14, 14}, {0, 14}};
    for (int c = 0; c < 4; ++c) {
      ids[c] = points->InsertNextPoint(x0 + corners[c][0], y + corners[c][1], 0);
    }
    quads->InsertNextCell(4, ids);
    colours->InsertNextTuple3(byte(linearToSrgb(lin.x())), byte(linearToSrgb(lin.y())),
                              byte(linearToSrgb(lin.z())));
    const std::string name = e == 23 && present.size() > 24
                                 ? fmt::format("... {} more", present.size() - 23)
                                 : r.names[std::size_t(present[std::size_t(e)])];
    renderer->AddViewProp(text(name, 14, x0 + 22, y, false));
  }
  vtkNew<vtkPolyData> swatches;
  swatches->SetPoints(points);
  swatches->SetPolys(quads);
  swatches->GetCellData()->SetScalars(colours);
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(swatches);
  mapper->SetScalarModeToUseCellData();
  vtkNew<vtkActor2D> legend;
  legend->SetMapper(mapper);
  renderer->AddViewProp(legend);
}

}  // namespace

void requireDisplay(const char* what) {
  const char* d = std::getenv("DISPLAY");
  if (!d || !*d) {
    throw IoError(std::string(what) +
                  " needs an X display for VTK, and DISPLAY is not set: run it under "
                  "`xvfb-run -a` (package xvfb) to render off screen");
  }
}

render::RenderedImage renderSlice(const vdb::SliceRaster& r, const SliceStyle& style) {
  requireDisplay("slice");
  const auto plot = plotSize(style);
  CLAY_CHECK_MSG(r.window.width == plot[0] && r.window.height == plot[1],
                 "the raster has the style's plot size");
  const PlotBox box(r.window);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  for (const auto& p : sliceProps(r, style)) renderer->AddViewProp(p);
  placeCamera(renderer, box, style);
  if (style.axes) addAxes(renderer, box, style);
  if (!style.title.empty()) {
    renderer->AddViewProp(text(style.title, 18, kLeft, style.height - kTop + 10, false));
  }
  if (style.legend) addLegend(renderer, r, style);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->AddRenderer(renderer);
  window->SetSize(style.width, style.height);
  window->SetMultiSamples(0);
  window->Render();
  render::RenderedImage out = windowImage(window);
  out.background = {1.0f, 1.0f, 1.0f};
  return out;
}

}  // namespace clay::viewer
