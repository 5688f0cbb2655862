// Loading mapping files in tests: the shipped ones, or text written in the test.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "input/mapping.hpp"

namespace facsrig::test {

inline Mapping shippedMapping(const std::string& name) {
  auto m = loadMapping(std::string(FACSRIG_MAPPINGS_DIR) + "/" + name);
  if (auto* e = std::get_if<std::string>(&m)) {
    ADD_FAILURE() << *e;
    return {};
  }
  return std::get<Mapping>(m);
}

inline Mapping mappingFrom(const std::string& text) {
  auto m = parseMapping(text, "test.json");
  if (auto* e = std::get_if<std::string>(&m)) {
    ADD_FAILURE() << *e;
    return {};
  }
  return std::get<Mapping>(m);
}

inline std::string mappingError(const std::string& text) {
  auto m = parseMapping(text, "bad.json");
  if (auto* e = std::get_if<std::string>(&m)) return *e;
  return "(accepted)";
}

inline ChannelId ch(const char* name) { return *channelByName(name); }

}  // namespace facsrig::test
