// Timelines with say events through the facsrig binary: `render --timeline`
// places the voice at its event's time in the WAV and the MP4 (ffprobe:
// audio and video last the same within one frame); `play` speaks them live;
// an unknown voice is an error naming file:line before anything plays.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

#include "plugins/speech/speech_test_files.hpp"

namespace facsrig {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("facsrig_tlsay_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

const char* kSentence = "Bob bought a map, mostly.";

TEST(TimelineSayRender, TheVoiceStartsAtItsEventInTheWavAndTheMp4) {
  const fs::path dir = freshDir("render");
  const fs::path stim = dir / "stim.csv", frames = dir / "frames", video = dir / "stim.mp4";
  std::ofstream(stim) << "time,AU6,AU12,speed,say\n0,2,3,0.3,\n1.0,,,," << kSentence << "\n";
  auto r = test::runFacsrig("render --timeline " + stim.string() + " --fps 25 --size 96x96 --aa none --no-idle --out " +
                                frames.string() + " --video " + video.string(),
                            "ASAN_OPTIONS=detect_leaks=0 ");
  ASSERT_EQ(r.status, 0) << r.output;
  // The reference voice from a fresh process too: espeak-ng keeps some state
  // between utterances, so a second synthesis in one process may differ by a few samples.
  auto ref = test::runFacsrig("render --say \"" + std::string(kSentence) + "\" --fps 25 --size 64x64 --aa none --no-idle --out " +
                                  (dir / "ref").string(),
                              "ASAN_OPTIONS=detect_leaks=0 ");
  ASSERT_EQ(ref.status, 0) << ref.output;
  const auto voice = test::readSamples(dir / "ref" / "speech.wav", 44);  // the voice, then silence
  const double voiceSeconds = double(voice.size()) / 22050 - 0.5 - 0.04;  // --say adds 0.5 s and rounds up to a frame
  const auto expectFrames = std::size_t(std::ceil((1.0 + voiceSeconds + 0.5) * 25 - 1e-9));
  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(frames)) pngs += e.path().extension() == ".png";
  EXPECT_NEAR(double(pngs), double(expectFrames), 1.0);
  // Silence for the first second, then exactly espeak-ng's samples.
  const auto wav = test::readSamples(frames / "speech.wav", 44);
  ASSERT_GE(wav.size(), 22050 + voice.size() - 22050 / 2);
  EXPECT_TRUE(std::all_of(wav.begin(), wav.begin() + 22050, [](std::int16_t s) { return s == 0; }));
  EXPECT_NE(wav[22050 + 400], 0);
  const std::size_t n = std::min(voice.size(), wav.size() - 22050);
  const auto differ = std::mismatch(voice.begin(), voice.begin() + std::ptrdiff_t(n), wav.begin() + 22050);
  EXPECT_EQ(differ.first, voice.begin() + std::ptrdiff_t(n)) << "sample " << differ.first - voice.begin() << " differs";
  EXPECT_NEAR(double(wav.size()) / 22050, double(pngs) / 25, 1.0 / 22050);
  const auto probe = nlohmann::json::parse(
      test::runTool("ffprobe -v error -show_entries stream=codec_type,duration -of json " + video.string()), nullptr, false);
  ASSERT_FALSE(probe.is_discarded());
  double v = -1, a = -1;
  for (const auto& s : probe["streams"]) (s["codec_type"] == "video" ? v : a) = std::stod(s["duration"].get<std::string>());
  EXPECT_NEAR(v, double(pngs) / 25, 1e-6);
  EXPECT_NEAR(a, v, 1.0 / 25) << "video " << v << " s, audio " << a << " s";
  std::cout << "render --timeline with a say event: video " << v << " s, audio " << a << " s\n";
  fs::remove_all(dir);
}

TEST(TimelineSayRender, UnknownVoiceIsAnErrorWithFileAndLineBeforeAnythingPlays) {
  const fs::path dir = freshDir("bad");
  const fs::path stim = dir / "stim.csv", rec = dir / "rec.csv";
  std::ofstream(stim) << "time,AU12,voice,say\n0,3,,\n1.0,,xx-nope,Hello there.\n";
  auto r = test::runFacsrig("play " + stim.string() + " --listen 127.0.0.1:0 --no-speech-audio --record " + rec.string(),
                            "ASAN_OPTIONS=detect_leaks=0 ");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(stim.string() + ":3: say: voice 'xx-nope': not an espeak-ng voice"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("rows over"), std::string::npos) << r.output;  // never started
  r = test::runFacsrig("render --timeline " + stim.string() + " --size 64x64 --out " + (dir / "f").string(),
                       "ASAN_OPTIONS=detect_leaks=0 ");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(stim.string() + ":3: say: voice 'xx-nope'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "f"));
  fs::remove_all(dir);
}

TEST(TimelineSayRender, PlaySpeaksTheEventsLive) {
  const fs::path dir = freshDir("play");
  const fs::path stim = dir / "stim.json";
  std::ofstream(stim) << R"({"rows":[{"time":0,"aus":{"AU12":3},"speed":0.3},{"time":0.2,"say":"Mama made a map.","rate":200},)"
                      << R"({"time":2.5}]})";
  auto r = test::runFacsrig("play " + stim.string() + " --listen 127.0.0.1:0 --no-idle --no-speech-audio",
                            "ASAN_OPTIONS=detect_leaks=0 SDL_AUDIODRIVER=dummy ");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("speech: 1 utterances"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("say: "), std::string::npos) << r.output;  // nothing refused
  fs::remove_all(dir);
}

}  // namespace
}  // namespace facsrig
