// Unit tests of facegen's pieces on small synthetic inputs (no ICT data).
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/quaternion.hpp>

#include "bake.hpp"
#include "glb.hpp"
#include "ict.hpp"
#include "model/identity.hpp"
#include "obj.hpp"
#include "profile.hpp"
#include "targets.hpp"
#include "wrinkle_map.hpp"

using namespace facegen;

namespace {

// Two quads side by side sharing an edge; the right one on its own uv island (a seam).
const char* kTwoQuads =
    "# two quads\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
    "vt 0 0\nvt 0.5 0\nvt 0.5 1\nvt 0 1\nvt 0.6 0\nvt 1 0\nvt 1 1\nvt 0.6 1\n"
    "usemtl M_Face\n"
    "f 1/1 2/2 3/3 4/4\n"
    "f 2/5/1 5/6/1 6/7/1 3/8/1\n";

std::string errorOf(const std::string& text) {
  try {
    parseObj(text, "t.obj");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(FacegenObj, ReadsPositionsUvsAndQuads) {
  const ObjMesh m = parseObj(kTwoQuads, "t.obj");
  ASSERT_EQ(m.v.size(), 6u);
  ASSERT_EQ(m.vt.size(), 8u);
  ASSERT_EQ(m.f.size(), 2u);
  EXPECT_EQ(m.f[1].n, 4);
  EXPECT_EQ(m.f[1].v[1], 4);
  EXPECT_EQ(m.f[1].t[2], 6);
}

TEST(FacegenObj, ErrorsNameFileAndLine) {
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nf 1 2 9\n"), "t.obj:3: vertex index 9 out of range");
  EXPECT_EQ(errorOf("v 0 0 x\n"), "t.obj:1: expected a number");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2\n"), "t.obj:4: a face needs at least 3 corners");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 2 0\nf 1 2 3 4 5\n"),
            "t.obj:6: faces with more than 4 corners are not supported");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1/4 2 3\n"), "t.obj:4: uv index 4 out of range");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 1 1 0\nf -1 -2 -3\n"), "t.obj:4: relative (negative) face indices are not supported");
  EXPECT_EQ(errorOf("# nothing\n"), "t.obj: no vertices");
}

TEST(FacegenObj, ShapesMustMatchTheNeutralCount) {
  EXPECT_EQ(parseObjPositions("v 1 2 3\nv 4 5 6\nf 1 2 1\n", "s.obj", 2)[1], glm::vec3(4, 5, 6));
  try {
    parseObjPositions("v 1 2 3\n", "s.obj", 2);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "s.obj: 1 vertices, expected 2 (the neutral mesh's count)");
  }
}

TEST(FacegenIct, PartsNeedIctsFaceCount) {
  EXPECT_THROW(ictFaceParts(2, "t.obj"), InputError);
  const auto parts = ictFaceParts(kIctFaces, "n.obj");
  EXPECT_EQ(parts.front(), kFace);
  EXPECT_EQ(parts[9230], kHeadNeck);
  EXPECT_EQ(parts[17006], kTeeth);
  EXPECT_EQ(parts.back(), kLashesR);
}

TEST(FacegenIct, LayoutSplitsVerticesAtUvSeams) {
  const ObjMesh m = parseObj(kTwoQuads, "t.obj");
  const Layout l = buildLayout(m, {kFace, kHeadNeck});
  // Vertices 2 and 3 (1-based) carry two uvs each: 6 positions, 8 render vertices.
  EXPECT_EQ(l.topo.size(), 8u);
  EXPECT_EQ(l.triangles[kFace].size(), 6u);
  EXPECT_EQ(l.triangles[kHeadNeck].size(), 6u);
  // glTF's v runs down.
  EXPECT_FLOAT_EQ(l.uv[3].y, 0.0f);
  EXPECT_FLOAT_EQ(l.uv[0].y, 1.0f);
}

TEST(FacegenIct, NormalsFaceTheWindingSide) {
  const ObjMesh m = parseObj(kTwoQuads, "t.obj");
  for (const glm::vec3& n : vertexNormals(m.f, m.v)) EXPECT_NEAR(n.z, 1.0f, 1e-6f);
}

TEST(FacegenIct, SparseTargetsDropOnlyTinyDeltas) {
  const ObjMesh m = parseObj(kTwoQuads, "t.obj");
  const Layout l = buildLayout(m, {kFace, kFace});
  std::vector<glm::vec3> d(6, glm::vec3(0.0f)), n(6, glm::vec3(0.0f));
  d[1] = glm::vec3(0, 0, 0.5f);     // kept: on a seam, so twice
  d[4] = glm::vec3(0.0005f, 0, 0);  // below the threshold
  const SparseTarget t = sparseTarget(l, d, n, 0.001f);
  EXPECT_EQ(t.index.size(), 2u);
  for (std::size_t k = 0; k < t.index.size(); ++k) EXPECT_EQ(l.topo[t.index[k]], 1u);
  EXPECT_FLOAT_EQ(t.maxDropped, 0.0005f);
}

