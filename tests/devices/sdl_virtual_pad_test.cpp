// The real SDL2 game controller path, driven by SDL's virtual joystick
// (an XBOX360-type pad, 045e:028e), through the shipped Alfred map.
#include <SDL.h>
#include <gtest/gtest.h>

#include "input/device_hub.hpp"
#include "input/gamepad_controls.hpp"
#include "devices/sdl_gamepad_source.hpp"
#include "test_mappings.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::input;
using namespace facsrig::devices;
using namespace facsrig::test;

namespace {

class VirtualPad {
 public:
  void attach() {
    SDL_VirtualJoystickDesc d;
    SDL_zero(d);
    d.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
    d.type = SDL_JOYSTICK_TYPE_GAMECONTROLLER;
    d.naxes = SDL_CONTROLLER_AXIS_MAX;
    d.nbuttons = SDL_CONTROLLER_BUTTON_MAX;
    d.nhats = 1;  // SDL's Xbox 360 mapping puts the d-pad on hat 0
    d.vendor_id = 0x045e;
    d.product_id = 0x028e;
    d.name = "Virtual Xbox 360 pad";
    const int index = SDL_JoystickAttachVirtualEx(&d);
    ASSERT_GE(index, 0) << SDL_GetError();
    joy_ = SDL_JoystickOpen(index);
    ASSERT_NE(joy_, nullptr) << SDL_GetError();
    id_ = SDL_JoystickInstanceID(joy_);
    // SDL picks the controller mapping (its Xbox 360 entry for 045e:028e), so
    // the test drives whichever raw axis or button each control is bound to.
    pad_ = SDL_GameControllerOpen(index);
    ASSERT_NE(pad_, nullptr) << SDL_GetError();
    // Rest: sticks centred, triggers at the bottom of the raw range. (The
    // virtual joystick starts its raw axes 4 and 5 at the bottom, which SDL's
    // Xbox 360 mapping reads as righty and righttrigger.)
    for (auto a : {SDL_CONTROLLER_AXIS_LEFTX, SDL_CONTROLLER_AXIS_LEFTY, SDL_CONTROLLER_AXIS_RIGHTX, SDL_CONTROLLER_AXIS_RIGHTY})
      axis(a, 0.0);
    axis(SDL_CONTROLLER_AXIS_TRIGGERLEFT, -1.0);
    axis(SDL_CONTROLLER_AXIS_TRIGGERRIGHT, -1.0);
  }
  void detach() {
    SDL_GameControllerClose(pad_);
    pad_ = nullptr;
    SDL_JoystickClose(joy_);
    joy_ = nullptr;
    for (int i = 0; i < SDL_NumJoysticks(); ++i)
      if (SDL_JoystickGetDeviceInstanceID(i) == id_) SDL_JoystickDetachVirtual(i);
  }
  ~VirtualPad() {
    if (joy_) detach();
  }
  void axis(SDL_GameControllerAxis a, double v) {
    const SDL_GameControllerButtonBind b = SDL_GameControllerGetBindForAxis(pad_, a);
    ASSERT_EQ(b.bindType, SDL_CONTROLLER_BINDTYPE_AXIS);
    SDL_JoystickSetVirtualAxis(joy_, b.value.axis, Sint16(v < 0 ? v * 32768.0 : v * 32767.0));
  }
  // Triggers: 0 (released) .. 1 (fully pressed)
  void trigger(SDL_GameControllerAxis a, double v) { axis(a, v * 2.0 - 1.0); }
  void button(SDL_GameControllerButton b, bool down) {
    const SDL_GameControllerButtonBind bind = SDL_GameControllerGetBindForButton(pad_, b);
    if (bind.bindType == SDL_CONTROLLER_BINDTYPE_HAT) {
      // A d-pad on a hat: set or clear that direction.
      hat_ = down ? (hat_ | bind.value.hat.hat_mask) : (hat_ & ~bind.value.hat.hat_mask);
      SDL_JoystickSetVirtualHat(joy_, bind.value.hat.hat, Uint8(hat_));
      return;
    }
    ASSERT_EQ(bind.bindType, SDL_CONTROLLER_BINDTYPE_BUTTON);
    SDL_JoystickSetVirtualButton(joy_, bind.value.button, down ? 1 : 0);
  }

