// SPDX-License-Identifier: Apache-2.0
// `clay view`: the interactive VTK window (viewer/interactive_view.h) on a model, a model
// with an animation or motion cache, or .vdb frames.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <sys/stat.h>
#include <time.h>

#include <cstdio>
#include <memory>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/input_options.h"
#include "cli/progress.h"
#include "cli/run.h"
#include "cli/watch_loop.h"
#include "core/scene_builder.h"
#include "io/file_watch.h"
#include "io/frame_pattern.h"
#include "pipeline/frame_inputs.h"
#include "pipeline/live_session.h"
#include "viewer/view_keys.h"
#include "viewer/viewer_api.h"

namespace clay::cli {
namespace {

struct ViewCommandOptions {
  pipeline::FrameInputOptions input;
  std::string size = "1280x800";
  std::string screenshot = "clay-view.####.png";
  std::vector<std::string> keys;
  bool exitAfterKeys = false;
  std::string blending = "conditional";
  WatchOptions watch;
  bool screenshotUpdates = false;
};

viewer::ViewFrame viewFrame(const pipeline::LiveFrame& live) {
  viewer::ViewFrame out;
  for (const auto& [block, piece] : live.pieces) out.pieces.push_back(piece);
  out.scene = live.scene;
  out.grids.meta = live.meta;
  return out;
}

// Seconds since the latest of `paths` was written (0 for those gone): how long the watch
// took to notice a save, debounce included.
double sinceLastWrite(const std::vector<std::string>& paths) {
  struct timespec latest {};
  for (const std::string& p : paths) {
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0 &&
        (st.st_mtim.tv_sec > latest.tv_sec ||
         (st.st_mtim.tv_sec == latest.tv_sec && st.st_mtim.tv_nsec > latest.tv_nsec))) {
      latest = st.st_mtim;
    }
  }
  if (latest.tv_sec == 0) return 0.0;
  struct timespec now {};
  ::clock_gettime(CLOCK_REALTIME, &now);
  return double(now.tv_sec - latest.tv_sec) + 1e-9 * double(now.tv_nsec - latest.tv_nsec);
}

std::string updateSummary(const std::vector<std::string>& saved, const pipeline::LiveFrame& f,
                          double noticed) {
  const std::string what =
      f.stats.full ? "resampled (" + f.stats.fullReason + ")"
                   : fmt::format("{} primitives changed, {} leaves re-evaluated",
                                 f.stats.changedPrimitives, f.stats.updatedLeaves.size());
  // With --anim: how much of the animation the edit made simulate again.
  const std::string animation =
      f.animation
          ? fmt::format(", animation {} frames kept and {} simulated ({})", f.animation->framesKept,
                        f.animation->framesSimulated, f.animation->edit)
          : "";
  return fmt::format(
      "{} saved: frame {} {}, {} of {} pieces meshed again{}; noticed in {:.0f} ms, read in "
      "{:.0f} ms, sampled in {:.0f} ms, meshed in {:.0f} ms",
      fmt::join(saved, ", "), f.frame, what, f.meshedPieces, f.pieces.size(), animation,
      1e3 * noticed, 1e3 * f.readSeconds, 1e3 * f.sampleSeconds, 1e3 * f.meshSeconds);
}

// The live loop: the window polls the watch; a save reloads the scripts into the session,
// an error is shown in the window and on the terminal, as a run would print it.
void viewWatching(const pipeline::FrameInputOptions& inputOptions, viewer::ViewOptions vo) {
  pipeline::LiveSession session(inputOptions);
  io::FileWatch files(session.scripts());
  const FrameRange range = session.frames();
  vo.firstFrame = range.first;
  vo.lastFrame = range.last;
  vo.watch = [&](int current) {
    viewer::WatchResult r;
    const std::vector<std::string> saved = files.poll();
    if (saved.empty()) return r;
    const double noticed = sinceLastWrite(saved);
    try {
      const pipeline::LiveFrame f = session.reload(current);
      r.frame = viewFrame(f);
      r.summary = updateSummary(saved, f, noticed);
    } catch (const Error&) {
      r.error = describeError(std::current_exception(), "view").text;
      diagnostic(r.error);
    }
    return r;
  };
  diagnostic(fmt::format("clay view: watching {}", fmt::join(session.scripts(), ", ")));
  viewer::viewerApi().runView([&](int f) { return viewFrame(session.frame(f)); }, vo);
}

int view(const ViewCommandOptions& opt) {
  const auto [w, h] = parseImageSize(opt.size, "--size", 200);
  // A bad screenshot path is a usage error now, not a failed key press later.
  asUsage([&] {
    return io::FramePattern(opt.screenshot, true, {".png", ".jpg", ".jpeg", ".exr"});
  });
  pipeline::FrameInputOptions inputOptions = opt.input;
  // The surface is meshed; slices of a model come from its field. No raw field: band-limited.
  inputOptions.sampler.grids = {false, true, false, false, false, false};
  if (!pipeline::isVdbInput(inputOptions.input) && !(inputOptions.voxel > 0)) {
    // A voxel a 128th of the model's largest extent: a smooth surface in about a second.
    const Aabb box = loadScene(inputOptions.input).influenceBounds();
    inputOptions.voxel = std::max(1e-3, (box.max - box.min).maxCoeff() / 128);
  }
  viewer::ViewOptions vo;
  vo.width = w;
  vo.height = h;
  vo.screenshot = opt.screenshot;
  vo.keys = opt.keys;
  vo.exitAfterKeys = opt.exitAfterKeys;
  vo.exitAfterUpdates = opt.watch.exitAfterUpdates;
  vo.screenshotUpdates = opt.screenshotUpdates;
  vo.field.rule = opt.blending == "naive" ? BlendingRule::Naive : BlendingRule::Conditional;
  vo.message = [](const std::string& m) { diagnostic("clay view: " + m); };
  if (opt.watch.enabled) {
    viewWatching(inputOptions, vo);
    return kExitOk;
  }
  pipeline::FrameInputs inputs(inputOptions);
  const FrameRange range = inputs.frames();
  for (const std::string& warning : inputs.warnings()) {
    diagnostic("clay view: warning: " + warning);
  }
  vo.firstFrame = range.first;
  vo.lastFrame = range.last;
  viewer::viewerApi().runView(
      [&](int f) {
        const pipeline::InputFrame frame = inputs.frame(f);
        viewer::ViewFrame out;
        out.pieces = {std::make_shared<const TriangleMesh>(
            pipeline::frameMesh(frame, 0.0, std::nullopt, true))};
        out.scene = frame.scene;
        out.grids = frame.grids;
        return out;
      },
      vo);
  return kExitOk;
}

}  // namespace

