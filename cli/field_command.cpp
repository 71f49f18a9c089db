// SPDX-License-Identifier: Apache-2.0
// `clay field FILE --at x,y,z`: the ABC scene field, winning component and gradient at
// points.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/points_file.h"
#include "pipeline/scene_json.h"
#include "core/error.h"
#include "core/field.h"
#include "core/scene_builder.h"

namespace clay::cli {
namespace {

struct FieldCommandOptions {
  std::string file;
  std::vector<std::string> at;
  std::vector<Vec3> points;  // parsed from `at`
  std::string pointsFile;
  bool json = false;
  std::string blending = "conditional";
};

int runField(const FieldCommandOptions& opt) {
  std::vector<Vec3> points = opt.points;
  if (!opt.pointsFile.empty()) {
    auto more = readPointsFile(opt.pointsFile);
    points.insert(points.end(), more.begin(), more.end());
  }
  const Scene scene = loadScene(opt.file);
  clay::FieldOptions fo;
  fo.rule = opt.blending == "naive" ? BlendingRule::Naive : BlendingRule::Conditional;
  const SceneField field(scene, fo);
  if (opt.json) {
    // Streamed element by element: a million points need no million-node JSON tree.
    std::cout << "[";
    for (size_t i = 0; i < points.size(); ++i) {
      std::string item = pipeline::sampleJson(scene, points[i], field.sample(points[i])).dump(2);
      for (size_t k = item.find('\n'); k != std::string::npos; k = item.find('\n', k + 3)) {
        item.replace(k, 1, "\n  ");
      }
      std::cout << (i ? ",\n  " : "\n  ") << item;
    }
    std::cout << (points.empty() ? "]\n" : "\n]\n");
    return kExitOk;
  }
  std::cout << "# x y z value component gx gy gz\n";
  for (const auto& p : points) {
    const FieldSample s = field.sample(p);
    const std::string comp =
        s.component >= 0 ? scene.components[s.component].name : "-";
    std::cout << fmt::format("{:.17g} {:.17g} {:.17g} {:.17g} {} {:.17g} {:.17g} {:.17g}\n", p.x(),
                             p.y(), p.z(), s.value, comp, s.gradient.x(), s.gradient.y(),
                             s.gradient.z());
  }
  return kExitOk;
}

}  // namespace

void addFieldCommand(CLI::App& app, CommandRun& run) {
  auto opt = std::make_shared<FieldCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "field", "Evaluate the ABC scene field at points: value, winning component, gradient.");
  cmd->add_option("FILE", opt->file, "Modelling script (.model)")->required();
  cmd->add_option("--at", opt->at, "A point x,y,z in world coordinates (repeatable)")
      ->type_name("X,Y,Z")
      ->allow_extra_args(false);
  cmd->add_option("--points", opt->pointsFile,
                  "Text file of points, one 'x y z' per line ('#' comments)")
      ->type_name("PTS");
  cmd->add_flag("--json", opt->json,
                "Print JSON: [{\"p\": [x,y,z], \"value\", \"component\": name|null, "
                "\"gradient\": [gx,gy,gz]}, ...] with full double precision");
  cmd->add_option("--blending", opt->blending,
                  "Blending term: 'conditional' (thesis 3.3.2, default) or 'naive' (Fig 3.19, "
                  "every blendable component counts; shows the C0 discontinuity)")
      ->check(CLI::IsMember({"conditional", "naive"}));
  cmd->callback([opt, &run] {
    if (opt->at.empty() && opt->pointsFile.empty()) {
      throw CLI::ValidationError("--at", "give at least one point: --at X,Y,Z or --points PTS");
    }
    for (const auto& a : opt->at) {
      try {
        opt->points.push_back(parsePointArgument(a));
      } catch (const Error& e) {
        throw CLI::ValidationError("--at", e.what());
      }
    }
    run = [opt] { return runField(*opt); };
  });
}

}  // namespace clay::cli
