// The survey as markdown: detection per identity and skin tone, the noise
// floor, each AU's reading against FACS, L/R sides, and ranks across AUs.
#pragma once

#include <string>

#include "tools/landmark-check/survey.hpp"

namespace facsrig::landmark_check {

struct Tally {
  int facesMissed = 0;  // identity/tone combinations (or AU renders) without a face
  int auFailures = 0;   // visible AU readings against FACS, lateral side checks, ranks
};

std::string writeReport(const SurveyPlan& plan, const Survey& survey, Tally& tally);

}  // namespace facsrig::landmark_check
