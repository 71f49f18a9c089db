// SPDX-License-Identifier: Apache-2.0
// How much memory Clay lets one piece of work take: half of this machine's physical
// memory, and the voxel count that fits in it. Both the bake's voxel budget (vdb/) and the
// frame reader's limits (frames/) refuse work against these, before allocating.
#pragma once

#include <cstdint>

namespace clay {

/// Bytes of memory the voxel budget counts as one voxel: grids, accumulators and the
/// level set together (vdb/voxel_budget.h, docs/benchmarks/large-inputs.md).
inline constexpr std::uint64_t kBudgetBytesPerVoxel = 48;

/// Half of this machine's physical memory, in bytes (4 GB if the system does not say).
std::uint64_t defaultMemoryBudget();

/// The default --max-voxels: what fits in defaultMemoryBudget() at kBudgetBytesPerVoxel
/// bytes a voxel.
std::uint64_t defaultMaxVoxels();

}  // namespace clay
