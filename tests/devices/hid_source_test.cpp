// HID devices through the mock backend: recorded reports drive the fader
// map; unplug releases, a hot-plug notice reopens; bad reports are counted.
#include <gtest/gtest.h>

#include "input/device_hub.hpp"
#include "devices/hid_source.hpp"
#include "devices/testing/mock_hid_backend.hpp"
#include "test_mappings.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::input;
using namespace facsrig::devices;
using namespace facsrig::test;

namespace {

DeviceInfo faderBox() {
  DeviceInfo d;
  d.kind = DeviceKind::Hid;
  d.vendorId = 0x16c0;
  d.productId = 0x27dd;
  d.name = "8-fader box";
  d.serial = "FB-0001";
  d.path = "/mock/hidraw0";
  d.usagePage = 1;
  d.usage = 4;
  d.interfaceNumber = 0;
  return d;
}

std::vector<std::uint8_t> faders(std::initializer_list<std::uint8_t> f, std::uint8_t buttons = 0) {
  std::vector<std::uint8_t> r(10, 0);  // report id 1, faders 1-8, buttons
  r[0] = 1;
  std::size_t i = 1;
  for (std::uint8_t v : f) r[i++] = v;
  r[9] = buttons;
  return r;
}

struct HidRig {
  std::shared_ptr<MockHidBackend> backend = std::make_shared<MockHidBackend>();
  std::shared_ptr<bool> hotplug = std::make_shared<bool>(false);
  AuController c;
  DeviceHub hub{{shippedMapping("fader-box-8.json")}, 60};
  HidSource* source = nullptr;
  HidRig() {
    const auto* ms = &hub.mappings();
    auto s = std::make_unique<HidSource>(backend, std::make_unique<MockHotplug>(hotplug),
                                         [ms](const DeviceInfo& d) { return findMapping(*ms, d) != nullptr; },
                                         /*rescanSeconds=*/1e9);  // only hot-plug notices rescan here
    source = s.get();
    hub.addSource(std::move(s));
  }
  void tick(int n = 1) {
    for (int i = 0; i < n; ++i) {
      hub.tick(c);
      c.tick();
    }
  }
  double t(const char* n) const { return c.target(ch(n)); }
  const MappingEngine* engine() const { return hub.engine(HidSource::keyOf([] {
    DeviceInfo d = faderBox();
    return d;
  }())); }
};

}  // namespace

TEST(HidSource, RecordedReportsDriveTheFaderMap) {
  HidRig r;
  r.backend->plug(faderBox());
  r.tick();
  ASSERT_EQ(r.hub.attachedCount(), 1u);
  ASSERT_NE(r.engine(), nullptr);
  // A recorded take: fader 1 up, fader 8 half, then fader 5 (smile) in steps.
  r.backend->push("/mock/hidraw0", faders({255, 0, 0, 0, 0, 0, 0, 128}));
  r.tick();
  EXPECT_DOUBLE_EQ(r.t("AU1L"), 5.0);
  EXPECT_NEAR(r.t("AU26"), 5.0 * (128.0 / 255 - 0.02) / 0.98, 1e-9);
  for (std::uint8_t v : {51, 102, 153, 204, 255}) r.backend->push("/mock/hidraw0", faders({255, 0, 0, 0, v, 0, 0, 128}));
  r.tick();  // five reports in one tick: the last one counts
  EXPECT_DOUBLE_EQ(r.t("AU12R"), 5.0);
  EXPECT_EQ(r.engine()->stats().reports, 6u);
}

TEST(HidSource, MalformedReportsAreIgnoredAndCounted) {
  HidRig r;
  r.backend->plug(faderBox());
  r.tick();
  r.backend->push("/mock/hidraw0", faders({200}));
  r.tick();
  const double au1 = r.t("AU1L");
  r.backend->push("/mock/hidraw0", {1, 0, 0});                          // short
  r.backend->push("/mock/hidraw0", {2, 0, 0, 0, 0, 0, 0, 0, 0, 0});     // report id the map does not describe
  r.backend->push("/mock/hidraw0", {1, 0, 0, 0, 0, 0, 0, 0, 0});        // one byte short
  r.tick();
  EXPECT_EQ(r.t("AU1L"), au1);
  EXPECT_EQ(r.engine()->stats().shortReports, 2u);
  EXPECT_EQ(r.engine()->stats().unknownReports, 1u);
  EXPECT_EQ(r.engine()->stats().reports, 1u);
}

TEST(HidSource, UnplugReleasesAndAHotplugNoticeReopens) {
  HidRig r;
  r.backend->plug(faderBox());
  r.tick();
  r.backend->push("/mock/hidraw0", faders({255, 255}));
  r.tick(3);
  ASSERT_DOUBLE_EQ(r.t("AU2L"), 5.0);
  r.backend->unplug("/mock/hidraw0");
  r.tick();
  EXPECT_EQ(r.hub.attachedCount(), 0u);
  EXPECT_EQ(r.t("AU1L"), 0.0);
  EXPECT_EQ(r.t("AU2L"), 0.0);
  EXPECT_GT(r.c.current(ch("AU2L")), 1.0);  // on its way down
  r.backend->plug(faderBox());               // back, but no notice yet: not rescanned
  r.tick();
  EXPECT_EQ(r.hub.attachedCount(), 0u);
  *r.hotplug = true;  // libusb says something arrived
  r.tick();
  ASSERT_EQ(r.hub.attachedCount(), 1u);
  EXPECT_EQ(r.backend->opens(), 2);
  r.backend->push("/mock/hidraw0", faders({0, 0, 0, 255}));
  r.tick();
  EXPECT_DOUBLE_EQ(r.t("AU6L"), 5.0);
  EXPECT_EQ(r.hub.stats().plugged, 2u);
}

TEST(HidSource, DevicesNoMappingWantsAreNotOpened) {
  HidRig r;
  DeviceInfo mouse = faderBox();
  mouse.productId = 0x0001;
  mouse.path = "/mock/hidraw1";
  r.backend->plug(mouse);
  r.tick();
  EXPECT_EQ(r.backend->opens(), 0);
  EXPECT_EQ(r.source->openCount(), 0u);
}

TEST(HidSource, AFailedOpenIsRetriedOnTheNextScan) {
  HidRig r;
  r.backend->setOpenFails(true);
  r.backend->plug(faderBox());
  r.tick();
  EXPECT_EQ(r.hub.attachedCount(), 0u);
  r.backend->setOpenFails(false);
  *r.hotplug = true;
  r.tick();
  EXPECT_EQ(r.hub.attachedCount(), 1u);
}

TEST(VidPid, ParsesHexPairsOnly) {
  std::uint16_t v = 0, p = 0;
  EXPECT_TRUE(parseVidPid("16c0:27dd", &v, &p));
  EXPECT_EQ(v, 0x16c0);
  EXPECT_EQ(p, 0x27dd);
  EXPECT_FALSE(parseVidPid("16c0", &v, &p));
  EXPECT_FALSE(parseVidPid("16c0:27ddx", &v, &p));
  EXPECT_FALSE(parseVidPid("zz:27dd", &v, &p));
}