TEST(FacegenIct, QuantisationKeepsItsErrorBound) {
  std::vector<glm::vec3> small(50), large(50);
  for (int i = 0; i < 50; ++i) {
    small[std::size_t(i)] = glm::vec3(std::sin(float(i)), std::cos(float(i) * 1.3f), 0.5f) * 0.004f;  // 4 mm
    large[std::size_t(i)] = glm::vec3(std::sin(float(i)), 0.2f, -1.0f) * 0.02f;                     // 20 mm
  }
  const QuantisedMode a = quantiseMode(small, 5e-5f), b = quantiseMode(large, 5e-5f);
  EXPECT_EQ(a.bytes, 1);
  EXPECT_EQ(b.bytes, 2);  // int8 steps of 20/127 mm would exceed 0.05 mm
  EXPECT_LT(a.maxError, 5e-5f);
  EXPECT_LT(b.maxError, 1e-6f);
  EXPECT_NEAR(float(a.q[0 * 3 + 1]) * a.scale, small[0].y, 5e-5f);
}

TEST(FacegenTargets, NodeRotationPlusCounterDeltaIsTheNeckTwist) {
  std::vector<glm::vec3> p = {{0, -18, 0}, {0, -12, 3}, {0, 5, 8}, {3, 0, 1}};
  const glm::vec3 pivot(0, -3, -1), axis(0, 1, 0);
  const auto full = neckRotation(p, pivot, axis, 30.0f, -17.0f, -10.0f);
  const auto counter = neckCounterRotation(p, pivot, axis, 30.0f, -17.0f, -10.0f);
  const glm::quat q = glm::angleAxis(glm::radians(30.0f), axis);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const glm::vec3 viaNode = pivot + q * (p[i] + counter[i] - pivot);
    EXPECT_LT(glm::length(viaNode - (p[i] + full[i])), 1e-4f) << i;
  }
  EXPECT_LT(glm::length(full[0]), 1e-6f);  // below the ramp: the neck's cut stays
  EXPECT_GT(glm::length(full[2]), 1.0f);   // the face turns
  EXPECT_LT(glm::length(counter[2]), 1e-6f);
}

TEST(FacegenTargets, NostrilWingMovesOutwardOnItsSideOnly) {
  std::vector<glm::vec3> p = {{1.5f, 0, 10}, {-1.5f, 0, 10}, {1.5f, 0, 5}, {4, 0, 10}};
  const auto d = nostrilWing(p, {true, true, true, true}, glm::vec3(1.5f, 0, 10), 0.45f, 0.15f, 1.2f);
  EXPECT_NEAR(d[0].x, 0.15f, 1e-6f);
  EXPECT_EQ(d[1], glm::vec3(0.0f));  // the other side
  EXPECT_EQ(d[2], glm::vec3(0.0f));  // behind the wing
  EXPECT_LT(d[3].x, 1e-4f);          // far away
}

TEST(FacegenBake, TexelsGetThePositionTheyMapTo) {
  // One quad whose uv covers the tile: texel colour = its x position.
  const ObjMesh m = parseObj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 1 0\nvt 2 0\nvt 2 1\nvt 1 1\nf 1/1 2/2 3/3 4/4\n", "q.obj");
  const auto n = vertexNormals(m.f, m.v);
  const Image img = bake(m, n, {0}, 1, 8, 4, false, [](const Texel& t) { return glm::vec4(t.p.x, t.p.y, 0, 1); });
  ASSERT_EQ(img.px.size(), 8u * 8u * 4u);
  // Left column ~ x 0, right ~ x 1; the top row is v = 1 (y = 1).
  EXPECT_LT(img.px[(3 * 8 + 0) * 4], 30);
  EXPECT_GT(img.px[(3 * 8 + 7) * 4], 220);
  EXPECT_GT(img.px[(0 * 8 + 3) * 4 + 1], 220);
  EXPECT_LT(img.px[(7 * 8 + 3) * 4 + 1], 30);
}

