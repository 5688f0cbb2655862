// The facsrig command as a user runs it.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <string>

#include "support/run_command.hpp"
#include <thread>

namespace {

using facsrig::test::Result;

Result run(const std::string& args) { return facsrig::test::runFacsrig(args); }

}  // namespace

TEST(Cli, HelpListsTheOptions) {
  Result r = run("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* opt : {"--listen", "--seed", "--tick-hz", "--no-idle", "--log-level", "--headless", "--version"})
    EXPECT_NE(r.output.find(opt), std::string::npos) << opt;
}

TEST(Cli, Version) {
  Result r = run("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("facsrig " FACSRIG_VERSION), std::string::npos) << r.output;
}

TEST(Cli, BadOptionsFailClearly) {
  Result unknown = run("--frobnicate");
  EXPECT_NE(unknown.status, 0);
  EXPECT_NE(unknown.output.find("--frobnicate"), std::string::npos) << unknown.output;
  Result hz = run("--tick-hz 0");
  EXPECT_NE(hz.status, 0);
  EXPECT_NE(hz.output.find("--tick-hz"), std::string::npos) << hz.output;
  Result listen = run("--listen nowhere --duration 0.1");
  EXPECT_NE(listen.status, 0);
  EXPECT_NE(listen.output.find("--listen nowhere"), std::string::npos) << listen.output;
  Result level = run("--log-level loud");
  EXPECT_NE(level.status, 0);
  Result seed = run("--seed banana");
  EXPECT_NE(seed.status, 0);
  Result profile = run("--profile /nonexistent.json --duration 0.1");
  EXPECT_EQ(profile.status, 1);
  EXPECT_NE(profile.output.find("/nonexistent.json: cannot open file"), std::string::npos) << profile.output;
}

TEST(Cli, RunsAndStopsAfterDuration) {
  Result r = run("--listen 127.0.0.1:0 --duration 0.3 --seed 1");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("(loopback)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stopped after"), std::string::npos) << r.output;
}

TEST(Cli, NonLoopbackListenIsLoggedAsSuch) {
  Result r = run("--listen 0.0.0.0:0 --duration 0.2");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("NOT loopback"), std::string::npos) << r.output;
}

TEST(Cli, InterruptStopsCleanly) {
  // Wait for the rig to say it runs (its signal handling is set up by then),
  // rather than guessing with a sleep.
  int out[2];
  ASSERT_EQ(pipe(out), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    dup2(out[1], STDERR_FILENO);
    close(out[0]);
    execl(FACSRIG_BINARY, FACSRIG_BINARY, "--listen", "127.0.0.1:0", "--headless", "--no-devices", nullptr);
    _exit(127);
  }
  close(out[1]);
  std::string seen;
  char buf[256];
  while (seen.find("Ctrl-C stops") == std::string::npos) {
    const ssize_t n = read(out[0], buf, sizeof buf);
    if (n <= 0) break;
    seen.append(buf, std::size_t(n));
  }
  ASSERT_NE(seen.find("Ctrl-C stops"), std::string::npos) << seen;
  kill(pid, SIGINT);
  while (read(out[0], buf, sizeof buf) > 0) {}
  close(out[0]);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFEXITED(st)) << "killed by signal " << (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
  EXPECT_EQ(WEXITSTATUS(st), 0);
}
