#include "plugins/speech/viseme_table.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "core/intensity.hpp"

namespace facsrig::plugins::speech {
namespace {

struct TableError {
  std::string message;
};
[[noreturn]] void fail(const std::string& pointer, const std::string& what) { throw TableError{pointer + ": " + what}; }

void onlyKeys(const nlohmann::json& j, const std::string& at, std::initializer_list<std::string_view> keys) {
  if (!j.is_object()) fail(at, "expected an object");
  for (const auto& [k, v] : j.items())
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) fail(at + "/" + k, "unknown key");
}

double number(const nlohmann::json& j, const std::string& at, double lo, double hi) {
  if (!j.is_number() || !std::isfinite(j.get<double>()) || j.get<double>() < lo || j.get<double>() > hi)
    fail(at, "expected a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return j.get<double>();
}

std::vector<core::ChannelId> channelsOf(const std::string& key, const std::string& at) {
  auto c = core::resolveAuKey(key);
  if (!c) fail(at, "unknown AU '" + key + "'");
  return *c;
}

// Stress, length and tie marks and combining diacritics carry no mouth shape.
bool ignoredCodePoint(char32_t c) {
  return (c >= 0x0300 && c <= 0x036F) || c == U'ˈ' || c == U'ˌ' || c == U'ː' || c == U'ˑ' || c == U'ʲ' ||
         c == U'ʰ' || c == U'ˤ' || c == U'‿' || c == U'-' || c == U'#' || c == U'_';
}

// The UTF-8 text without ignored code points (invalid bytes are kept as they are).
std::string stripMarks(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    const std::size_t n = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 1;
    if (i + n > s.size()) break;
    char32_t c = n == 1 ? b : b & (0x7F >> n);
    for (std::size_t k = 1; k < n; ++k) c = (c << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    if (!ignoredCodePoint(c)) out.append(s.substr(i, n));
    i += n;
  }
  return out;
}

}  // namespace

std::string_view visemeName(Viseme v) {
  static constexpr std::array<std::string_view, kVisemeCount> byId = {"sil", "PP", "FF", "TH", "DD", "kk", "CH", "SS",
                                                                      "nn",  "RR", "aa", "E",  "ih", "oh", "ou"};
  return byId[std::size_t(v)];
}

std::optional<Viseme> visemeByName(std::string_view name) {
  for (std::size_t i = 0; i < kVisemeCount; ++i)
    if (visemeName(Viseme(i)) == name) return Viseme(i);
  return std::nullopt;
}

std::variant<VisemeTable, std::string> VisemeTable::parse(const nlohmann::json& j, const std::string& source) {
  try {
    onlyKeys(j, "", {"format", "phonemes", "visemes", "comment"});
    if (j.value("format", "") != "facsrig-visemes/1") fail("/format", "expected \"facsrig-visemes/1\"");
    if (!j.contains("visemes") || !j["visemes"].is_object()) fail("/visemes", "expected an object of the 15 visemes");
    if (!j.contains("phonemes") || !j["phonemes"].is_object()) fail("/phonemes", "expected an object of IPA phonemes");
    VisemeTable t;
    // First the channels: every AU any viseme names.
    std::set<core::ChannelId> used;
    for (const auto& [name, v] : j["visemes"].items()) {
      const std::string at = "/visemes/" + name;
      if (!visemeByName(name)) fail(at, "not one of the 15 visemes (sil PP FF TH DD kk CH SS nn RR aa E ih oh ou)");
      onlyKeys(v, at, {"aus", "dominance", "falloff", "dominanceByAu", "comment"});
      if (!v.contains("aus") || !v["aus"].is_object()) fail(at + "/aus", "expected an object of AU intensities");
      for (const auto& [au, x] : v["aus"].items())
        for (core::ChannelId c : channelsOf(au, at + "/aus/" + au)) used.insert(c);
    }
    t.channels_.assign(used.begin(), used.end());
    for (std::size_t i = 0; i < kVisemeCount; ++i) {
      const std::string name(visemeName(Viseme(i)));
      if (!j["visemes"].contains(name)) fail("/visemes", "viseme " + name + " is missing");
      const auto& v = j["visemes"][name];
      const std::string at = "/visemes/" + name;
      VisemeShape& s = t.shapes_[i];
      s.target.assign(t.channels_.size(), 0.0);
      const double dominance = v.contains("dominance") ? number(v["dominance"], at + "/dominance", 0.001, 1000.0) : 1.0;
      s.dominance.assign(t.channels_.size(), dominance);
      s.falloff = v.contains("falloff") ? number(v["falloff"], at + "/falloff", 1.0, 1000.0) : 20.0;
      auto set = [&](const nlohmann::json& obj, const std::string& key, std::vector<double>& into, double lo, double hi) {
        if (!obj.is_object()) fail(at + "/" + key, "expected an object");
        for (const auto& [au, x] : obj.items()) {
          const double value = number(x, at + "/" + key + "/" + au, lo, hi);
          for (core::ChannelId c : channelsOf(au, at + "/" + key + "/" + au)) {
            auto it = std::find(t.channels_.begin(), t.channels_.end(), c);
            if (it == t.channels_.end()) fail(at + "/" + key + "/" + au, "no viseme sets this AU");
            into[std::size_t(it - t.channels_.begin())] = value;
          }
        }
      };
      set(v["aus"], "aus", s.target, 0.0, core::kMaxIntensity);
      if (v.contains("dominanceByAu")) set(v["dominanceByAu"], "dominanceByAu", s.dominance, 0.001, 1000.0);
    }
    if (j["phonemes"].size() > kMaxPhonemeEntries) fail("/phonemes", "more than " + std::to_string(kMaxPhonemeEntries) + " entries");
    for (const auto& [ipa, v] : j["phonemes"].items()) {
      const std::string at = "/phonemes/" + ipa;
      const std::string key = stripMarks(ipa);
      if (key.empty() || key.size() > 16) fail(at, "expected an IPA phoneme of 1-16 bytes (without stress or length marks)");
      std::vector<Viseme> list;
      const nlohmann::json names = v.is_array() ? v : nlohmann::json::array({v});
      if (names.empty() || names.size() > 2) fail(at, "expected a viseme name or a list of two");
      for (const auto& n : names) {
        auto vis = n.is_string() ? visemeByName(n.get<std::string>()) : std::nullopt;
        if (!vis) fail(at, "expected a viseme name (sil PP FF TH DD kk CH SS nn RR aa E ih oh ou)");
        list.push_back(*vis);
      }
      t.phonemes_.emplace_back(key, std::move(list));
    }
    std::stable_sort(t.phonemes_.begin(), t.phonemes_.end(),
                     [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
    return t;
  } catch (const TableError& e) {
    return source + ": " + e.message;
  }
}

std::variant<VisemeTable, std::string> VisemeTable::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return path + ": cannot open";
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) return path + ": not valid JSON";
  return parse(j, path);
}

std::vector<Viseme> VisemeTable::visemesOf(std::string_view ipa) const {
  const std::string rest0 = stripMarks(ipa);
  if (rest0.empty()) return {Viseme::sil};
  std::vector<Viseme> out;
  std::string_view rest = rest0;
  while (!rest.empty() && out.size() < 2) {
    auto it = std::find_if(phonemes_.begin(), phonemes_.end(), [&](const auto& p) { return rest.starts_with(p.first); });
    if (it == phonemes_.end()) {  // skip one code point the table does not know
      std::size_t n = 1;
      while (n < rest.size() && (static_cast<unsigned char>(rest[n]) & 0xC0) == 0x80) ++n;
      rest.remove_prefix(n);
      continue;
    }
    for (Viseme v : it->second)
      if (out.size() < 2) out.push_back(v);
    rest.remove_prefix(it->first.size());
  }
  return out;
}

}  // namespace facsrig::plugins::speech