TEST(FacegenBake, BakeIsDeterministic) {
  const ObjMesh m = parseObj("v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nf 1/1 2/2 3/3\n", "t.obj");
  const auto n = vertexNormals(m.f, m.v);
  auto shade = [](const Texel& t) { return glm::vec4(valueNoise(t.p * 7.0f), fbm(t.p, 3), 0.5f, 1.0f); };
  EXPECT_EQ(encodePng(bake(m, n, {0}, 0, 32, 3, true, shade)), encodePng(bake(m, n, {0}, 0, 32, 3, true, shade)));
}

// A plane z = 0 facing +z whose OBJ uv is its (x, y) / 4: glTF u grows with
// x, glTF v (down) against y.
TEST(FacegenWrinkles, BakedFrameIsTheUvGradients) {
  const ObjMesh m = parseObj("v 0 0 0\nv 4 0 0\nv 4 4 0\nv 0 4 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n", "p.obj");
  const auto n = vertexNormals(m.f, m.v);
  bake(m, n, {0}, 0, 4, 3, false, [](const Texel& t) {
    EXPECT_NEAR(t.gu.x, 1.0f, 1e-5f);
    EXPECT_NEAR(t.gv.y, -1.0f, 1e-5f);
    return glm::vec4(0.0f);
  });
}

TEST(FacegenWrinkles, CreaseIsATaperedTroughWithShoulders) {
  const std::vector<Crease> c{{{{-2.0f, 0.0f}, {2.0f, 0.0f}}, 0.1f, 0.05f}};
  EXPECT_NEAR(creaseHeight(c, {0.0f, 0.0f}), -0.05f, 1e-4f);  // full depth in the middle
  EXPECT_GT(creaseHeight(c, {0.0f, 0.2f}), 0.0f);             // a raised shoulder beside it
  EXPECT_EQ(creaseHeight(c, {0.0f, 1.0f}), 0.0f);             // nothing far away
  EXPECT_EQ(creaseHeight(c, {-2.0f, 0.0f}), 0.0f);            // tapered to nothing at the ends
  EXPECT_GT(creaseHeight(c, {-1.8f, 0.0f}), creaseHeight(c, {-1.5f, 0.0f}));
}

TEST(FacegenWrinkles, TexelsHoldTheSlopeFlatIs128) {
  const std::vector<Crease> c{{{{-2.0f, 0.0f}, {2.0f, 0.0f}}, 0.1f, 0.05f}};
  Texel t{};
  t.n = glm::vec3(0, 0, 1), t.gu = glm::vec3(1, 0, 0), t.gv = glm::vec3(0, -1, 0);
  auto byte = [](float x) { return int(std::lround(x * 255.0f)); };
  t.p = glm::vec3(0.0f, 2.0f, 0.0f);  // far: flat
  EXPECT_EQ(byte(wrinkleTexel(c, t).r), 128);
  EXPECT_EQ(byte(wrinkleTexel(c, t).g), 128);
  // Above the trough the skin rises with y, so the normal tilts to -y, which is +v.
  t.p = glm::vec3(0.0f, 0.06f, 0.0f);
  EXPECT_EQ(byte(wrinkleTexel(c, t).r), 128);
  EXPECT_GT(byte(wrinkleTexel(c, t).g), 150);
  t.p = glm::vec3(0.0f, -0.06f, 0.0f);
  EXPECT_LT(byte(wrinkleTexel(c, t).g), 106);
  t.n = glm::vec3(0, 0, -1);  // skin facing away (inside a nostril): flat
  EXPECT_EQ(byte(wrinkleTexel(c, t).g), 128);
}

TEST(FacegenWrinkles, EachSideHasItsOwnRegions) {
  FaceFrame fr{};
  for (auto& p : fr.lm) p = glm::vec3(0.0f);
  const auto regions = headWrinkleRegions();
  ASSERT_EQ(regions.size(), 12u);
  const glm::vec3 front(0, 0, 1);
  for (std::size_t r = 0; r < 6; ++r) {
    EXPECT_EQ(regions[r].name.substr(regions[r].name.size() - 2), "_L");
    EXPECT_EQ(regions[r + 6].name.substr(regions[r + 6].name.size() - 2), "_R");
    for (const auto& [target, gain] : regions[r].targets) EXPECT_EQ(target.substr(target.size() - 2), "_L");
  }
  // The forehead 2 cm above the brows: the left regions on the left only, halves at the midline.
  const glm::vec3 left(2.0f, 2.0f, 0.0f), right(-2.0f, 2.0f, 0.0f), mid(0.0f, 2.0f, 0.0f);
  EXPECT_GT(regionMask(fr, 0, left, front), 0.0f);
  EXPECT_EQ(regionMask(fr, 0, right, front), 0.0f);
  EXPECT_GT(regionMask(fr, 6, right, front), 0.0f);
  EXPECT_EQ(regionMask(fr, 6, left, front), 0.0f);
  EXPECT_NEAR(regionMask(fr, 0, mid, front) + regionMask(fr, 6, mid, front), 1.0f, 1e-5f);
  EXPECT_EQ(regionMask(fr, 0, left, glm::vec3(0, 0, -1)), 0.0f);  // not on skin facing away
}

