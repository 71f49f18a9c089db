// `clay bake MODEL --frames A-B --voxel V -o PATTERN`: the ABC field of every frame as a
// `.vdb` file (density, surface, component, Cd), updating each frame only where
// primitives moved.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/anim_inputs.h"
#include "cli/cli_support.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/frame_inputs.h"
#include "cli/interrupt.h"
#include "cli/progress.h"
#include "cli/usd_stage.h"
#include "core/error.h"
#include "io/frame_pattern.h"
#include "vdb/frame_check.h"
#include "vdb/frame_writer.h"
#include "vdb/voxel_budget.h"

namespace clay::cli {
namespace {

struct BakeOptions {
  std::string model;
  std::string anim;
  AnimInputs inputs;
  std::string motion;
  std::string frames;
  double voxel = 0.0;
  std::string output;
  std::vector<std::string> grids;
  bool half = false;
  bool full = false;
  bool skipExisting = false;
  std::uint64_t maxVoxels = vdb::defaultMaxVoxels();
  double halfWidth = 3.0;
  std::string blending = "conditional";
  double fps = 24.0;
  int frameOffset = 0;
  int threads = 0;
  bool quiet = false;
  std::string usd;
};

vdb::GridSet parseGrids(const std::vector<std::string>& names) {
  if (names.empty()) return {};
  vdb::GridSet g{false, false, false, false, false, false};
  for (const auto& n : names) {
    if (n == "density")
      g.density = true;
    else if (n == "surface")
      g.surface = true;
    else if (n == "vel" || n == "velocity")
      g.velocity = true;
    else if (n == "component")
      g.component = true;
    else if (n == "Cd" || n == "cd" || n == "colour" || n == "color")
      g.colour = true;
    else if (n == "field")
      g.field = true;
    else if (n == "all")
      g = {};
    else
      throw Error(fmt::format(
          "--grids: unknown grid '{}' (density, vel, surface, Cd, component, field, all)", n));
  }
  return g;
}

// The grids a frame baked with `g` holds (by the names vdb/frame_writer.cpp gives them).
std::vector<std::string> gridNames(const vdb::GridSet& g) {
  std::vector<std::string> names;
  if (g.field) names.push_back("field");
  if (g.density) names.push_back("density");
  if (g.surface) names.push_back("surface");
  if (g.velocity) names.push_back("vel");
  if (g.component) names.push_back("component");
  if (g.colour) names.push_back("Cd");
  return names;
}

std::string count(std::uint64_t n) {
  if (n >= 10'000'000) return fmt::format("{:.1f}M", double(n) / 1e6);
  if (n >= 10'000) return fmt::format("{:.1f}k", double(n) / 1e3);
  return std::to_string(n);
}

int bake(const BakeOptions& opt) {
  if (opt.anim.empty() && (!opt.inputs.sets.empty() || !opt.inputs.knobs.empty())) {
    throw UsageError("--set and --knob change an animation script's parameters: give --anim");
  }
  if (!opt.anim.empty()) overrideTexts(opt.inputs);  // a malformed --knob: usage error now
  if (!(opt.voxel > 0.0) || !std::isfinite(opt.voxel)) {
    throw UsageError(
        fmt::format("--voxel {}: expected a positive voxel size in world units", opt.voxel));
  }
  const vdb::GridSet grids = asUsage([&] { return parseGrids(opt.grids); });
  checkUsdStage(opt.usd);
  const ThreadLimit threads(opt.threads);
  if (isVdbInput(opt.model)) {
    throw UsageError(fmt::format("{}: bake takes a modelling script (.model), not .vdb frames",
                                 opt.model));
  }
  if (opt.motion.empty() && opt.anim.empty()) {
    // A model alone: the output pattern is checked before the model is loaded.
    const FrameSelection frames(opt.frames);
    const bool single = frames.range().value_or(FrameRange{1, 1}).count() == 1;
    asUsage([&] { return io::FramePattern(opt.output, single); });
  }
  FrameInputOptions in;
  in.input = opt.model;
  in.anim = opt.anim;
  in.motion = opt.motion;
  in.animInputs = opt.inputs;
  in.frames = opt.frames;
  in.voxel = opt.voxel;
  in.maxVoxels = opt.maxVoxels;
  in.sampler.rule = opt.blending == "naive" ? BlendingRule::Naive : BlendingRule::Conditional;
  in.sampler.grids = grids;
  in.sampler.halfWidth = opt.halfWidth;
  in.sampler.policy = opt.full ? vdb::UpdatePolicy::Full : vdb::UpdatePolicy::Auto;
  in.fps = opt.fps;
  in.frameOffset = opt.frameOffset;
  FrameInputs inputs(in);
  for (const std::string& w : inputs.warnings()) {
    diagnostic("clay bake: warning: " + w);
  }
  const FrameRange range = inputs.frames();
  const io::FramePattern pattern =
      asUsage([&] { return io::FramePattern(opt.output, range.count() == 1); });
  vdb::WriteOptions wo;
  wo.half = opt.half;

  installInterruptHandlers();

  Progress progress("frames", range.count(), opt.quiet);
  int written = 0, skipped = 0;
  std::uintmax_t bytes = 0;
  std::uint64_t evaluations = 0, fullEvaluations = 0;
  for (int frame = range.first; frame <= range.last; ++frame) {
    const int number = frame + opt.frameOffset;
    const std::string path = pattern.path(number);
    const int step = frame - range.first + 1;
    if (opt.skipExisting && std::filesystem::exists(path)) {
      // A leftover of a crash or a full disk is no finished frame: only whole files count.
      std::string why;
      if (vdb::isWholeFrameFile(path, gridNames(grids), &why)) {
        ++skipped;
        progress.step(step, fmt::format("frame {}: {} exists, skipped", number, path));
        continue;
      }
      progress.message(fmt::format("frame {}: {} is not a whole frame ({}); baking it again",
                                   number, path, why));
    }
    const auto t0 = progress.elapsed();
    InputFrame input = inputs.frame(frame);
    const vdb::SampleStats& stats = inputs.lastStats();
    evaluations += stats.evaluations;
    if (stats.full) fullEvaluations += stats.evaluations;

    vdb::Frame& out = input.grids;
    if (!grids.field) out.field = nullptr;
    createParentDirectories(path);
    bytes += vdb::writeFrame(path, out, wo);
    ++written;
    progress.step(
        step,
        fmt::format("frame {}: {} in {:.2f} s; {} active voxels, {} ({} primitive{} changed; {} "
                    "voxels re-evaluated, {} contributions)",
                    number, path, progress.elapsed() - t0, count(stats.activeVoxels),
                    stats.full ? "full sample, " + stats.fullReason : "incremental",
                    stats.changedPrimitives, stats.changedPrimitives == 1 ? "" : "s",
                    count(stats.combinedVoxels), count(stats.evaluations)));
  }
  progress.message(fmt::format(
      "baked {} frame{} ({} skipped) in {:.2f} s, {:.2f} s a frame; {:.1f} MB written; {} "
      "field contributions computed ({} of them in full samples)",
      written, written == 1 ? "" : "s", skipped, progress.elapsed(),
      written ? progress.elapsed() / written : 0.0, double(bytes) / 1e6, count(evaluations),
      count(fullEvaluations)));
  if (!opt.usd.empty()) writeUsdStage(opt.usd, opt.output);
  return kExitOk;
}

}  // namespace

void addBakeCommand(CLI::App& app, CommandRun& run) {
  auto opt = std::make_shared<BakeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bake",
      "Sample the ABC field of each frame into sparse OpenVDB grids and write a .vdb "
      "sequence that Houdini, Blender, Karma and OpenVDB's tools use as it is: a fog "
      "`density`, `vel` for motion blur, a level set `surface`, `Cd`, `component` and the raw "
      "ABC `field` (docs/baking.md). Each frame re-evaluates only the voxels where "
      "primitives changed since the previous one, or resamples it all when that is less "
      "work; the result equals a full resample bit for bit. Progress and per-frame "
      "statistics go to stderr.");
  cmd->add_option("MODEL", opt->model, "Modelling script (.model)")->required();
  auto* anim = cmd->add_option("--anim", opt->anim,
                               "Animation script (.anim) to run while baking, frames from 0 "
                               "up; the same frames as baking what `clay animate` writes");
  addAnimInputOptions(cmd, opt->inputs);
  cmd->add_option("--motion", opt->motion,
                  "Motion cache (JSON Lines, docs/motion-cache.md) giving every frame's "
                  "primitives; a frame range of it can be baked on its own")
      ->excludes(anim);
  cmd->add_option("--frames", opt->frames,
                  "Frames to bake, A-B or N (default: every frame of the motion cache, the "
                  "animation script's frames, or frame 1 for a model alone)");
  cmd->add_option("--voxel", opt->voxel, "Voxel size in world units")->required();
  cmd->add_option("-o,--output", opt->output,
                  "Output file pattern: #### pads the frame number to 4 digits, # does not "
                  "pad, %04d as printf; it goes right before .vdb (dancer.####.vdb). A single "
                  "frame may be a plain name. Missing directories are created")
      ->required();
  cmd->add_option("--grids", opt->grids,
                  "Grids to write, comma-separated: density (fog volume of the objects' union, "
                  "0 outside, 1 inside), vel (velocity, world units per second), surface "
                  "(narrow-band level set of the union), Cd (colour), component (winning "
                  "component index, names in metadata), field (the raw ABC field, with its "
                  "isovalue); default all (every frame command then works on the frames)")
      ->delimiter(',');
  cmd->add_option("--fps", opt->fps,
                  "Frames per second: the unit of `vel` (world units per second), written as "
                  "`fps` metadata on every grid")
      ->capture_default_str()
      ->check(CLI::Range(1e-3, 1e6));
  cmd->add_option("--frame-offset", opt->frameOffset,
                  "Write animation frame t as file number t + K with `frame` metadata t + K "
                  "(1001 is the studio convention); the animation's own frame is kept as "
                  "clay_animation_frame")
      ->capture_default_str();
  addThreadsOption(cmd, opt->threads);
  cmd->add_flag("--half", opt->half, "Save float grids as 16-bit halves");
  cmd->add_flag("--full", opt->full,
                "Resample every frame from scratch (for comparison: the default updates each "
                "frame, or resamples it when that is estimated to be less work)");
  cmd->add_flag("--skip-existing", opt->skipExisting,
                "Leave frames whose file exists alone (resumes an interrupted bake); a file "
                "that is not a whole frame with the grids asked for is baked again");
  cmd->add_option("--max-voxels", opt->maxVoxels,
                  "Refuse a frame whose grids would hold more voxels than this, counting the "
                  "per-component accumulators (estimated before allocating)")
      ->capture_default_str()
      ->check(CLI::Range(std::uint64_t{512}, ~std::uint64_t{0}).description("at least 512"));
  cmd->add_option("--half-width", opt->halfWidth,
                  "Half-width of the surface level set's narrow band, in voxels")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 64.0));
  cmd->add_option("--blending", opt->blending,
                  "conditional (thesis 3.3.2) or naive (Fig 3.19, for comparison)")
      ->capture_default_str()
      ->check(CLI::IsMember({"conditional", "naive"}));
  cmd->add_flag("-q,--quiet", opt->quiet, "No progress or per-frame lines (errors still)");
  addUsdOption(cmd, opt->usd);
  cmd->callback([opt, &run] { run = [opt] { return bake(*opt); }; });
}

}  // namespace clay::cli
