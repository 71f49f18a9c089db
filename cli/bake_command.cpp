// SPDX-License-Identifier: Apache-2.0
// `clay bake MODEL --frames A-B --voxel V -o PATTERN`: the ABC field of every frame as a
// `.vdb` file (density, vel, surface, Cd, component and field: frames/vocabulary.h),
// updating each frame only where primitives moved. The loop is pipeline/bake.h; this file
// parses the options and reports.
#include <fmt/format.h>

#include <memory>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/input_options.h"
#include "cli/interrupt.h"
#include "cli/progress.h"
#include "cli/usd_stage.h"
#include "core/error.h"
#include "io/frame_pattern.h"
#include "pipeline/bake.h"
#include "pipeline/grid_selection.h"
#include "pipeline/progress_line.h"

namespace clay::cli {
namespace {

struct BakeOptions {
  pipeline::FrameInputOptions input;
  std::string output;
  std::vector<std::string> grids;
  bool half = false;
  bool full = false;
  bool skipExisting = false;
  double halfWidth = 3.0;
  std::string blending = "conditional";
  int threads = 0;
  bool quiet = false;
  std::string usd;
};

std::string count(std::uint64_t n) {
  if (n >= 10'000'000) return fmt::format("{:.1f}M", double(n) / 1e6);
  if (n >= 10'000) return fmt::format("{:.1f}k", double(n) / 1e3);
  return std::to_string(n);
}

// The per-frame line of a frame baked or skipped (after pipeline::frameLine's prefix).
std::string frameReport(const pipeline::BakedFrame& f) {
  if (f.skipped) return fmt::format("{} exists, skipped", f.path);
  const vdb::SampleStats& s = f.stats;
  return fmt::format(
      "{} in {:.2f} s; {} active voxels, {} ({} primitive{} changed; {} voxels re-evaluated, "
      "{} contributions)",
      f.path, f.seconds, count(s.activeVoxels),
      s.full ? "full sample, " + s.fullReason : "incremental", s.changedPrimitives,
      s.changedPrimitives == 1 ? "" : "s", count(s.combinedVoxels), count(s.evaluations));
}

int bake(BakeOptions opt) {
  pipeline::FrameInputOptions& in = opt.input;
  if (in.anim.empty() && (!in.animInputs.sets.empty() || !in.animInputs.knobs.empty())) {
    throw UsageError("--set and --knob change an animation script's parameters: give --anim");
  }
  if (!in.anim.empty()) pipeline::overrideTexts(in.animInputs);  // a malformed --knob: now
  const vdb::GridSet grids = pipeline::parseGrids(opt.grids);
  checkUsdStage(opt.usd);
  const ThreadLimit threads(opt.threads);
  if (pipeline::isVdbInput(in.input)) {
    throw UsageError(
        fmt::format("{}: bake takes a modelling script (.model), not .vdb frames", in.input));
  }
  // A model alone: the output pattern is checked before the model is loaded.
  const bool still = in.motion.empty() && in.anim.empty();
  const bool single =
      still && FrameSelection(in.frames).range().value_or(FrameRange{1, 1}).count() == 1;
  if (still) asUsage([&] { return io::FramePattern(opt.output, single); });
  in.sampler.rule = opt.blending == "naive" ? BlendingRule::Naive : BlendingRule::Conditional;
  in.sampler.grids = grids;
  in.sampler.halfWidth = opt.halfWidth;
  in.sampler.policy = opt.full ? vdb::UpdatePolicy::Full : vdb::UpdatePolicy::Auto;
  pipeline::FrameInputs inputs(in);
  for (const std::string& w : inputs.warnings()) diagnostic("clay bake: warning: " + w);
  const FrameRange range = inputs.frames();
  const io::FramePattern pattern =
      asUsage([&] { return io::FramePattern(opt.output, range.count() == 1); });
  io::prepareOutput(pattern.path(inputs.fileNumberOf(range.first)));  // before any work
  pipeline::BakeOptions bo;
  bo.pattern = &pattern;
  bo.grids = pipeline::gridNames(grids);
  bo.skipExisting = opt.skipExisting;
  bo.writeField = grids.field;
  bo.write.half = opt.half;

  installInterruptHandlers();
  Progress progress("frames", range.count(), opt.quiet);
  const pipeline::BakeSummary sum = pipeline::bakeFrames(
      inputs, bo,
      [&](const pipeline::BakedFrame& f) {
        progress.message(pipeline::frameLine(
            f.fileNumber,
            fmt::format("{} is not a whole frame ({}); baking it again", f.path, f.rebakeReason)));
      },
      [&](const pipeline::BakedFrame& f) {
        progress.step(f.step, pipeline::frameLine(f.fileNumber, frameReport(f)));
      });
  progress.message(fmt::format(
      "baked {} frame{} ({} skipped) in {:.2f} s, {:.2f} s a frame; {:.1f} MB written; {} "
      "field contributions computed ({} of them in full samples)",
      sum.written, sum.written == 1 ? "" : "s", sum.skipped, progress.elapsed(),
      sum.written ? progress.elapsed() / sum.written : 0.0, double(sum.bytes) / 1e6,
      count(sum.evaluations), count(sum.fullEvaluations)));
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
  addFrameInputOptions(cmd, opt->input, InputKind::Model);
  cmd->add_option("-o,--output", opt->output,
                  "Output file pattern: #### pads the frame number to 4 digits, # does not "
                  "pad, %04d as printf; it goes right before .vdb (dancer.####.vdb). A single "
                  "frame may be a plain name. Missing directories are created")
      ->required();
  cmd->add_option("--grids", opt->grids,
                  "Grids to write, comma-separated: density (fog volume of the objects' union, "
                  "0 outside, 1 inside), vel (velocity, world units per second), surface "
                  "(narrow-band level set of the union), Cd (colour) and component (winning "
                  "component index, names in metadata), these two and vel over the band and the "
                  "inside; the default is all of these. field (the raw ABC field over every area "
                  "of influence, with its isovalue: what clay volume and the slices' field map "
                  "read) costs the band-limited sampling its savings; all for every grid. "
                  "Aliases: velocity for vel; cd, colour and color for Cd")
      ->delimiter(',');
  addThreadsOption(cmd, opt->threads);
  // The frame before is written beside the sampling (frames/frame_write_queue.h).
  cmd->get_option("--threads")
      ->description(
          "Sample with at most N worker threads (default 0: every core; for shared farm "
          "nodes); while a frame is sampled, one more thread writes the frame before, none "
          "with --threads 1");
  cmd->add_flag("--half", opt->half, "Save float grids as 16-bit halves");
  cmd->add_flag("--full", opt->full,
                "Resample every frame from scratch (for comparison: the default updates each "
                "frame, or resamples it when that is estimated to be less work)");
  cmd->add_flag("--skip-existing", opt->skipExisting,
                "Leave frames whose file exists alone (resumes an interrupted bake); a file "
                "that is not a whole frame with the grids asked for is baked again");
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