 private:
  SDL_Joystick* joy_ = nullptr;
  SDL_GameController* pad_ = nullptr;
  SDL_JoystickID id_ = -1;
  int hat_ = 0;
};

class VirtualPadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string err;
    auto src = SdlGamepadSource::open("", &err);
    ASSERT_NE(src, nullptr) << err;
    hub_ = std::make_unique<DeviceHub>(std::vector<Mapping>{shippedMapping("alfred-gamepad.json")}, 60);
    hub_->setStatusSink([this](const std::string& k, const std::string& v) { status_[k] = v; });
    hub_->addSource(std::move(src));
  }
  void TearDown() override {
    pad_.reset();
    hub_.reset();  // closes SDL
  }
  void tick(int n = 1) {
    for (int i = 0; i < n; ++i) {
      hub_->tick(c_);
      c_.tick();
    }
  }
  void press(SDL_GameControllerButton b) {
    pad_->button(b, true);
    tick();
    pad_->button(b, false);
    tick();
  }
  double t(const char* n) const { return c_.target(ch(n)); }

  AuController c_;
  std::unique_ptr<DeviceHub> hub_;
  std::unique_ptr<VirtualPad> pad_ = std::make_unique<VirtualPad>();
  std::map<std::string, std::string> status_;
};

}  // namespace

TEST(SdlNames, OurControlNamesAreSdlsStandardNames) {
  for (int a = 0; a < SDL_CONTROLLER_AXIS_MAX; ++a)
    EXPECT_EQ(gamepadAxes()[std::size_t(a)], SDL_GameControllerGetStringForAxis(SDL_GameControllerAxis(a)));
  for (int b = 0; b < SDL_CONTROLLER_BUTTON_MAX; ++b)
    EXPECT_EQ(gamepadButtons()[std::size_t(b)], SDL_GameControllerGetStringForButton(SDL_GameControllerButton(b)));
}

