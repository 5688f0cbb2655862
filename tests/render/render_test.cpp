// Real OSMesa frames: morph targets change exactly the pixels they should,
// renders repeat byte for byte, profiles (ARKit in three spellings, the
// default head's) drive the face where FACS says.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include <cstdlib>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>

#include "model/gltf_loader.hpp"
#include "model/identity.hpp"
#include "render/appearance.hpp"
#include "render/offscreen_renderer.hpp"
#include "bundled_head.hpp"
#include "test_glb.hpp"

namespace facsrig::test {
using namespace facsrig::core;
using namespace facsrig::image;
namespace {

using render::OffscreenOptions;
using render::OffscreenRenderer;

model::Model loadBytes(const std::vector<std::uint8_t>& bytes) {
  auto m = model::loadModelFromMemory(bytes, "panel.glb", ".");
  if (auto* e = std::get_if<std::string>(&m)) throw std::runtime_error(*e);
  return std::get<model::Model>(std::move(m));
}

RigProfile profileFrom(const std::string& text) {
  auto p = RigProfile::parse(text, "test-profile.json");
  if (auto* e = std::get_if<std::string>(&p)) throw std::runtime_error(*e);
  return std::get<RigProfile>(std::move(p));
}

RigProfile loadProfileFile(const std::string& path) {
  auto p = RigProfile::load(path);
  if (auto* e = std::get_if<std::string>(&p)) throw std::runtime_error(*e);
  return std::get<RigProfile>(std::move(p));
}

std::unique_ptr<OffscreenRenderer> make(model::Model m, RigProfile p, OffscreenOptions o) {
  auto r = OffscreenRenderer::create(std::move(m), std::move(p), o);
  if (auto* e = std::get_if<std::string>(&r)) throw std::runtime_error(*e);
  return std::move(std::get<std::unique_ptr<OffscreenRenderer>>(r));
}

FaceState face(std::initializer_list<std::pair<const char*, double>> aus) {
  FaceState f;
  f.target.assign(channelCount(), 0.0);
  f.current = f.output = f.target;
  for (const auto& [key, v] : aus) {
    const auto ids = resolveAuKey(key);  // named: a range-for over *optional() would dangle
    for (ChannelId c : *ids) f.target[c] = f.current[c] = f.output[c] = v;
  }
  return f;
}

bool differs(const Image& a, const Image& b, int x, int y, int threshold = 8) {
  const std::size_t i = (std::size_t(y) * std::size_t(a.width) + std::size_t(x)) * 4;
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(a.rgba[i + std::size_t(c)]) - int(b.rgba[i + std::size_t(c)])) > threshold) return true;
  return false;
}

struct Rect {
  float x0, y0, x1, y1;  // pixels, y from the top
  bool contains(float x, float y, float margin) const {
    return x >= x0 - margin && x <= x1 + margin && y >= y0 - margin && y <= y1 + margin;
  }
};

// The profile of the panel scenes: AU26 drives the target "shift".
const char* const kShiftProfile = R"({"format": "facsrig-profile/1", "channels": {"AU26": {"targets": {"shift": 1}}}})";

// Where the panel (offset by `shift`) lands on screen with the renderer's own framing.
Rect projectPanel(const model::Model& m, glm::vec3 shift, int w, int h) {
  const render::Camera cam = render::frameBounds(m.framingBounds(), render::CameraView::Front, float(w) / float(h));
  Rect r{1e9f, 1e9f, -1e9f, -1e9f};
  for (int k = 0; k < 4; ++k) {
    const glm::vec3 p{(k & 1) ? kPanelMax.x : kPanelMin.x, (k & 2) ? kPanelMax.y : kPanelMin.y, kPanelMin.z};
    const glm::vec4 c = cam.projection * cam.view * glm::vec4(p + shift, 1.0f);
    const float x = (c.x / c.w * 0.5f + 0.5f) * float(w), y = (1.0f - (c.y / c.w * 0.5f + 0.5f)) * float(h);
    r = {std::min(r.x0, x), std::min(r.y0, y), std::max(r.x1, x), std::max(r.y1, y)};
  }
  return r;
}

