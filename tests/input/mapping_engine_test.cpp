// The mapping engine against a real AuController: what each control does to
// the AU targets under the shipped maps and small maps written here.
#include <gtest/gtest.h>

#include "input/device_hub.hpp"
#include "input/mapping_engine.hpp"
#include "test_mappings.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::input;
using namespace facsrig::test;

namespace {

constexpr SourceId kPad = 100;

struct Rig {
  AuController c;
  Mapping m;
  MappingEngine e;
  explicit Rig(Mapping mapping) : m(std::move(mapping)), e(m, kPad, 60) {}
  // One simulation tick: the engine writes, then the controller moves.
  void tick(int n = 1) {
    for (int i = 0; i < n; ++i) {
      e.tick(c);
      c.tick();
    }
  }
  void press(const char* button) {
    e.setControl(button, 1.0);
    tick();
    e.setControl(button, 0.0);
    tick();
  }
  double t(const char* channel) const { return c.target(ch(channel)); }
};

}  // namespace

TEST(MappingEngine, AlfredUpperFaceSplitsEachStickAxisIntoTwoAus) {
  Rig r(shippedMapping("alfred-gamepad.json"));
  EXPECT_EQ(r.e.bank().name, "upper");
  r.e.setControl("lefty", -1.0);  // stick up
  r.tick();
  EXPECT_DOUBLE_EQ(r.t("AU1L"), 5.0);
  EXPECT_DOUBLE_EQ(r.t("AU1R"), 5.0);
  EXPECT_DOUBLE_EQ(r.t("AU4L"), 0.0);
  EXPECT_EQ(r.c.owner(ch("AU1L")), kPad);
  r.e.setControl("lefty", 0.55);  // down, half way past the dead zone
  r.tick();
  EXPECT_NEAR(r.t("AU4L"), 2.5, 1e-9);
  EXPECT_DOUBLE_EQ(r.t("AU1L"), 0.0);
  r.e.setControl("leftx", -1.0);
  r.e.setControl("lefttrigger", 1.0);
  r.tick();
  EXPECT_DOUBLE_EQ(r.t("AU2L"), 5.0);
  EXPECT_DOUBLE_EQ(r.t("AU2R"), 0.0);
  EXPECT_DOUBLE_EQ(r.t("AU6L"), 5.0);
  r.e.setControl("lefty", 0.05);  // inside the dead zone
  r.tick();
  EXPECT_DOUBLE_EQ(r.t("AU4L"), 0.0);
}

TEST(MappingEngine, AlfredLowerFaceUsesTheRightStickInPolarForm) {
  Rig r(shippedMapping("alfred-gamepad.json"));
  r.press("dpleft");
  EXPECT_EQ(r.e.bank().name, "lower");
  r.e.setControl("righty", -1.0);  // up: smile
  r.tick();
  EXPECT_NEAR(r.t("AU12L"), 5.0, 1e-9);
  EXPECT_NEAR(r.t("AU15L"), 0.0, 1e-9);
  const double d = std::sqrt(0.5);
  r.e.setControl("rightx", d);  // up-right, 45 degrees: smile and dimpler blended
  r.e.setControl("righty", -d);
  r.tick();
  EXPECT_NEAR(r.t("AU12R"), 2.5, 1e-6);
  EXPECT_NEAR(r.t("AU14R"), 2.5, 1e-6);
  r.e.setControl("rightx", -0.5);  // half way left: lips stretched at half intensity
  r.e.setControl("righty", 0.0);
  r.tick();
  EXPECT_NEAR(r.t("AU20L"), 5.0 * (0.5 - 0.1) / 0.9, 1e-6);
  EXPECT_NEAR(r.t("AU12L"), 0.0, 1e-9);
  r.e.setControl("righttrigger", 1.0);
  r.tick();
  EXPECT_DOUBLE_EQ(r.t("AU26"), 5.0);
}

