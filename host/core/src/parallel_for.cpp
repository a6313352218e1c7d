#include "rv/core/parallel_for.hpp"

#include <sched.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

namespace rv {
namespace {
// The cgroup v2 quota of this process's group: "max 100000" (none) or "QUOTA PERIOD" in
// /sys/fs/cgroup/<group>/cpu.max (Linux admin-guide/cgroup-v2.rst, "cpu.max"). 0 when none.
unsigned cgroup_cpu_limit() {
  std::ifstream self("/proc/self/cgroup");
  std::string line, group;
  while (std::getline(self, line))
    if (line.rfind("0::", 0) == 0)
      group = line.substr(3);
  if (group.empty())
    return 0;
  std::ifstream limit("/sys/fs/cgroup" + group + "/cpu.max");
  std::string quota;
  double period = 0;
  if (!(limit >> quota >> period) || quota == "max" || !(period > 0))
    return 0;
  try {
    const double q = std::stod(quota);
    return q > 0 ? static_cast<unsigned>(std::max(1.0, std::ceil(q / period))) : 0;
  } catch (...) {
    return 0;
  }
}
}  // namespace

// Read each time (a system call and two small files): a process may be moved to other CPUs.
unsigned available_cpus() noexcept {
  unsigned n = 0;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0)
    n = static_cast<unsigned>(CPU_COUNT(&set));
  if (n == 0)
    n = std::max(1u, std::thread::hardware_concurrency());
  try {
    if (const unsigned quota = cgroup_cpu_limit(); quota > 0)
      n = std::min(n, quota);
  } catch (...) {
  }
  return std::max(1u, n);
}

unsigned resolve_threads(unsigned requested) noexcept {
  return requested == 0 ? available_cpus() : requested;
}

}  // namespace rv
