// hid-learn's loop over the mock backend: what it prints and the skeleton it writes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "app/hid_learn.hpp"
#include "input/mapping.hpp"
#include "devices/testing/mock_hid_backend.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::app;
using namespace facsrig::input;
using namespace facsrig::devices;

TEST(HidLearn, ShowsChangedBitsAndWritesASkeleton) {
  MockHidBackend b;
  DeviceInfo d;
  d.vendorId = 0x16c0;
  d.productId = 0x27dd;
  d.name = "box";
  d.path = "/mock/hidraw0";
  b.plug(d);
  b.push(d.path, {1, 0, 0, 0});     // rest
  b.push(d.path, {1, 0, 0x80, 0});  // the user moves a fader ...
  b.push(d.path, {1, 0, 0xff, 0});
  b.push(d.path, {1, 0, 0xff, 0x01});  // ... and presses a button
  const std::string out = std::string(::testing::TempDir()) + "hid-learn-skeleton.json";
  int polls = 0;
  std::ostringstream o, e;
  HidLearnOptions opt;
  opt.vendorId = 0x16c0;
  opt.productId = 0x27dd;
  opt.output = out;
  ASSERT_EQ(runHidLearn(b, opt, o, e, [&] { return ++polls < 10; }), 0) << e.str();
  const std::string text = o.str();
  EXPECT_NE(text.find("numbered: byte 0 is the report id"), std::string::npos) << text;
  EXPECT_NE(text.find("report 1 byte 2: 00 -> 80 (bit 7)"), std::string::npos) << text;
  EXPECT_NE(text.find("report 1 byte 3: 00 -> 01 (bit 0)"), std::string::npos) << text;
  EXPECT_NE(text.find("fader1: report 1 byte 2 bit 0, 8 bits"), std::string::npos) << text;
  EXPECT_NE(text.find("button2: report 1 byte 3 bit 0, 1 bits"), std::string::npos) << text;
  auto m = loadMapping(out);
  ASSERT_TRUE(std::holds_alternative<Mapping>(m)) << std::get<std::string>(m);
  EXPECT_EQ(std::get<Mapping>(m).fields.size(), 2u);
  std::remove(out.c_str());
}

TEST(HidLearn, AMissingDeviceIsNamed) {
  MockHidBackend b;
  std::ostringstream o, e;
  HidLearnOptions opt;
  opt.vendorId = 0x1234;
  opt.productId = 0x5678;
  EXPECT_EQ(runHidLearn(b, opt, o, e, [] { return false; }), 1);
  EXPECT_EQ(e.str(), "facsrig hid-learn: no HID device 1234:5678 found (see `facsrig devices`)\n");
}
