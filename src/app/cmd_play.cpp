// `facsrig play FILE` / `facsrig play --openface FILE.csv`: the live rig
// (UDP API, every plug-in, the window) plus a timeline source.
#include <CLI/CLI.hpp>
#include <atomic>
#include <functional>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "core/log.hpp"
#include "session/performance.hpp"
#include "app/live_front_end.hpp"
#include "runtime/rig_session.hpp"
#include "session/timeline_player.hpp"
#include "plugins/speech/timeline_say.hpp"

namespace facsrig::app {
namespace {

struct PlaySettings {
  std::string timeline;
  std::string openface;
  double confidence = 0.8;
  double openfaceSpeed = 1.0;
  bool hold = false;
  runtime::RigSession session{"facsrig play", runtime::makePlugins()};
  LiveFrontEnd window;
};

// The timeline to play, with every warning logged; nothing after printing the error.
std::optional<session::Timeline> loadInput(const PlaySettings& s) {
  session::OpenFaceOptions o;
  o.minConfidence = s.confidence;
  o.speed = s.openfaceSpeed;
  const bool openface = !s.openface.empty();
  auto loaded = loadPerformance(openface ? s.openface : s.timeline, openface ? session::PerformanceKind::OpenFace : session::PerformanceKind::Timeline, o,
                                "facsrig play");
  if (auto* err = std::get_if<std::string>(&loaded)) {
    std::cerr << "facsrig play: " << *err << "\n";
    return std::nullopt;
  }
  session::Performance& p = std::get<session::Performance>(loaded);
  for (const auto& w : p.warnings) core::logWarn(w);
  if (openface) core::logInfo(describeOpenFace(p, s.confidence));
  return std::move(p.timeline);
}

int play(PlaySettings& s) {
  runtime::RigSession& session = s.session;
  if (s.timeline.empty() == s.openface.empty()) {
    std::cerr << "facsrig play: give a timeline FILE or --openface FILE.csv (one of them)\n";
    return 2;
  }
  if (auto code = session.build()) return *code;
  auto timeline = loadInput(s);
  if (!timeline) return 1;
  runtime::RigRuntime& rig = session.rig();
  // A scripted stimulus must play completely or not at all; a human performance
  // is retargeted onto whatever AUs this face has.
  if (!s.openface.empty()) {
    const auto dropped = dropUnsupported(*timeline, rig.controllerForSetup());
    if (!dropped.empty()) {
      std::string names;
      for (const auto& n : dropped) names += (names.empty() ? "" : " ") + n;
      core::logInfo("openface: this face does not show " + names + "; those AUs are left out");
    }
  } else if (std::string err = checkTimeline(*timeline, rig.controllerForSetup()); !err.empty()) {
    std::cerr << "facsrig play: " << err << "\n";
    return 1;
  }
  if (auto code = s.window.prepare(rig, "facsrig play", session.engine().profile)) return *code;
  if (auto code = session.open()) return *code;

  const std::string name = timeline->name;
  const std::size_t rows = timeline->rows.size();
  const double duration = timeline->duration();
  const int tickHz = session.engine().tickHz;
  const core::SourceId source = rig.registerSource((s.openface.empty() ? "timeline:" : "openface:") + name);
  // Say events are synthesised now: an unknown voice stops here, before anything plays.
  if (std::string err = plugins::speech::prepareSayEvents(rig, *timeline, source); !err.empty()) {
    std::cerr << "facsrig play: " << err << "\n";
    return 1;
  }
  auto player = std::make_shared<session::TimelinePlayer>(std::move(*timeline), tickHz, source);
  plugins::speech::playSayEvents(rig, *player, source);
  auto done = std::make_shared<std::atomic<bool>>(false);
  rig.addTickHook([player, done](core::AuController& c) {
    player->step(c);
    if (player->finished(c.tickCount())) done->store(true);
  });
  rig.setStatus("play", name);
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.3f", duration);
  core::logInfo("play: " + name + ": " + std::to_string(rows) + " rows over " + seconds + " s at " + std::to_string(tickHz) +
          " Hz (seed " + std::to_string(rig.controllerForSetup().config().seed) + ")" +
          (s.hold ? "; holding at the end until Ctrl-C" : ""));
  // The timeline's end stops the run unless --hold; announced once when holding.
  auto announced = std::make_shared<bool>(false);
  const std::function<bool()> finished = [done, hold = s.hold, announced] {
    if (!done->load()) return false;
    if (!hold) return true;
    if (!*announced) core::logInfo("play: timeline finished; holding (Ctrl-C stops)");
    *announced = true;
    return false;
  };
  session.run(s.window.frontEnd(session.duration(), finished), finished);
  core::logInfo(std::string("play: ") + (done->load() ? "finished" : "interrupted") + " after " +
          std::to_string(rig.latest().tick) + " ticks, " + std::to_string(player->rowsApplied()) + " of " +
          std::to_string(rows) + " rows applied" +
          (player->refused().empty() ? "" : ", " + std::to_string(player->refused().size()) + " refused"));
  if (session.exitStatus() != 0) return session.exitStatus();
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
  s->session.addOptions(*sub);
  s->window.addOptions(*sub);
  return {sub, [s] { return play(*s); }};
}

}  // namespace facsrig::app
