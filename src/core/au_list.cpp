#include "core/au_list.hpp"

#include <charconv>
#include <nlohmann/json.hpp>

#include "core/intensity.hpp"

namespace facsrig::core {

std::variant<std::vector<AuValue>, std::string> parseAuList(const std::string& text) {
  std::vector<AuValue> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    std::string item = text.substr(start, end - start);
    while (!item.empty() && item.front() == ' ') item.erase(item.begin());
    while (!item.empty() && item.back() == ' ') item.pop_back();
    start = end + 1;
    if (item.empty()) {
      if (end >= text.size()) break;
      continue;
    }
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) return "'" + item + "': expected AU=INTENSITY (e.g. AU12=3)";
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    auto ids = resolveAuKey(key);
    if (!ids) return "'" + item + "': unknown AU \"" + key + "\"";
    nlohmann::json v;
    double d = 0;
    const auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), d);
    if (ec == std::errc() && p == value.data() + value.size()) v = d;
    else v = value;
    auto i = parseIntensity(v);
    if (auto* err = std::get_if<std::string>(&i)) return "'" + item + "': " + *err;
    for (ChannelId c : *ids) out.push_back({c, std::get<double>(i)});
  }
  return out;
}

bool parseSize(const std::string& text, int& width, int& height, std::string* error) {
  const std::size_t x = text.find_first_of("xX");
  int w = 0, h = 0;
  if (x != std::string::npos) {
    const auto a = std::from_chars(text.data(), text.data() + x, w);
    const auto b = std::from_chars(text.data() + x + 1, text.data() + text.size(), h);
    if (a.ec == std::errc() && a.ptr == text.data() + x && b.ec == std::errc() && b.ptr == text.data() + text.size() &&
        w >= 1 && h >= 1 && w <= 8192 && h <= 8192) {
      width = w;
      height = h;
      return true;
    }
  }
  if (error) *error = "'" + text + "': expected WIDTHxHEIGHT, 1-8192 each (e.g. 1024x1024)";
  return false;
}

}  // namespace facsrig::core
