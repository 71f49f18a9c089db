// SPDX-License-Identifier: Apache-2.0
// Clay's sampler against the tool a Houdini or OpenVDB user would pick instead, side by side
// in one run (docs/benchmarks/peer.md): OpenVDB's tools::ParticlesToLevelSet rasterizing
// every primitive as the sphere of its iso radius (segments as spheres spaced a quarter of
// their radius apart along them), then the level set written with Blosc, against `clay bake
// --grids surface` and the default grids on the same frame (sampled and written with Blosc).
// They compute different things: OpenVDB a distance to a union of spheres, Clay the ABC field
// with precise contact surfaces; both write a narrow band of three voxels. Also printed:
// Clay's evaluated contributions with and without band-limited sampling, and voxels
// evaluated against voxels written.
//
//   clay_peer_bench [--quick] [--repeat N]    (frame 6 of the Dancer's jump with hair)
#include <openvdb/openvdb.h>
#include <openvdb/tools/ParticlesToLevelSet.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "anim/anim_parser.h"
#include "anim/animation.h"
#include "core/scene_builder.h"
#include "frames/frame_writer.h"
#include "vdb/frame_sampler.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using clay::Scene;
using clay::vdb::FrameSampler;
using clay::vdb::GridSet;
using clay::vdb::SampleStats;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The spheres OpenVDB rasterizes: ParticlesToLevelSet's particle list interface.
struct Spheres {
  using PosType = openvdb::Vec3R;
  std::vector<openvdb::Vec4R> s;  // x, y, z, radius
  size_t size() const { return s.size(); }
  void getPos(size_t n, openvdb::Vec3R& p) const { p = openvdb::Vec3R(s[n][0], s[n][1], s[n][2]); }
  void getPosRad(size_t n, openvdb::Vec3R& p, openvdb::Real& r) const {
    getPos(n, p);
    r = s[n][3];
  }
};

Spheres spheresOf(const Scene& scene) {
  Spheres out;
  for (const clay::Primitive& p : scene.primitives) {
    const auto r = p.potential.isoRadius(scene.iso);
    if (!r || !(*r > 0)) continue;
    const clay::Vec3 d = p.end - p.center;
    const int n = p.generator == clay::GeneratorKind::Segment
                      ? 1 + static_cast<int>(std::ceil(d.norm() / (0.25 * *r)))
                      : 1;
    for (int k = 0; k < n; ++k) {
      const clay::Vec3 c = n == 1 ? p.center : clay::Vec3(p.center + d * (double(k) / (n - 1)));
      out.s.emplace_back(c.x(), c.y(), c.z(), *r);
    }
  }
  return out;
}

struct Run {
  double seconds = 1e300;
  std::uint64_t active = 0, evaluations = 0, evaluatedLeaves = 0;
};

Run clayRun(const Scene& scene, double voxel, GridSet grids, bool bandLimit, const fs::path& file,
            int repeat) {
  Run best;
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = Clock::now();
    clay::vdb::SamplerOptions o(voxel);
    o.grids = grids;
    o.bandLimit = bandLimit;
    FrameSampler sampler(o);
    const SampleStats st = sampler.sampleFull(scene);
    clay::frames::writeFrame(file.string(), sampler.frame(), {});
    const double s = since(t0);
    if (s < best.seconds) best = {s, st.activeVoxels, st.evaluations, st.evaluatedLeaves};
  }
  return best;
}

Run openvdbPeer(const Spheres& spheres, double voxel, const fs::path& file, int repeat) {
  Run best;
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = Clock::now();
    auto grid = openvdb::createLevelSet<openvdb::FloatGrid>(voxel, 3.0);
    openvdb::tools::ParticlesToLevelSet<openvdb::FloatGrid> raster(*grid);
    raster.setRmin(0.0);
    raster.rasterizeSpheres(spheres);
    raster.finalize(true);
    grid->setName("surface");
    openvdb::io::File out(file.string());
    out.write({grid});
    out.close();
    const double s = since(t0);
    if (s < best.seconds) best = {s, grid->activeVoxelCount(), 0, 0};
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int repeat = 3;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) repeat = std::atoi(argv[++i]);
  }
  if (quick) repeat = 1;
  openvdb::initialize();
  const std::string src = CLAY_SOURCE_DIR;
  const Scene model = clay::loadScene(src + "/examples/dancer.model");
  clay::anim::AnimationSource anim(
      model, clay::anim::loadAnimation(src + "/examples/dancer-jump-hair.anim", model, {}));
  const Scene scene = anim.sceneAt(6);
  const Spheres spheres = spheresOf(scene);
  const fs::path dir = fs::temp_directory_path() / ("clay-peer-bench-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::printf(
      "Dancer's jump with hair, frame 6: %zu primitives, %zu spheres for OpenVDB; best of %d\n\n",
      scene.primitives.size(), spheres.size(), repeat);
  std::printf(
      "| voxel | OpenVDB ParticlesToLevelSet s | Clay --grids surface s | ratio | Clay "
      "default grids s | ratio | active voxels (OpenVDB / Clay) | contributions "
      "(band-limited / every leaf) | evaluated / written |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---|---|---:|\n");
  GridSet surface{false, true, false, false, false, false};
  GridSet defaults;  // `clay bake`'s: every grid but the raw field
  defaults.field = false;
  for (const double voxel : quick ? std::vector<double>{0.3} : std::vector<double>{0.1, 0.05}) {
    const Run peer = openvdbPeer(spheres, voxel, dir / "peer.vdb", repeat);
    const Run own = clayRun(scene, voxel, surface, true, dir / "surface.vdb", repeat);
    const Run all = clayRun(scene, voxel, defaults, true, dir / "all.vdb", repeat);
    const Run every = clayRun(scene, voxel, surface, false, dir / "every.vdb", 1);
    std::printf(
        "| %g | %.3f | %.3f | %.2fx | %.3f | %.2fx | %llu / %llu | %llu / %llu (%.2fx) | "
        "%.2f |\n",
        voxel, peer.seconds, own.seconds, own.seconds / peer.seconds, all.seconds,
        all.seconds / peer.seconds, static_cast<unsigned long long>(peer.active),
        static_cast<unsigned long long>(own.active),
        static_cast<unsigned long long>(own.evaluations),
        static_cast<unsigned long long>(every.evaluations),
        double(every.evaluations) / double(own.evaluations),
        double(own.evaluations) / double(own.active));
  }
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  std::printf("\npeak resident memory %.0f MB\n", double(u.ru_maxrss) / 1e3);
  fs::remove_all(dir);
  return 0;
}
