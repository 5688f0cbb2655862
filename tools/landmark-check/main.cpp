// landmark-check: Debian's dlib 68-point predictor as an independent reader
// of the default head's renders (docs/face-landmarks.md).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "core/log.hpp"
#include "tools/landmark-check/report.hpp"
#include "tools/landmark-check/survey.hpp"

using namespace facsrig;
using namespace facsrig::landmark_check;

int main(int argc, char** argv) {
  SurveyPlan plan;
  std::string out;
  bool strict = false;
  CLI::App app{"Renders the default head (neutral and every AU at 5) and has dlib's 68-point predictor read it"};
  app.add_option("--identities", plan.identities, "Identities read (0 = ICT's generic face)")->delimiter(',')
      ->check(CLI::NonNegativeNumber);
  app.add_option("--tones", plan.tones, "Monk skin tones of the AU readings")->delimiter(',')->check(CLI::Range(1, 10));
  app.add_option("--detect-tones", plan.detectTones, "Monk skin tones of the detection grid")->delimiter(',')
      ->check(CLI::Range(1, 10));
  app.add_option("--lateral-identities", plan.lateralIdentities, "Identities whose L/R channels are read")
      ->delimiter(',');
  app.add_option("--lateral-aus", plan.lateralAus, "AU codes whose L/R channels are read (default: all of --aus)")
      ->delimiter(',');
  app.add_option("--aus", plan.aus, "AU codes (default: the whole catalog)")->delimiter(',')->check(CLI::Range(1, 99));
  app.add_option("--size", plan.size, "Render width and height")->check(CLI::Range(128, 4096));
  app.add_option("--model", plan.model, "glTF model (default: the bundled head)");
  app.add_option("--profile", plan.profile, "Rig profile (default: the bundled head's)");
  app.add_option("--predictor", plan.predictor, "dlib 68-point model")->capture_default_str();
  app.add_option("--png-dir", plan.pngDir, "Keep every render, with dlib's points drawn, in this folder");
  app.add_option("--out", out, "Write the markdown report here (default: stdout)");
  app.add_flag("--strict", strict, "Exit 1 when a face is missed or a visible AU reads against FACS");
  CLI11_PARSE(app, argc, argv);
  if (plan.tones.empty() || plan.identities.empty()) {
    std::cerr << "landmark-check: error: --identities and --tones need at least one value\n";
    return 2;
  }
  if (!plan.pngDir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(plan.pngDir, ec);
    if (ec) {
      std::cerr << "landmark-check: error: --png-dir " << plan.pngDir << ": " << ec.message() << "\n";
      return 2;
    }
  }
  auto result = runSurvey(plan);
  if (auto* e = std::get_if<std::string>(&result)) {
    std::cerr << "landmark-check: error: " << *e << "\n";
    return 1;
  }
  Tally tally;
  const std::string md = writeReport(plan, std::get<Survey>(result), tally);
  if (out.empty()) {
    std::cout << md;
  } else {
    std::ofstream f(out);
    if (!(f << md)) {
      std::cerr << "landmark-check: error: " << out << ": cannot write\n";
      return 1;
    }
  }
  std::fprintf(stderr, "landmark-check: %d faces missed, %d readings against FACS\n", tally.facesMissed,
               tally.auFailures);
  return strict && (tally.facesMissed > 0 || tally.auFailures > 0) ? 1 : 0;
}
