// One helper thread for work split in two: the caller runs half 0, the
// helper half 1, and run() returns when both are done. Morph blending and
// skinning use it for their vertex ranges: the main thread prepares a frame
// alone (llvmpipe's rasteriser threads idle until the frame is drawn), so the
// second core is usually free then. Halves must touch disjoint data.
//
// If the helper has not started half 1 by the time half 0 is done (its core
// is busy, say with a PNG encoder), the caller runs half 1 itself. A call
// made while another is in progress (from a second thread, or nested inside
// a half) runs both halves on its own thread, so nothing is lost or waits
// on itself. An exception from either half reaches the caller after both
// halves have finished.
#pragma once

#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>

namespace facsrig::render {

class HelperThread {
 public:
  HelperThread();
  ~HelperThread();
  HelperThread(const HelperThread&) = delete;
  HelperThread& operator=(const HelperThread&) = delete;

  // f(1) on the helper while f(0) runs here; returns when both returned.
  // `f` is any callable taking the half; it is used in place, not copied.
  template <class F>
  void run(F&& f) {
    using Callable = std::remove_reference_t<F>;
    runJob(Job{const_cast<void*>(static_cast<const void*>(&f)),
             [](void* g, int half) { (*static_cast<Callable*>(g))(half); }});
  }

  // One job in the background: f() on the helper while the caller goes on,
  // until finish(), which waits for it (or runs it, if the helper has not
  // started it) and rethrows what it threw. `f` is used in place: it must
  // live until finish(). start() and finish() belong to one thread (the
  // owner's; not from inside the job). start() first finishes a job still
  // out (and so may throw its error before posting the new one); called
  // while a run() is in progress, it runs f() there and then, and what f
  // throws comes from start(). While a job is out, run() does both halves
  // on the caller's thread.
  template <class F>
  void start(F& f) {
    finish();
    startJob(Job{static_cast<void*>(&f), [](void* g, int) { (*static_cast<F*>(g))(); }});
  }
  void finish();

 private:
  // Half 1 of the job in hand: waiting for the helper, taken by it or by the
  // caller, or done by the helper.
  enum class Half { None, Posted, OnHelper, OnCaller, Done };
  struct Job {
    void* callable;
    void (*call)(void* callable, int half);
    void operator()(int half) const { call(callable, half); }
  };
  void runJob(const Job& job);
  void startJob(const Job& job);
  // Waits for half 1 of the posted job (or runs it here); returns its error.
  std::exception_ptr collect(const Job& job);
  void loop();

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  Job job_{};
  Half half_ = Half::None;
  std::exception_ptr helperError_;
  bool stop_ = false;
  std::atomic<bool> busy_{false};  // a run() or a started job is in progress
  bool started_ = false;           // a start()ed job is out (the caller's thread only)
  std::thread thread_;             // last: starts after the members it uses
};

}  // namespace facsrig::render
