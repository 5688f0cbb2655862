#include "render/helper_thread.hpp"

namespace facsrig::render {

HelperThread::HelperThread() : thread_([this] { loop(); }) {}

HelperThread::~HelperThread() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void HelperThread::runJob(const Job& f) {
  if (busy_.exchange(true)) {  // nested or concurrent: both halves here
    f(0);
    f(1);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = f;
    half_ = Half::Posted;
  }
  wake_.notify_one();
  std::exception_ptr error;
  try {
    f(0);
  } catch (...) {
    error = std::current_exception();
  }
  bool mine = false;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (half_ == Half::Posted) {
      half_ = Half::OnCaller;  // the helper has not started: no waiting for it
      mine = true;
    } else {
      done_.wait(lock, [this] { return half_ == Half::Done; });
      if (!error) error = helperError_;
    }
  }
  if (mine) {
    try {
      f(1);
    } catch (...) {
      if (!error) error = std::current_exception();
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = {};
    half_ = Half::None;
    helperError_ = nullptr;
  }
  busy_ = false;
  if (error) std::rethrow_exception(error);
}

void HelperThread::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || half_ == Half::Posted; });
    if (stop_) return;
    half_ = Half::OnHelper;
    const Job job = job_;
    lock.unlock();
    std::exception_ptr error;
    try {
      job(1);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    helperError_ = error;
    half_ = Half::Done;
    done_.notify_one();
  }
}

}  // namespace facsrig::render