TEST(MappingEngine, SwitchingBanksKeepsTheLeftBanksAusWithoutJumps) {
  Rig r(shippedMapping("alfred-gamepad.json"));
  r.e.setControl("lefty", -1.0);
  r.tick();
  ASSERT_DOUBLE_EQ(r.t("AU1L"), 5.0);
  r.press("dpdown");  // inner lips, stick still held up
  EXPECT_EQ(r.e.bank().name, "lips");
  EXPECT_DOUBLE_EQ(r.t("AU1L"), 5.0);  // kept
  // The held stick does not snap AU18 to 5: the new bank picks channels up only once its controls reach them.
  EXPECT_DOUBLE_EQ(r.t("AU18"), 0.0);
  r.e.setControl("lefty", 0.0);
  r.tick();
  r.e.setControl("lefty", -1.0);
  r.tick();
  EXPECT_DOUBLE_EQ(r.t("AU18"), 5.0);
  r.e.setControl("lefty", 0.0);
  r.tick();
  r.press("dpup");  // back to the upper face, stick at rest: AU1 stays where it was left
  EXPECT_DOUBLE_EQ(r.t("AU1L"), 5.0);
  EXPECT_DOUBLE_EQ(r.t("AU18"), 0.0);  // AU18 went back to 0 with the stick, in its own bank
  r.e.setControl("lefty", -0.5);       // below the kept 5: not yet picked up
  r.tick();
  EXPECT_DOUBLE_EQ(r.t("AU1L"), 5.0);
  r.e.setControl("lefty", -1.0);  // reaches it
  r.tick();
  r.e.setControl("lefty", -0.55);
  r.tick();
  EXPECT_NEAR(r.t("AU1L"), 2.5, 1e-9);
  r.press("dpright");  // next bank
  EXPECT_EQ(r.e.bank().name, "lower");
}

TEST(MappingEngine, ABankThatReleasesReturnsItsAusToRest) {
  Rig r(mappingFrom(R"({"facsrig_mapping": 1, "kind": "gamepad", "match": {"gamepad": "any"}, "release_speed": 0.2,
    "actions": [{"control": "dpup", "action": "next-bank"}],
    "banks": [{"name": "a", "on_leave": "release", "bindings": [{"control": "righttrigger", "au": "AU26"}]},
              {"name": "b", "bindings": [{"control": "lefttrigger", "au": "AU12"}]}]})"));
  r.e.setControl("righttrigger", 1.0);
  r.tick();
  ASSERT_DOUBLE_EQ(r.t("AU26"), 5.0);
  r.press("dpup");
  EXPECT_EQ(r.e.bank().name, "b");
  EXPECT_DOUBLE_EQ(r.t("AU26"), 0.0);
  EXPECT_GT(r.c.current(ch("AU26")), 0.0);  // on its way down, not snapped
}

TEST(MappingEngine, ButtonsFirePresetsNeutralFreezeAndIdleToggles) {
  Rig r(shippedMapping("alfred-gamepad.json"));
  r.c.apply({{{ch("AU26"), 4.0}}, std::nullopt, true, kApiSource, std::nullopt});
  r.press("a");  // happiness at 3 replaces the whole expression
  EXPECT_DOUBLE_EQ(r.t("AU6L"), 3.0);
  EXPECT_DOUBLE_EQ(r.t("AU12R"), 3.0);
  EXPECT_DOUBLE_EQ(r.t("AU26"), 0.0);

  r.press("start");  // hold the expression
  EXPECT_TRUE(r.c.frozen());
  r.e.setControl("lefty", -1.0);
  r.tick(3);
  EXPECT_DOUBLE_EQ(r.t("AU1L"), 0.0);
  r.e.setControl("lefty", 0.0);
  r.tick();
  r.press("start");
  EXPECT_FALSE(r.c.frozen());

  r.e.setControl("leftshoulder", 1.0);  // held: frozen only while pressed
  r.tick();
  EXPECT_TRUE(r.c.frozen());
  r.e.setControl("leftshoulder", 0.0);
  r.tick();
  EXPECT_FALSE(r.c.frozen());

  r.press("guide");
  for (std::size_t b = 0; b < kIdleBehaviourCount; ++b) EXPECT_FALSE(r.c.idle().enabled(IdleBehaviour(b)));
  r.press("guide");
  EXPECT_TRUE(r.c.idle().enabled(IdleBehaviour::Blink));

  r.press("back");  // neutral
  EXPECT_DOUBLE_EQ(r.t("AU6L"), 0.0);
  EXPECT_DOUBLE_EQ(r.t("AU12R"), 0.0);
}

TEST(MappingEngine, ATapShorterThanATickStillFires) {
  Rig r(shippedMapping("alfred-gamepad.json"));
  r.e.setControl("dpleft", 1.0);
  r.e.setControl("dpleft", 0.0);
  r.tick();
  EXPECT_EQ(r.e.bank().name, "lower");
}

