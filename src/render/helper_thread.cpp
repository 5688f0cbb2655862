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

void HelperThread::run(const std::function<void(int)>& f) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &f;
    ++posted_;
  }
  wake_.notify_one();
  f(0);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return finished_ == posted_; });
  job_ = nullptr;
}

void HelperThread::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || finished_ != posted_; });
    if (stop_) return;
    const std::function<void(int)>* job = job_;
    lock.unlock();
    (*job)(1);
    lock.lock();
    finished_ = posted_;
    done_.notify_one();
  }
}

}  // namespace facsrig::render
