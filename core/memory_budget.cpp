// SPDX-License-Identifier: Apache-2.0
#include "core/memory_budget.h"

#include <unistd.h>

namespace clay {
namespace {

// Physical memory in bytes; 8 GB when sysconf cannot tell.
double physicalMemory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && pageSize > 0 ? double(pages) * double(pageSize) : 8e9;
}

}  // namespace

std::uint64_t defaultMemoryBudget() { return static_cast<std::uint64_t>(physicalMemory() * 0.5); }

std::uint64_t defaultMaxVoxels() {
  return static_cast<std::uint64_t>(physicalMemory() * 0.5 / double(kBudgetBytesPerVoxel));
}

}  // namespace clay
