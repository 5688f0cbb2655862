// `facsrig check`: each kind of file, good and bad, through the real binary;
// the messages are the loaders' own (the ones the commands print).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/run_command.hpp"
#include "test_glb.hpp"

using facsrig::test::Result;
using facsrig::test::runFacsrig;

namespace {

const std::string kSrc = FACSRIG_SOURCE_DIR;

std::string write(const std::string& name, const std::string& text) {
  const std::string path = facsrig::test::tempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

bool has(const Result& r, const std::string& s) { return r.output.find(s) != std::string::npos; }

}  // namespace

TEST(Check, GoodMappingsFromContent) {
  const std::string box = FACSRIG_APP_DATA "/fader4.json";
  Result r = runFacsrig("check " + box + " " + kSrc + "/mappings/alfred-gamepad.json");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has(r, box + ": mapping \"4-fader box\" (hid, 2 bank(s), 8 binding(s), 2 global action(s))")) << r.output;
  EXPECT_TRUE(has(r, "2 files: 2 ok, 0 with errors")) << r.output;
  // Named anything: the kind comes from "facsrig_mapping".
  std::ifstream in(box);
  const std::string copy = write("box.txt", std::string(std::istreambuf_iterator<char>(in), {}));
  EXPECT_EQ(runFacsrig("check " + copy).status, 0);
}

TEST(Check, BadMappingGivesTheMappingLoadersMessage) {
  const std::string bad = write("bad_map.json", R"({"facsrig_mapping": 1, "name": "x", "kind": "hid",
    "match": {"vid": "1209", "pid": "0001"}, "hid": {"reports": [{"id": 0, "size": 2, "fields": {"f1": {"byte": 0, "bits": 8}}}]},
    "banks": [{"name": "a", "bindings": [{"control": "f9", "au": "AU12"}]}]})");
  Result r = runFacsrig("check " + bad);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(has(r, "facsrig check: " + bad + ": /banks/0/bindings/0/control")) << r.output;
  // The same words the rig says for --mapping.
  Result rig = runFacsrig("--headless --no-devices --mapping " + bad + " --duration 0.1 --listen 127.0.0.1:0");
  EXPECT_EQ(rig.status, 1);
  const auto line = rig.output.substr(rig.output.find(bad + ": /banks"));
  EXPECT_TRUE(has(r, line.substr(0, line.find('\n')))) << r.output << "\n---\n" << rig.output;
}

TEST(Check, BrokenJsonNamesLineAndColumn) {
  const std::string bad = write("broken.json", "{\"facsrig_mapping\": 1,\n  \"name\": }\n");
  Result r = runFacsrig("check " + bad);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(has(r, bad + ": line 2")) << r.output;
}

TEST(Check, Profiles) {
  Result good = runFacsrig("check " + kSrc + "/assets/profiles/arkit.json " + kSrc + "/assets/profiles/openfacs.json");
  EXPECT_EQ(good.status, 0) << good.output;
  EXPECT_TRUE(has(good, "arkit.json: rig profile")) << good.output;
  const std::string bad = write("bad_profile.json", R"({"format": "facsrig-profile/1", "channels": {"AU99": {"targets": {"x": 1}}}})");
  Result r = runFacsrig("check " + bad);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(has(r, "facsrig check: " + bad + ": /channels/AU99")) << r.output;
}

TEST(Check, Timelines) {
  Result good = runFacsrig("check " + kSrc + "/examples/surprise_then_smile.csv " + kSrc + "/examples/emfacs_envelopes.json");
  EXPECT_EQ(good.status, 0) << good.output;
  EXPECT_TRUE(has(good, "surprise_then_smile.csv: timeline (")) << good.output;
  const std::string bad = write("bad_timeline.csv", "time,AU12\n0,3\n0.5,seven\n");
  Result r = runFacsrig("check " + bad);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(has(r, "facsrig check: " + bad + ":3")) << r.output;
  const std::string badJson = write("bad_timeline.json", R"({"rows": [{"time": "soon", "aus": {"AU12": 3}}]})");
  r = runFacsrig("check " + badJson);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(has(r, badJson + ": /rows/0")) << r.output;
}

