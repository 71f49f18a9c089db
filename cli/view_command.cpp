// SPDX-License-Identifier: Apache-2.0
// `clay view`: the interactive VTK window (viewer/interactive_view.h) on a model, a model
// with an animation or motion cache, or .vdb frames.
#include <fmt/format.h>

#include <cstdio>
#include <memory>

#include "cli/cli_support.h"
#include "cli/input_options.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "pipeline/frame_inputs.h"
#include "cli/progress.h"
#include "core/scene_builder.h"
#include "io/frame_pattern.h"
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
};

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
  pipeline::FrameInputs inputs(inputOptions);
  const FrameRange range = inputs.frames();
  for (const std::string& warning : inputs.warnings()) {
    diagnostic("clay view: warning: " + warning);
  }
  viewer::ViewOptions vo;
  vo.width = w;
  vo.height = h;
  vo.firstFrame = range.first;
  vo.lastFrame = range.last;
  vo.screenshot = opt.screenshot;
  vo.keys = opt.keys;
  vo.exitAfterKeys = opt.exitAfterKeys;
  vo.field.rule = opt.blending == "naive" ? BlendingRule::Naive : BlendingRule::Conditional;
  vo.message = [](const std::string& m) { diagnostic("clay view: " + m); };
  viewer::viewerApi().runView(
      [&](int f) {
        const pipeline::InputFrame frame = inputs.frame(f);
        viewer::ViewFrame out;
        out.mesh = pipeline::frameMesh(frame, 0.0, std::nullopt, true);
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
  cmd->add_option("--blending", opt->blending, "Blending term for slices: conditional or naive")
      ->capture_default_str()
      ->check(CLI::IsMember({"conditional", "naive"}));
  cmd->callback([opt, &run] { run = [opt] { return view(*opt); }; });
}

}  // namespace clay::cli
