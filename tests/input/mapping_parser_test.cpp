// Mapping files: the shipped ones load; bad ones are refused with the file,
// the JSON path and the reason, and nothing of them is used.
#include <gtest/gtest.h>

#include "test_mappings.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::test;
using namespace facsrig::input;

namespace {
// A valid HID mapping to break in one place per test.
std::string hid(const std::string& fields, const std::string& bindings = R"([{"control": "f1", "au": "AU12"}])",
                int size = 4, int id = 1) {
  return R"({"facsrig_mapping": 1, "kind": "hid", "match": {"vid": "16c0", "pid": "27dd"},
             "hid": {"reports": [{"id": )" + std::to_string(id) + R"(, "size": )" + std::to_string(size) +
         R"(, "fields": )" + fields + R"(}]},
             "banks": [{"name": "main", "bindings": )" + bindings + "}]}";
}
std::string pad(const std::string& banks, const std::string& actions = "[]") {
  return R"({"facsrig_mapping": 1, "kind": "gamepad", "match": {"gamepad": "any"}, "actions": )" + actions +
         R"(, "banks": )" + banks + "}";
}
void expectError(const std::string& text, const std::string& path, const std::string& reason) {
  const std::string e = mappingError(text);
  EXPECT_EQ(e.rfind("bad.json: " + path + ": ", 0), 0u) << e;
  EXPECT_NE(e.find(reason), std::string::npos) << e;
}
}  // namespace

TEST(MappingFiles, ShippedMappingsLoad) {
  for (const char* f : {"alfred-gamepad.json", "emotion-wheel.json", "fader-box-8.json", "data-glove-5.json"}) {
    SCOPED_TRACE(f);
    Mapping m = shippedMapping(f);
    EXPECT_FALSE(m.banks.empty());
  }
  Mapping alfred = shippedMapping("alfred-gamepad.json");
  ASSERT_EQ(alfred.banks.size(), 3u);
  EXPECT_EQ(alfred.banks[0].name, "upper");
  EXPECT_EQ(alfred.banks[1].name, "lower");
  EXPECT_EQ(alfred.banks[2].name, "lips");
  EXPECT_TRUE(alfred.match.anyGamepad);
  Mapping glove = shippedMapping("data-glove-5.json");
  EXPECT_EQ(glove.fields.size(), 6u);
  EXPECT_EQ(glove.reports.at(0).id, 0);
}

TEST(MappingFiles, SyntaxErrorsGiveLineAndColumn) {
  const std::string e = mappingError("{\n  \"facsrig_mapping\": 1,\n  \"kind\": \"hid\" \"match\"\n}");
  EXPECT_EQ(e.rfind("bad.json: line 3, column", 0), 0u) << e;
}

TEST(MappingFiles, UnknownKeysAreRefusedWherever) {
  expectError(pad(R"([{"name": "a", "bindings": [], "colour": 1}])"), "/banks/0/colour", "unknown key");
  expectError(pad(R"([{"name": "a", "bindings": [{"control": "lefty", "au": "AU1", "deadzon": 0.1}]}])"),
              "/banks/0/bindings/0/deadzon", "unknown key");
  expectError(hid(R"({"f1": {"byte": 1, "bitz": 2}})"), "/hid/reports/0/fields/f1/bitz", "unknown key");
  expectError(R"({"facsrig_mapping": 1, "kind": "gamepad", "match": {"gamepad": "any"}, "banks": [], "x": 1})", "/x", "unknown key");
}

TEST(MappingFiles, UnknownControlsAndAusAreNamed) {
  expectError(pad(R"([{"name": "a", "bindings": [{"control": "lx", "au": "AU1"}]}])"), "/banks/0/bindings/0/control",
              "unknown gamepad control \"lx\"");
  expectError(pad(R"([{"name": "a", "bindings": [{"control": "lefty", "au": "AU99"}]}])"), "/banks/0/bindings/0/au",
              "unknown AU \"AU99\"");
  expectError(pad(R"([{"name": "a", "bindings": [{"control": "a", "aus": {"AU12": 3, "AU26L": 2}}]}])"),
              "/banks/0/bindings/0/aus/AU26L", "unknown AU");
  expectError(hid(R"({"f1": {"byte": 1}})", R"([{"control": "f2", "au": "AU12"}])"), "/banks/0/bindings/0/control",
              "not a field of /hid/reports (fields: f1)");
  expectError(pad(R"([{"name": "a", "bindings": [{"control": "lefttrigger", "split": {"negative": {"au": "AU1"}}}]}])"),
              "/banks/0/bindings/0/split", "not a centred axis");
}

TEST(MappingFiles, HidFieldsMustFitAndNotOverlap) {
  expectError(hid(R"({"f1": {"byte": 1, "bits": 16}, "f2": {"byte": 2, "bits": 8}})"), "/hid/reports/0/fields/f2",
              "overlaps field \"f1\" (bits 8-23 of report 1)");
  expectError(hid(R"({"f1": {"byte": 3, "bits": 16}})"), "/hid/reports/0/fields/f1",
              "out of range: bits 24-39 but report 1 is 4 bytes (bits 0-31)");
  expectError(hid(R"({"f1": {"byte": 0}})"), "/hid/reports/0/fields/f1/byte", "byte 0 of a numbered report is the report id");
  expectError(hid(R"({"f1": {"byte": 1, "bit": 8}})"), "/hid/reports/0/fields/f1/bit", "out of range 0-7: 8");
  expectError(hid(R"({"f1": {"byte": 1, "bits": 8, "logical": [0, 1023]}})"), "/hid/reports/0/fields/f1/logical/1",
              "out of range 0 to 255: 1023");
  // Unnumbered reports start their fields at byte 0.
  EXPECT_EQ(mappingError(hid(R"({"f1": {"byte": 0}})", R"([{"control": "f1", "au": "AU12"}])", 4, 0)), "(accepted)");
}

