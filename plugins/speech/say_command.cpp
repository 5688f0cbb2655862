#include "plugins/speech/say_command.hpp"

#include <nlohmann/json.hpp>

#include "core/api.hpp"

namespace facsrig::plugins::speech {

std::variant<SayRequest, SayStop> parseSayCommand(const nlohmann::json& m, const std::string& defaultVoice) {
  if (m.contains("stop")) {
    if (!core::Api::parseBool(m["stop"], "/stop")) throw core::ParseError("/stop: must be true (leave it out to speak)");
    if (m.contains("text")) throw core::ParseError("/stop: give text or stop, not both");
    return SayStop{};
  }
  if (!m.contains("text")) throw core::ParseError("/text: missing");
  if (!m["text"].is_string()) throw core::ParseError("/text: must be a string");
  SayRequest r;
  r.text = m["text"].get<std::string>();
  r.voice = defaultVoice;
  if (m.contains("voice")) {
    if (!m["voice"].is_string()) throw core::ParseError("/voice: must be a string (an espeak-ng voice, e.g. \"en-us\")");
    r.voice = m["voice"].get<std::string>();
  }
  if (m.contains("rate")) {
    const auto& v = m["rate"];
    if (!v.is_number_integer() && !(v.is_number_float() && v.get<double>() == double(std::int64_t(v.get<double>()))))
      throw core::ParseError("/rate: must be whole words per minute");
    const double rate = v.get<double>();
    if (rate < kMinRate || rate > kMaxRate)
      throw core::ParseError("/rate: must be " + std::to_string(kMinRate) + "-" + std::to_string(kMaxRate) + " words per minute");
    r.rate = int(rate);
  }
  if (std::string why = checkSayRequest(r); !why.empty()) throw core::ParseError((r.text.empty() || why.starts_with("text") ? "/text: " : "/voice: ") + why);
  return r;
}

}  // namespace facsrig::plugins::speech
