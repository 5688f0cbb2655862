#include "plugins/speech/timeline_speech_render.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <utility>
#include <map>

#include "runtime/assets.hpp"
#include "session/frame_stepper.hpp"
#include "core/log.hpp"
#include "render/offscreen_renderer.hpp"
#include "plugins/speech/speech_media.hpp"
#include "plugins/speech/speech_player.hpp"
#include "session/timeline_player.hpp"
#include "plugins/speech/wav_file.hpp"

namespace facsrig::plugins::speech {
namespace {

using namespace speech;
namespace fs = std::filesystem;

int fail(const std::string& what) {
  std::cerr << "facsrig render: " << what << "\n";
  return 1;
}

}  // namespace

SpokenTimeline::SpokenTimeline(session::Timeline t, int tickHz)
    : tickHz_(tickHz), rows_(std::make_unique<session::TimelinePlayer>(std::move(t), tickHz)) {
  rows_->onSay([this](const session::TimelineRow& row) {
    speech_.start(clips_.at(row.line), *face_);
    speech_.apply(*face_);  // this tick shows the voice's time 0, as live
  });
}

std::unique_ptr<SpokenTimeline> SpokenTimeline::make(session::Timeline t, const VisemeTable& table, int tickHz, std::string* error) {
  std::unique_ptr<SpokenTimeline> s(new SpokenTimeline(std::move(t), tickHz));
  const session::Timeline& tl = s->timeline();
  for (const session::TimelineRow& row : tl.rows) {
    if (!row.say) continue;
    const SayRequest r{row.say->text, row.say->voice.empty() ? "en-us" : row.say->voice, row.say->rate.value_or(kDefaultRate)};
    std::string why = checkSayRequest(r);
    auto clip = why.empty() ? makeClip(r, table, &why) : nullptr;
    if (!clip) {
      *error = placeOfRow(tl, row) + "say: " + why;
      return nullptr;
    }
    s->clips_[row.line] = clip;
  }
  return s;
}

double SpokenTimeline::duration() const {
  double end = timeline().duration();
  for (const session::TimelineRow& row : timeline().rows)
    if (row.say) end = std::max(end, double(session::tickOf(row.time, tickHz_)) / tickHz_ + clips_.at(row.line)->utterance.duration());
  return end;
}

int SpokenTimeline::sampleRate() const { return clips_.empty() ? 22050 : clips_.begin()->second->utterance.sampleRate; }

std::vector<std::int16_t> SpokenTimeline::voiceTrack(double seconds) const {
  const int rate = sampleRate();
  std::vector<std::int16_t> track(std::size_t(std::llround(seconds * rate)), 0);
  for (const session::TimelineRow& row : timeline().rows) {
    if (!row.say) continue;
    const auto& samples = clips_.at(row.line)->utterance.samples;
    const auto at = std::size_t(std::llround(double(session::tickOf(row.time, tickHz_)) / tickHz_ * rate));
    if (at >= track.size()) continue;
    std::fill(track.begin() + std::ptrdiff_t(at), track.end(), std::int16_t(0));
    std::copy_n(samples.begin(), std::min(samples.size(), track.size() - at), track.begin() + std::ptrdiff_t(at));
  }
  return track;
}

void SpokenTimeline::stepTo(core::AuController& face, std::uint64_t k, double fps) {
  if (!face_) {
    face_ = &face;
    start_ = face.tickCount();
    rows_->start(start_);
  }
  const std::uint64_t due = start_ + session::tickOfFrame(k, fps, tickHz_);
  for (;;) {
    rows_->step(face);  // rows and say events due at this tick, before it is simulated
    if (face.tickCount() >= due) break;
    speech_.apply(face);
    face.tick();
  }
}

int renderSpokenTimeline(session::Timeline timeline, core::AuController& face, double fps, const SpokenTimelineOutput& out,
                         render::OffscreenRenderer& renderer) {
  std::error_code ec;
  if (!out.video.empty() && !out.overwrite && fs::exists(out.video, ec))
    return fail("--video " + out.video + ": the file exists; it is not overwritten (--overwrite replaces it)");
  auto loaded = VisemeTable::load(runtime::assetPath("speech/visemes.json"));
  if (auto* e = std::get_if<std::string>(&loaded)) return fail(*e);
  std::string error;
  auto spoken = SpokenTimeline::make(std::move(timeline), std::get<VisemeTable>(loaded), face.config().tickHz, &error);
  if (!spoken) return fail(error);
  std::uint64_t frames = session::frameCount(spoken->duration() + out.tail, fps);
  if (out.maxFrames > 0) frames = std::min(frames, out.maxFrames);
  const std::vector<std::int16_t> voice = spoken->voiceTrack(double(frames) / fps);

  std::vector<std::unique_ptr<session::FrameSink>> sinks;
  const std::string wav = out.outDir.empty() ? out.video + ".speech.wav" : (fs::path(out.outDir) / "speech.wav").string();
  const std::string silentVideo = out.video.empty() ? "" : out.video + ".silent.mp4";
  if (!makeSpeechSinks(out.outDir, silentVideo, frames, fps, renderer, sinks, &error, out.overwrite)) return fail(error);
  core::FaceState state, next;
  image::Image image;
  // One frame ahead, as renderTimeline steps: the renderer blends the next
  // frame while this one is drawn.
  if (frames > 0) spoken->stepTo(face, 0, fps), face.snapshot(state);
  for (std::uint64_t k = 0; k < frames; ++k) {
    const bool more = k + 1 < frames;
    if (more) spoken->stepTo(face, k + 1, fps), face.snapshot(next);
    if (!renderer.render(state, image, &error, more ? &next : nullptr) || !writeFrameToAll(sinks, image, &error))
      return fail("frame " + std::to_string(k) + ": " + error);
    std::swap(state, next);
  }
  for (auto& sink : sinks)
    if (!sink->finish(&error)) return fail(error);
  if (!writeWav(wav, voice, spoken->sampleRate(), &error)) return fail(error);
  if (!out.video.empty()) {
    const bool ok = muxVoice(silentVideo, wav, out.video, &error);
    fs::remove(silentVideo, ec);
    if (out.outDir.empty()) fs::remove(wav, ec);
    if (!ok) return fail(out.video + ": " + error);
  }
  core::logInfo("render: " + spoken->timeline().name + ": " + std::to_string(frames) + " frames at " + std::to_string(fps) +
          " fps with " + std::to_string(spoken->sayEvents()) + " say events" + (out.outDir.empty() ? "" : ", " + wav) +
          (out.video.empty() ? "" : ", " + out.video));
  return 0;
}

}  // namespace facsrig::plugins::speech