TEST(MappingFiles, ReferencesAndConflictsAreChecked) {
  expectError(pad(R"([{"name": "a", "bindings": []}])", R"([{"control": "dpup", "action": "bank", "bank": "zz"}])"),
              "/actions/0/bank", "no bank named \"zz\"");
  expectError(pad(R"([{"name": "a", "bindings": [{"control": "a", "au": "AU12"}]}])",
                  R"([{"control": "a", "action": "neutral"}])"),
              "/banks/0/bindings/0/control", "already used by /actions/0");
  expectError(pad(R"([{"name": "a", "bindings": []}])", R"([{"control": "a", "action": "preset", "preset": "glee"}])"),
              "/actions/0/preset", "unknown emotion or preset \"glee\"");
  expectError(pad(R"([{"name": "a", "bindings": []}])", R"([{"control": "a", "action": "dance"}])"), "/actions/0/action",
              "unknown action \"dance\"");
  expectError(pad(R"([{"name": "a", "bindings": []}, {"name": "a", "bindings": []}])"), "/banks/1/name", "two banks named");
  expectError(pad(R"([{"name": "a", "mode": "emotion-blend", "bindings": [{"control": "a", "au": "AU12"}]}])"), "/banks/0/bindings",
              "needs a wheel of emotions");
  expectError(pad(R"([{"name": "a", "mode": "emotion-modify"}])"), "/banks/0/emotion", "missing");
  expectError(R"({"facsrig_mapping": 1, "kind": "gamepad", "match": {}, "banks": [{"name": "a"}]})", "/match", "says no device");
  expectError(R"({"facsrig_mapping": 2, "kind": "gamepad", "match": {"gamepad": "any"}, "banks": [{"name": "a"}]})",
              "/facsrig_mapping", "unsupported version");
}

TEST(MappingFiles, TransformValuesAreRangeChecked) {
  expectError(pad(R"([{"name": "a", "bindings": [{"control": "lefty", "au": "AU1", "deadzone": 1.5}]}])"),
              "/banks/0/bindings/0/deadzone", "out of range 0 to 0.95: 1.5");
  expectError(pad(R"([{"name": "a", "bindings": [{"control": "a", "au": "AU1", "curve": [[0, 0], [0.5, 0.2]]}]}])"),
              "/banks/0/bindings/0/curve", "start at x = 0 and end at x = 1");
  expectError(pad(R"([{"name": "a", "bindings": [{"control": "a", "au": "AU1", "max": 9}]}])"), "/banks/0/bindings/0/max",
              "out of range -5 to 5: 9");
  expectError(pad(R"([{"name": "a", "bindings": [{"control": "a", "au": "AU1", "latch": true, "hold": true}]}])"),
              "/banks/0/bindings/0/hold", "exclude each other");
}

TEST(MappingFiles, MissingFileIsNamed) {
  auto m = loadMapping("/nonexistent/map.json");
  ASSERT_TRUE(std::holds_alternative<std::string>(m));
  EXPECT_EQ(std::get<std::string>(m), "/nonexistent/map.json: cannot open file: No such file or directory");
}

TEST(MappingFiles, MatchingPrefersTheMostSpecific) {
  std::vector<Mapping> ms{shippedMapping("alfred-gamepad.json"),
                          mappingFrom(R"({"facsrig_mapping": 1, "kind": "gamepad", "match": {"vid": "054c", "name": "*DualSense*"},
                                          "banks": [{"name": "a"}]})"),
                          shippedMapping("fader-box-8.json")};
  DeviceInfo xbox{"k1", DeviceKind::Gamepad, 0x045e, 0x028e, "Xbox 360 Controller", "", "", "", "", 0, 0, -1};
  DeviceInfo ds{"k2", DeviceKind::Gamepad, 0x054c, 0x0ce6, "Sony DualSense Wireless Controller", "", "", "", "", 0, 0, -1};
  DeviceInfo box{"k3", DeviceKind::Hid, 0x16c0, 0x27dd, "faders", "", "", "", "", 0, 0, 0};
  DeviceInfo other{"k4", DeviceKind::Hid, 0x16c0, 0x27de, "x", "", "", "", "", 0, 0, 0};
  EXPECT_EQ(findMapping(ms, xbox), &ms[0]);
  EXPECT_EQ(findMapping(ms, ds), &ms[1]);
  EXPECT_EQ(findMapping(ms, box), &ms[2]);
  EXPECT_EQ(findMapping(ms, other), nullptr);
  EXPECT_TRUE(globMatch("*dual?ense*", "Sony DualSense Wireless"));
  EXPECT_FALSE(globMatch("*xbox", "Xbox 360"));
}
