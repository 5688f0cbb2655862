// Test support for the stream plug-ins: free loopback ports, child processes
// (liblo's oscdump, python3 with liblo, a second facsrig) read line by line
// with generous timeouts, and waiting for conditions instead of sleeping.
#pragma once

#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "runtime/rig_runtime.hpp"

namespace facsrig::test {

// A UDP port free right now on 127.0.0.1 (for tools that need a number).
inline std::uint16_t freeUdpPort() {
  int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(fd);
  return ntohs(a.sin_port);
}

// The port at the end of a plug-in's status line ("127.0.0.1:40123").
inline std::uint16_t statusPort(const runtime::RigRuntime& rig, const std::string& key) {
  for (const auto& [k, v] : rig.status())
    if (k == key) return std::uint16_t(std::stoi(v.substr(v.rfind(':') + 1)));
  return 0;
}

template <class Pred>
bool waitUntil(Pred pred, int timeoutMs = 10000) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return pred();
}

// A child process whose stdout and stderr are read through a pipe.
class Child {
 public:
  explicit Child(const std::vector<std::string>& argv) {
    int out[2];
    if (pipe(out) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], STDOUT_FILENO);
      dup2(out[1], STDERR_FILENO);
      close(out[0]);
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execvp(args[0], args.data());
      _exit(127);
    }
    close(out[1]);
    fd_ = out[0];
    fcntl(fd_, F_SETFL, O_NONBLOCK);
  }
  ~Child() { stop(); }
  Child(const Child&) = delete;  // one owner kills and reaps the process
  Child& operator=(const Child&) = delete;
  // Reads until `text` has been seen (true) or the timeout / end of output.
  bool waitFor(const std::string& text, int timeoutMs = 10000) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    while (output_.find(text) == std::string::npos) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now()).count();
      if (left <= 0 || !readSome(int(left))) break;
    }
    return output_.find(text) != std::string::npos;
  }
  // Reads until `text` has been seen `n` times.
  bool waitForCount(const std::string& text, std::size_t n, int timeoutMs = 10000) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    while (count(text) < n && std::chrono::steady_clock::now() < end) readSome(20);
    return count(text) >= n;
  }
  std::size_t count(const std::string& text) const {
    std::size_t n = 0;
    for (auto at = output_.find(text); at != std::string::npos; at = output_.find(text, at + 1)) ++n;
    return n;
  }
  const std::string& output() const { return output_; }
  // Waits for the child to exit by itself (reading its output); its status.
  int finish(int timeoutMs = 20000) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    while (std::chrono::steady_clock::now() < end) {
      int st = 0;
      if (waitpid(pid_, &st, WNOHANG) == pid_) {
        while (readSome(0)) {}
        close(fd_);
        pid_ = -1;
        return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
      }
      readSome(10);
    }
    return stop();
  }
  // SIGTERM, then reaps; returns the exit status (-1 if killed by a signal).
  int stop() {
    if (pid_ <= 0) return -1;
    kill(pid_, SIGTERM);
    int st = 0;
    waitpid(pid_, &st, 0);
    while (readSome(0)) {}
    close(fd_);
    pid_ = -1;
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }

 private:
  bool readSome(int timeoutMs) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeoutMs) <= 0) return false;
    char buf[4096];
    const ssize_t n = read(fd_, buf, sizeof buf);
    if (n <= 0) return false;
    output_.append(buf, std::size_t(n));
    return true;
  }
  pid_t pid_ = -1;
  int fd_ = -1;
  std::string output_;
};

// Runs `body` (python3, after `setup`) over and over, 20 times a second,
// until the returned child is stopped: for a test that must see a value a
// sender's silence would release again, however late its thread runs.
inline Child pythonRepeating(const std::string& setup, const std::string& body) {
  std::string loop = "import time\n" + setup + "\nwhile True:\n";
  for (std::size_t at = 0; at < body.size();) {
    const std::size_t end = body.find('\n', at);
    loop += "  " + body.substr(at, end == std::string::npos ? std::string::npos : end - at + 1);
    at = end == std::string::npos ? body.size() : end + 1;
  }
  loop += "\n  time.sleep(0.05)\n";
  return Child({"/usr/bin/python3", "-c", loop});
}

// Runs a python3 script to the end; returns its output (stdout + stderr).
inline std::string runPython(const std::string& script) {
  char path[] = "/tmp/facsrig-stream-test-XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) return "mkstemp failed";
  (void)!write(fd, script.data(), script.size());
  close(fd);
  // Debian's interpreter: python3-liblo is built for it (a pyenv python3 on PATH lacks it).
  Child py({"/usr/bin/python3", path});
  const int status = py.finish();
  unlink(path);
  return py.output() + (status == 0 ? "" : "\n(python3 exit status " + std::to_string(status) + ")");
}

}  // namespace facsrig::test
