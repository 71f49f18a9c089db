// SPDX-License-Identifier: Apache-2.0
#include "core/memory_budget.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <string>

namespace clay {
namespace {

// A cgroup's memory limit in bytes (v2 memory.max, else v1 memory.limit_in_bytes); 0 when
// there is none.
double cgroupLimit() {
  for (const char* path :
       {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    std::ifstream in(path);
    std::string text;
    if (!(in >> text) || text == "max") continue;
    try {
      const double bytes = std::stod(text);
      if (bytes > 0 && bytes < 1e18) return bytes;  // v1 says "no limit" with ~2^63
    } catch (...) {
    }
  }
  return 0.0;
}

}  // namespace

double usableMemory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  double bytes = pages > 0 && pageSize > 0 ? double(pages) * double(pageSize) : 8e9;
  struct rlimit as;
  if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
    bytes = std::min(bytes, double(as.rlim_cur));
  }
  if (const double cgroup = cgroupLimit(); cgroup > 0.0) bytes = std::min(bytes, cgroup);
  return bytes;
}

std::uint64_t defaultMemoryBudget() { return static_cast<std::uint64_t>(usableMemory() * 0.5); }

std::uint64_t defaultMaxVoxels() {
  return static_cast<std::uint64_t>(usableMemory() * 0.5 / double(kBudgetBytesPerVoxel));
}

}  // namespace clay
