// SPDX-License-Identifier: Apache-2.0
// `clay animate MODEL ANIM --frames A-B -o CACHE.jsonl`: runs an animation script
// (dance notation, coherence, flesh, knobs) and writes the motion cache that
// `clay bake --motion` reads (docs/motion-cache.md).
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "pipeline/anim_inputs.h"
#include "cli/cli_support.h"
#include "cli/input_options.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/interrupt.h"
#include "cli/progress.h"
#include "anim/motion_cache_writer.h"
#include "core/scene_builder.h"
#include "io/atomic_file.h"

namespace clay::cli {
namespace {

struct AnimateOptions {
  std::string model;
  std::string anim;
  std::string frames;
  std::string output = "-";
  pipeline::AnimInputs inputs;
  bool quiet = false;
};

// "; volume Stickleg +0.25% (corrected from +14.6%)" for each object (estimated).
std::string volumeReport(const Scene& scene, const anim::VolumeCorrection& v) {
  std::string out = "; volume";
  for (size_t o = 0; o < v.before.size(); ++o) {
    out += fmt::format(" {} {:+.2f}%", scene.objects[o].name, 100 * v.after[o]);
    if (v.lambda[o] != 0) out += fmt::format(" (corrected from {:+.2f}%)", 100 * v.before[o]);
  }
  return out;
}

int animate(const AnimateOptions& opt) {
  const bool toStdout = opt.output == "-";
  const FrameSelection selection(opt.frames);
  std::optional<FrameRange> range;
  if (selection.given()) range = selection.within(anim::kAnimationFrames);
  pipeline::overrideTexts(opt.inputs);  // a malformed --knob is a usage error before any work
  const Scene model = loadScene(opt.model);
  std::unique_ptr<anim::AnimationSource> source = pipeline::openAnimation(model, opt.anim, opt.inputs, range);
  const FrameRange frames = source->frames();

  Progress progress("frames", frames.count(), opt.quiet);
  for (const std::string& w : source->warnings()) progress.message("clay animate: warning: " + w);

  if (!toStdout) io::prepareOutput(opt.output);
  installInterruptHandlers();
  io::AtomicFile file(opt.output);
  std::ostream& out = file.stream();
  out << anim::motionCacheHeader(opt.model, source->iso(), source->connections()) << '\n';
  std::uint64_t primitives = 0;
  for (int frame = frames.first; frame <= frames.last; ++frame) {
    const auto t0 = progress.elapsed();
    const Scene scene = source->sceneAt(frame);
    const anim::AnimationFrameReport& r = source->lastReport();
    out << anim::motionCacheFrame(frame, scene, r.changed) << '\n';
    primitives = scene.primitives.size();
    std::string line = fmt::format("frame {}: {} primitives, {} changed", frame,
                                   scene.primitives.size(), r.changed.size());
    if (r.coherenceMoved > 0 || r.breached > 0)
      line += fmt::format("; coherence moved {}, {} connection{} breached", r.coherenceMoved,
                          r.breached, r.breached == 1 ? "" : "s");
    if (r.floorLifted > 0) line += fmt::format("; floor lifted {}", r.floorLifted);
    if (source->fleshCount() > 0)
      line += fmt::format("; flesh kinetic energy {:.4g}", r.kineticEnergy);
    if (r.volume) line += volumeReport(scene, *r.volume);
    line += fmt::format(" ({:.3f} s)", progress.elapsed() - t0);
    progress.step(frame - frames.first + 1, line);
  }
  file.commit();
  const double seconds = progress.elapsed();
  progress.message(
      fmt::format("animated {} frame{} in {:.2f} s ({:.1f} frames/s); {} primitives a frame ({} "
                  "flesh); {} connections; wrote {}",
                  frames.count(), frames.count() == 1 ? "" : "s", seconds,
                  seconds > 0 ? frames.count() / seconds : 0.0, primitives, source->fleshCount(),
                  source->connections().size(), toStdout ? "stdout" : opt.output));
  return kExitOk;
}

}  // namespace

void addAnimateCommand(CLI::App& app, CommandRun& run) {
  auto opt = std::make_shared<AnimateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "animate",
      "Run an animation script on a model (thesis chapter 4: dance notation, coherence "
      "with firmness, flesh coats and strands with Lennard-Jones physics, knobs) and write "
      "a motion cache, one JSON line per frame, that `clay bake --motion` reads. The same "
      "inputs give the same cache bit for bit. Progress goes to stderr.");
  cmd->add_option("MODEL", opt->model, "Modelling script (.model)")->required();
  cmd->add_option("ANIM", opt->anim, "Animation script (.anim, docs/animation-language.md)")
      ->required();
  cmd->add_option("--frames", opt->frames,
                  "Frames to write, A-B or N, from 0 up (default: the script's `frames`, "
                  "else 0 to the last frame of its last motion element). Frames before A "
                  "are simulated, not written")
      ->capture_default_str();
  cmd->add_option("-o,--output", opt->output,
                  "Motion cache to write (JSON Lines); - for stdout. Written to a temporary "
                  "name and renamed when complete")
      ->capture_default_str();
  addAnimInputOptions(cmd, opt->inputs);
  cmd->add_flag("-q,--quiet", opt->quiet, "No progress or per-frame lines (warnings still)");
  cmd->callback([opt, &run] { run = [opt] { return animate(*opt); }; });
}

}  // namespace clay::cli