TEST(Render, KnownMorphTargetChangesExactlyTheExpectedPixels) {
  for (bool sparse : {false, true}) {
    PanelScene s;
    s.sparse = sparse;
    const model::Model m = loadBytes(panelGlb(s));
    OffscreenOptions o;
    o.width = o.height = 128;
    o.antialiasing = render::Antialiasing::None;
    auto r = make(m, profileFrom(kShiftProfile), o);
    Image rest, moved;
    ASSERT_TRUE(r->render(face({}), rest));
    ASSERT_TRUE(r->render(face({{"AU26", 5}}), moved));
    const Rect before = projectPanel(m, {0, 0, 0}, 128, 128), after = projectPanel(m, s.panelMoves[0], 128, 128);
    int changed = 0, expectedInside = 0, missed = 0;
    for (int y = 0; y < 128; ++y)
      for (int x = 0; x < 128; ++x) {
        const float px = float(x) + 0.5f, py = float(y) + 0.5f;
        const bool d = differs(rest, moved, x, y);
        changed += d;
        const bool mayChange = before.contains(px, py, 1.0f) || after.contains(px, py, 1.0f);
        EXPECT_TRUE(mayChange || !d) << "pixel " << x << "," << y << " changed outside the panel's old and new place";
        // Well inside either place (they do not overlap), the pixel must change.
        if (before.contains(px, py, -1.0f) || after.contains(px, py, -1.0f)) {
          ++expectedInside;
          missed += !d;
        }
      }
    EXPECT_GT(expectedInside, 200);
    EXPECT_EQ(missed, 0) << "pixels in the panel's old or new place that did not change";
    EXPECT_GE(changed, expectedInside);
  }
}

// The panel alone in its "frame" box; its target moves it right by 0.6, well
// past its rest bounds.
PanelScene wanderingPanel() {
  PanelScene s;
  s.backPlane = false;
  s.panelMoves = {{0.6f, 0.0f, 0.0f}};
  return s;
}

// FXAA filters only the screen rectangle the model covers this frame: it
// must follow what a morph target moves, wherever it goes.
TEST(Render, FxaaFollowsAMorphedPartOutOfItsRestBounds) {
  const PanelScene scene = wanderingPanel();
  const model::Model m = loadBytes(panelGlb(scene));
  OffscreenOptions o;
  o.width = o.height = 128;
  o.antialiasing = render::Antialiasing::None;
  auto plain = make(m, profileFrom(kShiftProfile), o);
  o.antialiasing = render::Antialiasing::Fxaa;
  auto fxaa = make(m, profileFrom(kShiftProfile), o);
  Image hard, soft;
  ASSERT_TRUE(plain->render(face({{"AU26", 5}}), hard));
  ASSERT_TRUE(fxaa->render(face({{"AU26", 5}}), soft));
  const Rect moved = projectPanel(m, scene.panelMoves[0], 128, 128);
  ASSERT_GT(moved.x0, 64.0f);  // right of the rest place (x -0.3..0.1), which stays empty
  int softened = 0, outside = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      const float px = float(x) + 0.5f, py = float(y) + 0.5f;
      const bool edge = moved.contains(px, py, 2.0f) && !moved.contains(px, py, -2.0f);
      const bool d = differs(hard, soft, x, y, 2);
      softened += edge && d;
      outside += !moved.contains(px, py, 2.0f) && d;
    }
  EXPECT_GT(softened, int(moved.x1 - moved.x0));  // along the edges, on both sides
  EXPECT_EQ(outside, 0);                          // the smooth backdrop is left as it is
}

// glTF skinning: a bar whose upper half follows the joint "tip". Turned 90
// degrees about z (the profile rotates the joint node like any node), the
// upper half swings to -x about the middle and the lower half stays; the
// bar node's own offset (x = 5) is not applied, and the rest matches the bind pose.
TEST(Render, SkinnedMeshFollowsItsJoints) {
  test::GlbBuilder b;
  test::skinnedBar(b);
  const model::Model m = loadBytes(b.build());
  constexpr int size = 128;
  OffscreenOptions o;
  o.width = o.height = size;
  o.antialiasing = render::Antialiasing::None;
  auto r = make(m, profileFrom(R"({"format": "facsrig-profile/1", "channels": {"AU51": {"rotate": [{"node": "tip", "axis": [0, 0, 1], "degrees": 90}]}}})"),
                o);
  const render::Camera cam = render::frameBounds(m.framingBounds(), render::CameraView::Front, 1.0f);
  auto lit = [&](const Image& im, glm::vec2 at) {  // the white bar, not the grey backdrop
    const glm::vec4 c = cam.projection * cam.view * glm::vec4(at, 0.05f, 1.0f);
    const int x = int((c.x / c.w * 0.5f + 0.5f) * float(size)), y = int((1.0f - (c.y / c.w * 0.5f + 0.5f)) * float(size));
    const std::size_t i = (std::size_t(y) * size + std::size_t(x)) * 4;
    return im.rgba[i] > 200 && im.rgba[i + 1] > 200;
  };
  Image rest, turned;
  ASSERT_TRUE(r->render(face({}), rest));
  ASSERT_TRUE(r->render(face({{"AU51", 5}}), turned));
  const glm::vec2 top(0.0f, 0.35f), bottom(0.0f, -0.35f), left(-0.35f, 0.0f);
  EXPECT_TRUE(lit(rest, top));
  EXPECT_TRUE(lit(rest, bottom));
  EXPECT_FALSE(lit(rest, left));
  EXPECT_FALSE(lit(turned, top));
  EXPECT_TRUE(lit(turned, bottom));
  EXPECT_TRUE(lit(turned, left));
  // Back at rest, the same pixels as the first rest frame.
  Image again;
  ASSERT_TRUE(r->render(face({}), again));
  EXPECT_EQ(again.rgba, rest.rgba);
}

