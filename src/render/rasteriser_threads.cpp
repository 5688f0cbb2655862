#include "render/rasteriser_threads.hpp"

#include <sched.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

namespace facsrig::render {

namespace {

// CPUs a cgroup v2 quota allows ("QUOTA PERIOD" in cpu.max), or 0 for none.
int cgroupCpuLimit() {
  std::ifstream in("/sys/fs/cgroup/cpu.max");
  std::string quota;
  double period = 0;
  if (!(in >> quota >> period) || quota == "max" || !(period > 0)) return 0;
  char* end = nullptr;
  const double q = std::strtod(quota.c_str(), &end);
  if (end == quota.c_str() || !(q > 0)) return 0;
  return int(std::min(std::ceil(q / period), 4096.0));
}

}  // namespace

int usableCpus() {
  int n = 0;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) n = CPU_COUNT(&set);
  if (n <= 0) n = int(std::thread::hardware_concurrency());
  if (const int limit = cgroupCpuLimit(); limit > 0 && (n <= 0 || limit < n)) n = limit;
  return std::max(n, 1);
}

int rasteriserThreadsFor(int cpus) { return cpus > 1 ? std::min(cpus + 1, 16) : 0; }

void chooseRasteriserThreads() {
  const int threads = rasteriserThreadsFor(usableCpus());
  if (threads > 0) setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 0);
}

const char* rasteriserThreadsSetting() {
  const char* v = std::getenv("LP_NUM_THREADS");
  return v && *v ? v : "Mesa's default";
}

}  // namespace facsrig::render
