// The survey: renders the default head (neutral and each AU at 5) for a set
// of identities and skin tones with the offscreen renderer and has dlib read
// every frame. Collects readings only; judging is au_reading's, writing is
// report's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tools/landmark-check/au_reading.hpp"
#include "tools/landmark-check/face_reader.hpp"

namespace facsrig::landmark_check {

struct SurveyPlan {
  std::vector<int> identities{0, 1, 2, 3, 4, 5};  // AU readings and detection
  std::vector<int> tones{1, 5, 10};               // AU readings
  std::vector<int> detectTones{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};  // neutral detection on every identity
  std::vector<int> lateralIdentities{0};          // L/R channels read on these (first tone of `tones`)
  std::vector<int> lateralAus;                    // whose L/R channels are read; empty = every one of `aus`
  std::vector<int> aus;                           // catalog codes; empty = the whole catalog
  int size = 768;
  std::string model, profile, predictor = kDefaultPredictor;
  std::string pngDir;  // keep every render with dlib's points drawn
};

struct AuRender {
  std::string channel;  // "AU12" (both sides) or "AU12L"
  int code = 0;
  FaceSide side = FaceSide::Both;
  std::optional<FaceFound> found;
};

struct FaceRun {
  int identity = 0, tone = 0;
  std::optional<FaceFound> neutral;
  std::vector<AuRender> aus;
  Noise noise;  // this face's noise floor (readings of its neutral)
  int noiseSamples = 0;
};

struct Detection {
  int identity = 0, tone = 0;
  std::optional<FaceFound> found;
};

struct Survey {
  std::vector<FaceRun> faces;
  std::vector<Detection> detection;
  int noiseSamples = 0;      // readings compared for the noise floors
  bool rendersRepeat = true; // two renders of one face gave the same pixels
  int renders = 0;
  double renderSeconds = 0, readSeconds = 0, totalSeconds = 0;
  std::string glVersion;
};

// Runs the plan; an error names the file or the step that failed.
std::variant<Survey, std::string> runSurvey(const SurveyPlan& plan);

}  // namespace facsrig::landmark_check
