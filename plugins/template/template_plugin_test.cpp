// The template plug-in on a real RigRuntime (no socket): its option parses,
// its input sets targets as the named source, its output sees published frames.
#include "plugins/template/template_plugin.hpp"

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>

#include "core/au_catalog.hpp"
#include "runtime/rig_runtime.hpp"
#include "support/plugin_rig.hpp"

namespace facsrig {
using namespace facsrig::plugins::template_plugin;
using namespace facsrig::core;
using namespace facsrig::runtime;
namespace {

TEST(TemplatePlugin, SetsTargetsAsItsOwnSourceAndObservesFrames) {
  CLI::App app;
  auto plugin = makeTemplatePlugin();
  plugin->addOptions(app);
  const char* argv[] = {"facsrig", "--template-set", "AU12=4,AU1L=2"};
  app.parse(3, argv);
  RigRuntime rig(test::quietRuntimeOptions(), RigProfile::permissive());
  std::string error;
  ASSERT_TRUE(plugin->attach(rig, &error)) << error;
  rig.start();
  const FaceState first = rig.waitForTickAfter(0, 5000);
  const FaceState later = rig.waitForTickAfter(first.tick + 2, 5000);
  rig.stop();
  plugin->detach();
  const ChannelId au12r = *channelByName("AU12R"), au1l = *channelByName("AU1L"), au1r = *channelByName("AU1R");
  EXPECT_DOUBLE_EQ(later.target[au12r], 4.0);
  EXPECT_DOUBLE_EQ(later.target[au1l], 2.0);
  EXPECT_DOUBLE_EQ(later.target[au1r], 0.0);
  EXPECT_EQ(rig.sourceName(rig.controllerForSetup().owner(au12r)), "template");
  const auto status = rig.status();
  ASSERT_FALSE(status.empty());
  EXPECT_EQ(status.back().first, "template");
}

TEST(TemplatePlugin, RefusesABadListBeforeTheRigStarts) {
  CLI::App app;
  auto plugin = makeTemplatePlugin();
  plugin->addOptions(app);
  const char* argv[] = {"facsrig", "--template-set", "AU12=4,AU99=1"};
  app.parse(3, argv);
  RigRuntime rig(test::quietRuntimeOptions(), RigProfile::permissive());
  std::string error;
  EXPECT_FALSE(plugin->attach(rig, &error));
  EXPECT_NE(error.find("AU99"), std::string::npos) << error;
}

TEST(TemplatePlugin, AttachesNothingWhenNotAskedFor) {
  CLI::App app;
  auto plugin = makeTemplatePlugin();
  plugin->addOptions(app);
  const char* argv[] = {"facsrig"};
  app.parse(1, argv);
  RigRuntime rig(test::quietRuntimeOptions(), RigProfile::permissive());
  std::string error;
  EXPECT_TRUE(plugin->attach(rig, &error));
  EXPECT_TRUE(rig.status().empty());
}

}  // namespace
}  // namespace facsrig
