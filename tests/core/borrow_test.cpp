// Borrowing channels (speech): the borrower's value is shown exactly, the
// other sources' targets stay underneath, and giving back approaches them.
#include <gtest/gtest.h>

#include <cmath>

#include "core/au_controller.hpp"

namespace facsrig {
using namespace facsrig::core;
namespace {

ControllerConfig quiet() {
  ControllerConfig c;
  c.seed = 1;
  return c;
}

TEST(Borrow, ShowsTheBorrowersValueAndKeepsTheTargetUnderneath) {
  AuController c(quiet());
  c.idle().setAllEnabled(false);
  const ChannelId au25 = *channelByName("AU25"), au12 = *channelByName("AU12L");
  c.apply(TargetRequest{{{au25, 2.0}, {au12, 3.0}}, 1.0, false, kApiSource, std::nullopt});
  c.tick();
  c.borrow(au25, 0.0);
  c.tick();
  EXPECT_TRUE(c.borrowed(au25));
  EXPECT_DOUBLE_EQ(c.current(au25), 0.0);
  EXPECT_DOUBLE_EQ(c.target(au25), 2.0);  // the expression stays the target
  EXPECT_DOUBLE_EQ(c.current(au12), 3.0);  // channels not borrowed go on
  // Another source writes underneath while borrowed: shown only after give-back.
  c.apply(TargetRequest{{{au25, 4.0}}, 0.5, true, 7, std::nullopt});
  c.borrow(au25, 1.5);
  c.tick();
  EXPECT_DOUBLE_EQ(c.current(au25), 1.5);
  c.giveBack(au25);
  EXPECT_FALSE(c.borrowed(au25));
  c.tick();
  EXPECT_GT(c.current(au25), 1.5);  // approaching, not snapping
  EXPECT_LT(c.current(au25), 4.0);
  for (int i = 0; i < 120; ++i) c.tick();
  EXPECT_NEAR(c.current(au25), 4.0, 1e-6);
}

TEST(Borrow, ClampsBadValuesAndIgnoresUnsupportedChannelsAndFreezing) {
  AuController c(quiet());
  const ChannelId au26 = *channelByName("AU26");
  c.borrow(au26, 99.0);
  c.tick();
  EXPECT_DOUBLE_EQ(c.current(au26), 5.0);
  c.borrow(au26, std::nan(""));
  c.tick();
  EXPECT_DOUBLE_EQ(c.current(au26), 0.0);
  std::vector<bool> supported(channelCount(), true);
  supported[au26] = false;
  c.giveBack(au26);
  c.setSupported(supported);
  c.borrow(au26, 3.0);
  EXPECT_FALSE(c.borrowed(au26));
  c.setSupported(std::vector<bool>(channelCount(), true));
  c.borrow(au26, 3.0);
  c.setFrozen(true);  // freezing holds the face and ends the borrow
  EXPECT_FALSE(c.borrowed(au26));
  c.borrow(au26, 3.0);
  EXPECT_FALSE(c.borrowed(au26));
}

}  // namespace
}  // namespace facsrig