// The backdrop is drawn once per frame size and copied into every frame
// after it: a resized renderer must show the new size's backdrop, as a new
// renderer does, lighter at the top than at the bottom.
TEST(Render, BackdropIsRedrawnForANewSize) {
  const model::Model m = loadBytes(panelGlb(wanderingPanel()));
  for (auto aa : {render::Antialiasing::None, render::Antialiasing::Fxaa, render::Antialiasing::Msaa4}) {
    OffscreenOptions o;
    o.width = 96;
    o.height = 64;
    o.antialiasing = aa;
    auto resized = make(m, profileFrom(kShiftProfile), o);
    Image before, after, fresh;
    ASSERT_TRUE(resized->render(face({}), before));
    std::string error;
    ASSERT_TRUE(resized->resize(64, 96, &error)) << error;
    ASSERT_TRUE(resized->render(face({}), after));
    o.width = 64;
    o.height = 96;
    auto made = make(m, profileFrom(kShiftProfile), o);
    ASSERT_TRUE(made->render(face({}), fresh));
    ASSERT_EQ(after.width, 64);
    EXPECT_TRUE(after.rgba == fresh.rgba) << "resized frame differs from a new renderer's";
    const auto luma = [&](int x, int y) {
      const std::size_t i = (std::size_t(y) * 64 + std::size_t(x)) * 4;
      return int(after.rgba[i]) + int(after.rgba[i + 1]) + int(after.rgba[i + 2]);
    };
    EXPECT_GT(luma(2, 2), luma(2, 93) + 60);  // the gradient: top lighter than bottom
  }
}

TEST(Render, SameInputGivesSameBytesAndCamerasDiffer) {
  PanelScene s;
  auto r = make(loadBytes(panelGlb(s)),
                profileFrom(kShiftProfile),
                {96, 96, render::CameraView::ThreeQuarter, render::Antialiasing::Fxaa, false});
  Image a, b, c;
  ASSERT_TRUE(r->render(face({{"AU26", 2.5}}), a));
  ASSERT_TRUE(r->render(face({}), c));
  ASSERT_TRUE(r->render(face({{"AU26", 2.5}}), b));
  EXPECT_EQ(a.rgba, b.rgba);
  EXPECT_NE(a.rgba, c.rgba);
  r->setCamera(render::CameraView::Profile);
  ASSERT_TRUE(r->render(face({{"AU26", 2.5}}), c));
  EXPECT_NE(a.rgba, c.rgba);
  // Every antialiasing mode renders; MSAA and the edge filter both soften the panel's edges.
  for (auto aa : {render::Antialiasing::None, render::Antialiasing::Msaa4}) {
    r->setAntialiasing(aa);
    ASSERT_TRUE(r->render(face({}), c));
    EXPECT_EQ(c.rgba.size(), std::size_t(96 * 96 * 4));
  }
}

