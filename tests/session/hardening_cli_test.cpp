// Issue 15, as a user (or an attacker) meets it: the real binary, real files,
// real signals, real sockets. Hostile files are made here, not committed.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "net/udp_client.hpp"
#include "support/run_command.hpp"
#include "session/timeline.hpp"

namespace fs = std::filesystem;
using facsrig::test::Result;
using nlohmann::json;

namespace {

std::string temp(const std::string& name) {
  const std::string p = testing::TempDir() + "/hard_" + std::to_string(::getpid()) + "_" + name;
  fs::remove_all(p);
  return p;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

int freePort() {
  int probe = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(probe, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  socklen_t len = sizeof addr;
  ::getsockname(probe, reinterpret_cast<sockaddr*>(&addr), &len);
  ::close(probe);
  return ntohs(addr.sin_port);
}

// The live rig as a child process, recording to `rec`; `fileLimit` > 0 caps
// the size of files it may write (RLIMIT_FSIZE: a full disk without root).
struct LiveRig {
  pid_t pid = -1;
  int port = freePort();
  facsrig::test::UdpClient client{std::uint16_t(port)};

  LiveRig(const std::string& rec, std::vector<std::string> extra = {}, rlim_t fileLimit = 0) {
    pid = ::fork();
    if (pid != 0) return;
    if (fileLimit) {
      rlimit l{fileLimit, fileLimit};
      ::setrlimit(RLIMIT_FSIZE, &l);
    }
    const std::string listen = "127.0.0.1:" + std::to_string(port);
    std::vector<std::string> args{FACSRIG_BINARY, "--listen", listen, "--no-idle", "--no-devices", "--headless",
                                  "--log-level", "error", "--record", rec};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(FACSRIG_BINARY, argv.data());
    ::_exit(127);
  }
  bool serving() {
    for (int i = 0; i < 40; ++i)
      if (client.request(R"({"cmd":"help"})", 250)) return true;
    return false;
  }
  int wait() {
    int status = 0;
    ::waitpid(pid, &status, 0);
    pid = -1;
    return status;
  }
  ~LiveRig() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      wait();
    }
  }
};

std::string setRequest(int i) {
  return R"({"cmd":"set","aus":{"AU12":)" + std::to_string(i % 5) + R"(},"speed":0.)" + std::to_string(i % 9 + 1) +
         R"(,"merge":true})";
}

}  // namespace

// kill -9 right after the last acknowledgement (no tick waited for): every
// acknowledged set is in the file. Before, rows were written at the next tick.
TEST(Durability, KillDashNineLosesNoAcknowledgedSet) {
  const std::string rec = temp("kill9.csv");
  LiveRig rig(rec);
  ASSERT_TRUE(rig.serving());
  const int sets = 300;
  for (int i = 1; i <= sets; ++i) {
    auto r = rig.client.requestWithId(setRequest(i), i);
    ASSERT_TRUE(r);
    ASSERT_EQ(json::parse(*r)["recording"], "ok") << *r;
  }
  ::kill(rig.pid, SIGKILL);
  EXPECT_TRUE(WIFSIGNALED(rig.wait()));
  std::vector<std::string> warnings;
  auto t = facsrig::session::readTimelineFile(rec, &warnings);
  ASSERT_TRUE(std::holds_alternative<facsrig::session::Timeline>(t)) << std::get<std::string>(t);
  const auto& rows = std::get<facsrig::session::Timeline>(t).rows;
  ASSERT_EQ(rows.size(), std::size_t(sets)) << readAll(rec);
  for (int i = 1; i <= sets; ++i) {
    EXPECT_EQ(rows[std::size_t(i - 1)].speed, (i % 9 + 1) / 10.0) << i;
    EXPECT_EQ(rows[std::size_t(i - 1)].values.at(0).value, double(i % 5)) << i;
  }
  fs::remove(rec);
}

// Each signal that used to kill the rig with no end row now stops it
// cleanly; SIGPIPE is ignored (a closed pipe is a write error, not death).
TEST(Durability, EverySignalThatStopsTheRigLeavesACompleteRecording) {
  for (int sig : {SIGHUP, SIGUSR1, SIGALRM, SIGTERM, SIGINT, SIGPIPE}) {
    const std::string rec = temp("signal.csv");
    LiveRig rig(rec);
    ASSERT_TRUE(rig.serving()) << strsignal(sig);
    ASSERT_TRUE(rig.client.requestWithId(setRequest(1), 1));
    ::kill(rig.pid, sig);
    if (sig == SIGPIPE) {
      ASSERT_TRUE(rig.client.requestWithId(R"({"cmd":"get"})", 2)) << "SIGPIPE stopped the rig";
      ::kill(rig.pid, SIGTERM);
    }
    const int status = rig.wait();
    ASSERT_TRUE(WIFEXITED(status)) << strsignal(sig) << " killed the rig";
    EXPECT_EQ(WEXITSTATUS(status), 0) << strsignal(sig);
    const std::string text = readAll(rec);
    // The end row: a time and nothing else.
    const auto last = text.rfind('\n', text.size() - 2);
    ASSERT_NE(last, std::string::npos);
    EXPECT_EQ(text.substr(last + 1).find_first_not_of("0123456789."), text.substr(last + 1).find(','))
        << strsignal(sig) << ": " << text;
    EXPECT_EQ(text.substr(last + 1).find_first_not_of(",\n", text.substr(last + 1).find(',')), std::string::npos)
        << strsignal(sig) << ": " << text;
    fs::remove(rec);
  }
}

