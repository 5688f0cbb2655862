// Synthesises "say" requests on a thread of its own, so the simulation
// thread never waits for espeak-ng (15-100 ms an utterance). One request at a
// time and at most one waiting: the newest wins, so submit() and cancel()
// drop the waiting one and abort the one being synthesised (espeak-ng stops
// at its next audio callback). Finished clips are collected with take() on
// the simulation thread, which starts them; tickets tell them apart.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "plugins/speech/speech_clip.hpp"

namespace facsrig::plugins::speech {

class SpeechWorker {
 public:
  struct Result {
    std::uint64_t ticket = 0;
    std::shared_ptr<const SpeechClip> clip;  // null when refused or cancelled
    std::string error;                        // why not ("voice 'xx': ...", "cancelled")
    double synthesisMs = 0.0;
  };

  explicit SpeechWorker(const VisemeTable& table);  // the table outlives the worker
  ~SpeechWorker();                                  // cancels and joins
  SpeechWorker(const SpeechWorker&) = delete;
  SpeechWorker& operator=(const SpeechWorker&) = delete;

  // Queues `r` (checked by the caller) and cancels everything older; returns its ticket.
  std::uint64_t submit(SayRequest r);
  // Cancels the waiting and the running request.
  void cancel();
  // Requests finished since the last call, cancelled ones included.
  std::vector<Result> take();

 private:
  void run();

  const VisemeTable& table_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<std::pair<std::uint64_t, SayRequest>> waiting_;
  std::vector<Result> done_;
  std::uint64_t nextTicket_ = 0;
  std::atomic<std::uint64_t> floor_{0};  // tickets below it are cancelled
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace facsrig::plugins::speech
