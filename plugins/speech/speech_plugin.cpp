#include "plugins/speech/speech_plugin.hpp"

#include <chrono>
#include <cmath>
#include <memory>

#include "runtime/assets.hpp"
#include "plugins/speech/audio_out.hpp"
#include "core/log.hpp"
#include "runtime/rig_runtime.hpp"
#include "plugins/speech/say_command.hpp"
#include "plugins/speech/speech_player.hpp"

namespace facsrig {
namespace {

using namespace speech;

// Face-audio offset statistics: face time minus the device's consumed audio.
struct OffsetStats {
  std::uint64_t count = 0;
  double sum = 0.0, maxAbs = 0.0;
  void add(double offset) {
    ++count;
    sum += offset;
    maxAbs = std::max(maxAbs, std::abs(offset));
  }
};

class SpeechPlugin : public Plugin {
 public:
  void addOptions(CLI::App& app) override {
    app.add_option("--speech-table", tablePath_, "Viseme table for speech (default: assets/speech/visemes.json)")
        ->type_name("FILE.json");
    app.add_option("--speech-voice", voice_, "Default espeak-ng voice for \"say\"")->capture_default_str();
    app.add_flag("--no-speech-audio", silent_, "Speech moves the face without playing the voice");
  }

  bool attach(RigRuntime& rig, std::string* error) override {
    const std::string path = tablePath_.empty() ? assetPath("speech/visemes.json") : tablePath_;
    auto loaded = VisemeTable::load(path);
    if (auto* e = std::get_if<std::string>(&loaded)) {
      *error = "speech: " + *e;
      return false;
    }
    table_ = std::make_unique<VisemeTable>(std::move(std::get<VisemeTable>(loaded)));
    if (std::string why = checkSayRequest({"x", voice_, kDefaultRate}); !why.empty()) {
      *error = "--speech-voice " + voice_ + ": " + why;
      return false;
    }
    source_ = rig.registerSource("speech");
    rig_ = &rig;
    rig.api().addCommand("say", {"text", "voice", "rate", "stop"},
                         [this](const nlohmann::json& m) { return say(m); });
    rig.addTickHook([this](AuController& c) { tick(c); });
    rig.setStatus("speech", "ready");
    return true;
  }

  void detach() override {
    if (!rig_) return;
    std::string offset = offsets_.count ? ", face-audio offset mean " + std::to_string(int(std::lround(1000 * offsets_.sum / offsets_.count))) +
                                              " ms, max " + std::to_string(int(std::lround(1000 * offsets_.maxAbs))) + " ms"
                                        : "";
    logInfo("speech: " + std::to_string(utterances_) + " utterances" + offset);
  }

 private:
  nlohmann::json say(const nlohmann::json& m) {
    AuController& c = rig_->api().controller();
    auto parsed = parseSayCommand(m, voice_);
    if (std::holds_alternative<SayStop>(parsed)) {
      const bool was = player_.stop(c);
      audio_.stop();
      rig_->setStatus("speech", "ready");
      return {{"stopped", was}};
    }
    std::string error;
    const auto t0 = std::chrono::steady_clock::now();
    auto clip = makeClip(std::get<SayRequest>(parsed), *table_, &error);
    if (!clip) throw ParseError(error);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    player_.start(clip, c);
    playing_ = !silent_ && audio_.play(clip->utterance.samples, clip->utterance.sampleRate);
    if (!silent_ && !playing_ && !warnedSilent_) {
      logWarn("speech: " + audio_.problem() + "; speaking silently");
      warnedSilent_ = true;
    }
    ++utterances_;
    rig_->setStatus("speech", "speaking");
    return {{"duration", std::round(clip->utterance.duration() * 1000) / 1000},
            {"phonemes", clip->phonemeCount()},
            {"audio", playing_},
            {"synthesisMs", std::round(ms * 10) / 10}};
  }

  void tick(AuController& c) {
    if (!player_.playing()) return;
    player_.apply(c);
    if (!player_.playing()) {
      rig_->setStatus("speech", "ready");
      playing_ = false;
      return;
    }
    if (playing_) {
      const double heard = audio_.position();
      if (heard > 0.0 && heard < player_.clip()->utterance.duration()) offsets_.add(player_.time() - heard);
    }
  }

  std::string tablePath_, voice_ = "en-us";
  bool silent_ = false, playing_ = false, warnedSilent_ = false;
  std::unique_ptr<VisemeTable> table_;
  RigRuntime* rig_ = nullptr;
  SourceId source_ = 0;
  SpeechPlayer player_;
  AudioOut audio_;
  OffsetStats offsets_;
  std::uint64_t utterances_ = 0;
};

}  // namespace

std::unique_ptr<Plugin> makeSpeechPlugin() { return std::make_unique<SpeechPlugin>(); }

}  // namespace facsrig