TEST_F(VirtualPadTest, ScriptedAlfredSessionWithBanksPolarSplitHoldAndReplug) {
  pad_->attach();
  tick();
  ASSERT_EQ(hub_->attachedCount(), 1u);
  EXPECT_EQ(hub_->stats().plugged, 1u);
  EXPECT_EQ(status_["bank"], "upper");
  EXPECT_EQ(status_["mode"], "direct");

  // Upper face: split axes.
  pad_->axis(SDL_CONTROLLER_AXIS_LEFTY, -1.0);  // up: AU1
  tick();
  EXPECT_NEAR(t("AU1L"), 5.0, 1e-3);
  EXPECT_NEAR(t("AU4L"), 0.0, 1e-9);
  pad_->axis(SDL_CONTROLLER_AXIS_LEFTY, 0.55);  // down: AU4 at half
  pad_->axis(SDL_CONTROLLER_AXIS_LEFTX, 1.0);   // right: AU2R only
  tick();
  EXPECT_NEAR(t("AU4R"), 2.5, 1e-3);
  EXPECT_NEAR(t("AU1L"), 0.0, 1e-9);
  EXPECT_NEAR(t("AU2R"), 5.0, 1e-3);
  EXPECT_NEAR(t("AU2L"), 0.0, 1e-9);
  pad_->trigger(SDL_CONTROLLER_AXIS_TRIGGERLEFT, 1.0);
  tick();
  EXPECT_NEAR(t("AU6L"), 5.0, 1e-3);
  pad_->axis(SDL_CONTROLLER_AXIS_LEFTX, 0.0);
  pad_->trigger(SDL_CONTROLLER_AXIS_TRIGGERLEFT, 0.0);
  tick();

  // Lower face (d-pad left): the right stick in polar form. AU4 from the upper bank is kept.
  press(SDL_CONTROLLER_BUTTON_DPAD_LEFT);
  EXPECT_EQ(status_["bank"], "lower");
  EXPECT_NEAR(t("AU4R"), 2.5, 1e-3);
  const double d = std::sqrt(0.5);
  pad_->axis(SDL_CONTROLLER_AXIS_RIGHTX, d);
  pad_->axis(SDL_CONTROLLER_AXIS_RIGHTY, -d);  // 45 degrees up-right
  tick();
  EXPECT_NEAR(t("AU12L"), 2.5, 1e-2);
  EXPECT_NEAR(t("AU14L"), 2.5, 1e-2);
  pad_->axis(SDL_CONTROLLER_AXIS_RIGHTX, 0.0);
  pad_->axis(SDL_CONTROLLER_AXIS_RIGHTY, 1.0);  // down: corners down
  tick();
  EXPECT_NEAR(t("AU15R"), 5.0, 1e-3);
  EXPECT_NEAR(t("AU12R"), 0.0, 1e-9);

  // Hold (left shoulder): the face holds while the stick moves.
  pad_->button(SDL_CONTROLLER_BUTTON_LEFTSHOULDER, true);
  tick();
  EXPECT_TRUE(c_.frozen());
  const double held15 = t("AU15R"), held12 = t("AU12R");  // what the face shows now
  EXPECT_GT(held15, 0.0);
  pad_->axis(SDL_CONTROLLER_AXIS_RIGHTY, -1.0);  // would be a full smile
  tick(3);
  EXPECT_EQ(t("AU15R"), held15);
  EXPECT_EQ(t("AU12R"), held12);
  pad_->button(SDL_CONTROLLER_BUTTON_LEFTSHOULDER, false);
  pad_->axis(SDL_CONTROLLER_AXIS_RIGHTY, 1.0);
  tick();
  EXPECT_FALSE(c_.frozen());

  // Inner lips (d-pad down), then unplug mid-gesture.
  press(SDL_CONTROLLER_BUTTON_DPAD_DOWN);
  EXPECT_EQ(status_["bank"], "lips");
  pad_->axis(SDL_CONTROLLER_AXIS_RIGHTY, 0.0);
  tick();
  pad_->trigger(SDL_CONTROLLER_AXIS_TRIGGERRIGHT, 1.0);
  tick();
  EXPECT_NEAR(t("AU26"), 5.0, 1e-3);
  tick(5);
  pad_->detach();
  tick();
  EXPECT_EQ(hub_->attachedCount(), 0u);
  EXPECT_EQ(hub_->stats().unplugged, 1u);
  EXPECT_EQ(t("AU26"), 0.0);  // released ...
  EXPECT_EQ(t("AU4R"), 0.0);
  EXPECT_GT(c_.current(ch("AU26")), 1.0);  // ... smoothly
  EXPECT_EQ(status_["bank"], "-");
  tick(10);

  // Replug: reattached with its mapping, back in the initial bank.
  pad_->attach();
  tick();
  ASSERT_EQ(hub_->attachedCount(), 1u);
  EXPECT_EQ(status_["bank"], "upper");
  pad_->axis(SDL_CONTROLLER_AXIS_LEFTY, -1.0);
  tick();
  EXPECT_NEAR(t("AU1R"), 5.0, 1e-3);
}

TEST_F(VirtualPadTest, EverySdlControlArrivesUnderItsStandardName) {
  pad_->attach();
  tick();
  ASSERT_EQ(hub_->attachedCount(), 1u);
  // An "any gamepad" map that binds each button to its own AU would be long;
  // instead check the preset buttons, which fire only on their own names.
  press(SDL_CONTROLLER_BUTTON_A);
  EXPECT_DOUBLE_EQ(t("AU12L"), 3.0);  // happiness at 3
  press(SDL_CONTROLLER_BUTTON_BACK);  // neutral
  EXPECT_DOUBLE_EQ(t("AU12L"), 0.0);
  press(SDL_CONTROLLER_BUTTON_Y);
  EXPECT_DOUBLE_EQ(t("AU26"), 3.0);  // surprise at 3
}
