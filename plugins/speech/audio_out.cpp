#include "plugins/speech/audio_out.hpp"

#include <SDL.h>

namespace facsrig::plugins::speech {

AudioOut::~AudioOut() {
  if (device_) {
    SDL_CloseAudioDevice(device_);
    SDL_QuitSubSystem(SDL_INIT_AUDIO);
  }
}

bool AudioOut::ensureOpen(int sampleRate) {
  if (device_ && rate_ == sampleRate) return true;
  if (failed_) return false;
  if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0) {
    problem_ = std::string("no audio: ") + SDL_GetError();
    failed_ = true;
    return false;
  }
  SDL_AudioSpec want{}, have{};
  want.freq = sampleRate;
  want.format = AUDIO_S16SYS;
  want.channels = 1;
  want.samples = 512;  // about 23 ms at 22050 Hz: the device's share of the offset
  device_ = SDL_OpenAudioDevice(nullptr, 0, &want, &have, 0);
  if (!device_) {
    problem_ = std::string("no audio device: ") + SDL_GetError();
    SDL_QuitSubSystem(SDL_INIT_AUDIO);
    failed_ = true;
    return false;
  }
  rate_ = sampleRate;
  SDL_PauseAudioDevice(device_, 0);
  return true;
}

bool AudioOut::play(const std::vector<std::int16_t>& samples, int sampleRate) {
  if (!ensureOpen(sampleRate)) return false;
  SDL_ClearQueuedAudio(device_);
  queuedBytes_ = samples.size() * sizeof(std::int16_t);
  if (SDL_QueueAudio(device_, samples.data(), Uint32(queuedBytes_)) != 0) {
    problem_ = std::string("audio queue: ") + SDL_GetError();
    queuedBytes_ = 0;
    return false;
  }
  return true;
}

void AudioOut::stop() {
  if (device_) SDL_ClearQueuedAudio(device_);
  queuedBytes_ = 0;
}

double AudioOut::position() const {
  if (!device_ || rate_ <= 0) return -1.0;
  const std::uint64_t left = SDL_GetQueuedAudioSize(device_);
  const std::uint64_t taken = queuedBytes_ > left ? queuedBytes_ - left : 0;
  return double(taken / sizeof(std::int16_t)) / rate_;
}

}  // namespace facsrig::plugins::speech
