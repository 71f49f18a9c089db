// SPDX-License-Identifier: Apache-2.0
// Meshing and rendering benchmark (issue 5): OpenVDB meshing throughput against OpenVDB's
// own `vdb_tool -ls2mesh` on the same grid, and rays per second of the mesh method on the
// Dancer and a 200-primitive blob, with POV-Ray rendering the same blob (`blob { threshold
// T sphere { ... } }`, the same potential) at the same resolution, one sample per pixel,
// timed in the same run.
//
//   build/bench/clay_render_bench [--quick] [--width W --height H]
//
// A plain program timed with std::chrono; docs/benchmarks/render.md records the figures.
#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "core/scene_builder.h"
#include "frames/frame_writer.h"
#include "io/mesh_io.h"
#include "render/camera.h"
#include "render/embree_mesh.h"
#include "render/exact_render.h"
#include "render/render.h"
#include "vdb/frame_sampler.h"
#include "vdb/mesh.h"

namespace {

using clay::Scene;
using clay::Vec3;

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// 200 POV primitives in a cluster, every one blendable with every other (one component),
// from a fixed seed: an undeformed blob POV-Ray can render too.
Scene blob200() {
  std::string text = "iso 0.5\nobject Blob\n  component blob\n";
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-6.0, 6.0);
  for (int i = 0; i < 200; ++i) {
    text += fmt::format("    point ({:.3f},{:.3f},{:.3f}) POV 1.6 1\n", u(rng), u(rng), u(rng));
  }
  text += "end\n";
  const std::string path = (std::filesystem::temp_directory_path() / "clay-blob200.model").string();
  std::ofstream(path) << text;
  return clay::loadScene(path);
}

void writePov(const Scene& s, const clay::render::Camera& c, const std::string& path) {
  std::ofstream f(path);
  // POV-Ray is left-handed: mirror z so the picture is the same.
  auto v = [](const Vec3& p) { return fmt::format("<{},{},{}>", p.x(), p.y(), -p.z()); };
  f << fmt::format(
      "camera {{ perspective location {} look_at {} up y right x*{}/{} angle {} }}\n", v(c.eye),
      v(c.target), c.width, c.height,
      2.0 * std::atan(std::tan(clay::radians(c.fovDeg) / 2) * c.width / c.height) * 180.0 / M_PI);
  // Shadowless: the Clay figures are primary rays only.
  f << "light_source { <-30, 30, -30> color rgb 1 shadowless }\nbackground { color rgb 0 }\n";
  f << fmt::format("blob {{ threshold {}\n", s.iso);
  for (const auto& p : s.primitives) {
    f << fmt::format("  sphere {{ {}, {}, {} }}\n", v(p.center), p.radius(), p.strength());
  }
  f << "  pigment { color rgb 0.8 } }\n";
}

// POV-Ray's own "Trace Time: ... (S seconds)" from its statistics, or -1.
double povTraceSeconds(const std::string& log) {
  std::ifstream f(log);
  std::string line;
  while (std::getline(f, line)) {
    const auto at = line.find("Trace Time:");
    const auto open = line.rfind('(');
    if (at != std::string::npos && open != std::string::npos) {
      return std::atof(line.c_str() + open + 1);
    }
  }
  return -1;
}

struct Row {
  std::string name;
  size_t triangles = 0;
  double meshSeconds = 0, activeVoxels = 0, raysPerSecond = 0, traceSeconds = 0;
  double exactRaysPerSecond = 0, exactSeconds = 0;
  double bareRaysPerSecond = 0;  // Embree alone: primary rays, no shading
};

