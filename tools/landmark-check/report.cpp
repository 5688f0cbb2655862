#include "tools/landmark-check/report.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "core/au_catalog.hpp"

namespace facsrig::landmark_check {

namespace {

std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}

std::string faceName(int id, int tone) { return "id " + std::to_string(id) + "/skin " + std::to_string(tone); }

void detectionTable(const SurveyPlan& plan, const Survey& s, std::ostringstream& o, Tally& t) {
  o << "## Detection: neutral face, every identity x Monk skin tone\n\n"
    << "dlib's HOG frontal face detector on the neutral front render; each cell is the detector's confidence "
       "(higher is surer; dlib's threshold is 0).\n\n| identity |";
  for (int tone : plan.detectTones) o << " skin " << tone << " |";
  o << "\n|---|";
  for (std::size_t i = 0; i < plan.detectTones.size(); ++i) o << "---|";
  int id = -1;
  for (const Detection& d : s.detection) {
    if (d.identity != id) o << "\n| " << d.identity << " |", id = d.identity;
    if (d.found) o << " " << fmt("%.2f", d.found->confidence) << " |";
    else o << " **none** |", ++t.facesMissed;
  }
  o << "\n\n";
}

void noiseTable(const Survey& s, std::ostringstream& o) {
  o << "## Noise floor\n\nPer face, the largest change of each reading between readings of its neutral face ("
    << s.noiseSamples
    << " pairs in all: a second render, a render without antialiasing, copies shifted by (1,1), (3,0) and (0,5) "
       "px). Two renders of one face gave "
    << (s.rendersRepeat ? "identical pixels" : "DIFFERENT pixels")
    << ". A movement counts when it is larger than twice the face's noise and 0.5 px.\n\n"
       "| face | pairs | median over readings (px) | largest (px) |\n|---|---|---|---|\n";
  for (const FaceRun& f : s.faces) {
    if (!f.neutral) continue;
    std::vector<double> v(f.noise.px.begin(), f.noise.px.end());
    const auto worst = std::max_element(v.begin(), v.end());
    const std::string worstName = measureName(Measure(worst - v.begin()));
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    o << "| " << faceName(f.identity, f.tone) << " | " << f.noiseSamples << " | " << fmt("%.2f", v[v.size() / 2])
      << " | " << fmt("%.2f", *std::max_element(v.begin(), v.end())) << " (" << worstName << ") |\n";
  }
  o << "\n";
}

std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? '/' : c;
  return out;
}

void auTable(const SurveyPlan& plan, const Survey& s, std::ostringstream& o, Tally& t) {
  struct Row {
    std::string expectation, first;
    int pass = 0, fail = 0, unseen = 0, missed = 0, darkFail = 0;
    std::string failing;
  };
  std::map<int, Row> rows;
  for (const FaceRun& f : s.faces) {
    if (!f.neutral) {
      ++t.facesMissed;
      continue;
    }
    for (const AuRender& a : f.aus) {
      if (a.side != FaceSide::Both) continue;
      Row& r = rows[a.code];
      if (!a.found) {
        ++r.missed, ++t.facesMissed;
        if (f.tone == plan.tones.back()) ++r.darkFail;
        r.failing += faceName(f.identity, f.tone) + ": no face; ";
        continue;
      }
      const AuReading rd = readAu(a.code, a.side, f.neutral->shape, a.found->shape, f.noise);
      if (r.expectation.empty()) r.expectation = rd.expectation, r.first = rd.detail;
      if (rd.verdict == Verdict::Pass) ++r.pass;
      if (rd.verdict == Verdict::Unseen) ++r.unseen;
      if (rd.verdict == Verdict::Fail) {
        ++r.fail, ++t.auFailures;
        if (f.tone == plan.tones.back()) ++r.darkFail;
        r.failing += faceName(f.identity, f.tone) + "; ";
      }
    }
  }
  o << "## Each AU at 5 against neutral (both sides)\n\n"
       "Pass: the FACS direction read beyond the noise floor; unseen: dlib's 68 points cannot show it (the "
       "figures are reported, not judged). IOD: inter-ocular distance of the neutral face. The reading column "
       "is the first face of the survey.\n\n"
       "| AU | FACS, as dlib can see it | pass | fail | unseen | no face | of fail + no face, on skin " << plan.tones.back()
    << " | reading (first face) | failing faces |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [code, r] : rows)
    o << "| AU" << code << " | " << cell(r.expectation) << " | " << r.pass << " | " << r.fail << " | " << r.unseen
      << " | " << r.missed << " | " << r.darkFail << " | " << cell(r.first) << " | " << cell(r.failing) << " |\n";
  o << "\n";
}

