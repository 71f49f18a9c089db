// SPDX-License-Identifier: Apache-2.0
// `clay tet INPUT -o OUT.####.vtu`: tetrahedral meshes of frames (TetGen over the closed
// isosurface mesh), as VTK .vtu and optionally TetGen's .node/.ele, with volume and quality.
#include <fmt/format.h>
#include <openvdb/tools/Interpolation.h>

#include <filesystem>
#include <memory>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/input_options.h"
#include "cli/interrupt.h"
#include "cli/progress.h"
#include "core/field.h"
#include "io/mesh_io.h"
#include "pipeline/frame_inputs.h"
#include "tet/object_volumes.h"
#include "tet/tet_mesh.h"
#include "vdb/mesh.h"
#include "viewer/viewer_api.h"

namespace clay::cli {
namespace {

struct TetCommandOptions {
  pipeline::FrameInputOptions input;
  std::string output;
  bool tetgenFiles = false;
  double quality = 2.0;
  double maxVolume = 0.0;
  double adaptivity = 0.0;
  std::string from = "auto";
  int threads = 0;
  bool quiet = false;
};

// Each tet's winning component at its centroid (from the analytic field for a model frame,
// the nearest voxel of `component` for a .vdb one) and that component's object, as labelled
// cell arrays; none when the frame cannot tell.
void addComponentLabels(const tet::TetMesh& tets, const pipeline::InputFrame& frame,
                        const SceneField* field, viewer::TetArrays& arrays) {
  const frames::Frame& g = frame.grids;
  if (!field && !g.component) return;
  std::vector<std::string> objectNames;
  const std::vector<int> objects = tet::componentObjects(g.meta.components, &objectNames);
  viewer::TetArrays::Labels component{"component", std::vector<std::int32_t>(tets.tets.size(), -1),
                                      g.meta.components};
  viewer::TetArrays::Labels object{"object", std::vector<std::int32_t>(tets.tets.size(), -1),
                                   objectNames};
  for (size_t t = 0; t < tets.tets.size(); ++t) {
    Vec3 c = Vec3::Zero();
    for (std::uint32_t v : tets.tets[t]) c += 0.25 * tets.points[v];
    int w = -1;
    if (field) {
      w = field->sample(c).component;
    } else {
      w = g.component->getConstAccessor().getValue(
          openvdb::Coord::round(g.component->worldToIndex(openvdb::Vec3d(c.x(), c.y(), c.z()))));
    }
    if (w < 0 || static_cast<size_t>(w) >= objects.size()) continue;  // no name to give it
    component.values[t] = w;
    object.values[t] = objects[static_cast<size_t>(w)];
  }
  arrays.cellLabels.push_back(std::move(component));
  arrays.cellLabels.push_back(std::move(object));
}

// What the frame knows at the mesh points: the ABC field's gradient (a model frame) and the
// velocity (a frame with `vel`, trilinear between voxel centres).
void addPointVectors(const tet::TetMesh& tets, const pipeline::InputFrame& frame,
                     const SceneField* field, viewer::TetArrays& arrays) {
  if (field) {
    std::vector<Vec3> gradient(tets.points.size());
    for (size_t i = 0; i < tets.points.size(); ++i)
      gradient[i] = field->sample(tets.points[i]).gradient;
    arrays.pointVectors.emplace_back("gradient", std::move(gradient));
  }
  if (const auto& vel = frame.grids.velocity) {
    const openvdb::tools::GridSampler<openvdb::Vec3SGrid, openvdb::tools::BoxSampler> sampler(*vel);
    std::vector<Vec3> velocity(tets.points.size());
    for (size_t i = 0; i < tets.points.size(); ++i) {
      const Vec3& p = tets.points[i];
      const openvdb::Vec3s v = sampler.wsSample(openvdb::Vec3d(p.x(), p.y(), p.z()));
      velocity[i] = Vec3(v.x(), v.y(), v.z());
    }
    arrays.pointVectors.emplace_back("velocity", std::move(velocity));
  }
}

viewer::TetArrays frameArrays(const tet::TetMesh& tets, const pipeline::InputFrame& frame) {
  std::unique_ptr<SceneField> field;
  if (frame.scene) field = std::make_unique<SceneField>(*frame.scene);
  viewer::TetArrays arrays;
  addComponentLabels(tets, frame, field.get(), arrays);
  addPointVectors(tets, frame, field.get(), arrays);
  return arrays;
}

int tet(const TetCommandOptions& opt) {
  const bool plyInput = opt.input.input.size() > 4 &&
                        opt.input.input.compare(opt.input.input.size() - 4, 4, ".ply") == 0;
  const ThreadLimit threads(opt.threads);
  const std::optional<vdb::MeshSource> from = pipeline::parseMeshSource(opt.from);
  std::unique_ptr<pipeline::FrameInputs> inputs;
  FrameRange range{1, 1};
  if (!plyInput) {
    pipeline::FrameInputOptions in = opt.input;
    // The grid meshed only: the raw field (which costs band-limiting) only when it is.
    in.sampler.grids = {false, !from || *from == vdb::MeshSource::Surface,
                        false, false,
                        false, from == vdb::MeshSource::Field};
    in.sampler.grids.density = from == vdb::MeshSource::Density;
    // An animated model's velocity at the mesh points (point data "velocity").
    in.sampler.grids.velocity = !in.anim.empty() || !in.motion.empty();
    inputs = std::make_unique<pipeline::FrameInputs>(in);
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
  io::prepareOutput(pattern.path(inputs ? inputs->fileNumberOf(range.first) : range.first));
  installInterruptHandlers();
  for (int f = range.first; f <= range.last; ++f) {
    const auto t0 = progress.elapsed();
    std::optional<pipeline::InputFrame> frame;
    if (inputs) frame = inputs->frame(f);
    const int number = frame ? frame->fileNumber : f;
    const TriangleMesh surface = plyInput
                                     ? io::readPly(opt.input.input)
                                     : pipeline::frameMesh(*frame, opt.adaptivity, from, false);
    const tet::TetMesh tets = tet::tetrahedralize(surface, to);
    const tet::TetStats s = tet::tetStats(tets);
    const std::string path = pattern.path(number);
    createParentDirectories(path);
    viewer::viewerApi().writeVtu(path, tets,
                                 frame ? frameArrays(tets, *frame) : viewer::TetArrays{});
    if (opt.tetgenFiles) tet::writeTetGenFiles(path.substr(0, path.size() - 4), tets);
    const vdb::MeshStats ms = vdb::meshStats(surface);
    progress.step(
        f - range.first + 1,
        fmt::format("frame {}: {}: {} tets, {} points; volume {:.6g} (surface mesh {:.6g}); "
                    "dihedral angles {:.1f}-{:.1f} deg, radius-edge ratio max {:.2f} mean "
                    "{:.2f} ({:.2f} s)",
                    number, path, s.tets, s.points, s.volume, ms.enclosedVolume, s.minDihedralDeg,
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
      ".node/.ele. Each .vtu of a frame has Int32 cell arrays component and object (the "
      "winner at each tet's centroid; names in the field data's component_names and "
      "object_names) and point vectors: the field's gradient (model inputs) and the "
      "velocity (animated models, frames with vel). Reports the tet count, the volume and "
      "quality figures on stderr.");
  addFrameInputOptions(cmd, opt->input);
  cmd->add_option("-o,--output", opt->output, "Output file or pattern: out.####.vtu")->required();
  cmd->add_option("--from", opt->from,
                  "Grid whose surface is tetrahedralised, as in clay mesh: surface, density, "
                  "field (its contact walls make slivers) or auto (the first the frame has)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "surface", "density", "field"}));
  addThreadsOption(cmd, opt->threads);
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