// Two renderers alive on one thread (a tool comparing two models, a test
// with and without a part): each makes its own context current to draw.
TEST(Render, TwoRenderersAliveEachDrawTheirOwnFrames) {
  PanelScene s;
  const auto profile = R"({"format": "facsrig-profile/1", "channels": {"AU26": {"targets": {"shift": 1}}}})";
  const OffscreenOptions o{64, 64, render::CameraView::Front, render::Antialiasing::Fxaa, false};
  Image alone, a1, b, a2;
  {
    auto only = make(loadBytes(panelGlb(s)), profileFrom(profile), o);
    ASSERT_TRUE(only->render(face({{"AU26", 5}}), alone));
  }
  auto a = make(loadBytes(panelGlb(s)), profileFrom(profile), o);
  auto other = make(loadBytes(panelGlb(s)), profileFrom(profile), {48, 32, render::CameraView::Profile, render::Antialiasing::None, false});
  std::string error;
  ASSERT_TRUE(a->render(face({{"AU26", 5}}), a1, &error)) << error;
  ASSERT_TRUE(other->render(face({}), b, &error)) << error;
  ASSERT_TRUE(a->render(face({{"AU26", 5}}), a2, &error)) << error;
  EXPECT_EQ(a1.rgba, alone.rgba);
  EXPECT_EQ(a2.rgba, alone.rgba);
  EXPECT_EQ(b.rgba.size(), std::size_t(48 * 32 * 4));
  other.reset();  // its GL objects go in its own context; `a` still draws
  ASSERT_TRUE(a->render(face({{"AU26", 5}}), a2, &error)) << error;
  EXPECT_EQ(a2.rgba, alone.rgba);
}

TEST(Render, ProfileNamingAbsentTargetsIsAnError) {
  PanelScene s;
  auto r = OffscreenRenderer::create(
      loadBytes(panelGlb(s)),
      profileFrom(R"({"format": "facsrig-profile/1", "channels": {"AU12": {"targets": {"mouthSmile": 1}}}})"), {64, 64});
  ASSERT_TRUE(std::holds_alternative<std::string>(r));
  EXPECT_NE(std::get<std::string>(r).find("test-profile.json: /channels/AU12/targets/mouthSmile: morph target \"mouthSmile\" not in model panel.glb"),
            std::string::npos)
      << std::get<std::string>(r);
}

class ArkitProfile : public ::testing::TestWithParam<ArkitSpelling> {};

TEST_P(ArkitProfile, ModelRespondsToAu12WhateverTheSpelling) {
  PanelScene s;
  s.sparse = true;
  s.targets.clear();
  s.panelMoves.clear();
  for (const auto& n : arkitNames()) {
    s.targets.push_back(spell(n, GetParam()));
    s.panelMoves.push_back(n == "mouthSmileLeft"    ? glm::vec3(0.3f, 0, 0)
                           : n == "mouthSmileRight" ? glm::vec3(0, 0.2f, 0)
                                                    : glm::vec3(0));
  }
  const model::Model m = loadBytes(panelGlb(s));
  auto r = make(m, loadProfileFile(std::string(FACSRIG_SOURCE_ASSETS) + "/profiles/arkit.json"),
                {96, 96, render::CameraView::Front, render::Antialiasing::None, false});
  EXPECT_TRUE(r->binding().problems().empty());
  Image neutral, smile, brows;
  ASSERT_TRUE(r->render(face({}), neutral));
  ASSERT_TRUE(r->render(face({{"AU12", 5}}), smile));
  ASSERT_TRUE(r->render(face({{"AU4", 5}}), brows));
  EXPECT_NE(neutral.rgba, smile.rgba) << "AU12 did not move mouthSmile" << spell("Left", GetParam());
  EXPECT_EQ(neutral.rgba, brows.rgba) << "AU4 moved a target it does not drive";
}

INSTANTIATE_TEST_SUITE_P(Spellings, ArkitProfile,
                         ::testing::Values(ArkitSpelling::Apple, ArkitSpelling::Ict, ArkitSpelling::LiveLinkFace));

TEST(Render, CanonicalNamesJoinTheThreeSpellings) {
  EXPECT_EQ(render::canonicalTargetName("eyeBlinkLeft"), render::canonicalTargetName("eyeBlink_L"));
  EXPECT_EQ(render::canonicalTargetName("eyeBlinkLeft"), render::canonicalTargetName("EyeBlinkLeft"));
  EXPECT_NE(render::canonicalTargetName("eyeBlinkLeft"), render::canonicalTargetName("eyeBlinkRight"));
}

TEST(Render, OpenFacsProfileParses) {
  const RigProfile p = loadProfileFile(std::string(FACSRIG_SOURCE_ASSETS) + "/profiles/openfacs.json");
  const auto& t = p.targetNames();
  EXPECT_NE(std::find(t.begin(), t.end(), "head_PHMMouthSmile"), t.end());
  EXPECT_NE(std::find(t.begin(), t.end(), "head_PHMMouthOpenWide"), t.end());
  EXPECT_TRUE(p.supports(*channelByName("AU26")));
}

