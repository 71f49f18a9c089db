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
  bool quiet = false;
};

struct GridChoice {
  bool density = false, surface = false, component = false, colour = false;
};

GridChoice parseGrids(const std::vector<std::string>& names) {
  GridChoice g;
  if (names.empty()) return {true, true, true, true};
  for (const auto& n : names) {
    if (n == "density")
      g.density = true;
    else if (n == "surface")
      g.surface = true;
    else if (n == "component")
      g.component = true;
    else if (n == "Cd" || n == "cd" || n == "colour" || n == "color")
      g.colour = true;
    else if (n == "all")
      g = {true, true, true, true};
    else
      throw Error(fmt::format("--grids: unknown grid '{}' (density, surface, component, Cd)", n));
  }
  return g;
}

std::vector<std::string> gridNames(const GridChoice& g) {
  std::vector<std::string> names;
  if (g.density) names.push_back("density");
  if (g.surface) names.push_back("surface");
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
  const GridChoice grids = asUsage([&] { return parseGrids(opt.grids); });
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
  in.sampler.surface = grids.surface;
  in.sampler.halfWidth = opt.halfWidth;
  in.full = opt.full;
  FrameInputs inputs(in);
  for (const std::string& w : inputs.warnings()) {
    std::fprintf(stderr, "clay bake: warning: %s\n", w.c_str());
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
    const std::string path = pattern.path(frame);
    const int step = frame - range.first + 1;
    if (opt.skipExisting && std::filesystem::exists(path)) {
      // A leftover of a crash or a full disk is no finished frame: only whole files count.
      std::string why;
      if (vdb::isWholeFrameFile(path, gridNames(grids), &why)) {
        ++skipped;
        progress.step(step, fmt::format("frame {}: {} exists, skipped", frame, path));
        continue;
      }
      progress.message(fmt::format("frame {}: {} is not a whole frame ({}); baking it again",
                                   frame, path, why));
    }
    const auto t0 = progress.elapsed();
    InputFrame input = inputs.frame(frame);
    const vdb::SampleStats& stats = inputs.lastStats();
    evaluations += stats.evaluations;
    if (stats.full) fullEvaluations += stats.evaluations;

    vdb::Frame& out = input.grids;
    if (!grids.density) out.density = nullptr;
    if (!grids.component) out.component = nullptr;
    if (!grids.colour) out.colour = nullptr;
    createParentDirectories(path);
    bytes += vdb::writeFrame(path, out, wo);
    ++written;
    progress.step(
        step,
        fmt::format("frame {}: {} in {:.2f} s; {} active voxels, {} ({} primitive{} changed; {} "
                    "voxels re-evaluated, {} contributions)",
                    frame, path, progress.elapsed() - t0, count(stats.activeVoxels),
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
  return kExitOk;
}

}  // namespace

void addBakeCommand(CLI::App& app, CommandRun& run) {
  auto opt = std::make_shared<BakeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bake",
      "Sample the ABC field of each frame into sparse OpenVDB grids and write a .vdb "
      "sequence (Houdini, Blender and OpenVDB's tools read it). Each frame re-evaluates only "
      "the voxels where primitives changed since the previous one; the result equals a full "
      "resample bit for bit. Progress and per-frame statistics go to stderr.");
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
                  "Grids to write, comma-separated: density (fog volume of the field), "
                  "surface (narrow-band level set of the isosurface), component (winning "
                  "component index, names in metadata), Cd (colour); default all")
      ->delimiter(',');
  cmd->add_flag("--half", opt->half, "Save float grids as 16-bit halves");
  cmd->add_flag("--full", opt->full, "Resample every frame from scratch (for comparison)");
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
  cmd->callback([opt, &run] { run = [opt] { return bake(*opt); }; });
}

}  // namespace clay::cli
