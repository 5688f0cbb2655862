#include "tools/landmark-check/survey.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>

#include "core/au_catalog.hpp"
#include "core/still_face.hpp"
#include "core/log.hpp"
#include "model/gltf_loader.hpp"
#include "model/identity.hpp"
#include "render/appearance.hpp"
#include "render/offscreen_renderer.hpp"
#include "runtime/assets.hpp"

namespace facsrig::landmark_check {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Every channel of `key` ("AU12", "AU12L") at 5, the rest at 0; "" = neutral.
core::FaceState stillState(const std::string& key) {
  std::vector<core::AuValue> held;
  if (!key.empty())
    for (core::ChannelId c : core::resolveAuKey(key).value_or(std::vector<core::ChannelId>{})) held.push_back({c, 5.0});
  return core::stillFace(held);
}

// The image moved by (dx, dy) pixels, the uncovered edge filled with the corner colour.
image::Image shifted(const image::Image& in, int dx, int dy) {
  image::Image out = in;
  const std::uint8_t* corner = in.rgba.data();
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      const int sx = x - dx, sy = y - dy;
      const std::uint8_t* src = (sx < 0 || sy < 0 || sx >= in.width || sy >= in.height)
                                    ? corner
                                    : &in.rgba[(std::size_t(sy) * std::size_t(in.width) + std::size_t(sx)) * 4];
      std::copy(src, src + 4, &out.rgba[(std::size_t(y) * std::size_t(in.width) + std::size_t(x)) * 4]);
    }
  return out;
}

class Session {
 public:
  Session(const SurveyPlan& plan, Survey& survey) : plan_(plan), survey_(survey) {}

  std::optional<std::string> open() {
    const std::string modelPath = plan_.model.empty() ? runtime::assetPath("face/face.glb") : plan_.model;
    const std::string profilePath = plan_.profile.empty() ? runtime::assetPath("face/profile.json") : plan_.profile;
    auto m = model::loadModel(modelPath);
    if (auto* e = std::get_if<std::string>(&m)) return *e;
    auto p = core::RigProfile::load(profilePath);
    if (auto* e = std::get_if<std::string>(&p)) return *e;
    model::Model model = std::get<model::Model>(std::move(m));
    const std::string ids = (std::filesystem::path(modelPath).parent_path() / "identity.bin").string();
    if (auto e = appearance_.loadIdentities(model, ids)) return *e;
    render::OffscreenOptions o;
    o.width = o.height = plan_.size;
    o.camera = render::CameraView::Front;
    auto r = render::OffscreenRenderer::create(std::move(model), std::get<core::RigProfile>(std::move(p)), o);
    if (auto* e = std::get_if<std::string>(&r)) return *e;
    renderer_ = std::move(std::get<std::unique_ptr<render::OffscreenRenderer>>(r));
    survey_.glVersion = renderer_->glVersion();
    auto fr = FaceReader::create(plan_.predictor);
    if (auto* e = std::get_if<std::string>(&fr)) return *e;
    reader_ = std::move(std::get<std::unique_ptr<FaceReader>>(fr));
    return std::nullopt;
  }

  void setFace(int identity, int tone) {
    render::AppearanceChange c;
    c.identity = model::drawIdentity(std::uint64_t(identity), appearance_.modes());
    c.skin = render::monkSkinTone(tone);
    renderer_->changeAppearance(appearance_, c);
    identity_ = identity, tone_ = tone;
  }

  std::optional<std::string> render(const std::string& key, image::Image& image) {
    const auto t = Clock::now();
    std::string error;
    if (!renderer_->render(stillState(key), image, &error)) return "render " + key + ": " + error;
    survey_.renderSeconds += since(t);
    ++survey_.renders;
    return std::nullopt;
  }

  std::optional<FaceFound> read(const image::Image& image, const std::string& label) {
    const auto t = Clock::now();
    auto found = reader_->read(image);
    survey_.readSeconds += since(t);
    if (!plan_.pngDir.empty()) {
      const std::string path = plan_.pngDir + "/id" + std::to_string(identity_) + "-skin" + std::to_string(tone_) +
                               "-" + (label.empty() ? "neutral" : label) + ".png";
      std::string error;
      if (!image::writePng(found ? markLandmarks(image, *found) : image, path, &error)) core::logWarn("landmark-check: " + error);
    }
    return found;
  }

