#pragma once
// How many rasteriser threads llvmpipe (Mesa's CPU driver) starts. Chosen
// once, before the first GL context, and only when the environment does not
// set LP_NUM_THREADS itself: a user's setting always wins.

namespace facsrig::render {

// The CPUs this process may run on (its affinity mask), at least 1.
int usableCpus();

// The thread count for `cpus` CPUs, or 0 to leave Mesa's default (one CPU:
// llvmpipe then rasterises on the drawing thread). One more thread than
// CPUs: Renderer::drawScene hands the skin's scene to the rasterisers and
// then bins the rest of the frame on the drawing thread, which with one
// thread per CPU takes a CPU's share from them while they shade.
int rasteriserThreadsFor(int cpus);

// Sets LP_NUM_THREADS to rasteriserThreadsFor(usableCpus()) unless it is set.
void chooseRasteriserThreads();

// LP_NUM_THREADS as it stands ("Mesa's default" when unset), for reports.
const char* rasteriserThreadsSetting();

}  // namespace facsrig::render