TEST(MappingEngine, UdpAndDeviceCombineLatestWinsWithSoftTakeover) {
  Rig r(shippedMapping("alfred-gamepad.json"));
  r.e.setControl("lefty", -1.0);
  r.tick();
  ASSERT_DOUBLE_EQ(r.t("AU1L"), 5.0);
  // The API writes AU1 later: it wins.
  r.c.apply({{{ch("AU1L"), 2.0}, {ch("AU1R"), 2.0}}, std::nullopt, true, kApiSource, std::nullopt});
  r.tick();
  EXPECT_DOUBLE_EQ(r.t("AU1L"), 2.0);
  // The pad moving on the far side of 2 does not yank it back ...
  r.e.setControl("lefty", -0.9);
  r.tick();
  EXPECT_DOUBLE_EQ(r.t("AU1L"), 2.0);
  // ... until it crosses the API's value, then the pad has it again.
  r.e.setControl("lefty", -0.3);
  r.tick();
  EXPECT_NEAR(r.t("AU1L"), 5.0 * (0.3 - 0.1) / 0.9, 1e-9);
  EXPECT_EQ(r.c.owner(ch("AU1L")), kPad);
  // A neutral from the API resets everything; the pad at rest does not fight it.
  r.e.setControl("lefty", 0.0);
  r.tick();
  r.e.setControl("lefttrigger", 1.0);
  r.tick();
  r.c.reset();
  r.tick(2);
  EXPECT_DOUBLE_EQ(r.t("AU6L"), 0.0);
  r.e.setControl("lefttrigger", 0.0);  // back to rest, then a new press works as ever
  r.tick();
  r.e.setControl("lefttrigger", 0.5);
  r.tick();
  EXPECT_NEAR(r.t("AU6L"), 5.0 * (0.5 - 0.05) / 0.95, 1e-9);
}

TEST(MappingEngine, EmotionBlendWheelPicksAndBlendsNeighbours) {
  Rig r(shippedMapping("emotion-wheel.json"));
  EXPECT_EQ(r.e.bank().mode, BankMode::EmotionBlend);
  r.e.setControl("lefty", -1.0);  // up: happiness, full
  r.tick();
  EXPECT_NEAR(r.t("AU6L"), 5.0, 1e-9);
  EXPECT_NEAR(r.t("AU12R"), 5.0, 1e-9);
  EXPECT_NEAR(r.t("AU26"), 0.0, 1e-9);
  // 60 degrees: half way between happiness (90) and surprise (30)
  r.e.setControl("leftx", std::cos(std::numbers::pi / 3));
  r.e.setControl("lefty", -std::sin(std::numbers::pi / 3));
  r.tick();
  EXPECT_NEAR(r.t("AU12L"), 2.5, 1e-6);
  EXPECT_NEAR(r.t("AU26"), 2.5, 1e-6);      // surprise's jaw drop, at half
  EXPECT_NEAR(r.t("AU5L"), 1.0, 1e-6);      // surprise's 5B at half
  // Half radius: the intensity follows the (curved) radius
  r.e.setControl("leftx", 0.0);
  r.e.setControl("lefty", 0.6);  // down: sadness
  r.tick();
  const double m = std::pow((0.6 - 0.15) / 0.85, 1.3);
  EXPECT_NEAR(r.t("AU15L"), 5.0 * m, 1e-6);
  EXPECT_NEAR(r.t("AU12L"), 0.0, 1e-9);
}

TEST(MappingEngine, EmotionModifyScalesAndAdjustsTheChosenEmotion) {
  Rig r(shippedMapping("emotion-wheel.json"));
  r.press("dpdown");
  ASSERT_EQ(r.e.bank().mode, BankMode::EmotionModify);
  EXPECT_EQ(r.e.emotion(), "happiness");
  r.e.setControl("righttrigger", 1.0);
  r.tick();
  EXPECT_NEAR(r.t("AU12L"), 5.0, 1e-9);
  r.e.setControl("leftx", -1.0);  // take the left corner back by 3
  r.tick();
  EXPECT_NEAR(r.t("AU12L"), 2.0, 1e-9);
  EXPECT_NEAR(r.t("AU12R"), 5.0, 1e-9);
  r.e.setControl("leftx", 0.0);
  r.e.setControl("lefty", -1.0);  // brows up on top
  r.tick();
  EXPECT_NEAR(r.t("AU1L"), 2.0, 1e-9);
  r.press("b");  // anger
  EXPECT_EQ(r.e.emotion(), "anger");
  EXPECT_NEAR(r.t("AU12L"), 0.0, 1e-9);
  EXPECT_NEAR(r.t("AU4L"), 5.0, 1e-9);
  EXPECT_NEAR(r.t("AU23"), 5.0, 1e-9);
  EXPECT_NEAR(r.t("AU1L"), 2.0, 1e-9);  // the adjustment stays
}