// The bundled head (assets/face/face.glb): regions from its irises and ICT's
// landmark vertices (identity.bin maps them to render vertices).
class DefaultHead : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string path = assetsDir() + "/face/face.glb";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "bundled head not present: " << path;
    auto m = model::loadModel(path);
    ASSERT_TRUE(std::holds_alternative<model::Model>(m)) << std::get<std::string>(m);
    model_ = std::get<model::Model>(std::move(m));
    profile_ = loadProfileFile(assetsDir() + "/face/profile.json");
    auto id = model::loadIdentityModes(assetsDir() + "/face/identity.bin");
    ASSERT_TRUE(std::holds_alternative<model::IdentityModes>(id)) << std::get<std::string>(id);
    topo_ = std::get<model::IdentityModes>(id).topo;
    cam_ = render::frameBounds(model_.framingBounds(), render::CameraView::Front, 1.0f);
    glm::vec3 sum[2] = {glm::vec3(0.0f), glm::vec3(0.0f)};
    int n[2] = {0, 0};
    const auto& s = model_.meshes[0].streams[0];
    for (const auto& p : model_.meshes[0].primitives)
      if (model_.materials[std::size_t(p.material)].name == "iris")
        for (std::uint32_t v : p.indices) {
          const int e = s.positions[v].x >= 0 ? 0 : 1;
          sum[e] += s.positions[v], ++n[e];
        }
    ASSERT_GT(n[0], 0);
    ASSERT_GT(n[1], 0);
    eyeL_ = project(sum[0] / float(n[0]));
    eyeR_ = project(sum[1] / float(n[1]));
  }
  // Pixel (y down) of a point of mesh 0 in its rest pose, for a kSize frame.
  glm::vec2 project(const glm::vec3& local, int size = kSize) const {
    const glm::mat4 world = model_.restWorldMatrices()[0];
    const glm::vec4 c = cam_.projection * cam_.view * world * glm::vec4(local, 1.0f);
    return glm::vec2((c.x / c.w * 0.5f + 0.5f) * float(size), (1.0f - (c.y / c.w * 0.5f + 0.5f)) * float(size));
  }
  // The front view without antialiasing, size x size: what the per-part checks read.
  auto frontRenderer(int size, const model::Model& m) const {
    return make(m, *profile_, {size, size, render::CameraView::Front, render::Antialiasing::None, false});
  }
  auto frontRenderer(int size) const { return frontRenderer(size, model_); }
  // ICT landmark vertex (README index) in the rest pose.
  glm::vec3 landmark(std::uint32_t ictVertex) const {
    for (std::size_t i = 0; i < topo_.size(); ++i)
      if (topo_[i] == ictVertex) return model_.meshes[0].streams[0].positions[i];
    return glm::vec3(0.0f);
  }
  static glm::vec3 rgb(const Image& im, glm::vec2 p) {
    const std::size_t at = (std::size_t(p.y) * std::size_t(im.width) + std::size_t(p.x)) * 4;
    return glm::vec3(im.rgba[at], im.rgba[at + 1], im.rgba[at + 2]);
  }
  static float luma(glm::vec3 c) { return 0.299f * c.r + 0.587f * c.g + 0.114f * c.b; }
  // Counts pixels that differ inside a box given in interocular distances
  // from the eyes' midpoint (y down).
  int changedIn(const Image& a, const Image& b, float y0, float y1) const {
    const float d = std::abs(eyeL_.x - eyeR_.x);
    const glm::vec2 mid = (eyeL_ + eyeR_) * 0.5f;
    int n = 0;
    for (int y = int(mid.y + y0 * d); y < int(mid.y + y1 * d); ++y)
      for (int x = int(mid.x - 0.5f * d); x < int(mid.x + 0.5f * d); ++x)
        if (x >= 0 && y >= 0 && x < kSize && y < kSize) n += differs(a, b, x, y, 6);
    return n;
  }
  static constexpr int kSize = 256;
  model::Model model_;
  std::optional<RigProfile> profile_;
  std::vector<std::uint32_t> topo_;
  render::Camera cam_;
  glm::vec2 eyeL_, eyeR_;
};

TEST_F(DefaultHead, JawDropChangesTheMouthNotTheForehead) {
  auto r = make(model_, *profile_, {kSize, kSize, render::CameraView::Front, render::Antialiasing::Fxaa, false});
  Image neutral, jaw;
  ASSERT_TRUE(r->render(face({}), neutral));
  ASSERT_TRUE(r->render(face({{"AU26", 5}}), jaw));
  EXPECT_GT(changedIn(neutral, jaw, 1.0f, 1.8f), 100) << "mouth region";
  // "Not" allows a few pixels of filtering at far-away edges (< 0.5 % of the region).
  EXPECT_LE(changedIn(neutral, jaw, -1.0f, -0.15f), 12) << "forehead and brow region";
}