  // Neutral, plus the noise floor: a second render, a render without
  // antialiasing and three shifted copies, each against the first reading.
  std::optional<std::string> neutral(FaceRun& run) {
    image::Image a, b;
    if (auto e = render("", a)) return e;
    run.neutral = read(a, "");
    if (!run.neutral) return std::nullopt;
    if (auto e = render("", b)) return e;
    if (a.rgba != b.rgba) survey_.rendersRepeat = false;
    cover(run, read(b, "neutral-again"), 0, 0);
    renderer_->setAntialiasing(render::Antialiasing::None);
    auto e = render("", b);
    renderer_->setAntialiasing(render::Antialiasing::Fxaa);
    if (e) return e;
    cover(run, reader_->read(b), 0, 0);
    for (auto [dx, dy] : {std::pair{1, 1}, std::pair{3, 0}, std::pair{0, 5}})
      cover(run, reader_->read(shifted(a, dx, dy)), dx, dy);
    return std::nullopt;
  }

  std::optional<std::string> au(FaceRun& run, int code, FaceSide side) {
    std::string key = "AU" + std::to_string(code) + (side == FaceSide::Left ? "L" : side == FaceSide::Right ? "R" : "");
    image::Image image;
    if (auto e = render(key, image)) return e;
    run.aus.push_back(AuRender{key, code, side, read(image, key)});
    return std::nullopt;
  }

  std::optional<FaceFound> detectNeutral() {
    image::Image image;
    if (render("", image)) return std::nullopt;
    return reader_->read(image);
  }

 private:
  void cover(FaceRun& run, const std::optional<FaceFound>& other, int dx, int dy) {
    if (!other) return;
    Shape68 back = other->shape;
    for (glm::vec2& p : back.p) p -= glm::vec2(float(dx), float(dy));
    run.noise.cover(run.neutral->shape, back);
    ++run.noiseSamples, ++survey_.noiseSamples;
  }

  const SurveyPlan& plan_;
  Survey& survey_;
  render::AppearanceRuntime appearance_;
  std::unique_ptr<render::OffscreenRenderer> renderer_;
  std::unique_ptr<FaceReader> reader_;
  int identity_ = 0, tone_ = 0;
};

std::vector<const core::AuInfo*> planAus(const SurveyPlan& plan) {
  std::vector<const core::AuInfo*> out;
  for (const core::AuInfo& a : core::auCatalog())
    if (plan.aus.empty() || std::find(plan.aus.begin(), plan.aus.end(), a.code) != plan.aus.end()) out.push_back(&a);
  return out;
}

}  // namespace

std::variant<Survey, std::string> runSurvey(const SurveyPlan& plan) {
  const auto start = Clock::now();
  Survey survey;
  Session s(plan, survey);
  if (auto e = s.open()) return *e;
  const auto aus = planAus(plan);
  for (int code : plan.aus)
    if (std::none_of(aus.begin(), aus.end(), [code](const core::AuInfo* a) { return a->code == code; }))
      return "--aus: AU" + std::to_string(code) + " is not in the catalog";
  for (int code : plan.lateralAus)
    if (std::none_of(aus.begin(), aus.end(), [code](const core::AuInfo* a) { return a->code == code && a->lateral; }))
      return "--lateral-aus: AU" + std::to_string(code) + " is not an AU read here with L/R channels";
  for (int id : plan.identities)
    for (int tone : plan.tones) {
      s.setFace(id, tone);
      FaceRun run;
      run.identity = id, run.tone = tone;
      if (auto e = s.neutral(run)) return *e;
      const bool lateral = tone == plan.tones.front() &&
          std::find(plan.lateralIdentities.begin(), plan.lateralIdentities.end(), id) != plan.lateralIdentities.end();
      for (const core::AuInfo* a : aus) {
        if (auto e = s.au(run, a->code, FaceSide::Both)) return *e;
        const bool sideRead = plan.lateralAus.empty() ||
            std::find(plan.lateralAus.begin(), plan.lateralAus.end(), a->code) != plan.lateralAus.end();
        if (lateral && a->lateral && sideRead)
          for (FaceSide side : {FaceSide::Left, FaceSide::Right})
            if (auto e = s.au(run, a->code, side)) return *e;
      }
      core::logInfo("landmark-check: identity " + std::to_string(id) + ", skin " + std::to_string(tone) + ": " +
              (run.neutral ? "face found" : "NO FACE"));
      survey.faces.push_back(std::move(run));
    }
  for (int id : plan.identities)
    for (int tone : plan.detectTones) {
      s.setFace(id, tone);
      survey.detection.push_back(Detection{id, tone, s.detectNeutral()});
    }
  survey.totalSeconds = since(start);
  return survey;
}

}  // namespace facsrig::landmark_check
