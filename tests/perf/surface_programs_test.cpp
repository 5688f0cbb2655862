// The surface shader is compiled per material variant (shading kind, alpha
// mask, textures, wrinkle map active): every variant must compile and link
// on llvmpipe, each gets its own program, and keys never collide.
#include <gtest/gtest.h>

#include <set>

#include "render/osmesa_context.hpp"
#include "render/surface_programs.hpp"

namespace facsrig::test {
namespace {

using render::Shading;
using render::SurfaceVariant;

std::vector<SurfaceVariant> allVariants() {
  std::vector<SurfaceVariant> out;
  for (int s = int(Shading::Skin); s <= int(Shading::ShadowOverlay); ++s)
    for (int bits = 0; bits < 8; ++bits)
      for (bool w : {false, true}) out.push_back({Shading(s), (bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0, w});
  return out;
}

TEST(SurfacePrograms, EveryVariantHasItsOwnKey) {
  std::set<int> keys;
  for (const SurfaceVariant& v : allVariants()) EXPECT_TRUE(keys.insert(v.key()).second) << "key " << v.key();
  EXPECT_EQ(keys.size(), allVariants().size());
}

TEST(SurfacePrograms, EveryVariantCompilesIntoItsOwnProgram) {
  std::string error;
  auto ctx = render::OsMesaContext::create(&error);
  ASSERT_TRUE(ctx) << error;
  render::SurfacePrograms programs(ctx->gl());
  std::set<unsigned> ids;
  // Without and with every texture and the wrinkle map: each #if branch once.
  for (const SurfaceVariant& v : allVariants()) {
    ASSERT_EQ(programs.find(v), nullptr);
    ASSERT_TRUE(programs.prepare(v, &error)) << error;
    const render::SurfaceProgram* p = programs.find(v);
    ASSERT_NE(p, nullptr);
    EXPECT_TRUE(ids.insert(p->id).second);
    // Every lit variant takes the lights; the unlit overlay needs none.
    if (v.shading != Shading::ShadowOverlay) {
      EXPECT_GE(p->loc[render::kLightDir], 0) << v.key();
    }
    EXPECT_GE(p->loc[render::kViewProjection], 0);
    ASSERT_TRUE(programs.prepare(v, &error));  // prepared twice: the same program
    EXPECT_EQ(programs.find(v)->id, p->id);
  }
  EXPECT_EQ(ids.size(), std::size_t(7 * 8 * 2));
}

}  // namespace
}  // namespace facsrig::test