TEST_F(DefaultHead, BrowRaisersChangeTheForeheadNotTheMouth) {
  auto r = make(model_, *profile_, {kSize, kSize, render::CameraView::Front, render::Antialiasing::Fxaa, false});
  Image neutral, brows;
  ASSERT_TRUE(r->render(face({}), neutral));
  ASSERT_TRUE(r->render(face({{"AU1", 5}, {"AU2", 5}}), brows));
  EXPECT_GT(changedIn(neutral, brows, -1.0f, -0.15f), 100) << "forehead and brow region";
  EXPECT_LE(changedIn(neutral, brows, 1.0f, 1.8f), 12) << "mouth region";
}

// One check per part: the iris is darker than the sclera beside it, the painted
// brows darker than the forehead above them, and the teeth show at AU26 5.
TEST_F(DefaultHead, IrisDarkerThanSclera) {
  constexpr int size = 512;
  Image im;
  ASSERT_TRUE(frontRenderer(size)->render(face({}), im));
  const float k = float(size) / float(kSize);
  for (glm::vec2 eye : {eyeL_ * k, eyeR_ * k}) {
    const float iris = luma(rgb(im, eye + glm::vec2(0.0f, -0.01f * size)));
    // The sclera beside the iris, on either side: its lightest pixel.
    float sclera = 0.0f;
    for (float dx = 0.02f; dx < 0.04f; dx += 0.002f)
      for (float side : {-1.0f, 1.0f}) sclera = std::max(sclera, luma(rgb(im, eye + glm::vec2(side * dx * size, 0.0f))));
    EXPECT_LT(iris + 40.0f, sclera) << "at " << eye.x << "," << eye.y;
  }
}

// One round pupil in each eye: the painted pupil covers the dark hole in the
// middle of ICT's iris mesh (a gaze axis through the disk's rim once painted
// it 3 mm off, beside the hole: two dark spots run together).
TEST_F(DefaultHead, OneRoundPupilInEachEye) {
  constexpr int size = 1024;
  Image im;
  ASSERT_TRUE(frontRenderer(size)->render(face({}), im));
  const float k = float(size) / float(kSize);
  for (glm::vec2 eye : {eyeL_ * k, eyeR_ * k}) {
    // The darkest pixel near the eye is in the pupil.
    glm::ivec2 seed(0);
    float darkest = 1e9f;
    for (int y = int(eye.y) - 20; y <= int(eye.y) + 10; ++y)
      for (int x = int(eye.x) - 20; x <= int(eye.x) + 20; ++x)
        if (const float l = luma(rgb(im, glm::vec2(x, y))); l < darkest) darkest = l, seed = {x, y};
    ASSERT_LT(darkest, 35.0f) << "no pupil near " << eye.x << "," << eye.y;
    // Dark: within 10 levels of the pupil's darkest pixel (how black the
    // pupil renders is the tone curve's business, its shape is the eye's).
    auto dark = [&](int x, int y) {
      return x >= 0 && y >= 0 && x < size && y < size && luma(rgb(im, glm::vec2(x, y))) < darkest + 10.0f;
    };
    // The dark spot around it (4-connected, at most 30 pixels away).
    std::set<std::pair<int, int>> spot;
    std::vector<glm::ivec2> todo{seed};
    glm::ivec2 lo = seed, hi = seed;
    while (!todo.empty()) {
      const glm::ivec2 p = todo.back();
      todo.pop_back();
      if (std::abs(p.x - seed.x) > 30 || std::abs(p.y - seed.y) > 30 || !dark(p.x, p.y) || !spot.insert({p.x, p.y}).second)
        continue;
      lo = glm::min(lo, p), hi = glm::max(hi, p);
      for (const glm::ivec2 d : {glm::ivec2(1, 0), glm::ivec2(-1, 0), glm::ivec2(0, 1), glm::ivec2(0, -1)}) todo.push_back(p + d);
    }
    const int w = hi.x - lo.x + 1, h = hi.y - lo.y + 1;
    const std::string at = "pupil at " + std::to_string(lo.x) + "," + std::to_string(lo.y) + " " + std::to_string(w) + "x" +
                           std::to_string(h) + ", " + std::to_string(spot.size()) + " pixels";
    // Round and of a pupil's size (3 mm is about 10 pixels here), not two
    // spots run together.
    EXPECT_LE(w, h * 13 / 10 + 1) << at;
    EXPECT_LE(h, w * 13 / 10 + 1) << at;
    EXPECT_GE(spot.size(), 40u) << at;
    EXPECT_LE(std::max(w, h), 20) << at;
    // Nothing else dark beside it, within its own width on either side.
    int beside = 0;
    for (int y = lo.y; y <= hi.y; ++y)
      for (int x = lo.x - w; x <= hi.x + w; ++x) beside += dark(x, y) && !spot.count({x, y});
    EXPECT_LE(beside, int(spot.size()) / 4) << at << "; dark pixels beside it: " << beside;
  }
}

