// Tests on the committed asset (assets/face/): the glTF opens as plain glTF
// 2.0, the profile drives every AU of the catalog, and each AU at 5 moves
// ICT's 68 landmark vertices the way FACS describes - on the generic face and
// on 20 drawn identities.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <set>
#include <tiny_gltf.h>

#include "core/au_catalog.hpp"
#include "vertex_order.hpp"
#include "model/gltf_loader.hpp"
#include "model/identity.hpp"
#include "render/morph_blender.hpp"
#include "render/pose_binding.hpp"
#include "core/rig_profile.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::model;
using namespace facsrig::render;

namespace {

const std::string kDir = FACE_ASSET_DIR;

// ICT's landmark vertex indices (its README), Multi-PIE 68-point order.
const int kLandmarks[68] = {
    1225, 1888, 1052, 367,  1719, 1722, 2199, 1447, 966,  3661, 4390, 3927, 3924, 2608, 3272, 4088, 3443,
    268,  493,  1914, 2044, 1401, 3615, 4240, 4114, 2734, 2509, 978,  4527, 4942, 4857, 1140, 2075, 1147,
    4269, 3360, 1507, 1542, 1537, 1528, 1518, 1511, 3742, 3751, 3756, 3721, 3725, 3732, 5708, 5695, 2081,
    0,    4275, 6200, 6213, 6346, 6461, 5518, 5957, 5841, 5702, 5711, 5533, 6216, 6207, 6470, 5517, 5966};
// Multi-PIE mirror twins (the point on the other side of the face).
int mirrorOf(int i) {
  static const std::map<int, int> pairs = [] {
    std::map<int, int> p;
    auto add = [&](int a, int b) { p[a] = b, p[b] = a; };
    for (int k = 0; k < 8; ++k) add(k, 16 - k);
    for (int k = 0; k < 5; ++k) add(17 + k, 26 - k);
    add(31, 35), add(32, 34), add(36, 45), add(37, 44), add(38, 43), add(39, 42), add(40, 47), add(41, 46);
    add(48, 54), add(49, 53), add(50, 52), add(55, 59), add(56, 58), add(60, 64), add(61, 63), add(65, 67);
    return p;
  }();
  auto it = pairs.find(i);
  return it == pairs.end() ? i : it->second;
}

struct Asset {
  model::Model model;
  RigProfile profile = RigProfile::permissive();
  model::IdentityModes modes;
  std::vector<std::uint32_t> landmark;  // render vertex of each landmark
  std::vector<std::uint32_t> sclera[2];  // render vertices of the left (+x) / right eyeball shell (sclera + cornea)
  std::vector<std::uint32_t> iris[2];
  std::vector<std::uint32_t> scleraOnly[2];  // without the cornea's bulge
};

const Asset& asset() {
  static Asset* a = [] {
    auto* s = new Asset;
    auto m = model::loadModel(kDir + "/face.glb");
    if (auto* e = std::get_if<std::string>(&m)) throw std::runtime_error(*e);
    s->model = std::get<model::Model>(std::move(m));
    auto p = RigProfile::load(kDir + "/profile.json");
    if (auto* e = std::get_if<std::string>(&p)) throw std::runtime_error(*e);
    s->profile = std::get<RigProfile>(std::move(p));
    auto id = model::loadIdentityModes(kDir + "/identity.bin");
    if (auto* e = std::get_if<std::string>(&id)) throw std::runtime_error(*e);
    s->modes = std::get<model::IdentityModes>(std::move(id));
    std::map<std::uint32_t, std::uint32_t> first;
    for (std::uint32_t i = 0; i < s->modes.topo.size(); ++i) first.try_emplace(s->modes.topo[i], i);
    for (int v : kLandmarks) s->landmark.push_back(first.at(std::uint32_t(v)));
    const auto& mesh = s->model.meshes[0];
    for (const auto& prim : mesh.primitives)
      if (prim.material >= 0 && (s->model.materials[std::size_t(prim.material)].name == "sclera" ||
                                 s->model.materials[std::size_t(prim.material)].name == "cornea"))
        for (std::uint32_t v : prim.indices) {
          s->sclera[mesh.streams[0].positions[v].x >= 0 ? 0 : 1].push_back(v);
          if (s->model.materials[std::size_t(prim.material)].name == "sclera")
            s->scleraOnly[mesh.streams[0].positions[v].x >= 0 ? 0 : 1].push_back(v);
        }
      else if (prim.material >= 0 && s->model.materials[std::size_t(prim.material)].name == "iris")
        for (std::uint32_t v : prim.indices) s->iris[mesh.streams[0].positions[v].x >= 0 ? 0 : 1].push_back(v);
    return s;
  }();
  return *a;
}

// World positions of every vertex of mesh 0 for AU intensities `aus` on `m`.
std::vector<glm::vec3> posed(const model::Model& m, const std::map<std::string, double>& aus) {
  const Asset& a = asset();
  FaceState st;
  st.output.assign(channelCount(), 0.0);
  for (const auto& [key, v] : aus) {
    auto ids = resolveAuKey(key);
    if (!ids) throw std::runtime_error("bad AU " + key);
    for (ChannelId c : *ids) st.output[c] = v;
  }
  const RigPose rp = a.profile.evaluate(st);
  render::PoseBinding binding(m, a.profile);
  render::ModelPose mp = render::restPose(m);
  binding.apply(rp, mp);
  render::MorphBlender blender(m.meshes[0].streams[0]);
  blender.blend(mp.weights[0]);
  const model::Node& node = m.nodes[0];
  const glm::mat4 world = glm::translate(glm::mat4(1.0f), node.translation + mp.translation[0]) *
                          glm::mat4_cast(node.rotation * mp.rotation[0]);
  std::vector<glm::vec3> out;
  out.reserve(blender.positions().size());
  for (const glm::vec3& p : blender.positions()) out.push_back(glm::vec3(world * glm::vec4(p, 1.0f)));
  return out;
}

struct Marks {
  std::vector<glm::vec3> p;  // 68 landmarks, metres
  glm::vec3 operator[](int i) const { return p[std::size_t(i)]; }
};
Marks marks(const std::vector<glm::vec3>& all) {
  Marks m;
  for (std::uint32_t v : asset().landmark) m.p.push_back(all[v]);
  return m;
}

constexpr float kMm = 0.001f;

// The FACS reading of one AU at 5, against the rest pose r; empty when it holds.
std::string facsCheck(const std::string& au, const Marks& r, const Marks& x) {
  auto dy = [&](int i) { return x[i].y - r[i].y; };
  auto dz = [&](int i) { return x[i].z - r[i].z; };
  auto absx = [&](const Marks& m, int i) { return std::abs(m[i].x); };
  auto dist = [](const Marks& m, int i, int j) { return glm::length(m[i] - m[j]); };
  auto width = [&](const Marks& m) { return dist(m, 48, 54); };
  auto gap = [&](const Marks& m) { return dist(m, 62, 66); };
  auto eyeOpen = [&](const Marks& m) { return (dist(m, 37, 41) + dist(m, 38, 40) + dist(m, 43, 47) + dist(m, 44, 46)) / 4; };
  std::string f;
  auto need = [&](bool ok, const char* what) {
    if (!ok) f += std::string(f.empty() ? "" : "; ") + what;
  };
  // Inner brow ends: 21/22; outer: 17/26; upper lids 37,38,43,44; lower 40,41,46,47.
  const float innerUp = (dy(21) + dy(22)) / 2, outerUp = (dy(17) + dy(26)) / 2;
  if (au == "AU1") need(innerUp > 2 * kMm && innerUp > outerUp + 1 * kMm, "inner brow up more than outer");
  if (au == "AU2") need(outerUp > 2 * kMm && outerUp > innerUp, "outer brow up more than inner");
  if (au == "AU4")
    need((dy(19) + dy(24)) / 2 < -1.5f * kMm && absx(x, 21) + absx(x, 22) < absx(r, 21) + absx(r, 22) - 0.5f * kMm,
         "brows down and together");
  if (au == "AU5") need((dy(37) + dy(38) + dy(43) + dy(44)) / 4 > 0.7f * kMm, "upper lids up");
  if (au == "AU6") need((dy(40) + dy(41) + dy(46) + dy(47)) / 4 > 0.5f * kMm && eyeOpen(x) < eyeOpen(r), "cheeks/lower lids up, eye narrowed");
  if (au == "AU7") need((dy(40) + dy(41) + dy(46) + dy(47)) / 4 > 0.3f * kMm && eyeOpen(x) < eyeOpen(r) - 0.5f * kMm, "lower lids up, eye narrowed");
  if (au == "AU9") need((dy(31) + dy(35)) / 2 > 1 * kMm, "nostril wings up");
  if (au == "AU10") need(dy(51) > 1 * kMm && (dy(50) + dy(52)) / 2 > 1 * kMm, "upper lip up");
  if (au == "AU11") need((dy(50) + dy(52)) / 2 > 0.5f * kMm, "mid-lateral upper lip up");
  if (au == "AU12")
    need((dy(48) + dy(54)) / 2 > 2 * kMm && width(x) > width(r) + 2 * kMm, "lip corners up and out");
  if (au == "AU13") need((dy(48) + dy(54)) / 2 > 1.5f * kMm, "corners up");
  if (au == "AU14") need(dz(48) + dz(54) < 0 || width(x) > width(r), "corners back (dimpler)");
  if (au == "AU15") need((dy(48) + dy(54)) / 2 < -1.5f * kMm, "lip corners down");
  if (au == "AU16") need(dy(57) < -1.5f * kMm, "lower lip down");
  if (au == "AU17") need(dy(57) > 0.5f * kMm, "lower lip pushed up");
  if (au == "AU18") need(width(x) < width(r) - 3 * kMm && (dz(51) + dz(57)) / 2 > 1 * kMm, "lips narrowed and forward");
  if (au == "AU20") need(width(x) > width(r) + 2 * kMm, "lips stretched sideways");
  if (au == "AU22") need((dz(51) + dz(57)) / 2 > 1 * kMm, "lips funnel forward");
  if (au == "AU23") need(dist(x, 51, 57) < dist(r, 51, 57) - 0.5f * kMm, "red parts narrowed");
  // ICT's inner lip landmarks roll apart as the lips press; the red parts' height is the reading.
  if (au == "AU24") need(dist(x, 51, 57) < dist(r, 51, 57) - 2 * kMm && width(x) < width(r) + 3 * kMm, "lips pressed together");
  if (au == "AU25") need(gap(x) > gap(r) + 2 * kMm && dy(8) > -6 * kMm, "lips part, jaw nearly still");
  if (au == "AU26") need(dy(8) < -8 * kMm && gap(x) > gap(r) + 8 * kMm, "chin down, lips parted");
  if (au == "AU27") need(dy(8) < -18 * kMm, "mouth stretched open");
  if (au == "AU28") need(dist(x, 51, 57) < dist(r, 51, 57) - 3 * kMm, "lips sucked in");
  if (au == "AU38") need(dist(x, 31, 35) > dist(r, 31, 35) + 0.5f * kMm, "nostrils wider");
  if (au == "AU39") need(dist(x, 31, 35) < dist(r, 31, 35) - 0.3f * kMm, "nostrils narrower");
  if (au == "AU41") need(eyeOpen(x) < eyeOpen(r) - 1.5f * kMm && eyeOpen(x) > 1 * kMm, "upper lids lower, eye still open");
  if (au == "AU42") need(eyeOpen(x) < eyeOpen(r) * 0.45f && eyeOpen(x) > 0.2f * kMm, "a slit");
  // Closed: each upper lid landmark comes down to the lower one (at rest 8 mm apart); what
  // is left is the lids' thickness and the landmarks' offset along the lid (about 1 mm).
  auto shut = [&](int up, int low) { return x[up].y - x[low].y < 1.2f * kMm && dist(x, up, low) < 2 * kMm; };
  if (au == "AU43" || au == "AU45") {
    const float worst = std::max({x[37].y - x[41].y, x[38].y - x[40].y, x[43].y - x[47].y, x[44].y - x[46].y});
    if (!(shut(37, 41) && shut(38, 40) && shut(43, 47) && shut(44, 46)))
      f += "eyes closed, no gap (gap " + std::to_string(worst / kMm) + " mm)";
  }
  if (au == "AU46") need(shut(37, 41) && shut(38, 40) && shut(43, 47) && shut(44, 46), "eyes closed, no gap");
  if (au == "AU44") need(eyeOpen(x) < eyeOpen(r) - 1.5f * kMm, "squint");
  if (au == "AU51") need(x[30].x > r[30].x + 20 * kMm && glm::length(x[8] - r[8]) > 10 * kMm, "face turns to its left (+x)");
  if (au == "AU52") need(x[30].x < r[30].x - 20 * kMm, "face turns to its right (-x)");
  if (au == "AU53") need(x[30].y > r[30].y + 5 * kMm || dz(8) > 5 * kMm, "head up");
  if (au == "AU54") need(dy(30) < -5 * kMm, "head down");
  if (au == "AU55") need(x[27].x > r[27].x + 5 * kMm, "head tilts to its left");
  if (au == "AU56") need(x[27].x < r[27].x - 5 * kMm, "head tilts to its right");
  if (au == "AU57") need(dz(30) > 10 * kMm, "head forward");
  if (au == "AU58") need(dz(30) < -10 * kMm, "head back");
  if (au == "AU63") need((dy(37) + dy(44)) / 2 > 0.3f * kMm, "upper lids follow the eyes up");
  if (au == "AU64") need((dy(37) + dy(44)) / 2 < -0.3f * kMm, "upper lids follow the eyes down");
  return f;
}

std::vector<std::string> auNames() {
  std::vector<std::string> out;
  for (const AuInfo& a : auCatalog()) out.push_back("AU" + std::to_string(a.code));
  return out;
}

glm::vec3 centroid(const std::vector<glm::vec3>& all, const std::vector<std::uint32_t>& idx) {
  glm::vec3 c(0.0f);
  for (std::uint32_t v : idx) c += all[v];
  return c / float(idx.size());
}

}  // namespace

