#include "plugins/speech/speech_render.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <utility>

#include "runtime/assets.hpp"
#include "session/frame_sink.hpp"
#include "session/frame_stepper.hpp"
#include "core/log.hpp"
#include "render/offscreen_renderer.hpp"
#include "plugins/speech/speech_player.hpp"
#include "plugins/speech/speech_media.hpp"
#include "plugins/speech/wav_file.hpp"

namespace facsrig::plugins::speech {
namespace {

using namespace speech;
namespace fs = std::filesystem;

}  // namespace

void SpeechRenderOptions::add(CLI::App& sub) {
  sub.add_option("--say", say, "Render the head speaking this text (espeak-ng), frames at --fps, voice as speech.wav");
  sub.add_option("--voice", voice, "With --say: espeak-ng voice")->capture_default_str();
  sub.add_option("--rate", rate, "With --say: words per minute")->check(CLI::Range(80, 450))->capture_default_str();
  sub.add_option("--speech-table", table, "With --say: viseme table (default: assets/speech/visemes.json)");
}

int renderSpeechJob(const SpeechRenderOptions& s, const std::vector<core::AuValue>& expression, const core::ControllerConfig& config,
                    bool idle, double fps, const std::string& outDir, const std::string& video,
                    render::OffscreenRenderer& renderer) {
  auto loaded = VisemeTable::load(s.table.empty() ? runtime::assetPath("speech/visemes.json") : s.table);
  if (auto* e = std::get_if<std::string>(&loaded)) {
    std::cerr << "facsrig render: " << *e << "\n";
    return 1;
  }
  const VisemeTable& table = std::get<VisemeTable>(loaded);
  std::string error;
  auto clip = makeClip({s.say, s.voice, s.rate}, table, &error);
  if (!clip) {
    std::cerr << "facsrig render: --say: " << error << "\n";
    return 1;
  }
  const std::uint64_t frames = session::frameCount(clip->utterance.duration() + s.tail, fps);
  // The voice padded with silence to exactly the frames' length.
  std::vector<std::int16_t> voice = clip->utterance.samples;
  voice.resize(std::size_t(std::llround(double(frames) / fps * clip->utterance.sampleRate)), 0);

  std::vector<std::unique_ptr<session::FrameSink>> sinks;
  const std::string wav = outDir.empty() ? video + ".speech.wav" : (fs::path(outDir) / "speech.wav").string();
  const std::string silentVideo = video + ".silent.mp4";
  if (!makeSpeechSinks(outDir, video.empty() ? "" : silentVideo, frames, fps, renderer, sinks, &error)) {
    std::cerr << "facsrig render: " << error << "\n";
    return 1;
  }

  core::AuController face(config);
  face.setSupported(renderer.profile().supportedChannels());
  if (!idle) face.idle().setAllEnabled(false);
  face.apply(core::TargetRequest{expression, 1.0, false, core::kApiSource, std::nullopt});
  for (int t = 0; t < config.tickHz; ++t) face.tick();  // settled at the expression
  SpeechPlayer player;
  player.start(clip, face);
  const std::uint64_t first = face.tickCount() + 1;
  core::FaceState state, next;
  image::Image image;
  const auto stepTo = [&](std::uint64_t k, core::FaceState& out) {
    const std::uint64_t due = first + session::tickOfFrame(k, fps, config.tickHz);
    while (face.tickCount() < due) {
      player.apply(face);
      face.tick();
    }
    face.snapshot(out);
  };
  // One frame ahead, as renderTimeline steps: the renderer blends the next
  // frame while this one is drawn.
  if (frames > 0) stepTo(0, state);
  for (std::uint64_t k = 0; k < frames; ++k) {
    const bool more = k + 1 < frames;
    if (more) stepTo(k + 1, next);
    if (!renderer.render(state, image, &error, more ? &next : nullptr) || !writeFrameToAll(sinks, image, &error)) {
      std::cerr << "facsrig render: " << error << "\n";
      return 1;
    }
    std::swap(state, next);
  }
  for (auto& sink : sinks)
    if (!sink->finish(&error)) {
      std::cerr << "facsrig render: " << error << "\n";
      return 1;
    }
  if (!writeWav(wav, voice, clip->utterance.sampleRate, &error)) {
    std::cerr << "facsrig render: " << error << "\n";
    return 1;
  }
  if (!video.empty()) {
    const bool ok = muxVoice(silentVideo, wav, video, &error);
    std::error_code ec;
    fs::remove(silentVideo, ec);
    if (outDir.empty()) fs::remove(wav, ec);
    if (!ok) {
      std::cerr << "facsrig render: " << video << ": " << error << "\n";
      return 1;
    }
  }
  core::logInfo("render: \"" + s.say.substr(0, 40) + "\": " + std::to_string(frames) + " frames at " + std::to_string(fps) +
          " fps, " + std::to_string(clip->phonemeCount()) + " phonemes, " + std::to_string(clip->utterance.duration()) +
          " s of voice" + (outDir.empty() ? "" : ", " + wav) + (video.empty() ? "" : ", " + video));
  return 0;
}

}  // namespace facsrig::plugins::speech
