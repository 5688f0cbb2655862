// The fixture of the stream plug-in tests (osc, vmc): the plug-in on a
// started quiet rig, its warnings kept, its port read from its status line.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "plugins/streams/stream_test_support.hpp"
#include "support/plugin_rig.hpp"

namespace facsrig::test {

// `statusKey` names the status line that carries the port.
struct StreamPluginTest : ::testing::Test {
  StreamPluginTest(std::unique_ptr<runtime::Plugin> plugin, std::string statusKey)
      : plugged(std::move(plugin)), statusKey_(std::move(statusKey)) {}

  void start(const std::vector<std::string>& args) {
    core::setLogSink([this](core::LogLevel level, std::string_view m) {
      std::lock_guard lock(logMutex);
      if (level == core::LogLevel::Warn) warnings.emplace_back(m);
    });
    std::string error;
    ASSERT_TRUE(plugged.start(args, &error)) << error;
    rig = &plugged.rig();
    port = statusPort(*rig, statusKey_);
  }
  void TearDown() override {
    plugged.stop();
    core::setLogSink(nullptr);
  }
  std::size_t warningCount() {
    std::lock_guard lock(logMutex);
    return warnings.size();
  }

  PluginRig plugged;
  runtime::RigRuntime* rig = nullptr;
  std::mutex logMutex;
  std::vector<std::string> warnings;
  std::uint16_t port = 0;

 private:
  std::string statusKey_;
};

}  // namespace facsrig::test