void lateralTable(const Survey& s, std::ostringstream& o, Tally& t) {
  o << "## L/R channels\n\nThe channel's own side read alone, and the mean landmark movement on the subject's "
       "left / right half (the driven side must move more; judged when the AU itself reads right).\n\n"
       "| channel | face | verdict | side movement L / R (px) | reading |\n|---|---|---|---|---|\n";
  for (const FaceRun& f : s.faces) {
    if (!f.neutral) continue;
    for (const AuRender& a : f.aus) {
      if (a.side == FaceSide::Both) continue;
      if (!a.found) {
        o << "| " << a.channel << " | " << faceName(f.identity, f.tone) << " | **no face** | | |\n";
        ++t.facesMissed;
        continue;
      }
      const AuReading rd = readAu(a.code, a.side, f.neutral->shape, a.found->shape, f.noise);
      const SideMovement m = sideMovement(f.neutral->shape, a.found->shape);
      const bool sideOk = a.side == FaceSide::Left ? m.left > m.right : m.right > m.left;
      std::string verdict = verdictName(rd.verdict);
      if (rd.verdict == Verdict::Fail) ++t.auFailures;
      // The side counts once the AU itself is read; a failed reading is already counted.
      if (rd.verdict == Verdict::Pass && !sideOk) verdict += ", WRONG SIDE", ++t.auFailures;
      o << "| " << a.channel << " | " << faceName(f.identity, f.tone) << " | " << verdict << " | "
        << fmt("%.2f", m.left) << " / " << fmt("%.2f", m.right) << " | " << cell(rd.detail) << " |\n";
    }
  }
  o << "\n";
}

// Readings ranked across AUs on one face.
void rankTable(const Survey& s, std::ostringstream& o, Tally& t) {
  int chinFaces = 0, chinHold = 0, eyeFaces = 0, eyeHold = 0;
  std::string chinFail, eyeFail;
  for (const FaceRun& f : s.faces) {
    if (!f.neutral) continue;
    std::map<int, const Shape68*> at;
    for (const AuRender& a : f.aus)
      if (a.side == FaceSide::Both && a.found) at[a.code] = &a.found->shape;
    auto change = [&](int code, Measure m) { return measure(*at[code], m) - measure(f.neutral->shape, m); };
    if (at.count(25) && at.count(26) && at.count(27)) {
      ++chinFaces;
      const double c25 = change(25, Measure::ChinRise), c26 = change(26, Measure::ChinRise), c27 = change(27, Measure::ChinRise);
      if (c27 < c26 && c26 < c25) ++chinHold;
      else chinFail += faceName(f.identity, f.tone) + " (" + fmt("%.1f", c25) + ", " + fmt("%.1f", c26) + ", " + fmt("%.1f", c27) + " px); ";
    }
    if (at.count(41) && at.count(42) && at.count(45)) {
      ++eyeFaces;
      const double o41 = measure(*at[41], Measure::EyeOpening), o42 = measure(*at[42], Measure::EyeOpening),
                   o45 = measure(*at[45], Measure::EyeOpening);
      if (o41 > o42 && o42 > o45) ++eyeHold;
      else eyeFail += faceName(f.identity, f.tone) + " (" + fmt("%.1f", o41) + ", " + fmt("%.1f", o42) + ", " + fmt("%.1f", o45) + " px); ";
    }
  }
  t.auFailures += (chinFaces - chinHold) + (eyeFaces - eyeHold);
  o << "## Ranks across AUs\n\n| rank | faces holding | failing |\n|---|---|---|\n"
    << "| chin drop AU25 < AU26 < AU27 | " << chinHold << "/" << chinFaces << " | " << chinFail << " |\n"
    << "| eye opening AU41 > AU42 > AU45 | " << eyeHold << "/" << eyeFaces << " | " << eyeFail << " |\n\n";
}

}  // namespace

std::string writeReport(const SurveyPlan& plan, const Survey& s, Tally& t) {
  std::ostringstream o;
  o << "<!-- written by landmark-check: " << s.renders << " renders at " << plan.size << "x" << plan.size
    << ", front camera; " << s.glVersion << " -->\n\n";
  detectionTable(plan, s, o, t);
  noiseTable(s, o);
  auTable(plan, s, o, t);
  rankTable(s, o, t);
  lateralTable(s, o, t);
  o << "Time: " << fmt("%.1f", s.totalSeconds) << " s in all; rendering " << fmt("%.1f", s.renderSeconds)
    << " s for " << s.renders << " renders, dlib " << fmt("%.1f", s.readSeconds) << " s.\n";
  return o.str();
}

}  // namespace facsrig::landmark_check