TEST(FaceAsset, SizesStayWithinTheRepositoryBudget) {
  std::uintmax_t total = 0;
  for (const auto& e : std::filesystem::directory_iterator(kDir)) {
    EXPECT_LT(e.file_size(), 20u * 1000 * 1000) << e.path();
    total += e.file_size();
  }
  EXPECT_LT(total, 30u * 1000 * 1000);
}

// The generator orders triangles and vertices for llvmpipe's vertex splitter
// (tools/facegen/vertex_order.hpp): 26,846 vertex shader runs for 23,896
// vertex uses (a seam vertex counted once per primitive), 1.12 each; in the
// layout's numbering before (buildLayout) they were 36,207, 1.52.
TEST(FaceAsset, VerticesAreOrderedForTheSplitter) {
  const auto& mesh = asset().model.meshes[0];
  std::size_t runs = 0, used = 0;
  for (const auto& p : mesh.primitives) {
    runs += facegen::splitterFetches(p.indices);
    used += std::set<std::uint32_t>(p.indices.begin(), p.indices.end()).size();
  }
  EXPECT_LT(double(runs), 1.2 * double(used)) << runs << " shader runs for " << used << " vertices";
}

TEST(FaceAsset, PlainGltfWithNamedTargets) {
  // tinygltf as an independent reader: the file is plain glTF 2.0 (no extensions).
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&m, &err, &warn, kDir + "/face.glb")) << err;
  EXPECT_TRUE(m.extensionsUsed.empty());
  ASSERT_EQ(m.meshes.size(), 1u);
  const auto& names = m.meshes[0].extras.Get("targetNames");
  ASSERT_TRUE(names.IsArray());
  std::set<std::string> got;
  for (std::size_t i = 0; i < names.ArrayLen(); ++i) got.insert(names.Get(int(i)).Get<std::string>());
  for (const char* n : {"eyeBlink_L", "mouthSmile_R", "jawOpen", "browInnerUp_L", "PupilDilate_L", "cheekRaiser_R"})
    EXPECT_TRUE(got.count(n)) << n;
  for (const auto& p : m.meshes[0].primitives) EXPECT_EQ(p.targets.size(), names.ArrayLen());
}

