// SPDX-License-Identifier: Apache-2.0
// `clay volume INPUT -o volumes.csv [--plot volumes.png]`: each object's volume per frame,
// from its voxels and from its tetrahedralised surface, to show how far squash and stretch
// drift from constant volume (thesis 5.2.2).
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

#include "cli/cli_support.h"
#include "io/parent_directories.h"
#include "cli/input_options.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "pipeline/frame_inputs.h"
#include "cli/interrupt.h"
#include "cli/progress.h"
#include "io/atomic_file.h"
#include "tet/object_volumes.h"
#include "render/volume_plot.h"

namespace clay::cli {
namespace {

struct VolumeOptions {
  pipeline::FrameInputOptions input;
  std::string output = "-";
  std::string plot;
  double quality = 2.0;
  int threads = 0;
  bool quiet = false;
};

int volume(const VolumeOptions& opt) {
  const ThreadLimit threads(opt.threads);
  pipeline::FrameInputOptions in = opt.input;
  in.sampler.grids = {false, false, false, false, true, true};  // field and component
  pipeline::FrameInputs inputs(in);
  const FrameRange range = inputs.frames();
  if (!opt.plot.empty()) {
    const std::string ext = std::filesystem::path(opt.plot).extension().string();
    if (ext != ".png" && ext != ".jpg" && ext != ".exr") {
      throw UsageError(fmt::format("--plot '{}': expected a .png, .jpg or .exr file", opt.plot));
    }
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
  std::vector<render::PlotSeries> series;
  std::vector<int> frames;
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
    frames.push_back(frame.fileNumber);
    std::string line = fmt::format("frame {}:", frame.fileNumber);
    for (const tet::ObjectVolume& v : volumes) {
      auto [it, added] = first.emplace(v.object, std::make_pair(v.voxelVolume, v.tetVolume));
      const double dv = it->second.first > 0 ? v.voxelVolume / it->second.first - 1.0 : 0.0;
      const double dt = it->second.second > 0 ? v.tetVolume / it->second.second - 1.0 : 0.0;
      csv += fmt::format("{},{},{},{:.9g},{:.9g},{},{:.6g},{:.6g}\n", frame.fileNumber, v.object, v.voxels,
                         v.voxelVolume, v.tetVolume, v.tets, dv, dt);
      line += fmt::format(" {} {:.6g} (voxels) {:.6g} (tets), {:+.2f}%", v.object, v.voxelVolume,
                          v.tetVolume, 100.0 * dt);
      auto s = std::find_if(series.begin(), series.end(),
                            [&](const render::PlotSeries& p) { return p.name == v.object; });
      if (s == series.end()) {
        series.push_back({v.object, {}});
        s = series.end() - 1;
      }
      s->values.resize(frames.size() - 1, 0.0);
      s->values.push_back(v.tetVolume);
    }
    progress.step(f - range.first + 1, line + fmt::format(" ({:.2f} s)", progress.elapsed() - t0));
  }
  installInterruptHandlers();
  io::writeFileAtomically(opt.output, csv);
  if (!opt.plot.empty()) {
    render::writeVolumePlot(opt.plot, frames, series);
    std::string legend;
    for (size_t i = 0; i < series.size(); ++i) {
      legend += fmt::format("{}{} {}", i ? ", " : "", render::plotColourName(i), series[i].name);
    }
    progress.message(fmt::format("plot {}: tet volume per frame; {}", opt.plot, legend));
  }
  return kExitOk;
}

}  // namespace

void addVolumeCommand(CLI::App& app, CommandRun& run) {
  auto opt = std::make_shared<VolumeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "volume",
      "The volume of each object in each frame, from its voxels inside the isosurface and "
      "from TetGen's tetrahedralisation of its surface, as CSV (and a PNG plot): how far "
      "squash and stretch drift from constant volume (thesis 5.2.2).");
  addFrameInputOptions(cmd, opt->input);
  cmd->add_option("-o,--output", opt->output, "CSV file to write; - for stdout")
      ->capture_default_str();
  cmd->add_option("--plot", opt->plot, "Also plot the tet volumes per frame (.png, .jpg, .exr)");
  cmd->add_option("--quality", opt->quality, "TetGen radius-edge bound, as in clay tet")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 100.0));
  addThreadsOption(cmd, opt->threads);
  cmd->add_flag("-q,--quiet", opt->quiet, "No progress or per-frame lines");
  cmd->callback([opt, &run] { run = [opt] { return volume(*opt); }; });
}

}  // namespace clay::cli
