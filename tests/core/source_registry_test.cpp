#include "core/source_registry.hpp"

#include <gtest/gtest.h>

namespace facsrig {
using namespace facsrig::core;
namespace {

TEST(SourceRegistry, TheApiIsSourceZeroAndNamesKeepTheirIds) {
  SourceRegistry r;
  EXPECT_EQ(r.name(kApiSource), "api");
  EXPECT_EQ(r.registerSource("api"), kApiSource);
  const SourceId pad = r.registerSource("sdl:030000005e0400008e02000014010000");
  const SourceId osc = r.registerSource("osc:127.0.0.1:9000");
  EXPECT_NE(pad, osc);
  EXPECT_NE(pad, kApiSource);
  EXPECT_EQ(r.registerSource("sdl:030000005e0400008e02000014010000"), pad);  // replugged: same id
  EXPECT_EQ(r.name(osc), "osc:127.0.0.1:9000");
  EXPECT_EQ(r.size(), 3u);
}

TEST(SourceRegistry, NamesAreCleanedForCsvAndLogs) {
  SourceRegistry r;
  const SourceId id = r.registerSource("pad,\"evil\"\n\x1b[2J");
  EXPECT_EQ(r.name(id), "pad__evil___[2J");
  EXPECT_EQ(r.name(r.registerSource("")), "unnamed");
  EXPECT_EQ(r.name(999), "source#999");
  EXPECT_EQ(r.name(r.registerSource(std::string(500, 'x'))).size(), 200u);
}

TEST(SourceRegistry, NewNamesPastTheBoundShareOneId) {
  SourceRegistry r;
  const SourceId early = r.registerSource("sdl:pad");
  for (std::size_t k = r.size(); k + 1 < SourceRegistry::kMaxSources; ++k) r.registerSource("osc:host:" + std::to_string(k));
  EXPECT_EQ(r.size(), SourceRegistry::kMaxSources - 1);
  const SourceId a = r.registerSource("osc:host:a"), b = r.registerSource("osc:host:b");
  EXPECT_EQ(a, b);
  EXPECT_EQ(r.name(a), "other");
  EXPECT_EQ(r.size(), SourceRegistry::kMaxSources);
  EXPECT_EQ(r.registerSource("sdl:pad"), early);  // known names keep their ids
  for (int k = 0; k < 1000; ++k) r.registerSource("osc:flood:" + std::to_string(k));
  EXPECT_EQ(r.size(), SourceRegistry::kMaxSources);
}

}  // namespace
}  // namespace facsrig
