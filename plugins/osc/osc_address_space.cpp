#include "plugins/osc/osc_address_space.hpp"

#include <nlohmann/json.hpp>
#include <string_view>

namespace facsrig::plugins::osc {
namespace {

using nlohmann::json;
constexpr std::string_view kRoot = "/facsrig/";

std::string typesOf(const streams::OscMessage& m) {
  std::string t;
  for (const streams::OscArg& a : m.args) t += a.type;
  return t;
}

[[noreturn]] void refuse(const streams::OscMessage& m, const std::string& expected) {
  throw std::invalid_argument(m.path + ": expected arguments " + expected + ", got \"" + typesOf(m) + "\"");
}

bool flag(const streams::OscMessage& m, std::size_t k) {
  const streams::OscArg& a = m.args[k];
  if (a.isBool()) return a.number != 0;
  if (a.isNumber() && (a.number == 0 || a.number == 1)) return a.number != 0;
  refuse(m, "i (0 or 1), T or F");
}

double number(const streams::OscMessage& m, std::size_t k, const std::string& expected) {
  if (!m.args[k].isNumber()) refuse(m, expected);
  return m.args[k].number;
}

json setPairs(const streams::OscMessage& m) {
  const std::string expected = "s f [s f ...]";
  if (m.args.empty() || m.args.size() % 2) refuse(m, expected);
  json cmd = {{"cmd", "set"}, {"aus", json::object()}};
  for (std::size_t k = 0; k < m.args.size(); k += 2) {
    if (!m.args[k].isText()) refuse(m, expected);
    const std::string& name = m.args[k].text;
    if (name == "merge") cmd["merge"] = flag(m, k + 1);
    else if (name == "speed") cmd["speed"] = number(m, k + 1, expected);
    else if (cmd["aus"].contains(name)) throw std::invalid_argument(m.path + ": " + name + " given twice");
    else cmd["aus"][name] = number(m, k + 1, expected);
  }
  return cmd;
}

// /facsrig/say s [s [i]]: text, voice, rate (the speech plug-in's "say").
json sayCommand(const streams::OscMessage& m) {
  const std::string expected = "s [s [i]] (text, voice, rate)";
  const std::size_t n = m.args.size();
  if (n < 1 || n > 3 || !m.args[0].isText() || (n >= 2 && !m.args[1].isText())) refuse(m, expected);
  json cmd = {{"cmd", "say"}, {"text", m.args[0].text}};
  if (n >= 2) cmd["voice"] = m.args[1].text;
  if (n == 3) {
    const double rate = number(m, 2, expected);
    const bool whole = m.args[2].type == 'i' || m.args[2].type == 'h';
    cmd["rate"] = whole ? json(std::int64_t(rate)) : json(rate);  // the say command checks it is whole
  }
  return cmd;
}

json translate(const streams::OscMessage& m) {
  const std::string_view path(m.path);
  const std::string_view rest = path.substr(kRoot.size());
  const std::size_t n = m.args.size();
  if (rest.starts_with("au/")) {
    const std::string au(rest.substr(3));
    if (n < 1 || n > 2) refuse(m, "f [speed]");
    json cmd = {{"cmd", "set"}, {"aus", {{au, number(m, 0, "f [speed]")}}}, {"merge", true}};
    if (n == 2) cmd["speed"] = number(m, 1, "f [speed]");
    return cmd;
  }
  if (rest == "set") return setPairs(m);
  if (rest == "preset") {
    if (n < 1 || n > 3 || !m.args[0].isText()) refuse(m, "s [intensity [speed]]");
    json cmd = {{"cmd", "preset"}, {"name", m.args[0].text}};
    if (n >= 2) cmd["intensity"] = number(m, 1, "s [intensity [speed]]");
    if (n == 3) cmd["speed"] = number(m, 2, "s [intensity [speed]]");
    return cmd;
  }
  if (rest == "reset") {
    if (n > 1) refuse(m, "[speed]");
    json cmd = {{"cmd", "reset"}};
    if (n == 1) cmd["speed"] = number(m, 0, "[speed]");
    return cmd;
  }
  if (rest.starts_with("idle/")) {
    if (n != 1) refuse(m, "i (0 or 1), T or F");
    return json{{"cmd", "idle"}, {std::string(rest.substr(5)), flag(m, 0)}};
  }
  if (rest == "freeze" || rest == "get") {
    if (n > 1) refuse(m, "[i]");
    const bool on = n == 1 ? flag(m, 0) : rest == "freeze";
    return rest == "freeze" ? json{{"cmd", "freeze"}, {"on", on}} : json{{"cmd", "get"}, {"all", on}};
  }
  if (rest == "say") return sayCommand(m);
  if (rest == "say/stop") {
    if (n) refuse(m, "none");
    return json{{"cmd", "say"}, {"stop", true}};
  }
  throw std::invalid_argument(m.path + ": unknown address (see docs/api.md)");
}

}  // namespace

std::optional<json> oscToCommand(const streams::OscMessage& m, std::string* error) {
  if (!m.path.starts_with(kRoot)) {
    *error = m.path + ": not a facsrig address (they start with /facsrig/)";
    return std::nullopt;
  }
  try {
    return translate(m);
  } catch (const std::invalid_argument& e) {
    *error = e.what();
    return std::nullopt;
  }
}

std::vector<streams::OscMessage> oscReply(const json& reply) {
  std::vector<streams::OscMessage> out;
  out.push_back({"/facsrig/reply", {streams::oscString(reply.dump(-1, ' ', false, json::error_handler_t::replace))}});
  if (auto it = reply.find("current"); it != reply.end() && it->is_object())
    for (const auto& [name, v] : it->items())
      if (v.is_number()) out.push_back({"/facsrig/current/" + name, {streams::oscFloat(v.get<double>())}});
  return out;
}

}  // namespace facsrig::plugins::osc
