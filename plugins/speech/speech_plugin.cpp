#include "plugins/speech/speech_plugin.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "runtime/assets.hpp"
#include "plugins/speech/audio_out.hpp"
#include "core/log.hpp"
#include "runtime/rig_runtime.hpp"
#include "plugins/speech/say_command.hpp"
#include "plugins/speech/speech_player.hpp"
#include "plugins/speech/speech_worker.hpp"

namespace facsrig::plugins::speech {
namespace {

using namespace speech;

constexpr std::size_t kMaxPrepared = 256;      // different prepared utterances
constexpr double kMaxPreparedSeconds = 1800;   // of prepared speech (80 MB of samples)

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

class SpeechPlugin : public runtime::Plugin {
 public:
  void addOptions(CLI::App& app) override {
    app.add_option("--speech-table", tablePath_, "Viseme table for speech (default: assets/speech/visemes.json)")
        ->type_name("FILE.json");
    app.add_option("--speech-voice", voice_, "Default espeak-ng voice for \"say\"")->capture_default_str();
    app.add_flag("--no-speech-audio", silent_, "Speech moves the face without playing the voice");
  }

  bool attach(runtime::RigRuntime& rig, std::string* error) override {
    const std::string path = tablePath_.empty() ? runtime::assetPath("speech/visemes.json") : tablePath_;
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
    worker_ = std::make_unique<SpeechWorker>(*table_);
    source_ = rig.registerSource("speech");
    rig_ = &rig;
    rig.api().addCommand("say", {"text", "voice", "rate", "stop", "prepare"},
                         [this](const nlohmann::json& m) { return say(m); });
    rig.addTickHook([this](core::AuController& c) { tick(c); });
    rig.setStatus("speech", "ready");
    return true;
  }

  void detach() override {
    if (!rig_) return;
    worker_.reset();  // the rig has stopped: nothing is answered any more
    pending_.reset();
    std::string offset = offsets_.count ? ", face-audio offset mean " + std::to_string(int(std::lround(1000 * offsets_.sum / offsets_.count))) +
                                              " ms, max " + std::to_string(int(std::lround(1000 * offsets_.maxAbs))) + " ms"
                                        : "";
    core::logInfo("speech: " + std::to_string(utterances_) + " utterances" + offset);
  }

 private:
  // Runs on the simulation thread (the API): checks the request, hands it to
  // the worker and defers the reply until the clip is ready (tick()).
  nlohmann::json say(const nlohmann::json& m) {
    core::AuController& c = rig_->api().controller();
    const bool prepare = m.contains("prepare") && core::Api::parseBool(m["prepare"], "/prepare");
    if (m.contains("prepare") && (!prepare || m.contains("stop"))) throw core::ParseError("/prepare: must be true, with text");
    auto parsed = parseSayCommand(m, voice_);
    if (prepare) return prepareClip(std::get<SayRequest>(parsed));
    if (std::holds_alternative<SayStop>(parsed)) {
      const bool was = player_.stop(c) || pending_.has_value();
      worker_->cancel();
      answerPending("stopped before it was spoken");
      audio_.stop();
      rig_->setStatus("speech", "ready");
      return {{"stopped", was}};
    }
    answerPending("replaced by a newer say before it was spoken");
    const SayRequest& request = std::get<SayRequest>(parsed);
    if (auto ready = prepared_.find(keyOf(request)); ready != prepared_.end()) {
      worker_->cancel();
      return startClip(ready->second, c, 0.0);  // prepared: starts on this tick, no synthesis
    }
    const std::uint64_t ticket = worker_->submit(request);
    pending_ = Pending{ticket, c.tickCount(), rig_->api().deferReply()};
    rig_->setStatus("speech", "synthesising");
    return {};
  }

  void answerPending(const std::string& why) {
    if (pending_) std::exchange(pending_, std::nullopt)->reply({{"error", why}});
  }

