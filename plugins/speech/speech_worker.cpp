#include "plugins/speech/speech_worker.hpp"

#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>

namespace facsrig::plugins::speech {

namespace {
constexpr std::size_t kMaxDone = 8;
constexpr int kWorkerNice = 5;
}  // namespace

SpeechWorker::SpeechWorker(const VisemeTable& table) : table_(table), thread_([this] { run(); }) {}

SpeechWorker::~SpeechWorker() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
    floor_ = nextTicket_ + 1;
  }
  wake_.notify_all();
  thread_.join();
}

std::uint64_t SpeechWorker::submit(SayRequest r) {
  std::uint64_t ticket;
  {
    std::lock_guard lock(mutex_);
    ticket = ++nextTicket_;
    floor_ = ticket;
    waiting_.emplace(ticket, std::move(r));
  }
  wake_.notify_one();
  return ticket;
}

void SpeechWorker::cancel() {
  std::lock_guard lock(mutex_);
  floor_ = nextTicket_ + 1;
  waiting_.reset();
}

std::vector<SpeechWorker::Result> SpeechWorker::take() {
  std::lock_guard lock(mutex_);
  return std::exchange(done_, {});
}

void SpeechWorker::run() {
  // Below the simulation thread: on a busy machine the ticks come first (Linux nice is per thread).
  ::setpriority(PRIO_PROCESS, pid_t(::gettid()), kWorkerNice);
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return quit_ || waiting_; });
    if (quit_) return;
    auto [ticket, request] = std::move(*waiting_);
    waiting_.reset();
    lock.unlock();
    Result r;
    r.ticket = ticket;
    const auto t0 = std::chrono::steady_clock::now();
    r.clip = makeClip(request, table_, &r.error, [this, ticket = ticket] { return ticket < floor_.load(); });
    r.synthesisMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    lock.lock();
    if (done_.size() >= kMaxDone) done_.erase(done_.begin());  // nobody is taking them: stay bounded
    done_.push_back(std::move(r));
  }
}

}  // namespace facsrig::plugins::speech