TEST(Check, OpenFaceCsvs) {
  Result good = runFacsrig("check " + kSrc + "/tests/data/session/openface_messy.csv");
  EXPECT_EQ(good.status, 0) << good.output;
  EXPECT_TRUE(has(good, "openface_messy.csv: OpenFace CSV (6 frames, 3 used")) << good.output;
  const std::string bad = write("bad_of.csv", "frame, face_id, timestamp, confidence, success, AU12_r\n1, 0, 0.0, 0.9, 1, 1.5\n2, 0, zero, 0.9, 1, 2\n");
  Result r = runFacsrig("check " + bad);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(has(r, "facsrig check: " + bad + ":3")) << r.output;
}

TEST(Check, DeviceReplays) {
  Result good = runFacsrig("check " FACSRIG_APP_DATA "/take_hold.jsonl");
  EXPECT_EQ(good.status, 0) << good.output;
  EXPECT_TRUE(has(good, "take_hold.jsonl: device replay (19 events, 1 plug-in(s)")) << good.output;
  const std::string bad = write("bad.jsonl", "{\"t\": 0, \"device\": \"x\", \"report\": \"00\"}\n");
  Result r = runFacsrig("check " + bad);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(has(r, bad + ":1: /device: \"x\" is not plugged in")) << r.output;
}

TEST(Check, Models) {
  facsrig::test::PanelScene s;
  s.targets = {"mouthSmileLeft", "jawOpen"};
  s.panelMoves = {{0.1f, 0, 0}, {0, 0.1f, 0}};
  const std::string glb = facsrig::test::tempDir() + "/two_shapes.glb";
  ASSERT_TRUE(facsrig::test::writeFile(glb, facsrig::test::panelGlb(s)));
  Result good = runFacsrig("check " + glb);
  EXPECT_EQ(good.status, 0) << good.output;
  EXPECT_TRUE(has(good, glb + ": glTF model (")) << good.output;
  // Against a generic profile: how much of it the model can show.
  Result cov = runFacsrig("check --profile arkit " + glb);
  EXPECT_EQ(cov.status, 0) << cov.output;
  EXPECT_TRUE(has(cov, "note: profile arkit on " + glb + ": ")) << cov.output;
  const std::string junk = write("junk.glb", "glTF but not really");
  Result r = runFacsrig("check " + junk);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(has(r, "facsrig check: " + junk)) << r.output;
}

TEST(Check, MissingFilesUnknownKindsAndMixedResults) {
  Result r = runFacsrig("check /nonexistent/map.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r, "facsrig check: /nonexistent/map.json: cannot open file: No such file or directory")) << r.output;
  const std::string what = write("what.json", R"({"hello": 1})");
  r = runFacsrig("check " + what);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r, "cannot tell what kind of file this is")) << r.output;
  r = runFacsrig("check --kind timeline " + what);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r, what + ":")) << r.output;
  r = runFacsrig("check " FACSRIG_APP_DATA "/fader4.json /nonexistent/x.csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r, "2 files: 1 ok, 1 with errors")) << r.output;
  EXPECT_EQ(runFacsrig("check").status, 106);  // CLI11: FILE is required
}

TEST(Help, EveryCommandEndsWithExamplesAndItsDocsPage) {
  for (const char* cmd : {"", "render", "inspect", "bench", "play", "heatmap", "devices", "hid-learn", "check"}) {
    Result r = runFacsrig(std::string(cmd) + " --help");
    EXPECT_EQ(r.status, 0) << cmd;
    EXPECT_TRUE(has(r, "\nExamples:\n  facsrig ")) << cmd << ": " << r.output;
    EXPECT_TRUE(has(r, "Documentation: ")) << cmd;
    EXPECT_TRUE(has(r, ".md")) << cmd;
  }
}

TEST(Version, SaysWhereTheDataComesFrom) {
  Result r = runFacsrig("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_TRUE(has(r, "facsrig " FACSRIG_VERSION "\ndata: ")) << r.output;
  EXPECT_TRUE(has(r, "($FACSRIG_ASSETS)")) << r.output;  // the tests set it
  r = runFacsrig("--version", "env -u FACSRIG_ASSETS -u FACSRIG_MAPPINGS ");
  EXPECT_TRUE(has(r, "data: " + kSrc + "/assets (build tree (")) << r.output;
  EXPECT_TRUE(has(r, "mappings: " + kSrc + "/mappings")) << r.output;
}
