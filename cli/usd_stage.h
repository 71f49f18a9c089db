// SPDX-License-Identifier: Apache-2.0
// `clay bake --usd STAGE` and `clay mesh --usd STAGE`: once the frames are on disk, the USD
// stage of the whole sequence is written (or, after a resumed or chunked bake, rewritten
// from every frame present) by the external command clay-usd (Python, usd-core;
// docs/pipeline.md): of the .vdb frames for a bake, of the PLY meshes alone for a mesh.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace clay::cli {

/// Registers --usd STAGE on `cmd` (`clay bake`'s: a stage of its .vdb frames), storing the
/// path in `stage`.
void addUsdOption(CLI::App* cmd, std::string& stage);

/// Registers --usd STAGE on `clay mesh` (a stage of its PLY meshes alone), storing the
/// path in `stage`.
void addMeshUsdOption(CLI::App* cmd, std::string& stage);

/// Before any work: when `stage` is given, checks its extension (.usda, .usdc, .usd) and
/// that clay-usd can be found. Throws UsageError naming --usd otherwise.
void checkUsdStage(const std::string& stage);

/// Runs `clay-usd PATTERN -o STAGE` as a child process (its lines go where this run's
/// progress goes). Throws IoError when it fails, with its exit status.
void writeUsdStage(const std::string& stage, const std::string& pattern);

/// Runs `clay-usd --meshes MESH_PATTERN -o STAGE [--fps F]`, the stage of a PLY mesh
/// sequence alone, as writeUsdStage does. `fps` (positive and finite, or nullopt for
/// clay usd's default) is the frames' rate, the unit of the meshes' velocities. Throws
/// IoError when it fails, with its exit status.
void writeUsdMeshStage(const std::string& stage, const std::string& meshPattern,
                       std::optional<double> fps);

}  // namespace clay::cli
