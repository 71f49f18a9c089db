// SPDX-License-Identifier: Apache-2.0
// `clay mesh INPUT -o OUT.####.ply`: triangle meshes of frames' isosurfaces (OpenVDB's
// volumeToMesh), as OBJ or binary PLY with normals, colours and component indices.
#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/input_options.h"
#include "cli/interrupt.h"
#include "cli/progress.h"
#include "cli/usd_stage.h"
#include "io/mesh_io.h"
#include "pipeline/frame_inputs.h"
#include "vdb/mesh.h"

namespace clay::cli {
namespace {

struct MeshOptions {
  pipeline::FrameInputOptions input;
  std::string output;
  std::string usd;  ///< --usd STAGE: a stage of the PLY meshes, after them ("" for none).
  double adaptivity = 0.0;
  std::string from = "auto";
  int threads = 0;
  bool quiet = false;
};

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// --usd before any work: a stage of PLY meshes (OBJ has no velocities or components, and
// clay usd reads PLY only), and clay usd found.
void checkMeshUsd(const MeshOptions& opt) {
  if (opt.usd.empty()) return;
  checkUsdStage(opt.usd);
  std::string lower = opt.output;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!endsWith(lower, ".ply")) {
    throw UsageError(fmt::format(
        "--usd {}: a stage is made of PLY meshes (-o NAME.####.ply), not {}: OBJ has no "
        "velocities or components",
        opt.usd, opt.output));
  }
}

int mesh(const MeshOptions& opt) {
  checkMeshUsd(opt);
  const ThreadLimit threads(opt.threads);
  const std::optional<vdb::MeshSource> from = pipeline::parseMeshSource(opt.from);
  pipeline::FrameInputOptions in = opt.input;
  // A model's frames: the grid meshed and the velocities; normals, colours and components
  // come from the analytic field.
  in.sampler.grids = {false, !from || *from == vdb::MeshSource::Surface,
                      true,  false,
                      false, from == vdb::MeshSource::Field};
  in.sampler.grids.density = from == vdb::MeshSource::Density;
  pipeline::FrameInputs inputs(in);
  const FrameRange range = inputs.frames();
  const io::FramePattern pattern = asUsage([&] {
    return io::FramePattern(opt.output, range.count() == 1, {".ply", ".obj"});
  });
  io::prepareOutput(pattern.path(inputs.fileNumberOf(range.first)));  // before any work
  Progress progress("frames", range.count(), opt.quiet);
  for (const std::string& w : inputs.warnings()) progress.message("clay mesh: warning: " + w);
  installInterruptHandlers();
  std::optional<double> fps;  // the frames' rate, the unit of the meshes' velocities
  for (int f = range.first; f <= range.last; ++f) {
    const auto t0 = progress.elapsed();
    const pipeline::InputFrame frame = inputs.frame(f);
    const double rate = frame.grids.meta.fps;
    if (!fps && std::isfinite(rate) && rate > 0) fps = rate;
    const TriangleMesh m = pipeline::frameMesh(frame, opt.adaptivity, from, /*attributes=*/true);
    const std::string path = pattern.path(frame.fileNumber);
    createParentDirectories(path);
    io::writeMesh(path, m);
    const vdb::MeshStats s = vdb::meshStats(m);
    progress.step(
        f - range.first + 1,
        fmt::format(
            "frame {}: {}: {} vertices, {} triangles, {} piece{}, {}, Euler "
            "characteristic {}, area {:.6g}, volume {:.6g} ({:.2f} s)",
            frame.fileNumber, path, s.vertices, s.triangles, s.components,
            s.components == 1 ? "" : "s",
            s.closed && s.consistentlyOriented ? "closed and oriented" : "NOT closed/oriented",
            s.eulerCharacteristic, s.area, s.enclosedVolume, progress.elapsed() - t0));
  }
  progress.message(fmt::format("meshed {} frame{} in {:.2f} s", range.count(),
                               range.count() == 1 ? "" : "s", progress.elapsed()));
  if (!opt.usd.empty()) writeUsdMeshStage(opt.usd, opt.output, fps);
  return kExitOk;
}

}  // namespace

void addMeshCommand(CLI::App& app, CommandRun& run) {
  auto opt = std::make_shared<MeshOptions>();
  CLI::App* cmd = app.add_subcommand(
      "mesh",
      "Extract the surface of each frame as a closed triangle mesh (OpenVDB volumeToMesh) "
      "and write it as OBJ or binary PLY (colours sRGB-encoded as Blender and MeshLab read "
      "them; PLY also per-vertex velocity vx vy vz in world units per second). From a model "
      "the normals are the ABC field's analytic gradient and the colours component colours "
      "weighted over the blending components; from .vdb frames they come from the grids. "
      "Statistics per frame go to stderr.");
  addFrameInputOptions(cmd, opt->input);
  cmd->add_option("-o,--output", opt->output,
                  "Output file or pattern: out.####.ply or out.####.obj (#### as in bake)")
      ->required();
  cmd->add_option("--adaptivity", opt->adaptivity,
                  "0 gives uniform triangles; up to 1 merges flat regions into fewer, larger "
                  "ones")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--from", opt->from,
                  "Grid to mesh: surface (the union's level set at 0), density (the union's fog "
                  "at 0.5), field (the raw ABC field at its isovalue: contact surfaces become "
                  "internal walls), or auto (the first of surface, density, field the frame "
                  "has)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "surface", "density", "field"}));
  addMeshUsdOption(cmd, opt->usd);
  addThreadsOption(cmd, opt->threads);
  cmd->add_flag("-q,--quiet", opt->quiet, "No progress or per-frame lines");
  cmd->callback([opt, &run] { run = [opt] { return mesh(*opt); }; });
}

}  // namespace clay::cli
