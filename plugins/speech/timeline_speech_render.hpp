// `facsrig render --timeline` for a timeline with say events: the face at
// frame k shows time k/fps exactly as live playback would (rows and say
// events on their ticks, speech borrowing the mouth); the voices are placed
// at their events' ticks in one WAV (a later say cuts an earlier one short,
// as live), written to DIR/speech.wav and muxed into --video.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/au_controller.hpp"
#include "plugins/speech/speech_clip.hpp"
#include "plugins/speech/speech_player.hpp"
#include "session/timeline_player.hpp"

namespace facsrig::render {
class OffscreenRenderer;
}

namespace facsrig::plugins::speech {

// A timeline with its say events synthesised, stepped frame by frame.
class SpokenTimeline {
 public:
  // Synthesises every say event (default voice en-us); nothing with
  // *error "file:line: say: reason" when one cannot be spoken.
  static std::unique_ptr<SpokenTimeline> make(session::Timeline t, const speech::VisemeTable& table, int tickHz,
                                              std::string* error);
  // Seconds until the end of the last row or voice, whichever is later.
  double duration() const;
  // The voices on one track `seconds` long: each from its row's tick; a
  // later say cuts an earlier one short, as live.
  std::vector<std::int16_t> voiceTrack(double seconds) const;
  int sampleRate() const;
  std::size_t sayEvents() const { return clips_.size(); }
  const session::Timeline& timeline() const { return rows_->timeline(); }
  // The utterance of the say event on `line` (CSV line or JSON row index + 1).
  const speech::SpeechClip& clipOf(std::size_t line) const { return *clips_.at(line); }

  // Steps `face` (fresh, configured) to frame k at `fps` (k = 0, 1, ... in order).
  void stepTo(core::AuController& face, std::uint64_t k, double fps);

 private:
  SpokenTimeline(session::Timeline t, int tickHz);
  int tickHz_;
  std::unique_ptr<session::TimelinePlayer> rows_;
  std::map<std::size_t, std::shared_ptr<const speech::SpeechClip>> clips_;  // by row line
  speech::SpeechPlayer speech_;
  core::AuController* face_ = nullptr;
  std::uint64_t start_ = 0;
};

struct SpokenTimelineOutput {
  std::string outDir, video;
  bool overwrite = false;
  std::uint64_t maxFrames = 0;  // 0: all
  double tail = 0.5;            // seconds after the last voice, so the mouth is seen returning
};

// `face` is fresh and configured (supported channels, idle). Returns the
// exit status, having printed any error (an unknown voice as file:line).
int renderSpokenTimeline(session::Timeline timeline, core::AuController& face, double fps, const SpokenTimelineOutput& out,
                         render::OffscreenRenderer& renderer);

}  // namespace facsrig::plugins::speech
