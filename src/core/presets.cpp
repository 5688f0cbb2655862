#include "core/presets.hpp"

#include <algorithm>

namespace facsrig::core {
namespace {

const std::vector<Preset>& table() {
  // Letters as levels: A 1, B 2, C 3, D 4, E 5; an AU without a letter is at E.
  static const std::vector<Preset> t{
      {"happiness", "EMFACS 6 + 12", {{"AU6", 5}, {"AU12", 5}}, std::nullopt},
      {"sadness", "EMFACS 1 + 4 + 15", {{"AU1", 5}, {"AU4", 5}, {"AU15", 5}}, std::nullopt},
      {"surprise", "EMFACS 1 + 2 + 5B + 26", {{"AU1", 5}, {"AU2", 5}, {"AU5", 2}, {"AU26", 5}}, std::nullopt},
      {"fear", "EMFACS 1 + 2 + 4 + 5 + 7 + 20 + 26",
       {{"AU1", 5}, {"AU2", 5}, {"AU4", 5}, {"AU5", 5}, {"AU7", 5}, {"AU20", 5}, {"AU26", 5}}, std::nullopt},
      {"anger", "EMFACS 4 + 5 + 7 + 23", {{"AU4", 5}, {"AU5", 5}, {"AU7", 5}, {"AU23", 5}}, std::nullopt},
      {"disgust", "EMFACS 9 + 15 + 16", {{"AU9", 5}, {"AU15", 5}, {"AU16", 5}}, std::nullopt},
      {"contempt", "EMFACS R12A + R14A", {{"AU12R", 1}, {"AU14R", 1}}, std::nullopt},
      {"openfacs-surprise", "OpenFACS demo: AU1 3, AU2 3, AU5 3, AU26 3 at speed 0.05",
       {{"AU1", 3}, {"AU2", 3}, {"AU5", 3}, {"AU26", 3}}, 0.05},
      {"openfacs-happiness", "OpenFACS demo: AU6 5, AU12 3, AU25 5", {{"AU6", 5}, {"AU12", 3}, {"AU25", 5}}, std::nullopt},
      {"openfacs-sadness", "OpenFACS demo: AU1 5, AU4 5, AU15 5, AU17 3",
       {{"AU1", 5}, {"AU4", 5}, {"AU15", 5}, {"AU17", 3}}, std::nullopt},
      {"neutral", "every AU at 0", {}, std::nullopt},
  };
  return t;
}

}  // namespace

std::span<const Preset> presets() { return table(); }

const Preset* findPreset(std::string_view name) {
  for (const Preset& p : table())
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<AuValue> presetValues(const Preset& p, double intensity) {
  const double scale = std::clamp(intensity, 0.0, 5.0) / 5.0;
  std::vector<AuValue> out;
  for (const auto& [key, level] : p.aus) {
    const std::vector<ChannelId> ids = resolveAuKey(key).value();
    for (ChannelId c : ids) out.push_back({c, level * scale});
  }
  return out;
}

}  // namespace facsrig::core