Row measure(const std::string& name, const Scene& scene, double voxel, int w, int h) {
  Row r;
  r.name = name;
  clay::vdb::SamplerOptions so;
  so.voxelSize = voxel;
  clay::vdb::FrameSampler sampler(so);
  sampler.sampleFull(scene);
  const auto& g = sampler.frame();
  r.activeVoxels = static_cast<double>(g.field->activeVoxelCount());
  const auto t0 = std::chrono::steady_clock::now();
  const clay::TriangleMesh mesh = clay::vdb::meshFromDensity(*g.field, scene.iso, 0.0);
  r.meshSeconds = since(t0);
  r.triangles = mesh.triangles.size();
  clay::Aabb bounds;
  for (const Vec3& p : mesh.points) bounds.extend(p);
  clay::render::RenderOptions ro;
  ro.camera = clay::render::framing(bounds, w, h, 40.0);
  ro.shadows = false;  // primary rays only, comparable with POV-Ray's and Embree's rates
  clay::render::RenderStats st;
  clay::render::renderMesh(mesh, ro, &st);
  r.raysPerSecond = st.raysPerSecond();
  r.traceSeconds = st.traceSeconds;
  {
    // Embree's own rate on the same rays: intersect only, rows in parallel.
    const clay::render::EmbreeMesh embree(mesh);
    const auto& cam = ro.camera;
    const auto t2 = std::chrono::steady_clock::now();
    const long hits = tbb::parallel_reduce(
        tbb::blocked_range<int>(0, cam.height), 0L,
        [&](const tbb::blocked_range<int>& rows, long n) {
          for (int y = rows.begin(); y != rows.end(); ++y)
            for (int x = 0; x < cam.width; ++x)
              n += embree.intersect(cam.primaryRay(x + 0.5, y + 0.5)).hit() ? 1 : 0;
          return n;
        },
        [](long a, long b) { return a + b; });
    r.bareRaysPerSecond = double(cam.width) * cam.height / since(t2);
    (void)hits;
  }
  // The exact method: best of three (the machine is a shared VM), surface build included.
  r.exactSeconds = 1e30;
  for (int run = 0; run < 3; ++run) {
    clay::render::RenderStats ex;
    const auto t1 = std::chrono::steady_clock::now();
    clay::render::renderExact(scene, ro, &ex);
    const double seconds = since(t1);
    if (seconds < r.exactSeconds) {
      r.exactSeconds = seconds;
      r.exactRaysPerSecond = ex.raysPerSecond();
    }
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int w = 640, h = 480;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick"))
      quick = true;
    else if (!std::strcmp(argv[i], "--width") && i + 1 < argc)
      w = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--height") && i + 1 < argc)
      h = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr, "usage: clay_render_bench [--quick] [--width W --height H]\n");
      return 2;
    }
  }
  if (quick) w = 64, h = 48;
  try {
    const int cores = tbb::info::default_concurrency();
    const Scene dancer = clay::loadScene(std::string(CLAY_SOURCE_DIR) + "/examples/dancer.model");
    const Scene blob = blob200();
    fmt::print("{} threads; images {}x{}, 1 sample per pixel, primary rays only\n", cores, w, h);
    fmt::print("{:<24} {:>10} {:>8} {:>10} {:>13} {:>14} {:>13} {:>9}\n", "scene", "triangles",
               "mesh s", "Mvoxels/s", "mesh Mrays/s", "Embree Mrays/s", "exact Mrays/s", "exact s");
    const Row rows[] = {measure("Dancer (voxel 0.1)", dancer, quick ? 0.4 : 0.1, w, h),
                        measure("200-primitive blob", blob, quick ? 0.4 : 0.08, w, h)};
    const double blobExactSeconds = rows[1].exactSeconds;
    for (const Row& r : rows) {
      fmt::print("{:<24} {:>10} {:>8.3f} {:>10.2f} {:>13.2f} {:>14.2f} {:>13.3f} {:>9.3f}\n",
                 r.name, r.triangles, r.meshSeconds, r.activeVoxels / r.meshSeconds / 1e6,
                 r.raysPerSecond / 1e6, r.bareRaysPerSecond / 1e6, r.exactRaysPerSecond / 1e6,
                 r.exactSeconds);
    }
    if (quick) return 0;
    // The exact method's rates as docs/benchmarks/render.md records them (2026-12-24, after
    // the tile candidates, a quiet machine; the low end of each range): a run far below on
    // a quiet machine says it slowed down.
    const double recorded[] = {6.77, 5.95};
    fmt::print(
        "exact Mrays/s against the recorded {:.2f} (Dancer) and {:.2f} (blob): {:.2f}x, "
        "{:.2f}x\n",
        recorded[0], recorded[1], rows[0].exactRaysPerSecond / 1e6 / recorded[0],
        rows[1].exactRaysPerSecond / 1e6 / recorded[1]);
    // OpenVDB's own mesher on the same level set, through its command-line tool.
    const auto dir = std::filesystem::temp_directory_path();
    {
      clay::vdb::SamplerOptions so;
      so.voxelSize = 0.1;
      clay::vdb::FrameSampler sampler(so);
      sampler.sampleFull(dancer);
      auto surface = sampler.frame().surface->copy();  // the frame's own level set
      surface->setName("surface");
      openvdb::io::File((dir / "clay-bench-surface.vdb").string()).write({surface});
      auto t0 = std::chrono::steady_clock::now();
      const clay::TriangleMesh m = clay::vdb::meshFromLevelSet(*surface, 0.0);
      clay::io::writeObj((dir / "clay-bench-clay.obj").string(), m);
      const double ours = since(t0);
      const std::string cmd = fmt::format("vdb_tool -read {} -ls2mesh -write {} > /dev/null 2>&1",
                                          (dir / "clay-bench-surface.vdb").string(),
                                          (dir / "clay-bench-tool.obj").string());
      t0 = std::chrono::steady_clock::now();
      const int rc = std::system(cmd.c_str());
      const double tool = since(t0);
      fmt::print(
          "Dancer level set ({:.2f} M active voxels): clay meshFromLevelSet + OBJ {:.3f} s, "
          "vdb_tool -read -ls2mesh -write {:.3f} s{} (ratio {:.2f})\n",
          static_cast<double>(surface->activeVoxelCount()) / 1e6, ours, tool,
          rc ? " (vdb_tool failed)" : "", tool / ours);
    }
    // POV-Ray on the same blob, same camera and size, one sample per pixel.
    {
      clay::vdb::SamplerOptions so;
      so.voxelSize = 0.08;
      clay::vdb::FrameSampler sampler(so);
      sampler.sampleFull(blob);
      const auto mesh = clay::vdb::meshFromDensity(*sampler.frame().field, blob.iso, 0.0);
      clay::Aabb bounds;
      for (const Vec3& p : mesh.points) bounds.extend(p);
      const auto cam = clay::render::framing(bounds, w, h, 40.0);
      writePov(blob, cam, (dir / "clay-bench-blob.pov").string());
      const std::string log = (dir / "clay-bench-povray.log").string();
      const std::string cmd =
          fmt::format("povray +I{} +O{} +W{} +H{} -D -A +Q9 Work_Threads={} > {} 2>&1",
                      (dir / "clay-bench-blob.pov").string(),
                      (dir / "clay-bench-blob.png").string(), w, h, cores, log);
      double wall = 1e30, trace = 1e30;
      int rc = 0;
      for (int run = 0; run < 3; ++run) {
        const auto t0 = std::chrono::steady_clock::now();
        rc |= std::system(cmd.c_str());
        wall = std::min(wall, since(t0));
        trace = std::min(trace, povTraceSeconds(log));
      }
      fmt::print(
          "POV-Ray 3.7 blob, same camera, {}x{}, {} threads, best of 3: {:.3f} s wall ({:.3f} "
          "Mrays/s, start-up and parsing included), {:.3f} s tracing by its own statistics "
          "({:.3f} Mrays/s){}\n",
          w, h, cores, wall, w * h / wall / 1e6, trace, w * h / trace / 1e6,
          rc ? " (povray failed)" : "");
      fmt::print(
          "exact method against POV-Ray on the blob: {:.1f}x its wall time, {:.1f}x its "
          "trace time\n",
          wall / blobExactSeconds, trace / blobExactSeconds);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "clay_render_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
