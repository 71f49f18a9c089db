// SPDX-License-Identifier: Apache-2.0
// `clay render INPUT -o OUT.####.png`: raytraced images of frames with Embree, written
// through OpenImageIO (PNG, JPEG, EXR with depth, normal and component AOVs).
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/input_options.h"
#include "cli/interrupt.h"
#include "cli/progress.h"
#include "cli/watch_loop.h"
#include "frames/frame_writer.h"
#include "pipeline/frame_inputs.h"
#include "render/camera.h"
#include "render/exact_render.h"
#include "render/image_plugin.h"
#include "render/render.h"

namespace clay::cli {
namespace {

struct RenderCommandOptions {
  pipeline::FrameInputOptions input;
  std::string output;
  std::string method = "mesh";
  std::string fit = "influence";
  std::vector<double> eye, target, up, view, background, floor;
  std::vector<std::string> lights;
  double fov = 40.0;
  int width = 640, height = 480, spp = 1;
  bool noShadows = false;
  bool alpha = false;
  double adaptivity = 0.0;
  int threads = 0;
  bool quiet = false;
  WatchOptions watch;
};

// --light X,Y,Z[,I]: a directional light towards (X,Y,Z), white of intensity I (default 1).
render::Light parseLight(const std::string& text) {
  std::vector<double> v;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = text.find(',', start);
    const std::string part =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    const double x = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(x)) {
      throw UsageError(fmt::format("--light '{}': expected X,Y,Z or X,Y,Z,INTENSITY", text));
    }
    v.push_back(x);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if ((v.size() != 3 && v.size() != 4) || Vec3(v[0], v[1], v[2]).squaredNorm() == 0.0 ||
      (v.size() == 4 && v[3] < 0.0)) {
    throw UsageError(fmt::format(
        "--light '{}': expected a non-zero direction X,Y,Z and an optional intensity >= 0", text));
  }
  const double intensity = v.size() == 4 ? v[3] : 1.0;
  return {Vec3(v[0], v[1], v[2]), Vec3::Constant(intensity)};
}

Vec3 vec(const std::vector<double>& v, const char* option) {
  if (v.size() != 3) throw UsageError(fmt::format("{}: expected X,Y,Z", option));
  return Vec3(v[0], v[1], v[2]);
}

// --floor NX,NY,NZ,OFFSET: the plane n . p = offset, as an animation script's `floor`
// statement gives it (the normal need not be unit: it is normalised as the script's is).
std::optional<FloorPlane> floorPlane(const std::vector<double>& v) {
  if (v.empty()) return std::nullopt;
  const Vec3 n(v[0], v[1], v[2]);
  const double scale = n.cwiseAbs().maxCoeff();
  if (v.size() != 4 || !isFinite(n) || !(scale > 0.0) || !std::isfinite(v[3])) {
    throw UsageError("--floor: expected a non-zero normal and an offset NX,NY,NZ,OFFSET");
  }
  return FloorPlane{(n / scale).normalized(), v[3]};
}

// The camera, fixed over the sequence: --eye/--target as given, else framing the box of the
// subject over every frame rendered (pipeline::FrameInputs::subjectBounds, or with --fit surface
// the tighter surfaceBounds), so that no frame is cropped however far the subject moves.
// Both methods frame a model alike.
render::Camera sequenceCamera(const RenderCommandOptions& opt, pipeline::FrameInputs& inputs,
                              const FrameRange& range) {
  render::Camera c;
  if (!opt.eye.empty() || !opt.target.empty()) {
    c.target = opt.target.empty() ? Vec3::Zero() : vec(opt.target, "--target");
    c.eye = opt.eye.empty() ? Vec3(c.target + Vec3(0, 0, 10)) : vec(opt.eye, "--eye");
    c.width = opt.width;
    c.height = opt.height;
    c.fovDeg = opt.fov;
    if (!opt.up.empty()) c.up = vec(opt.up, "--up");
  }
  if (opt.target.empty()) {
    Aabb bounds;
    const bool surface = opt.fit == "surface";
    for (int f = range.first; f <= range.last; ++f) {
      bounds.extend(surface ? inputs.surfaceBounds(f) : inputs.subjectBounds(f));
    }
    if (bounds.empty()) bounds.extend(Vec3::Zero());
    if (!opt.eye.empty()) {
      c.target = Vec3(0.5 * (bounds.min + bounds.max));
    } else {
      const Vec3 view = opt.view.empty() ? Vec3(0, 0, -1) : vec(opt.view, "--view");
      c = asUsage([&] { return render::framing(bounds, opt.width, opt.height, opt.fov, view); });
      if (!opt.up.empty()) c.up = vec(opt.up, "--up");
    }
  }
  asUsage([&] {
    c.validate();
    return 0;
  });
  return c;
}

int render(const RenderCommandOptions& opt) {
  if (opt.method == "exact" && pipeline::isVdbInput(opt.input.input)) {
    throw UsageError(
        "--method exact traces the implicit surface of a model: give a .model (with --anim or "
        "--motion), or use --method mesh for .vdb frames");
  }
  const ThreadLimit threads(opt.threads);
  pipeline::FrameInputOptions inputOptions = opt.input;
  // The surface is meshed; colours come from the model's field. No raw field: band-limited.
  inputOptions.sampler.grids = {false, true, false, false, false, false};
  // The exact method traces the model's own field: no grid to sample.
  const bool exactMethod = opt.method == "exact";
  std::vector<std::string> notes;
  if (exactMethod) {
    inputOptions.sampleGrids = false;
    if (opt.input.voxel > 0.0) {
      notes.push_back(
          "clay render: note: --voxel is not used by --method exact, which traces "
          "the implicit surface itself");
    }
  }
  pipeline::FrameInputs inputs(inputOptions);
  const FrameRange range = inputs.frames();
  const io::FramePattern pattern = asUsage([&] {
    return io::FramePattern(opt.output, range.count() == 1, {".png", ".jpg", ".jpeg", ".exr"});
  });
  if (!opt.eye.empty()) vec(opt.eye, "--eye");
  if (!opt.target.empty()) vec(opt.target, "--target");
  if (!opt.up.empty()) vec(opt.up, "--up");
  if (!opt.view.empty()) vec(opt.view, "--view");
  if (!opt.background.empty()) vec(opt.background, "--background");
  const std::optional<FloorPlane> floor = floorPlane(opt.floor);
  std::vector<render::Light> lights;
  for (const std::string& l : opt.lights) lights.push_back(parseLight(l));
  io::prepareOutput(pattern.path(inputs.fileNumberOf(range.first)));  // before any work
  Progress progress("frames", range.count(), opt.quiet);
  for (const std::string& w : inputs.warnings()) progress.message("clay render: warning: " + w);
  for (const std::string& n : notes) progress.message(n);
  installInterruptHandlers();
  const render::Camera camera = sequenceCamera(opt, inputs, range);
  render::RenderStats total;
  for (int f = range.first; f <= range.last; ++f) {
    const auto t0 = progress.elapsed();
    const pipeline::InputFrame frame = inputs.frame(f);
    const bool exact = exactMethod;
    const TriangleMesh mesh =
        exact ? TriangleMesh{} : pipeline::frameMesh(frame, opt.adaptivity, std::nullopt, true);
    render::RenderOptions ro;
    ro.camera = camera;
    ro.spp = opt.spp;
    ro.shadows = !opt.noShadows;
    ro.floor = floor;
    if (!lights.empty()) ro.lights = lights;
    if (!opt.background.empty()) ro.background = vec(opt.background, "--background");
    render::RenderStats stats;
    const render::RenderedImage image = exact ? render::renderExact(*frame.scene, ro, &stats)
                                              : render::renderMesh(mesh, ro, &stats);
    total.primaryRays += stats.primaryRays;
    total.shadowRays += stats.shadowRays;
    total.traceSeconds += stats.traceSeconds;
    const std::string path = pattern.path(frame.fileNumber);
    createParentDirectories(path);
    render::ImageWriteOptions wo;
    wo.opaque = !opt.alpha;  // PNG; JPEG is always opaque, EXR always keeps alpha
    render::writeImage(path, image, wo);
    progress.step(
        f - range.first + 1,
        fmt::format("frame {}: {}: {}, {} rays, {:.2f} Mrays/s ({:.2f} s)", frame.fileNumber, path,
                    exact ? fmt::format("{} primitives, exact", frame.scene->primitives.size())
                          : fmt::format("{} triangles", mesh.triangles.size()),
                    stats.rays(), stats.raysPerSecond() / 1e6, progress.elapsed() - t0));
  }
  progress.message(fmt::format("rendered {} frame{} in {:.2f} s; {:.2f} Mrays/s while tracing",
                               range.count(), range.count() == 1 ? "" : "s", progress.elapsed(),
                               total.raysPerSecond() / 1e6));
  return kExitOk;
}

}  // namespace

