// SPDX-License-Identifier: Apache-2.0
// `clay volume INPUT -o volumes.csv [--plot volumes.png]`: each object's volume per frame,
// from its voxels and from its tetrahedralised surface, to show how far squash and stretch
// drift from constant volume (thesis 5.2.2). The plot is matplotlib's, drawn by the Python
// tool clay-plot (python/clay/plot/) from the CSV, run as `clay usd` runs clay-usd.
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include "anim/anim_parser.h"
#include "cli/cli_support.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/external_command.h"
#include "cli/input_options.h"
#include "cli/interrupt.h"
#include "cli/progress.h"
#include "core/scene_builder.h"
#include "io/atomic_file.h"
#include "io/parent_directories.h"
#include "pipeline/anim_inputs.h"
#include "pipeline/frame_inputs.h"
#include "tet/object_volumes.h"

namespace clay::cli {
namespace {

struct VolumeOptions {
  pipeline::FrameInputOptions input;
  std::string output = "-";
  std::string plot;
  double tolerance = 0.0;  ///< --tolerance; 0: the animation's `preserve volume`, if any.
  bool relative = false;
  double quality = 2.0;
  int threads = 0;
  bool quiet = false;
};

// The band the plot draws: --tolerance, else the tolerance of the animation's `preserve
// volume` (its script with --set), else none. A motion cache or .vdb frames do not say
// whether their animation kept its volume: --tolerance tells.
std::optional<double> plotTolerance(const VolumeOptions& opt) {
  if (opt.tolerance > 0.0) return opt.tolerance;
  if (opt.input.anim.empty() || !opt.input.motion.empty()) return std::nullopt;
  const anim::AnimScript script = anim::loadAnimation(
      opt.input.anim, loadScene(opt.input.input), pipeline::overrideTexts(opt.input.animInputs));
  if (!script.parameters.preserveVolume) return std::nullopt;
  return script.parameters.preserveVolume->tolerance;
}

// The plot's title: the model's file name, and the animation's.
std::string plotTitle(const VolumeOptions& opt, const std::string& model) {
  namespace fs = std::filesystem;
  std::string title =
      "Volume per frame: " + fs::path(model.empty() ? opt.input.input : model).filename().string();
  const std::string& motion = opt.input.motion.empty() ? opt.input.anim : opt.input.motion;
  if (!motion.empty()) title += ", " + fs::path(motion).filename().string();
  return title;
}

// A temporary copy of the CSV for clay-plot when the CSV went to stdout; removed with it.
class TemporaryCsv {
 public:
  explicit TemporaryCsv(const std::string& text) {
    std::string name = (std::filesystem::temp_directory_path() / "clay-volume-XXXXXX.csv").string();
    const int fd = ::mkstemps(name.data(), 4);
    if (fd < 0) throw IoError(fmt::format("cannot write {}: {}", name, std::strerror(errno)));
    path_ = name;
    ::close(fd);
    io::writeFileAtomically(path_, text);
  }
  ~TemporaryCsv() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  TemporaryCsv(const TemporaryCsv&) = delete;
  TemporaryCsv& operator=(const TemporaryCsv&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Runs clay-plot on the CSV written (or a temporary copy of stdout's): its exit status.
int plot(const VolumeOptions& opt, const std::string& csv, const std::string& model,
         std::optional<double> tolerance) {
  std::optional<TemporaryCsv> copy;
  if (opt.output == "-") copy.emplace(csv);
  std::vector<std::string> args{copy ? copy->path() : opt.output, "-o", opt.plot, "--title",
                                plotTitle(opt, model)};
  if (tolerance) {
    args.push_back("--tolerance");
    args.push_back(fmt::format("{}", *tolerance));
  }
  if (opt.relative) args.push_back("--relative");
  if (opt.quiet) args.push_back("-q");
  return runExternalCommand("plot", args, {}, false);
}

int volume(const VolumeOptions& opt) {
  const ThreadLimit threads(opt.threads);
  pipeline::FrameInputOptions in = opt.input;
  in.sampler.grids = {false, false, false, false, true, true};  // field and component
  pipeline::FrameInputs inputs(in);
  const FrameRange range = inputs.frames();
  if (!(opt.tolerance >= 0.0 && opt.tolerance < 1.0)) {
    throw UsageError(
        fmt::format("--tolerance {}: expected a fraction in (0, 1), e.g. 0.01", opt.tolerance));
  }
  std::optional<double> tolerance;
  if (!opt.plot.empty()) {
    const std::string ext = std::filesystem::path(opt.plot).extension().string();
    if (ext != ".png" && ext != ".svg" && ext != ".pdf") {
      throw UsageError(fmt::format("--plot '{}': expected a .png, .svg or .pdf file", opt.plot));
    }
    tolerance = plotTolerance(opt);
    // clay-plot and its matplotlib are there, before minutes of work (it says what is not).
    const int status = runExternalCommand("plot", {"--check"}, {}, false);
    if (status != kExitOk) return status;
  } else if (opt.tolerance > 0.0 || opt.relative) {
    throw UsageError(
        fmt::format("{} goes with --plot", opt.relative ? "--relative" : "--tolerance"));
  }
  // Where the results go is checked before minutes of work, not after.
  io::prepareOutput(opt.output);
  if (!opt.plot.empty()) io::prepareOutput(opt.plot);
  tet::TetOptions to;
  to.minRadiusEdgeRatio = opt.quality;
  Progress progress("frames", range.count(), opt.quiet);
  for (const std::string& w : inputs.warnings()) progress.message("clay volume: warning: " + w);
  std::string csv = "frame,object,voxels,voxel_volume,tet_volume,tets,voxel_change,tet_change\n";
  std::map<std::string, std::pair<double, double>> first;  // object -> (voxel, tet) volume
  std::string model;  // the first frame's model, for the plot's title
  for (int f = range.first; f <= range.last; ++f) {
    const auto t0 = progress.elapsed();
    const pipeline::InputFrame frame = inputs.frame(f);
    const frames::Frame& g = frame.grids;
    if (!g.field || !g.component || !(g.meta.iso > 0.0)) {
      throw IoError(
          fmt::format("{}: frame {} needs the field and component grids and an isovalue (bake "
                      "with --grids field,component or all)",
                      frame.source, frame.fileNumber));
    }
    const auto volumes =
        tet::objectVolumes(*g.field, *g.component, g.meta.components, g.meta.iso, to);
    if (f == range.first) model = g.meta.model;
    std::string line = fmt::format("frame {}:", frame.fileNumber);
    for (const tet::ObjectVolume& v : volumes) {
      auto [it, added] = first.emplace(v.object, std::make_pair(v.voxelVolume, v.tetVolume));
      const double dv = it->second.first > 0 ? v.voxelVolume / it->second.first - 1.0 : 0.0;
      const double dt = it->second.second > 0 ? v.tetVolume / it->second.second - 1.0 : 0.0;
      csv += fmt::format("{},{},{},{:.9g},{:.9g},{},{:.6g},{:.6g}\n", frame.fileNumber, v.object,
                         v.voxels, v.voxelVolume, v.tetVolume, v.tets, dv, dt);
      line += fmt::format(" {} {:.6g} (voxels) {:.6g} (tets), {:+.2f}%", v.object, v.voxelVolume,
                          v.tetVolume, 100.0 * dt);
    }
    progress.step(f - range.first + 1, line + fmt::format(" ({:.2f} s)", progress.elapsed() - t0));
  }
  installInterruptHandlers();
  io::writeFileAtomically(opt.output, csv);
  if (!opt.plot.empty()) return plot(opt, csv, model, tolerance);
  return kExitOk;
}

}  // namespace

void addVolumeCommand(CLI::App& app, CommandRun& run) {
  auto opt = std::make_shared<VolumeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "volume",
      "The volume of each object in each frame, from its voxels inside the isosurface and "
      "from TetGen's tetrahedralisation of its surface, as CSV (and a plot): how far "
      "squash and stretch drift from constant volume (thesis 5.2.2).");
  addFrameInputOptions(cmd, opt->input);
  cmd->add_option("-o,--output", opt->output, "CSV file to write; - for stdout")
      ->capture_default_str();
  cmd->add_option("--plot", opt->plot,
                  "Also plot each object's tet and voxel volumes per frame (world units^3) "
                  "with matplotlib, by the Python tool clay-plot: .png, .svg or .pdf; with the "
                  "+-tolerance band when the animation has `preserve volume`");
  cmd->add_option("--tolerance", opt->tolerance,
                  "The plot's band: first-frame volume x (1 +- FRACTION), FRACTION in (0, 1) "
                  "(default: the --anim script's `preserve volume` tolerance when it is on; "
                  "a motion cache or .vdb frames do not say)");
  cmd->add_flag("--relative", opt->relative,
                "Plot the change from the first frame in % rather than the volume");
  cmd->add_option("--quality", opt->quality, "TetGen radius-edge bound, as in clay tet")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 100.0));
  addThreadsOption(cmd, opt->threads);
  cmd->add_flag("-q,--quiet", opt->quiet, "No progress or per-frame lines");
  cmd->callback([opt, &run] { run = [opt] { return volume(*opt); }; });
}

}  // namespace clay::cli
