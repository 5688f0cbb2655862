// `facsrig render --say` as a user runs it: frames, espeak-ng's voice as a
// WAV, and an MP4 whose audio and video last the same within one frame
// (ffprobe) and whose audio is that voice (decoded and correlated).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "plugins/speech/espeak_synth.hpp"
#include "support/run_command.hpp"

#include "plugins/speech/speech_test_files.hpp"

namespace facsrig {
using namespace facsrig::plugins::speech;
namespace {

namespace fs = std::filesystem;
constexpr double kFps = 25.0;
const char* kText = "Bob bought a map.";

fs::path freshDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("facsrig_speech_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The best normalised correlation of b against a over lags in [-maxLag, maxLag].
double bestCorrelation(const std::vector<std::int16_t>& a, const std::vector<std::int16_t>& b, int maxLag) {
  double best = 0.0;
  const std::size_t n = std::min(a.size(), b.size());
  for (int lag = -maxLag; lag <= maxLag; lag += 1) {
    double ab = 0, aa = 0, bb = 0;
    for (std::size_t i = std::size_t(std::max(0, -lag)); i + std::size_t(std::max(0, lag)) < n; i += 2) {
      const double x = a[i], y = b[i + std::size_t(std::max(0, lag))];
      ab += x * y;
      aa += x * x;
      bb += y * y;
    }
    if (aa > 0 && bb > 0) best = std::max(best, ab / std::sqrt(aa * bb));
  }
  return best;
}

TEST(SpeechRender, FramesWavAndMp4WithTheVoiceInSync) {
  const fs::path dir = freshDir("render");
  const fs::path frames = dir / "frames", video = dir / "say.mp4";
  auto r = test::runFacsrig("render --say \"" + std::string(kText) + "\" --aus AU12=2 --fps 25 --size 96x96 --aa none --no-idle --out " +
                            frames.string() + " --video " + video.string(), "ASAN_OPTIONS=detect_leaks=0 ");
  ASSERT_EQ(r.status, 0) << r.output;
  std::string error;
  auto voice = plugins::speech::synthesize({kText, "en-us", 160}, &error);
  ASSERT_TRUE(voice) << error;
  const auto expectFrames = std::size_t(std::ceil((voice->duration() + 0.5) * kFps - 1e-9));
  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(frames)) pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, expectFrames);
  // The WAV is espeak-ng's samples, then silence to the frames' length.
  const auto wav = test::readSamples(frames / "speech.wav", 44);
  ASSERT_GE(wav.size(), voice->samples.size());
  EXPECT_TRUE(std::equal(voice->samples.begin(), voice->samples.end(), wav.begin()));
  EXPECT_NEAR(double(wav.size()) / 22050.0, double(expectFrames) / kFps, 1.0 / 22050);
  // ffprobe: both streams, the same duration within one frame.
  const auto probe = nlohmann::json::parse(
      test::runTool("ffprobe -v error -show_entries stream=codec_type,duration -of json " + video.string()), nullptr, false);
  ASSERT_FALSE(probe.is_discarded());
  double v = -1, a = -1;
  for (const auto& s : probe["streams"]) (s["codec_type"] == "video" ? v : a) = std::stod(s["duration"].get<std::string>());
  EXPECT_NEAR(v, double(expectFrames) / kFps, 1e-6);
  EXPECT_NEAR(a, v, 1.0 / kFps) << "video " << v << " s, audio " << a << " s";
  // The MP4's audio, decoded, is the voice.
  test::runTool("ffmpeg -v error -y -i " + video.string() + " -f s16le -ac 1 -ar 22050 " + (dir / "decoded.raw").string());
  const auto decoded = test::readSamples(dir / "decoded.raw");
  EXPECT_GT(bestCorrelation(voice->samples, decoded, 1200), 0.9);
  EXPECT_FALSE(fs::exists(video.string() + ".silent.mp4"));
  fs::remove_all(dir);
}

TEST(SpeechRender, RefusesBadSpeechBeforeWritingAnything) {
  const fs::path dir = freshDir("bad");
  auto r = test::runFacsrig("render --say hello --voice xx-nope --size 64x64 --out " + (dir / "f").string(),
                            "ASAN_OPTIONS=detect_leaks=0 ");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--say: voice 'xx-nope': not an espeak-ng voice"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "f"));
  r = test::runFacsrig("render --say " + std::string(700, 'a') + " --size 64x64 --out " + (dir / "f").string(),
                       "ASAN_OPTIONS=detect_leaks=0 ");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("over the limit of 600"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace facsrig
