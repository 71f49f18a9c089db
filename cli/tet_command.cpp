// `clay tet INPUT -o OUT.####.vtu`: tetrahedral meshes of frames (TetGen over the closed
// isosurface mesh), as VTK .vtu and optionally TetGen's .node/.ele, with volume and quality.
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/frame_inputs.h"
#include "cli/interrupt.h"
#include "cli/progress.h"
#include "vdb/mesh.h"
#include "io/mesh_io.h"
#include "tet/tet_mesh.h"
#include "viewer/vtu_writer.h"

namespace clay::cli {
namespace {

struct TetCommandOptions {
  FrameInputOptions input;
  std::string output;
  bool tetgenFiles = false;
  double quality = 2.0;
  double maxVolume = 0.0;
  double adaptivity = 0.0;
  bool quiet = false;
};

// The closed surface of a frame: a .ply mesh as given, else the frame's isosurface.
TriangleMesh surfaceOf(FrameInputs* inputs, const std::string& plyPath, int frame,
                       double adaptivity) {
  if (!plyPath.empty()) return io::readPly(plyPath);
  return frameMesh(inputs->frame(frame), adaptivity, MeshSource::Auto, /*attributes=*/false);
}

int tet(const TetCommandOptions& opt) {
  const bool plyInput = opt.input.input.size() > 4 &&
                        opt.input.input.compare(opt.input.input.size() - 4, 4, ".ply") == 0;
  std::unique_ptr<FrameInputs> inputs;
  FrameRange range{1, 1};
  if (!plyInput) {
    inputs = std::make_unique<FrameInputs>(opt.input);
    range = inputs->frames();
  }
  const io::FramePattern pattern =
      asUsage([&] { return io::FramePattern(opt.output, range.count() == 1, {".vtu"}); });
  tet::TetOptions to;
  to.minRadiusEdgeRatio = opt.quality;
  to.maxVolume = opt.maxVolume;
  Progress progress("frames", range.count(), opt.quiet);
  if (inputs) {
    for (const std::string& w : inputs->warnings()) progress.message("clay tet: warning: " + w);
  }
  installInterruptHandlers();
  for (int f = range.first; f <= range.last; ++f) {
    const auto t0 = progress.elapsed();
    const TriangleMesh surface =
        surfaceOf(inputs.get(), plyInput ? opt.input.input : "", f, opt.adaptivity);
    const tet::TetMesh tets = tet::tetrahedralize(surface, to);
    const tet::TetStats s = tet::tetStats(tets);
    const std::string path = pattern.path(f);
    createParentDirectories(path);
    viewer::writeVtu(path, tets);
    if (opt.tetgenFiles) tet::writeTetGenFiles(path.substr(0, path.size() - 4), tets);
    const vdb::MeshStats ms = vdb::meshStats(surface);
    progress.step(
        f - range.first + 1,
        fmt::format("frame {}: {}: {} tets, {} points; volume {:.6g} (surface mesh {:.6g}); "
                    "dihedral angles {:.1f}-{:.1f} deg, radius-edge ratio max {:.2f} mean "
                    "{:.2f} ({:.2f} s)",
                    f, path, s.tets, s.points, s.volume, ms.enclosedVolume, s.minDihedralDeg,
                    s.maxDihedralDeg, s.maxRadiusEdgeRatio, s.meanRadiusEdgeRatio,
                    progress.elapsed() - t0));
  }
  progress.message(fmt::format("tetrahedralised {} frame{} in {:.2f} s", range.count(),
                               range.count() == 1 ? "" : "s", progress.elapsed()));
  return kExitOk;
}

}  // namespace

void addTetCommand(CLI::App& app, CommandRun& run) {
  auto opt = std::make_shared<TetCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "tet",
      "Tetrahedralise each frame's closed isosurface mesh with TetGen (or a closed .ply mesh "
      "given as INPUT) and write VTK .vtu files (ParaView, VTK) and optionally TetGen's "
      ".node/.ele. Reports the tet count, the volume and quality figures on stderr.");
  addFrameInputOptions(cmd, opt->input);
  cmd->add_option("-o,--output", opt->output, "Output file or pattern: out.####.vtu")->required();
  cmd->add_flag("--tetgen-files", opt->tetgenFiles,
                "Also write TetGen's .node and .ele beside each .vtu");
  cmd->add_option("--quality", opt->quality,
                  "Largest radius-edge ratio TetGen may leave (its -q; smaller is better "
                  "shaped but more tets)")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 100.0));
  cmd->add_option("--max-volume", opt->maxVolume,
                  "Largest tet volume in world units cubed (TetGen's -a; 0: no limit)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--adaptivity", opt->adaptivity, "Surface mesh adaptivity, as in clay mesh")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("-q,--quiet", opt->quiet, "No progress or per-frame lines");
  cmd->callback([opt, &run] { run = [opt] { return tet(*opt); }; });
}

}  // namespace clay::cli
