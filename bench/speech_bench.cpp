// Speech cost: text to first viseme (espeak-ng synthesises the whole
// utterance before the first viseme is known, so this is the latency a
// "say" adds), synthesis cost per second of speech, and the per-tick cost of
// the coarticulated mouth, and how long one "say" holds the tick loop up:
// synthesis on the simulation thread (as before) against the plug-in's worker.
// Run: build/bench/speech_bench
#include <CLI/CLI.hpp>
#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <future>
#include <mutex>

#include "runtime/assets.hpp"
#include "runtime/rig_runtime.hpp"
#include "plugins/speech/speech_clip.hpp"
#include "plugins/speech/speech_plugin.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::runtime;
using namespace facsrig::plugins::speech;
using namespace facsrig::plugins::speech;

namespace {

const VisemeTable& table() {
  static const VisemeTable t = std::get<VisemeTable>(VisemeTable::load(assetPath("speech/visemes.json")));
  return t;
}

const char* kShort = "Hello.";
const char* kSentence = "Bob bought a map of the old harbour and walked home by the sea.";
const std::string kLong = std::string(kSentence) + " " + kSentence + " " + kSentence + " " + kSentence;

const char* textOf(int which) { return which == 0 ? kShort : which == 1 ? kSentence : kLong.c_str(); }

void BM_TextToFirstViseme(benchmark::State& state) {
  std::string error;
  std::vector<double> v;
  double speech = 0.0;
  for (auto _ : state) {
    auto clip = makeClip({textOf(int(state.range(0))), "en-us", 160}, table(), &error);
    clip->track.valuesAt(0.0, v);
    speech = clip->utterance.duration();
    benchmark::DoNotOptimize(v.data());
  }
  state.counters["speech_s"] = speech;
  // Seconds of speech made per second of CPU: the real-time factor.
  state.counters["speech_per_cpu_s"] = benchmark::Counter(speech * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TextToFirstViseme)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_MouthTrackTick(benchmark::State& state) {
  std::string error;
  auto clip = makeClip({kSentence, "en-us", 160}, table(), &error);
  std::vector<double> v;
  double t = 0.0;
  for (auto _ : state) {
    clip->track.valuesAt(t, v);
    t += 1.0 / 60;
    if (t > clip->track.duration()) t = 0.0;
    benchmark::DoNotOptimize(v.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("ticks (all mouth channels)");
}
BENCHMARK(BM_MouthTrackTick);

// The longest text a say takes (600 bytes) at the slowest rate.
std::string longestText() {
  std::string text;
  while (text.size() + 40 <= 600) text += "Bob bought a map of the bay, mostly. ";
  return text;
}

// The largest gap between published ticks (nominal 16.7 ms at 60 Hz) while
// one longest say is handled. Arg 0: synthesised in a simulation-thread action,
// as the say handler did before; 1: the "say" command, whose synthesis runs
// on the speech plug-in's worker (the reply waits, the ticks do not).
void BM_TickGapDuringSay(benchmark::State& state) {
  const bool onSimThread = state.range(0) == 0;
  auto plugin = makeSpeechPlugin();
  CLI::App app;
  plugin->addOptions(app);
  const char* argv[] = {"bench", "--no-speech-audio"};
  app.parse(2, const_cast<char**>(argv));
  RuntimeOptions o;
  o.udp = false;
  o.idle = false;
  RigRuntime rig(o, RigProfile::permissive());
  std::string error;
  if (!plugin->attach(rig, &error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  using Clock = std::chrono::steady_clock;
  std::mutex m;
  Clock::time_point last{};
  double maxGap = 0.0;
  rig.addFrameObserver([&](const FaceState&) {
    std::lock_guard lock(m);
    const auto now = Clock::now();
    if (last != Clock::time_point{}) maxGap = std::max(maxGap, std::chrono::duration<double, std::milli>(now - last).count());
    last = now;
  });
  rig.start();
  const std::string text = longestText();
  double sum = 0.0, worst = 0.0;
  for (auto _ : state) {
    rig.waitForTickAfter(rig.latest().tick + 2, 5000);
    {
      std::lock_guard lock(m);
      maxGap = 0.0;
    }
    std::promise<void> done;
    rig.post([&](AuController&) {
      if (state.range(0) == 2) {
        done.set_value();  // no say: the baseline gap of the loaded machine
      } else if (onSimThread) {
        std::string e;
        benchmark::DoNotOptimize(makeClip({text, "en-us", 80}, table(), &e));
        done.set_value();
      } else {
        rig.api().command({{"cmd", "say"}, {"text", text}, {"rate", 80}}, kApiSource,
                          [&](const nlohmann::json&) { done.set_value(); });
      }
    });
    done.get_future().wait();
    rig.waitForTickAfter(rig.latest().tick + (state.range(0) == 2 ? 12 : 2), 5000);
    rig.post([&](AuController&) { rig.api().command({{"cmd", "say"}, {"stop", true}}, kApiSource); });
    std::lock_guard lock(m);
    sum += maxGap;
    worst = std::max(worst, maxGap);
  }
  rig.stop();
  plugin->detach();
  state.counters["max_tick_gap_ms"] = sum / double(state.iterations());
  state.counters["worst_tick_gap_ms"] = worst;
  state.SetLabel(onSimThread ? "synthesis on the simulation thread (before)"
                 : state.range(0) == 1 ? "synthesis on the worker (now)" : "no say (baseline)");
}
BENCHMARK(BM_TickGapDuringSay)->Arg(0)->Arg(1)->Arg(2)->Iterations(12)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
