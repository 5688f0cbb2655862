// The voice through SDL2 audio. The device is opened at the first utterance,
// not at start (a quiet server stays quiet); with no audio device speech
// runs silent, still in time (the face follows the simulation clock either
// way). position() tells how much of the clip the device has consumed, so
// the plug-in can measure the face-audio offset.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace facsrig::plugins::speech {

class AudioOut {
 public:
  AudioOut() = default;
  ~AudioOut();
  AudioOut(const AudioOut&) = delete;
  AudioOut& operator=(const AudioOut&) = delete;

  // Queues the samples to play now, replacing anything still queued; false
  // when there is no device (then it stays silent and does not retry).
  bool play(const std::vector<std::int16_t>& samples, int sampleRate);
  void stop();
  // Seconds of the last clip the device has taken from the queue; -1 when silent.
  double position() const;
  bool open() const { return device_ != 0; }
  const std::string& problem() const { return problem_; }

 private:
  bool ensureOpen(int sampleRate);
  std::uint32_t device_ = 0;
  int rate_ = 0;
  bool failed_ = false;
  std::uint64_t queuedBytes_ = 0;
  std::string problem_;
};

}  // namespace facsrig::plugins::speech