void addRenderCommand(CLI::App& app, CommandRun& run) {
  auto opt = std::make_shared<RenderCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Raytrace each frame with Embree and write images through OpenImageIO: PNG and JPEG "
      "(8-bit sRGB) or EXR with the AOVs Z (depth), N (normal) and id (component). Lambert + "
      "Blinn-Phong shading, shadows, field-weighted component colours.");
  addFrameInputOptions(cmd, opt->input);
  cmd->get_option("--voxel")->description(
      "Voxel size in world units, for a model with --method mesh (which meshes the sampled "
      "field); --method exact needs none");
  cmd->add_option("-o,--output", opt->output, "Output image or pattern: out.####.png, .jpg or .exr")
      ->required();
  cmd->add_option("--method", opt->method,
                  "mesh: the frame's isosurface triangles in an Embree scene; exact: the "
                  "implicit surface itself as in the thesis's Appendix A (model input): "
                  "bounding spheres in Embree, intervals of constant influence, the ABC "
                  "field's polynomial solved in each, normals from the analytic gradient")
      ->capture_default_str()
      ->check(CLI::IsMember({"mesh", "exact"}));
  cmd->add_option("--eye", opt->eye,
                  "Camera position X,Y,Z (default: framing the subject over every frame rendered)")
      ->delimiter(',')
      ->expected(3);
  cmd->add_option("--target", opt->target, "Point looked at X,Y,Z")->delimiter(',')->expected(3);
  cmd->add_option("--up", opt->up, "Up direction X,Y,Z")->delimiter(',')->expected(3);
  cmd->add_option("--view", opt->view,
                  "Direction X,Y,Z the default camera looks along (default 0,0,-1, the front "
                  "view); it still frames the subject over every frame")
      ->delimiter(',')
      ->expected(3)
      ->excludes(cmd->get_option("--eye"))
      ->excludes(cmd->get_option("--target"));
  cmd->add_option("--fit", opt->fit,
                  "What the default camera frames over every frame: influence, the areas of "
                  "influence around the surface (safe: the surface is inside them), or "
                  "surface, the isosurface's box from a lattice of 64 cells a side over "
                  "them (a larger subject; parts thinner than a cell may be cut). .vdb "
                  "frames are framed on their active voxels either way")
      ->capture_default_str()
      ->check(CLI::IsMember({"influence", "surface"}));
  cmd->add_option("--fov", opt->fov, "Vertical field of view, degrees")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 170.0));
  cmd->add_option("--width", opt->width, "Image width, pixels")
      ->capture_default_str()
      ->check(CLI::Range(1, 16384));
  cmd->add_option("--height", opt->height, "Image height, pixels")
      ->capture_default_str()
      ->check(CLI::Range(1, 16384));
  cmd->add_option("--spp", opt->spp, "Samples per pixel (stratified, deterministic)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--no-shadows", opt->noShadows, "No shadow rays");
  cmd->add_option("--light", opt->lights,
                  "A directional light towards X,Y,Z with intensity I (X,Y,Z[,I]; repeatable; "
                  "default: a key light from the upper left front and a fill)")
      ->allow_extra_args(false);
  cmd->add_option("--background", opt->background,
                  "Background colour R,G,B (linear, 0-1; default 0.05,0.05,0.05) that PNG and "
                  "JPEG pictures are composited over")
      ->delimiter(',')
      ->expected(3);
  cmd->add_option("--floor", opt->floor,
                  "Draw a floor, the plane NX*x + NY*y + NZ*z = OFFSET seen from the side the "
                  "normal points to (NX,NY,NZ,OFFSET, world units: an animation script's "
                  "`floor (NX,NY,NZ) OFFSET`, e.g. 0,1,0,0), lit and shadowed like the "
                  "subject. It does not change the default camera's framing")
      ->delimiter(',')
      ->expected(4);
  cmd->add_flag("--alpha", opt->alpha,
                "PNG: keep the alpha channel (coverage; transparent background) instead of "
                "compositing over --background. EXR always has alpha, JPEG never");
  cmd->add_option("--adaptivity", opt->adaptivity, "Mesh adaptivity, as in clay mesh")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  addThreadsOption(cmd, opt->threads);
  cmd->add_flag("-q,--quiet", opt->quiet, "No progress or per-frame lines");
  addWatchOptions(cmd, opt->watch, "the rendered images");
  cmd->callback([opt, &run] {
    run = watchable(opt->watch, opt->input, "render", [opt] { return render(*opt); });
  });
}

}  // namespace clay::cli
