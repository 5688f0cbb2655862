#include "render/helper_thread.hpp"

namespace facsrig::render {

namespace {

// Runs one half; what it throws comes back instead of escaping.
template <class Job>
std::exception_ptr runHalf(const Job& job, int half) {
  try {
    job(half);
  } catch (...) {
    return std::current_exception();
  }
  return nullptr;
}

}  // namespace

HelperThread::HelperThread() : thread_([this] { loop(); }) {}

HelperThread::~HelperThread() {
  try {
    finish();
  } catch (...) {  // a background job's error with nobody left to take it
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void HelperThread::runJob(const Job& f) {
  if (busy_.exchange(true)) {  // nested, concurrent or a job out: both halves here
    const std::exception_ptr first = runHalf(f, 0), second = runHalf(f, 1);
    if (first || second) std::rethrow_exception(first ? first : second);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = f;
    half_ = Half::Posted;
  }
  wake_.notify_one();
  std::exception_ptr error = runHalf(f, 0);
  const std::exception_ptr second = collect(f);
  if (!error) error = second;
  busy_ = false;
  if (error) std::rethrow_exception(error);
}

std::exception_ptr HelperThread::collect(const Job& f) {
  std::exception_ptr error;
  bool mine = false;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (half_ == Half::Posted) {
      half_ = Half::OnCaller;  // the helper has not started: no waiting for it
      mine = true;
    } else {
      done_.wait(lock, [this] { return half_ == Half::Done; });
      error = helperError_;
    }
  }
  if (mine) error = runHalf(f, 1);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = {};
    half_ = Half::None;
    helperError_ = nullptr;
  }
  return error;
}

void HelperThread::startJob(const Job& f) {
  if (busy_.exchange(true)) {  // a run() in progress (here or on another thread): the job runs here
    f(1);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = f;
    half_ = Half::Posted;
  }
  started_ = true;
  wake_.notify_one();
}

void HelperThread::finish() {
  if (!started_) return;
  started_ = false;
  Job f;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    f = job_;
  }
  const std::exception_ptr error = collect(f);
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
    const std::exception_ptr error = runHalf(job, 1);
    lock.lock();
    helperError_ = error;
    half_ = Half::Done;
    done_.notify_one();
  }
}

}  // namespace facsrig::render
