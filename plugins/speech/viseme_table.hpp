// The viseme table: which of the 15 visemes (sil, PP, FF, TH, DD, kk, CH, SS,
// nn, RR, aa, E, ih, oh, ou) each espeak-ng IPA phoneme shows, and which AUs
// each viseme sets, with its dominance for coarticulation. It is data
// (assets/speech/visemes.json, docs/speech.md), written in AUs rather than a
// head's morph targets, so it drives any head through its rig profile.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/au_catalog.hpp"

namespace facsrig::plugins::speech {

enum class Viseme : std::uint8_t { sil, PP, FF, TH, DD, kk, CH, SS, nn, RR, aa, E, ih, oh, ou };
inline constexpr std::size_t kVisemeCount = 15;
std::string_view visemeName(Viseme v);
std::optional<Viseme> visemeByName(std::string_view name);

inline constexpr std::size_t kMaxPhonemeEntries = 512;  // bounds a hostile table file

// One viseme's mouth: a target and a dominance per mouth channel (the
// table's channels(), in order) and how fast its dominance falls off.
struct VisemeShape {
  std::vector<double> target;
  std::vector<double> dominance;
  double falloff = 20.0;  // per second outside the phoneme's own interval
};

class VisemeTable {
 public:
  // Parses and checks the whole table; errors read "SOURCE: /json/pointer: what".
  static std::variant<VisemeTable, std::string> parse(const nlohmann::json& j, const std::string& source);
  static std::variant<VisemeTable, std::string> load(const std::string& path);

  // The channels speech drives (every AU the visemes name), ascending.
  const std::vector<core::ChannelId>& channels() const { return channels_; }
  const VisemeShape& shape(Viseme v) const { return shapes_[std::size_t(v)]; }

  // The visemes of one phoneme as espeak-ng names it in IPA: stress and
  // length marks and combining diacritics are ignored, the rest is split
  // into the longest names the table knows (a diphthong "aɪ" can map to two
  // visemes). Empty for a pause gives {sil}; nothing known gives {}.
  std::vector<Viseme> visemesOf(std::string_view ipa) const;

 private:
  std::vector<core::ChannelId> channels_;
  std::array<VisemeShape, kVisemeCount> shapes_;
  std::vector<std::pair<std::string, std::vector<Viseme>>> phonemes_;  // longest names first
};

}  // namespace facsrig::plugins::speech