TEST(MappingEngine, LatchToggleAndHoldPeak) {
  Rig r(mappingFrom(R"({"facsrig_mapping": 1, "kind": "gamepad", "match": {"gamepad": "any"},
    "banks": [{"name": "a", "bindings": [{"control": "rightshoulder", "au": "AU43", "latch": true},
                                          {"control": "righttrigger", "au": "AU26", "hold": true}]}]})"));
  r.press("rightshoulder");
  EXPECT_DOUBLE_EQ(r.t("AU43L"), 5.0);  // latched on after release
  r.press("rightshoulder");
  EXPECT_DOUBLE_EQ(r.t("AU43L"), 0.0);
  r.e.setControl("righttrigger", 0.8);
  r.tick();
  r.e.setControl("righttrigger", 0.0);
  r.tick();
  EXPECT_DOUBLE_EQ(r.t("AU26"), 4.0);  // held at its peak
  r.e.setControl("righttrigger", 0.2);
  r.tick();
  EXPECT_DOUBLE_EQ(r.t("AU26"), 1.0);
}

TEST(MappingEngine, FaderBoxReportsDecodeAndBadReportsAreCounted) {
  Rig r(shippedMapping("fader-box-8.json"));
  using R = MappingEngine::ReportResult;
  const std::vector<std::uint8_t> rep{1, 255, 0, 128, 0, 0, 0, 0, 255, 0};
  EXPECT_EQ(r.e.onReport(rep), R::Ok);
  r.tick();
  EXPECT_DOUBLE_EQ(r.t("AU1L"), 5.0);
  EXPECT_DOUBLE_EQ(r.t("AU2L"), 0.0);
  EXPECT_NEAR(r.t("AU4R"), 5.0 * (128.0 / 255.0 - 0.02) / 0.98, 1e-9);
  EXPECT_DOUBLE_EQ(r.t("AU26"), 5.0);
  EXPECT_EQ(r.e.onReport(std::vector<std::uint8_t>{1, 0, 0}), R::Short);
  EXPECT_EQ(r.e.onReport(std::vector<std::uint8_t>{2, 0, 0, 0, 0, 0, 0, 0, 0, 0}), R::UnknownId);
  EXPECT_EQ(r.e.onReport(std::vector<std::uint8_t>{}), R::Short);
  r.tick();
  EXPECT_DOUBLE_EQ(r.t("AU1L"), 5.0);  // nothing of the bad reports applied
  EXPECT_EQ(r.e.stats().shortReports, 2u);
  EXPECT_EQ(r.e.stats().unknownReports, 1u);
  EXPECT_EQ(r.e.stats().reports, 1u);
  // Button 3 (byte 9 bit 2): the happiness preset at 4.
  EXPECT_EQ(r.e.onReport(std::vector<std::uint8_t>{1, 255, 0, 128, 0, 0, 0, 0, 255, 0x04}), R::Ok);
  r.tick();
  EXPECT_DOUBLE_EQ(r.t("AU12L"), 4.0);
}

TEST(MappingEngine, GloveDecodesSixteenBitAndSignedFields) {
  Rig r(shippedMapping("data-glove-5.json"));
  // thumb 1023 (fully bent), ring 512, roll -900 (0xfc7c) = full tilt left
  std::vector<std::uint8_t> rep{0xff, 0x03, 0, 0, 0, 0, 0x00, 0x02, 0, 0, 0x7c, 0xfc};
  ASSERT_EQ(r.e.onReport(rep), MappingEngine::ReportResult::Ok);
  r.tick(60);  // smoothing settles
  EXPECT_DOUBLE_EQ(r.t("AU12L"), 5.0);
  EXPECT_NEAR(r.t("AU26"), 5.0 * (512.0 / 1023.0 - 0.1) / 0.8, 1e-3);
  EXPECT_DOUBLE_EQ(r.t("AU55"), 5.0);
  EXPECT_DOUBLE_EQ(r.t("AU56"), 0.0);
}