void addViewCommand(CLI::App& app, CommandRun& run) {
  auto opt = std::make_shared<ViewCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "An interactive VTK window: the surface in component colours, a slice plane to drag "
      "showing the cross-section of `clay slice`, primitives (toggle), flesh (toggle), frame "
      "stepping with keys and a slider, and a screenshot key. Keys:\n" +
          viewer::viewKeyHelp());
  addFrameInputOptions(cmd, opt->input);
  cmd->get_option("--voxel")->description(
      "Voxel size for meshing a model, world units (default: a 128th of its largest extent)");
  cmd->add_option("--size", opt->size, "Window size WxH in pixels")->capture_default_str();
  cmd->add_option("--screenshot", opt->screenshot,
                  "Where the i key saves: a pattern with #### (numbered from 1) or a path "
                  "(.png, .jpg or .exr)")
      ->capture_default_str();
  cmd->add_option("--keys", opt->keys,
                  "Key presses to send once the window is up, comma-separated key symbols "
                  "(Right,p,i): for scripted screenshots and tests")
      ->delimiter(',');
  cmd->add_flag("--exit-after-keys", opt->exitAfterKeys,
                "Close once the --keys are sent instead of waiting for the user");
  addWatchOptions(cmd, opt->watch,
                  "the window's picture (only what the edit changed; errors show in the window)");
  cmd->add_flag("--screenshot-updates", opt->screenshotUpdates,
                "With --watch: save a screenshot (to --screenshot's pattern) after each save is "
                "drawn: a record of an authoring session");
  cmd->add_option("--blending", opt->blending, "Blending term for slices: conditional or naive")
      ->capture_default_str()
      ->check(CLI::IsMember({"conditional", "naive"}));
  cmd->callback([opt, &run] { run = [opt] { return view(*opt); }; });
}

}  // namespace clay::cli
