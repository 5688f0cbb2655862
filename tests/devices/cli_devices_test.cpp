// The facsrig binary: devices, hid-learn, --mapping errors, and a device
// replay end to end, read back over the real UDP API.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/run_command.hpp"
#include <thread>

#include "udp_client.hpp"

namespace {

using facsrig::test::Result;

Result run(const std::string& args) { return facsrig::test::runFacsrig(args); }

std::uint16_t freeUdpPort() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(fd);
  return ntohs(a.sin_port);
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = std::string(::testing::TempDir()) + name;
  std::ofstream(path) << text;
  return path;
}

const std::string kReplay = std::string(FACSRIG_DEVICE_DATA) + "/alfred.replay.jsonl";

}  // namespace

TEST(DevicesCli, HelpShowsTheDeviceOptions) {
  Result r = run("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* opt : {"--mapping", "--device-replay", "--no-devices", "--gamecontrollerdb", "devices", "hid-learn"})
    EXPECT_NE(r.output.find(opt), std::string::npos) << opt;
}

TEST(DevicesCli, DevicesListsWhatIsPluggedAndTheMatchingMapping) {
  Result r = run("devices --device-replay " + kReplay);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("Gamepads (SDL game controllers):"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("HID devices (hidapi):"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("045e:028e  \"Xbox 360 Controller\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("mapping: \"Alfred three banks"), std::string::npos) << r.output;
  // The fader box gets a mapping only when one is given.
  EXPECT_NE(r.output.find("16c0:27dd  \"8-fader box\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("mapping: none matches"), std::string::npos) << r.output;
  Result withBox = run("devices --device-replay " + kReplay + " --mapping " FACSRIG_MAPPINGS_DIR "/fader-box-8.json");
  EXPECT_NE(withBox.output.find("mapping: \"8-fader box\""), std::string::npos) << withBox.output;
}

TEST(DevicesCli, BadInputsAreRefusedWithTheirPlace) {
  const std::string bad = writeTemp("bad-map.json",
      R"({"facsrig_mapping": 1, "kind": "gamepad", "match": {"gamepad": "any"}, "banks": [{"name": "a", "bindings": [{"control": "lefty", "au": "AU100"}]}]})");
  Result r = run("--listen 127.0.0.1:0 --duration 0.2 --mapping " + bad);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(bad + ": /banks/0/bindings/0/au: unknown AU \"AU100\""), std::string::npos) << r.output;
  const std::string badReplay = writeTemp("bad.jsonl", "{\"t\": 0, \"device\": \"p\", \"control\": \"a\", \"value\": 1}\n");
  Result rp = run("--listen 127.0.0.1:0 --duration 0.2 --device-replay " + badReplay);
  EXPECT_EQ(rp.status, 1);
  EXPECT_NE(rp.output.find("--device-replay " + badReplay + ":1: /device:"), std::string::npos) << rp.output;
  Result db = run("--listen 127.0.0.1:0 --duration 0.2 --gamecontrollerdb /nonexistent/gamecontrollerdb.txt");
  EXPECT_EQ(db.status, 1);
  EXPECT_NE(db.output.find("--gamecontrollerdb /nonexistent/gamecontrollerdb.txt: "), std::string::npos) << db.output;
  Result learn = run("hid-learn banana");
  EXPECT_EQ(learn.status, 2);
  EXPECT_NE(learn.output.find("\"banana\" is not VID:PID"), std::string::npos) << learn.output;
  Result missing = run("hid-learn 1234:5678 --duration 0.1");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.output.find("no HID device 1234:5678 found"), std::string::npos) << missing.output;
}

TEST(DevicesCli, DeviceReplayEndToEndOverUdp) {
  const std::uint16_t port = freeUdpPort();
  const std::string log = std::string(::testing::TempDir()) + "replay-run.log";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    FILE* f = std::freopen(log.c_str(), "w", stderr);
    (void)f;
    const std::string listen = "127.0.0.1:" + std::to_string(port);
    execl(FACSRIG_BINARY, FACSRIG_BINARY, "--listen", listen.c_str(), "--no-devices", "--no-idle", "--seed", "1",
          "--device-replay", kReplay.c_str(), "--mapping", FACSRIG_MAPPINGS_DIR "/fader-box-8.json", "--duration", "20",
          nullptr);
    _exit(127);
  }
  facsrig::test::UdpClient client(port);
  nlohmann::json target;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  while (std::chrono::steady_clock::now() < deadline) {
    auto reply = client.request(R"({"cmd": "get"})", 500);
    if (reply) {
      const auto j = nlohmann::json::parse(*reply, nullptr, false);
      if (j.is_object() && j.value("ok", false)) {
        target = j["target"];
        if (target.value("AU26", 0.0) == 5.0 && target.value("AU15L", 0.0) == 5.0) break;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the rest of the replay (its last line at 0.85 s)
  kill(pid, SIGINT);
  int st = 0;
  waitpid(pid, &st, 0);
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0);
  EXPECT_EQ(target.value("AU26", 0.0), 5.0) << target.dump();   // the pad, in the lower bank
  EXPECT_EQ(target.value("AU15L", 0.0), 5.0) << target.dump();  // fader 6 of the box
  EXPECT_EQ(target.value("AU1L", 0.0), 0.0) << target.dump();   // brows raised and let go
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_NE(s.str().find("\"Xbox 360 Controller\" 045e:028e plugged in; mapping \"Alfred three banks"), std::string::npos) << s.str();
  EXPECT_NE(s.str().find("ignored a short report (2 bytes)"), std::string::npos) << s.str();
  EXPECT_NE(s.str().find("finished (10 events)"), std::string::npos) << s.str();
}
