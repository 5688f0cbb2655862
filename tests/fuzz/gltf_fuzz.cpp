// libFuzzer target for the glTF loader (.glb and .gltf, detected by content).
// Invariants: no crash, hang or sanitizer report (loading, and the rest
// bounds of what loads); memory stays within the decode budget (run with
// -rss_limit_mb); an error names the file.
#include <cstdint>
#include <variant>
#include <vector>

#include "fuzz_support.hpp"
#include "model/gltf_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  facsrig::model::LoadLimits limits;
  limits.maxDecodedBytes = std::uint64_t(64) << 20;  // keeps each run fast; the logic is the same
  limits.maxTextureSize = 1024;
  // External uris resolve under a directory that does not exist.
  auto r = facsrig::model::loadModelFromMemory(bytes, "fuzz.glb", "/nonexistent-fuzz-dir", limits);
  if (auto* e = std::get_if<std::string>(&r)) facsrig::fuzz::checkError(*e, "fuzz.glb");
  // What a loaded model promises the renderer: its rest bounds (which skin
  // vertices by their joints) are computable for any file that loads.
  if (auto* m = std::get_if<facsrig::model::Model>(&r)) (void)m->restBounds();
  return 0;
}