TEST(DeviceHub, UnplugReleasesOnlyTheDevicesAusAndReplugReattaches) {
  DeviceHub hub({shippedMapping("alfred-gamepad.json")}, 60);
  AuController c;
  std::vector<std::pair<std::string, std::string>> status;
  hub.setStatusSink([&](const std::string& k, const std::string& v) { status.emplace_back(k, v); });
  DeviceEvent add;
  add.type = DeviceEvent::Type::Added;
  add.device = "pad";
  add.info = DeviceInfo{"pad", DeviceKind::Gamepad, 0x045e, 0x028e, "Xbox 360 Controller", "", "", "", "", 0, 0, -1};
  auto control = [](const char* n, double v) {
    DeviceEvent e;
    e.device = "pad";
    e.control = n;
    e.value = v;
    return e;
  };
  auto step = [&] {
    hub.tick(c);
    c.tick();
  };
  hub.handle(control("lefty", -1.0), c);  // before it is plugged: stray
  EXPECT_EQ(hub.stats().strayEvents, 1u);
  hub.handle(add, c);
  ASSERT_NE(hub.engine("pad"), nullptr);
  const SourceId id = hub.engine("pad")->source();
  EXPECT_NE(id, kApiSource);
  c.apply({{{ch("AU26"), 3.0}}, std::nullopt, true, kApiSource, std::nullopt});
  hub.handle(control("lefty", -1.0), c);
  step();
  EXPECT_DOUBLE_EQ(c.target(ch("AU1L")), 5.0);
  EXPECT_EQ(status.back(), (std::pair<std::string, std::string>("mode", "direct")));

  DeviceEvent rm;
  rm.type = DeviceEvent::Type::Removed;
  rm.device = "pad";
  hub.handle(rm, c);
  EXPECT_EQ(hub.engine("pad"), nullptr);
  EXPECT_DOUBLE_EQ(c.target(ch("AU1L")), 0.0);   // released ...
  EXPECT_GT(c.current(ch("AU1L")), 2.0);          // ... smoothly, from where it was
  EXPECT_DOUBLE_EQ(c.target(ch("AU26")), 3.0);   // the API's AU is not the pad's to release
  step();
  EXPECT_EQ(status.back().second, "-");

  hub.handle(add, c);  // back again: same source, its mapping, the initial bank
  ASSERT_NE(hub.engine("pad"), nullptr);
  EXPECT_EQ(hub.engine("pad")->source(), id);
  EXPECT_EQ(hub.engine("pad")->bank().name, "upper");
  hub.handle(control("lefty", 0.55), c);
  step();
  EXPECT_NEAR(c.target(ch("AU4L")), 2.5, 1e-9);
  EXPECT_EQ(hub.stats().plugged, 2u);
  EXPECT_EQ(hub.stats().unplugged, 1u);
}

TEST(DeviceHub, DevicesWithoutAMappingAreIgnored) {
  DeviceHub hub({shippedMapping("fader-box-8.json")}, 60);
  AuController c;
  DeviceEvent add;
  add.type = DeviceEvent::Type::Added;
  add.device = "pad";
  add.info.kind = DeviceKind::Gamepad;
  hub.handle(add, c);
  EXPECT_EQ(hub.attachedCount(), 0u);
  EXPECT_EQ(hub.stats().unmatched, 1u);
}

TEST(MappingEngine, ChannelsTheFaceLacksAreSkippedNotFatal) {
  Rig r(shippedMapping("alfred-gamepad.json"));
  std::vector<bool> mask(channelCount(), true);
  mask[ch("AU43L")] = mask[ch("AU43R")] = false;
  r.c.setSupported(mask);
  const auto missing = r.e.unsupported(r.c);
  ASSERT_EQ(missing.size(), 2u);
  r.e.setControl("righttrigger", 1.0);  // AU43 in the upper bank
  r.e.setControl("lefttrigger", 1.0);   // AU6
  r.tick();
  EXPECT_DOUBLE_EQ(r.t("AU43L"), 0.0);
  EXPECT_DOUBLE_EQ(r.t("AU6L"), 5.0);  // the rest of the request still applies
}

// What a display (the control panel) reads: a control's last input, unknown
// until reported, and each split half's drive after its dead zone.
TEST(MappingEngine, DisplaysReadEachControlsInputAndDrive) {
  Rig r(shippedMapping("alfred-gamepad.json"));
  EXPECT_FALSE(r.e.controlInput("nosuchcontrol"));
  r.e.setControl("lefty", -0.55);  // up, half way past the dead zone
  r.tick();
  ASSERT_TRUE(r.e.controlInput("lefty"));
  EXPECT_DOUBLE_EQ(*r.e.controlInput("lefty"), -0.55);
  double up = -1, down = -1;
  for (const Binding& b : r.e.bank().bindings) {
    if (b.control != "lefty") continue;
    const bool toAu1 = !b.drives.empty() && channel(b.drives[0].channel).name == "AU1L";
    (toAu1 ? up : down) = r.e.bindingDrive(b);
  }
  EXPECT_NEAR(up, 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(down, 0.0);
}