TEST(FaceAsset, EveryPartHasItsMaterial) {
  std::set<std::string> mats;
  for (const auto& p : asset().model.meshes[0].primitives) mats.insert(asset().model.materials[std::size_t(p.material)].name);
  for (const char* n : {"skin", "lips", "skin_head", "mouth_cavity", "eye_socket", "gums", "tongue", "teeth", "sclera",
                        "cornea", "iris", "lacrimal_fluid", "eye_blend", "eye_occlusion", "eyelashes"})
    EXPECT_TRUE(mats.count(n)) << n;
}

TEST(FaceAsset, ProfileDrivesEveryCatalogAuOnThisModel) {
  const Asset& a = asset();
  for (const Channel& c : channels()) EXPECT_TRUE(a.profile.mapping(c.id).has_value()) << c.name;
  render::PoseBinding binding(a.model, a.profile);
  EXPECT_TRUE(binding.problems().empty()) << (binding.problems().empty() ? "" : binding.problems()[0]);
}

TEST(FaceAsset, ZeroWeightsLeaveTheRestPoseUntouched) {
  const auto& m = asset().model;
  const auto p = posed(m, {});
  const glm::vec3 t = m.nodes[0].translation;
  for (std::size_t i = 0; i < p.size(); ++i) ASSERT_EQ(p[i], m.meshes[0].streams[0].positions[i] + t) << i;
  // Identity 0 restores exactly what the file holds.
  model::Model copy = m;
  auto baker = model::IdentityBaker::create(copy, asset().modes);
  ASSERT_TRUE(std::holds_alternative<model::IdentityBaker>(baker));
  auto& b = std::get<model::IdentityBaker>(baker);
  b.apply(copy, model::drawIdentity(5, b.modes()));
  EXPECT_NE(copy.meshes[0].streams[0].positions, m.meshes[0].streams[0].positions);
  b.apply(copy, model::drawIdentity(0, b.modes()));
  EXPECT_EQ(copy.meshes[0].streams[0].positions, m.meshes[0].streams[0].positions);
  EXPECT_EQ(copy.meshes[0].streams[0].normals, m.meshes[0].streams[0].normals);
}