  // Starts the clip the worker finished, if it is the one still wanted.
  void startReady(core::AuController& c) {
    for (SpeechWorker::Result& r : worker_->take()) {
      if (!pending_ || r.ticket != pending_->ticket) continue;  // answered when it was replaced
      Pending p = std::exchange(pending_, std::nullopt).value();
      if (!r.clip) {
        rig_->setStatus("speech", player_.playing() ? "speaking" : "ready");
        p.reply({{"error", r.error}});
        continue;
      }
      nlohmann::json fields = startClip(r.clip, c, r.synthesisMs);
      fields["ticksWhileSynthesising"] = c.tickCount() - p.tick;
      p.reply(std::move(fields));
    }
  }

  // Starts a clip so the present tick shows its time 0; the reply's fields.
  nlohmann::json startClip(const std::shared_ptr<const SpeechClip>& clip, core::AuController& c, double synthesisMs) {
    player_.start(clip, c);
    player_.apply(c);  // when started from a tick hook (a timeline), this tick already shows it
    playing_ = !silent_ && audio_.play(clip->utterance.samples, clip->utterance.sampleRate);
    if (!silent_ && !playing_ && !warnedSilent_) {
      core::logWarn("speech: " + audio_.problem() + "; speaking silently");
      warnedSilent_ = true;
    }
    ++utterances_;
    rig_->setStatus("speech", "speaking");
    return {{"duration", std::round(clip->utterance.duration() * 1000) / 1000},
            {"phonemes", clip->phonemeCount()},
            {"audio", playing_},
            {"synthesisMs", std::round(synthesisMs * 10) / 10}};
  }

  // {"prepare":true}: synthesise now, before the rig starts (facsrig play
  // does it for a timeline's say events), so the say itself starts at once.
  nlohmann::json prepareClip(const SayRequest& r) {
    if (rig_->running()) throw core::ParseError("/prepare: only before the rig starts (a live say is synthesised off the tick)");
    if (prepared_.size() >= kMaxPrepared)
      throw core::ParseError("/prepare: more than " + std::to_string(kMaxPrepared) + " different utterances");
    std::string error;
    auto clip = makeClip(r, *table_, &error);
    if (!clip) throw core::ParseError(error);
    if (preparedSeconds_ + clip->utterance.duration() > kMaxPreparedSeconds)
      throw core::ParseError("/prepare: more than " + std::to_string(int(kMaxPreparedSeconds)) + " s of prepared speech");
    preparedSeconds_ += clip->utterance.duration();
    prepared_[keyOf(r)] = clip;
    return {{"duration", std::round(clip->utterance.duration() * 1000) / 1000},
            {"phonemes", clip->phonemeCount()},
            {"prepared", true}};
  }

  static std::string keyOf(const SayRequest& r) { return r.voice + '\n' + std::to_string(r.rate) + '\n' + r.text; }

  void tick(core::AuController& c) {
    startReady(c);
    if (!player_.playing()) return;
    player_.apply(c);
    if (!player_.playing()) {
      rig_->setStatus("speech", pending_ ? "synthesising" : "ready");
      playing_ = false;
      return;
    }
    if (playing_) {
      const double heard = audio_.position();
      if (heard > 0.0 && heard < player_.clip()->utterance.duration()) offsets_.add(player_.time() - heard);
    }
  }

  // The say being synthesised: its reply waits for the clip.
  struct Pending {
    std::uint64_t ticket;
    std::uint64_t tick;  // the controller's tick when it was asked
    core::Api::Responder reply;
  };

  std::string tablePath_, voice_ = "en-us";
  bool silent_ = false, playing_ = false, warnedSilent_ = false;
  std::unique_ptr<VisemeTable> table_;
  runtime::RigRuntime* rig_ = nullptr;
  core::SourceId source_ = 0;
  SpeechPlayer player_;
  std::unique_ptr<SpeechWorker> worker_;
  std::optional<Pending> pending_;
  std::map<std::string, std::shared_ptr<const SpeechClip>> prepared_;  // by voice, rate and text
  double preparedSeconds_ = 0.0;
  AudioOut audio_;
  OffsetStats offsets_;
  std::uint64_t utterances_ = 0;
};

}  // namespace

std::unique_ptr<runtime::Plugin> makeSpeechPlugin() { return std::make_unique<SpeechPlugin>(); }

}  // namespace facsrig::plugins::speech
