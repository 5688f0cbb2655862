#include "plugins/speech/speech_player.hpp"

namespace facsrig::plugins::speech {

void SpeechPlayer::start(std::shared_ptr<const SpeechClip> clip, core::AuController& c) {
  if (clip_) stop(c);
  clip_ = std::move(clip);
  startTick_ = c.tickCount() + 1;
  time_ = 0.0;
}

bool SpeechPlayer::stop(core::AuController& c) {
  if (!clip_) return false;
  for (core::ChannelId ch : clip_->track.channels()) c.giveBack(ch);
  clip_.reset();
  return true;
}

void SpeechPlayer::apply(core::AuController& c) {
  if (!clip_) return;
  const std::uint64_t next = c.tickCount() + 1;
  time_ = double(next - startTick_) / double(c.config().tickHz);
  if (time_ > clip_->track.duration()) {
    stop(c);
    ++finished_;
    return;
  }
  clip_->track.valuesAt(time_, values_);
  const auto& channels = clip_->track.channels();
  for (std::size_t i = 0; i < channels.size(); ++i) c.borrow(channels[i], values_[i]);
}

}  // namespace facsrig::plugins::speech