class FacsAu : public ::testing::TestWithParam<std::string> {};

TEST_P(FacsAu, MovesLandmarksTheFacsWay) {
  const auto& m = asset().model;
  const Marks r = marks(posed(m, {}));
  const Marks x = marks(posed(m, {{GetParam(), 5.0}}));
  EXPECT_EQ(facsCheck(GetParam(), r, x), "");
}

TEST_P(FacsAu, MovesLandmarksTheFacsWayOnTwentyIdentities) {
  model::Model copy = asset().model;
  auto baker = std::get<model::IdentityBaker>(model::IdentityBaker::create(copy, asset().modes));
  std::string failures;
  for (int id = 1; id <= 20; ++id) {
    baker.apply(copy, model::drawIdentity(std::uint64_t(id), baker.modes()));
    const std::string f = facsCheck(GetParam(), marks(posed(copy, {})), marks(posed(copy, {{GetParam(), 5.0}})));
    if (!f.empty()) failures += "identity " + std::to_string(id) + ": " + f + "\n";
  }
  EXPECT_EQ(failures, "");
}

INSTANTIATE_TEST_SUITE_P(Catalog, FacsAu, ::testing::ValuesIn(auNames()),
                         [](const auto& info) { return info.param; });

TEST(FaceAsset, BlinkClosesWithoutLidsInsideTheEyeball) {
  const Asset& a = asset();
  for (int id : {0, 3, 11}) {
    model::Model copy = a.model;
    auto baker = std::get<model::IdentityBaker>(model::IdentityBaker::create(copy, a.modes));
    baker.apply(copy, model::drawIdentity(std::uint64_t(id), baker.modes()));
    const auto rest = posed(copy, {});
    const auto shut = posed(copy, {{"AU45", 5.0}});
    for (int e = 0; e < 2; ++e) {
      // The shell's bounding-box centre (the cornea bulges, so use the sclera's extent in x and y).
      glm::vec3 lo(1e9f), hi(-1e9f);
      for (std::uint32_t v : a.sclera[e]) lo = glm::min(lo, rest[v]), hi = glm::max(hi, rest[v]);
      const glm::vec3 c = (lo + hi) * 0.5f;
      float radius = 0.0f;
      for (std::uint32_t v : a.sclera[e]) radius += glm::length(rest[v] - c);
      radius /= float(a.sclera[e].size());
      // Lid landmarks (both eyes' upper and lower lids) stay on or outside the eyeball.
      const int lids[2][4] = {{43, 44, 46, 47}, {37, 38, 40, 41}};
      const Marks x = marks(shut);
      for (int l : lids[e]) {
        const glm::vec3 p = x[l];
        if ((p.x >= 0) != (e == 0)) continue;
        // The eyeball's surface in the landmark's direction: the sclera vertex nearest that
        // direction (the cornea's 1.4 mm bulge is left out: ICT's closed lids touch it).
        const glm::vec3 dir = glm::normalize(p - c);
        float best = -2.0f, surface = radius;
        for (std::uint32_t v : a.scleraOnly[e]) {
          const float cosA = glm::dot(glm::normalize(shut[v] - c), dir);
          if (cosA > best) best = cosA, surface = glm::length(shut[v] - c);
        }
        // 0.5 mm: the lid margin rests on the eyeball, whose facets are coarser than that.
        EXPECT_GT(glm::length(p - c), surface - 0.5f * kMm) << "identity " << id << " landmark " << l;
      }
    }
  }
}

