#include "plugins/vmc/vrm_presets.hpp"

#include <cctype>
#include <map>
#include <string>

#include "core/au_catalog.hpp"

namespace facsrig::plugins::vmc {
namespace {

struct Entry {
  std::vector<std::string_view> names;
  std::vector<std::pair<std::string_view, double>> aus;
};

// Emotions follow the EMFACS prototypes of src/core/presets.cpp; visemes
// open the jaw (AU25/26) and shape the lips (AU18 pucker, AU20 stretch,
// AU22 funnel) the way the vowel does.
const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = {
      {{"joy", "happy"}, {{"AU6", 5}, {"AU12", 5}}},
      {{"angry"}, {{"AU4", 5}, {"AU5", 5}, {"AU7", 5}, {"AU23", 5}}},
      {{"sorrow", "sad"}, {{"AU1", 5}, {"AU4", 5}, {"AU15", 5}}},
      {{"fun", "relaxed"}, {{"AU6", 1}, {"AU12", 3}}},
      {{"surprised"}, {{"AU1", 5}, {"AU2", 5}, {"AU5", 2}, {"AU26", 5}}},
      {{"a", "aa"}, {{"AU25", 5}, {"AU26", 4}}},
      {{"i", "ih"}, {{"AU20", 3}, {"AU25", 5}, {"AU26", 1}}},
      {{"u", "ou"}, {{"AU18", 4}, {"AU22", 2}, {"AU25", 3}}},
      {{"e", "ee"}, {{"AU20", 2}, {"AU25", 5}, {"AU26", 2.5}}},
      {{"o", "oh"}, {{"AU18", 2}, {"AU22", 3}, {"AU25", 5}, {"AU26", 3}}},
      {{"blink"}, {{"AU45", 5}}},
      {{"blink_l", "blinkleft"}, {{"AU43L", 5}}},
      {{"blink_r", "blinkright"}, {{"AU43R", 5}}},
  };
  return table;
}

const std::map<std::string, std::vector<core::AuValue>, std::less<>>& byName() {
  static const auto map = [] {
    std::map<std::string, std::vector<core::AuValue>, std::less<>> m;
    for (const Entry& e : entries()) {
      std::vector<core::AuValue> values;
      for (auto [key, level] : e.aus) {
        const std::vector<core::ChannelId> ids = core::resolveAuKey(key).value();
        for (core::ChannelId c : ids) values.push_back({c, level});
      }
      for (std::string_view n : e.names) m[std::string(n)] = values;
    }
    return m;
  }();
  return map;
}

}  // namespace

const std::vector<core::AuValue>* vrmPreset(std::string_view name) {
  if (name.size() > 32) return nullptr;
  std::string key;
  for (char c : name) key += char(std::tolower(static_cast<unsigned char>(c)));
  auto it = byName().find(key);
  return it == byName().end() ? nullptr : &it->second;
}

}  // namespace facsrig::plugins::vmc
