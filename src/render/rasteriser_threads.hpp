#pragma once
// How many rasteriser threads llvmpipe (Mesa's CPU driver) starts. Mesa reads
// LP_NUM_THREADS once, when the first GL context is made; main() sets it
// before any other thread runs (setenv races with getenv), and the context
// providers call it again for programs that skip main's path. A user's
// setting always wins.

namespace facsrig::render {

// The CPUs this process may use: its affinity mask, narrowed by a cgroup v2
// CPU quota (a container given 2 CPUs on a larger host), at least 1.
int usableCpus();

// The thread count for `cpus` CPUs, or 0 to leave Mesa's default (one CPU:
// llvmpipe then rasterises on the drawing thread). One more thread than
// CPUs: Renderer::drawScene hands the skin's scene to the rasterisers and
// then bins the rest of the frame on the drawing thread, which with one
// thread per CPU takes a CPU's share from them while they shade. Measured
// on two CPUs only; capped at 16 (older llvmpipe's most).
int rasteriserThreadsFor(int cpus);

// Sets LP_NUM_THREADS to rasteriserThreadsFor(usableCpus()) unless it is set.
void chooseRasteriserThreads();

// LP_NUM_THREADS as it stands ("Mesa's default" when unset), for reports.
const char* rasteriserThreadsSetting();

}  // namespace facsrig::render