TEST(FaceAsset, LateralTwinsMirror) {
  const auto& m = asset().model;
  const Marks r = marks(posed(m, {}));
  for (const AuInfo& au : auCatalog()) {
    if (!au.lateral) continue;
    const std::string base = "AU" + std::to_string(au.code);
    const Marks L = marks(posed(m, {{base + "L", 5.0}})), R = marks(posed(m, {{base + "R", 5.0}}));
    float worst = 0.0f;
    for (int i = 0; i < 68; ++i) {
      const glm::vec3 dl = L[i] - r[i];
      const glm::vec3 dr = R[mirrorOf(i)] - r[mirrorOf(i)];
      worst = std::max(worst, glm::length(glm::vec3(-dl.x, dl.y, dl.z) - dr));
    }
    EXPECT_LT(worst, 1.0f * kMm) << base << ": L and R differ by " << worst / kMm << " mm at some landmark";
    // And the left one moves the left (+x) side more.
    float left = 0.0f, right = 0.0f;
    for (int i = 0; i < 68; ++i) {
      if (r[i].x > 1 * kMm) left += glm::length(L[i] - r[i]);
      if (r[i].x < -1 * kMm) right += glm::length(L[i] - r[i]);
    }
    EXPECT_GT(left, right) << base << "L";
  }
}