TEST_F(DefaultHead, BrowsDarkerThanForehead) {
  constexpr int size = 512;
  Image im;
  ASSERT_TRUE(frontRenderer(size)->render(face({}), im));
  for (std::uint32_t brow : {493u, 4240u}) {  // landmarks 18 and 23 (brow, between inner end and peak)
    const glm::vec3 p = landmark(brow);
    const glm::vec2 b = project(p + glm::vec3(0.0f, -0.002f, 0.0f), size);
    const glm::vec2 f = project(p + glm::vec3(0.0f, 0.02f, 0.0f), size);
    EXPECT_LT(luma(rgb(im, b)) + 30.0f, luma(rgb(im, f))) << "brow at " << b.x << "," << b.y;
  }
}

// Every Monk tone renders at about the same fraction of its swatch, in the
// light (forehead) and in the shade (the cheeks' sides): the tone curve's toe
// once crushed the three deepest to half their swatches' lightness where the
// light ones kept 0.8 (sides 0.43 against 0.68), their shadows black.
TEST_F(DefaultHead, EveryMonkToneKeepsItsLightnessInLightAndShade) {
  constexpr int size = 512;
  const float k = float(size) / float(kSize), d = std::abs(eyeL_.x - eyeR_.x) * k;
  const glm::vec2 mid = (eyeL_ + eyeR_) * (0.5f * k);
  auto mean = [&](const Image& im, glm::vec2 c) {  // luma over a square 0.14 interocular wide
    float sum = 0.0f;
    int n = 0;
    for (int y = int(c.y - 0.07f * d); y < int(c.y + 0.07f * d); ++y)
      for (int x = int(c.x - 0.07f * d); x < int(c.x + 0.07f * d); ++x) sum += luma(rgb(im, glm::vec2(x, y))), ++n;
    return sum / float(n);
  };
  float lo[2] = {1e9f, 1e9f}, hi[2] = {0.0f, 0.0f};
  std::string seen;
  for (int tone = 1; tone <= 10; ++tone) {
    model::Model m = model_;
    ASSERT_GT(render::applySkinTone(m, *render::monkSkinTone(tone)), 0);
    Image im;
    ASSERT_TRUE(frontRenderer(size, m)->render(face({}), im));
    const unsigned s = *render::monkSwatch(tone);
    const float swatch = luma(glm::vec3(float(s >> 16), float((s >> 8) & 255), float(s & 255)));
    const float forehead = mean(im, mid + glm::vec2(0.0f, -0.6f * d)) / swatch;
    const float sides = (mean(im, mid + glm::vec2(-0.8f * d, 0.7f * d)) + mean(im, mid + glm::vec2(0.8f * d, 0.7f * d))) /
                        (2.0f * swatch);
    int i = 0;
    for (const float r : {forehead, sides}) lo[i] = std::min(lo[i], r), hi[i] = std::max(hi[i], r), ++i;
    seen += " " + std::to_string(tone) + ": " + std::to_string(forehead) + " / " + std::to_string(sides);
  }
  EXPECT_LT(hi[0], lo[0] * 1.25f) << "forehead / sides against the swatch:" << seen;
  EXPECT_LT(hi[1], lo[1] * 1.25f) << "forehead / sides against the swatch:" << seen;
  // In the light the skin keeps most of its swatch's lightness.
  EXPECT_GT(lo[0], 0.7f) << seen;
}

