// Loading mapping files in tests: the shipped ones, or text written in the test.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "input/mapping.hpp"

namespace facsrig::test {

inline input::Mapping shippedMapping(const std::string& name) {
  auto m = input::loadMapping(std::string(FACSRIG_MAPPINGS_DIR) + "/" + name);
  if (auto* e = std::get_if<std::string>(&m)) {
    ADD_FAILURE() << *e;
    return {};
  }
  return std::get<input::Mapping>(m);
}

inline input::Mapping mappingFrom(const std::string& text) {
  auto m = input::parseMapping(text, "test.json");
  if (auto* e = std::get_if<std::string>(&m)) {
    ADD_FAILURE() << *e;
    return {};
  }
  return std::get<input::Mapping>(m);
}

inline std::string mappingError(const std::string& text) {
  auto m = input::parseMapping(text, "bad.json");
  if (auto* e = std::get_if<std::string>(&m)) return *e;
  return "(accepted)";
}

inline core::ChannelId ch(const char* name) { return *core::channelByName(name); }

}  // namespace facsrig::test