TEST(FaceAsset, EyesTurnWithTheirShapes) {
  const Asset& a = asset();
  const auto rest = posed(a.model, {});
  auto irisShift = [&](const char* au, int e) {
    return centroid(posed(a.model, {{au, 5.0}}), a.iris[e]) - centroid(rest, a.iris[e]);
  };
  for (int e = 0; e < 2; ++e) {
    EXPECT_GT(irisShift("AU61", e).x, 1 * kMm) << e;  // both eyes turn to the character's left
    EXPECT_LT(irisShift("AU62", e).x, -1 * kMm) << e;
    EXPECT_GT(irisShift("AU63", e).y, 1 * kMm) << e;
    EXPECT_LT(irisShift("AU64", e).y, -1 * kMm) << e;
  }
}

TEST(FaceAsset, HeadTurnKeepsTheNeckCut) {
  const auto& m = asset().model;
  const auto rest = posed(m, {});
  float yMin = 1e9f;
  for (const glm::vec3& p : rest) yMin = std::min(yMin, p.y);
  for (const char* au : {"AU51", "AU53", "AU55", "AU57"}) {
    const auto p = posed(m, {{au, 5.0}});
    float worst = 0.0f;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (rest[i].y < yMin + 0.01f) worst = std::max(worst, glm::length(p[i] - rest[i]));
    EXPECT_LT(worst, 0.5f * kMm) << au;
  }
}
