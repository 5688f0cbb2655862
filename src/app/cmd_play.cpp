// `facsrig play FILE` / `facsrig play --openface FILE.csv`: plays a timeline
// (or an OpenFace performance) live on the rig, with the UDP API and every
// run extension (devices, --record, the window) active as in `facsrig`.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "log.hpp"
#include "openface.hpp"
#include "rig_runtime.hpp"
#include "run_extension.hpp"
#include "run_options.hpp"
#include "stop_signals.hpp"
#include "text_table.hpp"
#include "timeline_player.hpp"

namespace facsrig {
namespace {

struct PlaySettings {
  EngineOptions engine;
  std::string timeline;
  std::string openface;
  double confidence = 0.8;
  double openfaceSpeed = 1.0;
  bool hold = false;
  std::string listen = "127.0.0.1:5000";
  bool noIdle = false;
  bool headless = false;
  std::vector<std::unique_ptr<RunExtension>> extensions;
};

// The timeline to play, with every warning logged; nothing after printing the error.
std::optional<Timeline> loadInput(const PlaySettings& s) {
  std::vector<std::string> warnings;
  TimelineResult result;
  if (!s.openface.empty()) {
    OpenFaceOptions o;
    o.minConfidence = s.confidence;
    o.speed = s.openfaceSpeed;
    OpenFaceStats st;
    result = readOpenFace(s.openface, o, &st, &warnings);
    if (std::holds_alternative<Timeline>(result))
      logInfo("openface: " + s.openface + ": " + std::to_string(st.rows) + " frames, " + std::to_string(st.used) +
              " used, " + std::to_string(st.failed) + " with success 0 and " + std::to_string(st.lowConfidence) +
              " below confidence " + std::to_string(s.confidence).substr(0, 4) + " (the face holds the last good values)" +
              (st.otherFaces ? ", " + std::to_string(st.otherFaces) + " rows of other faces ignored" : ""));
  } else {
    result = readTimelineFile(s.timeline, &warnings);
    if (auto* err = std::get_if<std::string>(&result)) {
      std::string e;
      if (auto text = readTextFile(s.timeline, &e); text && looksLikeOpenFace(*text))
        *err += "\n  (this looks like OpenFace output: use facsrig play --openface " + s.timeline + ")";
    }
  }
  for (const auto& w : warnings) logWarn(w);
  if (auto* err = std::get_if<std::string>(&result)) {
    std::cerr << "facsrig play: " << *err << "\n";
    return std::nullopt;
  }
  return std::get<Timeline>(std::move(result));
}

int play(PlaySettings& s) {
  if (!s.engine.applyLogLevel()) return 2;
  if (s.timeline.empty() == s.openface.empty()) {
    std::cerr << "facsrig play: give a timeline FILE or --openface FILE.csv (one of them)\n";
    return 2;
  }
  std::string error;
  auto endpoint = parseEndpoint(s.listen, &error);
  if (!endpoint) {
    std::cerr << "facsrig play: --listen " << s.listen << ": " << error << "\n";
    return 2;
  }
  auto timeline = loadInput(s);
  if (!timeline) return 1;
  auto profile = loadProfile(s.engine.profile);
  if (auto* err = std::get_if<std::string>(&profile)) {
    std::cerr << "facsrig play: " << *err << "\n";
    return 1;
  }
  RuntimeOptions o;
  o.controller.tickHz = s.engine.tickHz;
  o.controller.seed = s.engine.seedOrRandom();
  o.controller.defaultSpeed = s.engine.defaultSpeed;
  o.listen = *endpoint;
  o.idle = !s.noIdle;

  const sigset_t signals = blockStopSignals();

  RigRuntime rig(o, std::move(std::get<RigProfile>(profile)));
  // A scripted stimulus must play completely or not at all; a human performance
  // is retargeted onto whatever AUs this face has.
  if (!s.openface.empty()) {
    const auto dropped = dropUnsupported(*timeline, rig.controllerForSetup());
    if (!dropped.empty()) {
      std::string names;
      for (const auto& n : dropped) names += (names.empty() ? "" : " ") + n;
      logInfo("openface: this face does not show " + names + "; those AUs are left out");
    }
  } else if (std::string err = checkTimeline(*timeline, rig.controllerForSetup()); !err.empty()) {
    std::cerr << "facsrig play: " << err << "\n";
    return 1;
  }
  if (!rig.open(&error)) {
    std::cerr << "facsrig play: " << error << "\n";
    return 1;
  }
  for (auto& e : s.extensions)
    if (!e->attach(rig, &error)) {
      std::cerr << "facsrig play: " << error << "\n";
      return 1;
    }

  const std::string name = timeline->name;
  const std::size_t rows = timeline->rows.size();
  const double duration = timeline->duration();
  auto player = std::make_shared<TimelinePlayer>(std::move(*timeline), o.controller.tickHz);
  auto done = std::make_shared<std::atomic<bool>>(false);
  rig.addTickHook([player, done](AuController& c) {
    player->step(c);
    if (player->finished(c.tickCount())) done->store(true);
  });
  rig.setStatus("play", name);
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.3f", duration);
  logInfo("play: " + name + ": " + std::to_string(rows) + " rows over " + seconds + " s at " +
          std::to_string(o.controller.tickHz) + " Hz (seed " + std::to_string(o.controller.seed) + ")" +
          (s.hold ? "; holding at the end until Ctrl-C" : ""));
  rig.start();

  bool interrupted = false;
  bool announced = false;
  while (!interrupted) {
    timespec ts{0, 50'000'000};
    if (sigtimedwait(&signals, nullptr, &ts) > 0) interrupted = true;
    if (done->load()) {
      if (!s.hold) break;
      if (!announced) logInfo("play: timeline finished; holding (Ctrl-C stops)");
      announced = true;
    }
  }
  rig.stop();
  for (auto& e : s.extensions) e->detach();
  logInfo(std::string("play: ") + (done->load() ? "finished" : "interrupted") + " after " +
          std::to_string(rig.latest().tick) + " ticks, " + std::to_string(player->rowsApplied()) + " of " +
          std::to_string(rows) + " rows applied" +
          (player->refused().empty() ? "" : ", " + std::to_string(player->refused().size()) + " refused"));
  return done->load() || s.hold ? 0 : 130;
}

}  // namespace

CommandEntry addPlayCommand(CLI::App& app) {
  auto s = std::make_shared<PlaySettings>();
  CLI::App* sub = app.add_subcommand("play", "Play a timeline (CSV/JSON) or an OpenFace CSV live on the rig, UDP API active");
  sub->add_option("FILE", s->timeline, "Timeline: CSV (time, AU columns, speed, ...) or JSON; see docs/sessions.md");
  sub->add_option("--openface", s->openface, "Play an OpenFace 2.x output CSV (AUxx_r at its timestamps)")->type_name("FILE.csv");
  sub->add_option("--confidence", s->confidence, "OpenFace rows below this confidence hold the last good values")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  sub->add_option("--openface-speed", s->openfaceSpeed, "Speed toward each OpenFace frame (1 = follow exactly)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  sub->add_flag("--hold", s->hold, "Keep running (and serving UDP) after the timeline ends, until Ctrl-C");
  s->engine.add(*sub);
  sub->add_option("--listen", s->listen, "UDP address for the JSON API (HOST:PORT)")->capture_default_str();
  sub->add_flag("--no-idle", s->noIdle, "Idle motion (blinks, mouth, eyelids, neck) off");
  sub->add_flag("--headless", s->headless, "No window (until the renderer exists every run is headless)");
  s->extensions = makeRunExtensions();
  for (auto& e : s->extensions) e->addOptions(*sub);
  return {sub, [s] { return play(*s); }};
}

}  // namespace facsrig
