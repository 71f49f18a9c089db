// SPDX-License-Identifier: Apache-2.0
#include "cli/usd_stage.h"

#include <fmt/format.h>

#include <vector>

#include "cli/cli_support.h"
#include "cli/external_command.h"
#include "core/error.h"

namespace clay::cli {
namespace {

bool hasUsdExtension(const std::string& path) {
  for (const char* ext : {".usda", ".usdc", ".usd"}) {
    const std::string e(ext);
    if (path.size() > e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0) {
      return true;
    }
  }
  return false;
}

}  // namespace

void addUsdOption(CLI::App* cmd, std::string& stage) {
  cmd->add_option("--usd", stage,
                  "Also write a USD stage (.usda text, .usdc binary, .usd) of every frame of "
                  "the output pattern on disk, best beside the frames: a UsdVol.Volume with "
                  "a time-sampled OpenVDBAsset per grid, asset paths relative to the stage. "
                  "Rewritten from all frames present by each bake, so resumed and chunked "
                  "bakes update it. Runs clay usd (docs/pipeline.md)")
      ->type_name("STAGE");
}

void checkUsdStage(const std::string& stage) {
  if (stage.empty()) return;
  if (!hasUsdExtension(stage)) {
    throw UsageError(fmt::format("--usd {}: expected a .usda, .usdc or .usd file", stage));
  }
  if (findExternalCommand("usd").empty()) {
    // The same message as `clay usd` gives without its tool.
    try {
      runExternalCommand("usd", {}, {}, false);
    } catch (const UsageError& e) {
      throw UsageError(fmt::format("--usd needs clay usd: {}", e.what()));
    }
  }
}

void addMeshUsdOption(CLI::App* cmd, std::string& stage) {
  cmd->add_option("--usd", stage,
                  "Also write a USD stage (.usda text, .usdc binary, .usd) of every mesh of "
                  "the output pattern on disk (PLY only), best beside them: a UsdGeom.Mesh a "
                  "frame, each in its own binary layer in STAGE.meshes/, empty on the other "
                  "frames, with velocities, colours and components; time codes the file "
                  "numbers. Runs clay usd --meshes (docs/pipeline.md)")
      ->type_name("STAGE");
}

namespace {

// Runs clay-usd with `args` (ending in -o STAGE); `again` is the command to give the user.
void runClayUsd(const std::string& stage, const std::vector<std::string>& args,
                const std::string& again) {
  createParentDirectories(stage);
  const int status = runExternalCommand("usd", args, {}, false);
  if (status != 0) {
    throw IoError(fmt::format(
        "--usd {}: clay usd failed (exit status {}); the frames are written, run `{}` again "
        "once fixed",
        stage, status, again));
  }
}

}  // namespace

void writeUsdStage(const std::string& stage, const std::string& pattern) {
  runClayUsd(stage, {pattern, "-o", stage}, fmt::format("clay usd '{}' -o {}", pattern, stage));
}

void writeUsdMeshStage(const std::string& stage, const std::string& meshPattern,
                       std::optional<double> fps) {
  std::vector<std::string> args{"--meshes", meshPattern, "-o", stage};
  std::string again = fmt::format("clay usd --meshes '{}' -o {}", meshPattern, stage);
  if (fps) {
    const std::string f = fmt::format("{}", *fps);  // shortest round trip
    args.insert(args.end(), {"--fps", f});
    again += " --fps " + f;
  }
  runClayUsd(stage, args, again);
}

}  // namespace clay::cli
