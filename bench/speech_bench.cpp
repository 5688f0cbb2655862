// Speech cost: text to first viseme (espeak-ng synthesises the whole
// utterance before the first viseme is known, so this is the latency a
// "say" adds), synthesis cost per second of speech, and the per-tick cost of
// the coarticulated mouth. Run: build/bench/speech_bench
#include <benchmark/benchmark.h>

#include "runtime/assets.hpp"
#include "plugins/speech/speech_clip.hpp"

using namespace facsrig;
using namespace facsrig::speech;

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

}  // namespace

BENCHMARK_MAIN();
