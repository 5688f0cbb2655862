// One helper thread for work split in two: the caller runs half 0, the
// helper half 1, and run() returns when both are done. Morph blending and
// skinning use it for their vertex ranges: the main thread prepares a frame
// alone (llvmpipe's rasteriser threads idle until the frame is drawn), so the
// second core is free then. Halves must touch disjoint data.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>

namespace facsrig::render {

class HelperThread {
 public:
  HelperThread();
  ~HelperThread();
  HelperThread(const HelperThread&) = delete;
  HelperThread& operator=(const HelperThread&) = delete;

  // f(1) on the helper while f(0) runs here; returns when both returned.
  void run(const std::function<void(int half)>& f);

 private:
  void loop();

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* job_ = nullptr;
  std::uint64_t posted_ = 0, finished_ = 0;
  bool stop_ = false;
  std::thread thread_;  // last: starts after the members it uses
};

}  // namespace facsrig::render
