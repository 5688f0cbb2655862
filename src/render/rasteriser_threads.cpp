#include "render/rasteriser_threads.hpp"

#include <sched.h>

#include <cstdlib>
#include <string>
#include <thread>

namespace facsrig::render {

int usableCpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) {
    const int n = CPU_COUNT(&set);
    if (n > 0) return n;
  }
  const unsigned n = std::thread::hardware_concurrency();
  return n > 0 ? int(n) : 1;
}

int rasteriserThreadsFor(int cpus) { return cpus > 1 ? cpus + 1 : 0; }

void chooseRasteriserThreads() {
  const int threads = rasteriserThreadsFor(usableCpus());
  if (threads > 0) setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 0);
}

const char* rasteriserThreadsSetting() {
  const char* v = std::getenv("LP_NUM_THREADS");
  return v && *v ? v : "Mesa's default";
}

}  // namespace facsrig::render
