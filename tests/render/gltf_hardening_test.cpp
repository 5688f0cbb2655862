// Issue 15: any glTF a user opens fails cleanly, with a message, in bounded
// memory and time. The hostile files are made here.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <variant>

#include "model/gltf_loader.hpp"
#include "test_glb.hpp"

using namespace facsrig;
using namespace facsrig::model;
using namespace facsrig::model;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::vector<std::uint8_t> bytesOf(const std::string& s) { return {s.begin(), s.end()}; }

std::string errorOf(const std::variant<Model, std::string>& r) {
  return std::holds_alternative<std::string>(r) ? std::get<std::string>(r) : "(loaded)";
}

// A minimal valid .gltf whose one buffer lives at `uri`.
std::string gltfWithBufferUri(const std::string& uri) {
  return json{{"asset", {{"version", "2.0"}}},
              {"buffers", json::array({{{"byteLength", 36}, {"uri", uri}}})},
              {"bufferViews", json::array({{{"buffer", 0}, {"byteLength", 36}}})},
              {"accessors", json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}}})},
              {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}}})}}})}}
      .dump();
}

}  // namespace

TEST(GltfHardening, DeepJsonIsRefusedBeforeTinygltfSeesIt) {
  // 100,000 levels in 200 KB overflowed tinygltf's stack (SIGSEGV, no message).
  const std::string deep = R"({"asset":{"version":"2.0"},"extras":)" + std::string(100000, '[') + std::string(100000, ']') + "}";
  EXPECT_EQ(errorOf(loadModelFromMemory(bytesOf(deep), "deep.gltf", ".")),
            "deep.gltf: line 1, column 100 (byte 100): nested deeper than 64 levels");
  // The same in a GLB's JSON chunk.
  facsrig::test::GlbBuilder b;
  b.doc()["extras"] = json::array();
  json* at = &b.doc()["extras"];
  for (int i = 0; i < 200; ++i) {
    at->push_back(json::array());
    at = &at->back();
  }
  EXPECT_NE(errorOf(loadModelFromMemory(b.build(), "deep.glb", ".")).find("deep.glb: JSON chunk: line 1, column"),
            std::string::npos);
}

TEST(GltfHardening, BufferUrisMustBeRegularFiles) {
  const std::string dir = facsrig::test::tempDir() + "/uris";
  fs::create_directories(dir + "/adir");
  const std::string fifo = dir + "/fifo.bin";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // A directory aborted with an uncaught bad_alloc; a FIFO blocked for ever.
  EXPECT_NE(errorOf(loadModelFromMemory(bytesOf(gltfWithBufferUri("adir")), "d.gltf", dir))
                .find(dir + "/adir: cannot open file: Is a directory"),
            std::string::npos);
  EXPECT_NE(errorOf(loadModelFromMemory(bytesOf(gltfWithBufferUri("fifo.bin")), "f.gltf", dir))
                .find(dir + "/fifo.bin: cannot open file: Is a FIFO (named pipe), not a regular file"),
            std::string::npos);
  // Shell-style expansion is not done on uris (tinygltf's default used wordexp).
  EXPECT_NE(errorOf(loadModelFromMemory(bytesOf(gltfWithBufferUri("$(touch%20x).bin")), "w.gltf", dir)).find("w.gltf: "),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/x"));
  fs::remove_all(dir);
}

TEST(GltfHardening, DeclaredSizesAreBudgetedBeforeDecoding) {
  // 5.5 KB of sparse accessors claiming 4 M vertices x 64 meshes grew to 3.9 GB.
  facsrig::test::GlbBuilder b;
  const int pos = b.sparseVec3(4u << 20, {0}, {{1, 0, 0}});
  for (int m = 0; m < 64; ++m)
    b.doc()["meshes"].push_back({{"primitives", json::array({{{"attributes", {{"POSITION", pos}}}}})}});
  const auto glb = b.build();
  EXPECT_LT(glb.size(), 8000u);
  EXPECT_EQ(errorOf(loadModelFromMemory(glb, "huge.glb", ".")),
            "huge.glb: /meshes: decoding needs 3072 MiB (declared accessor counts), more than the budget of 1024 MiB");
  // 256 sparse morph targets on 4 M vertices: refused before 17-26 s of work.
  facsrig::test::GlbBuilder t;
  const int p = t.sparseVec3(4u << 20, {0}, {{1, 0, 0}});
  json targets = json::array();
  for (int k = 0; k < 256; ++k) targets.push_back({{"POSITION", p}});
  t.doc()["meshes"].push_back({{"primitives", json::array({{{"attributes", {{"POSITION", p}}}, {"targets", targets}}})}});
  EXPECT_NE(errorOf(loadModelFromMemory(t.build(), "targets.glb", ".")).find("targets.glb: /meshes: decoding needs"),
            std::string::npos);
}

TEST(GltfHardening, ALongNodeChainLoadsAndACycleIsFound) {
  facsrig::test::GlbBuilder b;
  const int pos = b.vec3Accessor({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, true);
  b.doc()["meshes"].push_back({{"primitives", json::array({{{"attributes", {{"POSITION", pos}}}}})}});
  const int n = 65535;  // the quadratic cycle check took 9.6 s
  json nodes = json::array();
  for (int i = 0; i < n; ++i) nodes.push_back(i + 1 < n ? json{{"children", {i + 1}}} : json{{"mesh", 0}});
  b.doc()["nodes"] = nodes;
  auto r = loadModelFromMemory(b.build(), "chain.glb", ".");
  ASSERT_TRUE(std::holds_alternative<Model>(r)) << std::get<std::string>(r);
  EXPECT_EQ(std::get<Model>(r).nodes.size(), std::size_t(n));

  b.doc()["nodes"] = json::array({{{"mesh", 0}}, {{"children", {2}}}, {{"children", {1}}}});
  EXPECT_EQ(errorOf(loadModelFromMemory(b.build(), "cycle.glb", ".")), "cycle.glb: /nodes/1: node hierarchy has a cycle");
}

TEST(GltfHardening, ModelFilesAreBoundedAndTyped) {
  EXPECT_EQ(errorOf(loadModel("/dev/zero")), "/dev/zero: cannot open file: Is a character device, not a regular file");
  const std::string dir = facsrig::test::tempDir() + "/models";
  fs::create_directories(dir);
  EXPECT_EQ(errorOf(loadModel(dir)), dir + ": cannot open file: Is a directory");
  // A 2 GB sparse file was read in full; now refused by its size.
  const std::string sparse = dir + "/sparse.glb";
  std::ofstream(sparse).close();
  fs::resize_file(sparse, std::uintmax_t(3) << 30);
  EXPECT_EQ(errorOf(loadModel(sparse)),
            sparse + ": file too large: 3221225472 bytes, the limit for a glTF model is 536870912");
  fs::remove_all(dir);
}
