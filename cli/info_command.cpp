// SPDX-License-Identifier: Apache-2.0
// `clay info FILE`: what a modelling script defines, as text or JSON.
#include <fmt/format.h>

#include <iostream>
#include <map>
#include <memory>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "pipeline/scene_json.h"
#include "core/scene_builder.h"
#include "frames/vdb_info.h"

namespace clay::cli {
namespace {

struct InfoOptions {
  std::string file;
  bool json = false;
};

std::string vec(const Vec3& v) {
  return fmt::format("({:g}, {:g}, {:g})", v.x(), v.y(), v.z());
}

std::string potentialSummary(const Scene& scene, const SceneComponent& c) {
  std::map<std::string, int> counts;
  for (std::uint32_t k = 0; k < c.primitiveCount; ++k) {
    const Primitive& p = scene.primitives[c.firstPrimitive + k];
    std::string key(potentialName(p.potential.kind()));
    if (p.generator == GeneratorKind::Segment) key += " segment";
    ++counts[key];
  }
  std::string out;
  for (const auto& [k, n] : counts) out += fmt::format("{}{} {}", out.empty() ? "" : ", ", n, k);
  return out;
}

void printText(const Scene& scene, const std::string& file) {
  size_t joints = 0;
  for (const auto& c : scene.components) joints += c.joint ? 1 : 0;
  std::cout << fmt::format(
      "{}: iso {:g}; {} object{}, {} components ({} links, {} joint instances), {} "
      "primitives\n",
      file, scene.iso, scene.objects.size(), scene.objects.size() == 1 ? "" : "s",
      scene.components.size(), scene.components.size() - joints, joints, scene.primitives.size());
  for (const auto& obj : scene.objects) {
    const auto& anchor = scene.components[obj.anchor];
    std::cout << fmt::format("\nobject {}: {} components, anchor {} at {}\n", obj.name,
                             obj.components.size(), anchor.name, vec(obj.anchorTranslation));
    size_t width = 0;
    for (int ci : obj.components) {
      width = std::max(width, scene.components[ci].name.size());
    }
    std::cout << "  components (world origin, primitives):\n";
    for (int ci : obj.components) {
      const SceneComponent& c = scene.components[ci];
      const Vec3 origin(c.world(3, 0), c.world(3, 1), c.world(3, 2));
      std::cout << fmt::format("    {:<{}}  {:<5}  origin {:<22}  {}\n", c.name, width,
                               c.joint ? "joint" : "link", vec(origin), potentialSummary(scene, c));
    }
    std::cout << "  appearance graph (joint -- link, joint origin in the link's coordinates):\n";
    for (const auto& e : obj.edges) {
      std::cout << fmt::format(
          "    {} -- {}  at {}\n", scene.components[e.joint].name,
          scene.components[e.link].name, vec(e.displacement));
    }
  }
  if (scene.contact != ContactOptions{}) {
    std::cout << fmt::format(
        "\ncontact {}{}\n",
        scene.contact.rule == ContactRule::Max       ? "max (the largest unblendable field)"
        : scene.contact.rule == ContactRule::Overlap ? "overlap (objects superimposed, no contact)"
                                                     : "sum (the thesis's collision term)",
        scene.contact.smooth > 0 ? fmt::format(", rims blended over {:g}", scene.contact.smooth)
                                 : std::string());
  }
  const auto pairs = scene.blending.pairs();
  std::cout << fmt::format("\nblendable pairs ({}; every other pair is unblendable):\n",
                           pairs.size());
  for (auto [a, b] : pairs) {
    std::cout << fmt::format("    {} ~ {}\n", scene.components[a].name,
                             scene.components[b].name);
  }
  if (!scene.skins.empty()) {
    std::cout << "\nskins (coats of flesh):\n";
    for (const auto& s : scene.skins) {
      std::string cover;
      for (int c : s.components) cover += " " + scene.components[c].name;
      std::cout << fmt::format("    radius {:g} over{}\n", s.radius, cover);
    }
  }
  const Aabb box = scene.influenceBounds();
  std::cout << fmt::format("\nbounds of influence (the field is 0 outside): min {} max {}\n",
                           vec(box.min), vec(box.max));
}

bool isVdb(const std::string& path) {
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".vdb") == 0;
}

int runVdbInfo(const InfoOptions& opt) {
  const frames::VdbFileSummary s = frames::readVdbSummary(opt.file);
  if (opt.json) {
    nlohmann::ordered_json j;
    j["file"] = s.path;
    j["version"] = s.version;
    j["metadata"] = nlohmann::ordered_json::object();
    for (const auto& [k, v] : s.metadata) j["metadata"][k] = v;
    j["grids"] = nlohmann::ordered_json::array();
    for (const auto& g : s.grids) {
      nlohmann::ordered_json e;
      e["name"] = g.name;
      e["type"] = g.type;
      e["class"] = g.gridClass;
      e["voxel_size"] = {g.voxelSize[0], g.voxelSize[1], g.voxelSize[2]};
      if (g.counted) {
        e["active_voxels"] = g.activeVoxels;
        e["index_bounds"] = {{g.indexMin[0], g.indexMin[1], g.indexMin[2]},
                             {g.indexMax[0], g.indexMax[1], g.indexMax[2]}};
      } else {
        e["active_voxels"] = nullptr;
        e["index_bounds"] = nullptr;
      }
      e["background"] = g.background;
      e["half"] = g.savedAsHalf;
      e["metadata"] = nlohmann::ordered_json::object();
      for (const auto& [k, v] : g.metadata) e["metadata"][k] = v;
      j["grids"].push_back(e);
    }
    // Metadata is never a reason to fail: bytes that are not UTF-8 become U+FFFD.
    std::cout << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return kExitOk;
  }
  // Names and metadata come from the file: escaped, so they cannot drive the terminal.
  std::cout << fmt::format("{}: {} grid{} ({})\n", printable(s.path), s.grids.size(),
                           s.grids.size() == 1 ? "" : "s", s.version);
  for (const auto& [k, v] : s.metadata) {
    std::cout << fmt::format("  {}: {}\n", printable(k), printable(v));
  }
  for (const auto& g : s.grids) {
    const std::string active =
        g.counted ? fmt::format("{} active voxels, index bounds ({}, {}, {}) to ({}, {}, {})",
                                g.activeVoxels, g.indexMin[0], g.indexMin[1], g.indexMin[2],
                                g.indexMax[0], g.indexMax[1], g.indexMax[2])
                  : std::string("active voxels not counted (a tree clay does not check)");
    std::cout << fmt::format("\ngrid {}: {} {}, voxel size {:g}, {}, background {}{}\n",
                             printable(g.name), printable(g.type), g.gridClass, g.voxelSize[0],
                             active, g.background, g.savedAsHalf ? ", saved as half floats" : "");
    for (const auto& [k, v] : g.metadata) {
      std::cout << fmt::format("  {}: {}\n", printable(k), printable(v));
    }
  }
  return kExitOk;
}

int runInfo(const InfoOptions& opt) {
  if (isVdb(opt.file)) return runVdbInfo(opt);
  const Scene scene = loadScene(opt.file);
  if (opt.json) {
    std::cout << pipeline::sceneJson(scene).dump(2) << "\n";
  } else {
    printText(scene, opt.file);
  }
  return kExitOk;
}

}  // namespace

void addInfoCommand(CLI::App& app, CommandRun& run) {
  auto opt = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "info",
      "Summarise a modelling script (objects, components, joints and links, primitive "
      "counts, blendable pairs, bounds) or a baked .vdb frame (grids, classes, voxel size, "
      "active voxels, metadata).");
  cmd->add_option("FILE", opt->file, "Modelling script (.model) or frame (.vdb)")->required();
  cmd->add_flag("--json", opt->json,
                "Print JSON instead (world space): {\"iso\", \"objects\": [{\"name\", "
                "\"components\": [{\"name\", \"joint\", \"colour\", \"primitives\": "
                "[{\"center\", \"radius\", \"strength\", \"potential\", \"segment_end\"}]}]}], "
                "\"blendable\": [[a, b], ...], \"bounds\"}; for a .vdb: {\"file\", \"version\", "
                "\"metadata\", \"grids\": [{\"name\", \"type\", \"class\", \"voxel_size\", "
                "\"active_voxels\", \"index_bounds\", \"background\", \"half\", "
                "\"metadata\"}]}");
  cmd->callback([opt, &run] { run = [opt] { return runInfo(*opt); }; });
}

}  // namespace clay::cli
