// SPDX-License-Identifier: Apache-2.0
// `clay slice`: 2D cross-sections like the thesis's figures (VTK, off screen): component
// regions, the isocontour, contact lines, areas of influence, axes, scale bar and legend.
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <memory>
#include <optional>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/input_options.h"
#include "cli/interrupt.h"
#include "cli/progress.h"
#include "cli/watch_loop.h"
#include "core/plane_section.h"
#include "pipeline/frame_inputs.h"
#include "render/image_plugin.h"
#include "vdb/slice_raster.h"
#include "viewer/viewer_api.h"

namespace clay::cli {
namespace {

struct SliceCommandOptions {
  pipeline::FrameInputOptions input;
  std::string frame;
  std::string output;
  std::string axis;
  double at = 0.0;
  std::vector<double> plane;
  std::vector<double> region;
  std::string size = "900x700";
  bool field = false;
  std::vector<double> contours;
  bool noPrimitives = false, noLegend = false;
  std::string blending = "conditional";
  int threads = 0;
  bool quiet = false;
  WatchOptions watch;
};

// The plot's window in the plane: --region if given, else the first frame's box (its areas
// of influence, or the active voxels of its field or fog) extended by every other frame's
// subject (pipeline::FrameInputs::subjectBounds), so that a sequence keeps one framing that shows
// every frame whole. Frames then line up for a flip-book.
vdb::SliceWindow sliceWindow(const SliceCommandOptions& opt, const pipeline::InputFrame& first,
                             pipeline::FrameInputs& inputs, const FrameRange& range,
                             const SlicePlane& plane, const std::array<int, 2>& plot) {
  if (!opt.region.empty()) {
    vdb::SliceWindow w;
    w.width = plot[0];
    w.height = plot[1];
    w.pixel = std::max((opt.region[1] - opt.region[0]) / plot[0],
                       (opt.region[3] - opt.region[2]) / plot[1]);
    w.aMin = 0.5 * (opt.region[0] + opt.region[1]) - 0.5 * w.pixel * plot[0];
    w.bMax = 0.5 * (opt.region[2] + opt.region[3]) + 0.5 * w.pixel * plot[1];
    return w;
  }
  Aabb box = first.scene
                 ? first.scene->influenceBounds()
                 : vdb::activeBounds(first.grids.field ? *first.grids.field : *first.grids.density);
  if (range.count() > 1) {
    for (int f = range.first; f <= range.last; ++f) box.extend(inputs.subjectBounds(f));
  }
  if (box.empty()) box.extend(Vec3::Zero());
  return vdb::fitWindow(box, plane, plot[0], plot[1]);
}

int slice(const SliceCommandOptions& opt) {
  const ThreadLimit threads(opt.threads);
  if (opt.axis.empty() == opt.plane.empty()) {
    throw UsageError(
        "give the plane either as --axis x|y|z with --at W, or as --plane "
        "PX,PY,PZ,NX,NY,NZ");
  }
  std::optional<int> axis;
  if (!opt.axis.empty()) {
    axis = axisFromName(opt.axis);
    if (!axis) throw UsageError(fmt::format("--axis '{}': expected x, y or z", opt.axis));
  }
  if (!opt.region.empty() && (opt.region.size() != 4 || !(opt.region[1] > opt.region[0]) ||
                              !(opt.region[3] > opt.region[2]))) {
    throw UsageError("--region: expected A0,A1,B0,B1 with A0 < A1 and B0 < B1 (plane units)");
  }
  viewer::SliceStyle style;
  const auto size = parseImageSize(opt.size, "--size", 64);
  style.width = size[0];
  style.height = size[1];
  style.fieldMap = opt.field;
  style.contours = opt.contours;
  style.primitives = !opt.noPrimitives;
  style.legend = !opt.noLegend;
  const SlicePlane plane = axis ? axisPlane(*axis, opt.at) : asUsage([&] {
    return planeThrough(Vec3(opt.plane[0], opt.plane[1], opt.plane[2]),
                        Vec3(opt.plane[3], opt.plane[4], opt.plane[5]));
  });
  static const char* kNames[3] = {"x", "y", "z"};
  static const int kU[3] = {2, 0, 0}, kV[3] = {1, 2, 1};
  if (axis) {
    style.horizontalLabel = kNames[kU[*axis]];
    style.verticalLabel = kNames[kV[*axis]];
  } else {
    style.horizontalLabel =
        fmt::format("u ({:.3g}, {:.3g}, {:.3g})", plane.u.x(), plane.u.y(), plane.u.z());
    style.verticalLabel =
        fmt::format("v ({:.3g}, {:.3g}, {:.3g})", plane.v.x(), plane.v.y(), plane.v.z());
  }
  pipeline::FrameInputOptions inputOptions = opt.input;
  inputOptions.sampleGrids = false;  // a model's field is sampled on the plane itself
  if (!opt.frame.empty()) {
    if (!inputOptions.frames.empty()) throw UsageError("give --frame or --frames, not both");
    inputOptions.frames = opt.frame;
  }
  pipeline::FrameInputs inputs(inputOptions);
  const FrameRange range = inputs.frames();
  const io::FramePattern pattern = asUsage([&] {
    return io::FramePattern(opt.output, range.count() == 1, {".png", ".jpg", ".jpeg", ".exr"});
  });
  viewer::viewerApi().requireDisplay("slice");
  FieldOptions fieldOptions;
  fieldOptions.rule = opt.blending == "naive" ? BlendingRule::Naive : BlendingRule::Conditional;
  io::prepareOutput(pattern.path(inputs.fileNumberOf(range.first)));  // before any work
  Progress progress("frames", range.count(), opt.quiet);
  for (const std::string& w : inputs.warnings()) progress.message("clay slice: warning: " + w);
  installInterruptHandlers();
  std::optional<vdb::SliceWindow> window;  // one over a sequence (sliceWindow)
  const auto plot = viewer::viewerApi().plotSize(style);
  for (int f = range.first; f <= range.last; ++f) {
    const auto t0 = progress.elapsed();
    const pipeline::InputFrame frame = inputs.frame(f);
    if (!frame.scene && !frame.grids.field && !frame.grids.density) {
      throw IoError(fmt::format("{}: no 'field' or fog 'density' grid to slice", frame.source));
    }
    if (!window) window = sliceWindow(opt, frame, inputs, range, plane, plot);
    const vdb::SliceRaster raster =
        frame.scene ? vdb::sliceScene(*frame.scene, fieldOptions, plane, *window)
                    : vdb::sliceGrids(frame.grids, plane, *window);
    style.title = axis ? fmt::format("{} = {:g}", kNames[*axis], opt.at)
                       : fmt::format("plane through ({:g}, {:g}, {:g}), normal ({:g}, {:g}, {:g})",
                                     opt.plane[0], opt.plane[1], opt.plane[2], opt.plane[3],
                                     opt.plane[4], opt.plane[5]);
    if (range.count() > 1 || !inputs.fromModel()) {
      style.title += fmt::format("   frame {}", frame.fileNumber);
    }
    const render::RenderedImage image = viewer::viewerApi().renderSlice(raster, style);
    const std::string path = pattern.path(frame.fileNumber);
    createParentDirectories(path);
    render::ImageWriteOptions wo;
    wo.opaque = true;
    render::writeImage(path, image, wo);
    std::size_t contacts = 0;
    for (std::size_t q = 0; q < raster.contactPairs.size(); ++q) {
      contacts += viewer::viewerApi().contactSegments(raster, q).empty() ? 0 : 1;
    }
    progress.step(f - range.first + 1,
                  fmt::format("frame {}: {}: {} contact line{}, {} primitive section{} ({:.2f} s)",
                              frame.fileNumber, path, contacts, contacts == 1 ? "" : "s",
                              raster.sections.size(), raster.sections.size() == 1 ? "" : "s",
                              progress.elapsed() - t0));
  }
  return kExitOk;
}

}  // namespace

void addSliceCommand(CLI::App& app, CommandRun& run) {
  auto opt = std::make_shared<SliceCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "slice",
      "A 2D cross-section through a frame, as the thesis draws them: each component's inside "
      "region in its colour, the isocontour (black), contact lines between unblendable "
      "components (dashed black and white), the areas of influence the plane cuts (grey: positive "
      "strength, "
      "black: negative), axes in world units, a scale bar and a legend. Rendered off screen "
      "with VTK (needs an X display: run under xvfb-run -a without one).");
  addFrameInputOptions(cmd, opt->input);
  cmd->remove_option(cmd->get_option("--voxel"));
  cmd->remove_option(cmd->get_option("--max-voxels"));
  cmd->add_option("--frame", opt->frame, "One frame N (same as --frames N)");
  cmd->add_option("-o,--output", opt->output, "Output image or pattern: out.####.png, .jpg or .exr")
      ->required();
  cmd->add_option("--axis", opt->axis,
                  "Slice across this world axis (x, y or z); the picture shows the other two "
                  "with world coordinates: x-slices (z, y), y-slices (x, z), z-slices (x, y)");
  cmd->add_option("--at", opt->at, "Where on --axis, world units")->capture_default_str();
  cmd->add_option("--plane", opt->plane,
                  "Any plane: a point and a normal PX,PY,PZ,NX,NY,NZ (axes then in plane units "
                  "from the point)")
      ->delimiter(',')
      ->expected(6);
  cmd->add_option("--region", opt->region,
                  "Part of the plane to show A0,A1,B0,B1 in the picture's axis units (default: "
                  "the areas of influence, or the grid's active voxels)")
      ->delimiter(',')
      ->expected(4);
  cmd->add_option("--size", opt->size, "Image size WxH in pixels")->capture_default_str();
  cmd->add_flag("--field", opt->field,
                "Show the field as a colour map (blue low, red high) instead of region fills");
  cmd->add_option("--contours", opt->contours,
                  "Extra contour lines at these field values V1,V2,...")
      ->delimiter(',');
  cmd->add_flag("--no-primitives", opt->noPrimitives, "Do not outline the areas of influence");
  cmd->add_flag("--no-legend", opt->noLegend, "No legend of component names");
  cmd->add_option("--blending", opt->blending,
                  "Blending term for a model: conditional (the thesis's proposal, 3.4.2) or "
                  "naive (its C0-discontinuous first form)")
      ->capture_default_str()
      ->check(CLI::IsMember({"conditional", "naive"}));
  addThreadsOption(cmd, opt->threads);
  cmd->add_flag("-q,--quiet", opt->quiet, "No per-frame progress lines");
  addWatchOptions(cmd, opt->watch, "the slice pictures");
  cmd->callback([opt, &run] {
    run = watchable(opt->watch, opt->input, "slice", [opt] { return slice(*opt); });
  });
}

}  // namespace clay::cli
