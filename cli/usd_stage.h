// SPDX-License-Identifier: Apache-2.0
// `clay bake --usd STAGE`: once the frames are on disk, the USD stage of the whole sequence
// is written (or, after a resumed or chunked bake, rewritten from every frame present) by
// the external command clay-usd (Python, usd-core; docs/pipeline.md).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace clay::cli {

/// Registers --usd STAGE on `cmd`, storing the path in `stage`.
void addUsdOption(CLI::App* cmd, std::string& stage);

/// Before any work: when `stage` is given, checks its extension (.usda, .usdc, .usd) and
/// that clay-usd can be found. Throws UsageError naming --usd otherwise.
void checkUsdStage(const std::string& stage);

/// Runs `clay-usd PATTERN -o STAGE` as a child process (its lines go where this run's
/// progress goes). Throws IoError when it fails, with its exit status.
void writeUsdStage(const std::string& stage, const std::string& pattern);

}  // namespace clay::cli
