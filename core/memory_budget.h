// SPDX-License-Identifier: Apache-2.0
// How much memory Clay lets one piece of work take: half of what this process may use (the
// physical memory, an address-space limit or a cgroup's, the least), and the voxel count
// that fits in it. Both the bake's voxel budget (vdb/) and the
// frame reader's limits (frames/) refuse work against these, before allocating.
#pragma once

#include <cstdint>

namespace clay {

/// Bytes of memory the voxel budget counts as one voxel: grids, accumulators and the
/// level set together (vdb/voxel_budget.h, docs/benchmarks/large-inputs.md).
inline constexpr std::uint64_t kBudgetBytesPerVoxel = 48;

/// The memory this process may use, in bytes: the physical memory, or less where an
/// address-space limit (ulimit -v, prlimit --as) or a cgroup's memory limit says so.
double usableMemory();

/// Half of usableMemory(), in bytes (4 GB if the system does not say).
std::uint64_t defaultMemoryBudget();

/// The default --max-voxels: what fits in defaultMemoryBudget() at kBudgetBytesPerVoxel
/// bytes a voxel.
std::uint64_t defaultMaxVoxels();

}  // namespace clay