TEST(FacegenProfile, MirrorsSideNamesOnly) {
  EXPECT_EQ(mirrorName("mouthSmile_L"), "mouthSmile_R");
  EXPECT_EQ(mirrorName("eyeBlink_R"), "eyeBlink_L");
  EXPECT_EQ(mirrorName("jawOpen"), "jawOpen");
  const auto p = makeProfile();
  EXPECT_EQ(p["channels"]["AU12R"]["targets"]["mouthSmile_R"], 1.0);
  EXPECT_FALSE(p["channels"]["AU12R"]["targets"].contains("mouthSmile_L"));
}

// The runtime reader of identity.bin and ICT's coefficient JSON.
TEST(IdentityFile, DrawsAreReproducibleStandardNormals) {
  EXPECT_EQ(facsrig::model::drawIdentity(7, 100), facsrig::model::drawIdentity(7, 100));
  EXPECT_NE(facsrig::model::drawIdentity(7, 100), facsrig::model::drawIdentity(8, 100));
  for (float w : facsrig::model::drawIdentity(0, 100)) EXPECT_EQ(w, 0.0f);
  double sum = 0, sq = 0;
  const auto w = facsrig::model::drawIdentity(3, 20000);
  for (float x : w) sum += x, sq += double(x) * x;
  EXPECT_NEAR(sum / 20000, 0.0, 0.05);
  EXPECT_NEAR(sq / 20000, 1.0, 0.05);
}

TEST(IdentityFile, CoefficientErrorsNameFileAndPlace) {
  using facsrig::model::parseIdentityCoefficients;
  auto err = [](const std::string& t) {
    auto r = parseIdentityCoefficients(t, "me.json", 3);
    return std::holds_alternative<std::string>(r) ? std::get<std::string>(r) : std::string();
  };
  EXPECT_EQ(err("{\"identity_coefficients\": [1, 2]}"), "");
  EXPECT_EQ(std::get<std::vector<float>>(parseIdentityCoefficients("{\"identity_coefficients\": [1, 2]}", "x", 3))[2], 0.0f);
  EXPECT_EQ(err("{\"identity_coefficients\": [1, \"a\"]}"), "me.json: /identity_coefficients/1: expected a finite number within +-100");
  EXPECT_EQ(err("{\"identity_coefficients\": [1, 2, 3, 4]}"), "me.json: /identity_coefficients: 4 coefficients, the head has 3 identity modes");
  EXPECT_EQ(err("{}"), "me.json: /identity_coefficients: missing");
  EXPECT_EQ(err("[1"), "me.json: not JSON (byte 3)");
}

TEST(IdentityFile, TruncatedFilesAreRefusedWithTheOffset) {
  std::vector<std::uint8_t> b = {'F', 'R', 'I', 'D', 'E', 'N', 'T', '1'};
  auto u32 = [&](std::uint32_t x) {
    for (int i = 0; i < 4; ++i) b.push_back(std::uint8_t(x >> (8 * i)));
  };
  u32(2), u32(1), u32(3), u32(0);
  u32(0), u32(1), u32(1);  // render vertex -> ICT vertex
  u32(1);                  // int8 values
  const float scale = 0.5f;
  std::uint32_t sb;
  std::memcpy(&sb, &scale, 4);
  u32(sb);
  for (int i = 0; i < 6; ++i) b.push_back(std::uint8_t(std::int8_t(i - 3)));
  auto ok = facsrig::model::parseIdentityModes(b, "id.bin");
  ASSERT_TRUE(std::holds_alternative<facsrig::model::IdentityModes>(ok)) << std::get<std::string>(ok);
  EXPECT_FLOAT_EQ(float(std::get<facsrig::model::IdentityModes>(ok).q[0][0]) * scale, -1.5f);
  b.resize(b.size() - 2);
  auto bad = facsrig::model::parseIdentityModes(b, "id.bin");
  ASSERT_TRUE(std::holds_alternative<std::string>(bad));
  EXPECT_EQ(std::get<std::string>(bad), "id.bin: byte 44: file ends inside mode 0");
  b[0] = 'X';
  EXPECT_EQ(std::get<std::string>(facsrig::model::parseIdentityModes(b, "id.bin")), "id.bin: byte 0: not a facsrig identity file (FRIDENT1)");
}
