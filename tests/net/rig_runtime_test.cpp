// The live rig's start: with idle motion off (--no-idle) the face is still
// from the first published state on, as an offline render's first frame is;
// with it on, idle motion runs at full gain from the start.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "core/au_controller.hpp"
#include "runtime/rig_runtime.hpp"

namespace facsrig::test {
namespace {

runtime::RuntimeOptions noUdp(bool idle) {
  runtime::RuntimeOptions o;
  o.udp = false;
  o.idle = idle;
  o.controller.seed = 3;
  return o;
}

TEST(RigRuntime, IdleOffIsStillFromTheFirstTick) {
  runtime::RigRuntime rig(noUdp(false), core::RigProfile::permissive());
  for (double g : rig.latest().idleGain) EXPECT_EQ(g, 0.0);
  rig.start();
  while (rig.latest().tick < 3) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const core::FaceState s = rig.latest();
  rig.stop();
  for (double g : s.idleGain) EXPECT_EQ(g, 0.0);  // fading out would leave 1 - 3/30 here
  for (bool on : s.idleEnabled) EXPECT_FALSE(on);
}

TEST(RigRuntime, IdleOnRunsAtFullGainFromTheStart) {
  runtime::RigRuntime rig(noUdp(true), core::RigProfile::permissive());
  for (double g : rig.latest().idleGain) EXPECT_EQ(g, 1.0);
  for (bool on : rig.latest().idleEnabled) EXPECT_TRUE(on);
}

}  // namespace
}  // namespace facsrig::test