// The open mouth (AU26 at 5): teeth show, and the cavity behind them is
// dark, as in a photograph, not a lit pink wall of tongue and throat.
TEST_F(DefaultHead, OpenMouthShowsTeethInADarkCavity) {
  constexpr int size = 512;
  auto r = frontRenderer(size);
  Image neutral, open;
  ASSERT_TRUE(r->render(face({}), neutral));
  ASSERT_TRUE(r->render(face({{"AU26", 5}}), open));
  // The mouth box: between the lip corners (landmarks 48, 54), from the upper lip down 3 cm.
  const glm::vec2 c0 = project(landmark(5708), size), c1 = project(landmark(6213), size);
  const glm::vec2 top = project(landmark(0), size);
  const float x0 = std::min(c0.x, c1.x), x1 = std::max(c0.x, c1.x), w = x1 - x0;
  int teeth = 0;               // changed to light and nearly grey (lips and tongue are red)
  std::vector<float> opened;   // changed, in the inner half of the mouth's width
  for (int y = int(top.y); y < int(top.y + 0.06f * size); ++y)
    for (int x = int(x0); x < int(x1); ++x) {
      if (!differs(neutral, open, x, y, 20)) continue;
      const glm::vec3 c = rgb(open, glm::vec2(x, y));
      teeth += luma(c) > 120.0f && c.r - c.b < 40.0f;
      if (x >= int(x0 + 0.25f * w) && x < int(x1 - 0.25f * w)) opened.push_back(luma(c));
    }
  EXPECT_GT(teeth, 15);
  ASSERT_GT(opened.size(), 100u);
  std::sort(opened.begin(), opened.end());
  const float dark = opened[opened.size() / 4];  // the darkest quarter: the cavity
  const float lip = luma(rgb(open, top + glm::vec2(0.0f, -0.004f * size)));
  EXPECT_LT(dark, 45.0f);
  EXPECT_LT(dark * 2.5f, lip) << "upper lip " << lip;
}

// The wrinkle map: AU9 creases the nose root against the same face with the
// map taken out, leaves the forehead alone, and at rest the face is exactly
// the one without a map (no wrinkle active: the plain skin variant draws).
TEST_F(DefaultHead, NoseWrinklerCreasesTheNoseRootOnlyWhileActive) {
  ASSERT_GE(model_.meshes[0].wrinkleMap.texture, 0) << "the bundled head has no wrinkle map";
  model::Model plain = model_;
  plain.meshes[0].wrinkleMap = {};
  constexpr int size = 512;
  const OffscreenOptions o{size, size, render::CameraView::Front, render::Antialiasing::Fxaa, false};
  Image restA, restB, au9A, au9B;
  std::string error;
  {  // one OSMesa context at a time: each renderer draws with its own
    auto creased = make(model_, *profile_, o);
    ASSERT_TRUE(creased->render(face({}), restA, &error)) << error;
    ASSERT_TRUE(creased->render(face({{"AU9", 5}}), au9A, &error)) << error;
  }
  {
    auto smooth = make(plain, *profile_, o);
    ASSERT_TRUE(smooth->render(face({}), restB, &error)) << error;
    ASSERT_TRUE(smooth->render(face({{"AU9", 5}}), au9B, &error)) << error;
  }
  EXPECT_TRUE(restA.rgba == restB.rgba) << "the rest face changed";
  // Boxes in interocular distances from the eyes' midpoint (y down).
  const float k = float(size) / float(kSize), d = std::abs(eyeL_.x - eyeR_.x) * k;
  const glm::vec2 mid = (eyeL_ + eyeR_) * 0.5f * k;
  auto changed = [&](float x0, float x1, float y0, float y1) {
    int n = 0;
    for (int y = int(mid.y + y0 * d); y < int(mid.y + y1 * d); ++y)
      for (int x = int(mid.x + x0 * d); x < int(mid.x + x1 * d); ++x) n += differs(au9A, au9B, x, y, 2);
    return n;
  };
  const int noseRoot = changed(-0.3f, 0.3f, -0.2f, 0.35f), forehead = changed(-0.6f, 0.6f, -1.0f, -0.5f);
  EXPECT_GT(noseRoot, 100) << "nose root pixels changed by the wrinkle map";  // 210 when written
  EXPECT_EQ(forehead, 0) << "forehead pixels changed by the wrinkle map";
}

TEST_F(DefaultHead, HeadAndEyeNodesFollowTheEngine) {
  auto r = make(model_, *profile_, {128, 128, render::CameraView::Front, render::Antialiasing::None, false});
  Image neutral, turned, eyes;
  ASSERT_TRUE(r->render(face({}), neutral));
  ASSERT_TRUE(r->render(face({{"AU51", 4}}), turned));
  ASSERT_TRUE(r->render(face({{"AU61", 4}}), eyes));
  EXPECT_NE(neutral.rgba, turned.rgba);
  EXPECT_NE(neutral.rgba, eyes.rgba);
}

}  // namespace
}  // namespace facsrig::test