// A full disk (a 16 KiB file-size limit): the failure is in every reply and
// in `get`, and with --record-fail stop the rig stops itself, status 1.
TEST(Durability, AFailedRecordingIsLoudAndCanStopTheRig) {
  const std::string rec = temp("full.csv");
  {
    LiveRig rig(rec, {}, 16 << 10);
    ASSERT_TRUE(rig.serving());
    std::string state;
    for (int i = 1; i <= 2000 && state.rfind("failed", 0) != 0; ++i) {
      auto r = rig.client.requestWithId(setRequest(i), i);
      ASSERT_TRUE(r);
      state = json::parse(*r)["recording"].get<std::string>();
    }
    EXPECT_EQ(state, "failed: " + rec + ": write failed: File too large");
    auto g = rig.client.requestWithId(R"({"cmd":"get"})", 9999);
    ASSERT_TRUE(g);
    EXPECT_EQ(json::parse(*g)["recording"], state);
    ::kill(rig.pid, SIGTERM);
    const int status = rig.wait();
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 1);  // a run whose recording failed did not succeed
  }
  fs::remove(rec);
  {
    LiveRig rig(rec, {"--record-fail", "stop"}, 16 << 10);
    ASSERT_TRUE(rig.serving());
    for (int i = 1; i <= 2000; ++i)
      if (!rig.client.requestWithId(setRequest(i), i, 200)) break;  // it stops by itself
    const int status = rig.wait();
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 1);
  }
  fs::remove(rec);
}

// What is not a regular file is refused at once, with the reason and the file.
TEST(FileInputs, DirectoriesFifosAndDevicesAreRefusedByName) {
  const std::string dir = temp("dir");
  fs::create_directory(dir);
  const std::string fifo = temp("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string isDir = dir + ": cannot open file: Is a directory";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--headless --duration 0.1 --listen 127.0.0.1:0 --profile " + dir, "facsrig: " + isDir},
      {"--headless --duration 0.1 --listen 127.0.0.1:0 --mapping " + dir, isDir},
      {"play --listen 127.0.0.1:0 --openface " + dir, "facsrig play: " + isDir},
      {"play --listen 127.0.0.1:0 " + fifo, "facsrig play: " + fifo + ": cannot open file: Is a FIFO (named pipe), not a regular file"},
      {"heatmap /dev/zero --out " + temp("z.png"), "facsrig heatmap: /dev/zero: cannot open file: Is a character device, not a regular file"},
      {"inspect /dev/zero", "facsrig inspect: /dev/zero: cannot open file: Is a character device, not a regular file"},
      {"--headless --duration 0.1 --listen 127.0.0.1:0 --device-replay " + fifo, fifo + ": cannot open file: Is a FIFO"},
  };
  for (const auto& [args, message] : cases) {
    Result r = facsrig::test::runFacsrig(args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  }
  fs::remove_all(dir);
  fs::remove(fifo);
}

// Times are bounded where they are read, and a heat map is bounded in cost.
TEST(FileInputs, TimesAndDurationsAreBounded) {
  const std::string of = temp("of.csv"), csv = temp("far.csv"), week = temp("week.csv");
  std::ofstream(of) << "frame,face_id,timestamp,confidence,success,AU12_r\n1,0,0,0.98,1,1\n2,0,1e15,0.98,1,2\n";
  std::ofstream(csv) << "time,AU12\n0,1\n1e300,2\n";
  std::ofstream(week) << "time,AU12\n0,1\n604800,\n";  // 22 bytes: valid, but a week long
  Result r = facsrig::test::runFacsrig("heatmap " + of + " --out " + temp("a.png"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(of + ":3:5: column timestamp: must be seconds in [0, 604800], got \"1e15\""), std::string::npos)
      << r.output;
  r = facsrig::test::runFacsrig("play --listen 127.0.0.1:0 " + csv);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(csv + ":3:1: field time: time must be 0 to 604800 seconds, got \"1e300\""), std::string::npos)
      << r.output;
  r = facsrig::test::runFacsrig("heatmap " + week + " --out " + temp("b.png"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(week + ": lasts 604800 s; an activation map covers at most 14400 s"), std::string::npos)
      << r.output;
  for (const auto& f : {of, csv, week}) fs::remove(f);
}
