#include "core/api.hpp"

#include <cmath>

#include "core/intensity.hpp"
#include "core/strict_json.hpp"
#include "core/timing_json.hpp"
#include "core/presets.hpp"

namespace facsrig::core {

using nlohmann::json;

namespace {

bool isSpeedKey(std::string_view k) { return k == "Speed" || k == "speed"; }

double roundForWire(double v) { return std::round(v * 10000.0) / 10000.0 + 0.0; }

// Text from a datagram, shortened (control characters are escaped by printable()
// in ParseError and by the log).
std::string clip(std::string_view s, std::size_t n = 200) {
  return s.size() > n ? std::string(s.substr(0, n)) + "..." : std::string(s);
}

// An id is echoed exactly: a string of at most kMaxIdLength characters, or an
// integer (a 66-digit number would come back rounded, so it is refused).
bool validId(const json& id) {
  if (id.is_string()) return id.get_ref<const std::string&>().size() <= kMaxIdLength;
  return id.is_number_integer();
}

}  // namespace

Api::Api(AuController& controller) : controller_(controller) { registerCoreCommands(); }

void Api::addCommand(const std::string& name, std::vector<std::string> keys, Handler handler) {
  commands_[name] = Command{std::move(keys), std::move(handler)};
}

std::vector<AuValue> Api::parseAus(const json& aus, const std::string& path, bool (*skip)(std::string_view)) {
  if (!aus.is_object()) throw ParseError(path, "must be an object of AU intensities");
  std::vector<AuValue> out;
  out.reserve(aus.size() + 8);
  for (const auto& [key, value] : aus.items()) {
    if (skip && skip(key)) continue;
    const std::string p = jsonPath(path, printable(key, 24));
    auto ids = resolveAuKey(key);
    if (!ids) throw ParseError(p, "unknown AU " + quotedText(key, 24));
    auto v = parseIntensity(value);
    if (auto* err = std::get_if<std::string>(&v)) throw ParseError(p, *err);
    for (ChannelId c : *ids) out.push_back({c, std::get<double>(v)});
  }
  return out;
}

double Api::parseSpeed(const json& v, const std::string& path) {
  if (!v.is_number() || v.is_boolean()) throw ParseError(path, "speed must be a number in [0, 1]");
  const double s = v.get<double>();
  if (!std::isfinite(s) || s < 0.0 || s > 1.0) throw ParseError(path, "speed must be a number in [0, 1], got " + clip(v.dump(), 24));
  return s + 0.0;
}

bool Api::parseBool(const json& v, const std::string& path) {
  if (!v.is_boolean()) throw ParseError(path, "must be true or false");
  return v.get<bool>();
}

json Api::channelValues(const std::vector<double>& values, bool all) {
  json out = json::object();
  for (ChannelId c = 0; c < values.size(); ++c)
    if (all || values[c] != 0.0) out[channel(c).name] = roundForWire(values[c]);
  return out;
}

std::string Api::reply(json body, const json* id) {
  for (const auto& hook : beforeReply_) hook();
  for (const auto& fields : replyFields_) body.update(fields());
  if (id) body["id"] = *id;
  std::string text = body.dump(-1, ' ', false, json::error_handler_t::replace);
  if (text.size() > kMaxReply) {
    json small = {{"ok", false}, {"error", "reply too large"}};
    if (id) small["id"] = *id;
    text = small.dump();
  }
  return text;
}

namespace {
// Marks the command being run for deferReply(), then restores the previous one.
template <class T>
struct CurrentScope {
  CurrentScope(T*& slot, T* value) : slot_(slot), previous_(slot) { slot_ = value; }
  ~CurrentScope() { slot_ = previous_; }
  T*& slot_;
  T* previous_;
};

// What a command changes is owned by `source` while it runs, then by the API again.
struct SourceScope {
  SourceScope(SourceId& slot, SourceId source) : slot_(slot) { slot_ = source; }
  ~SourceScope() { slot_ = kApiSource; }
  SourceId& slot_;
};
}  // namespace

std::optional<std::string> Api::handle(std::string_view datagram, const Caller& caller) {
  const SourceScope owner(source_, caller.source);
  ++stats_.datagrams;
  json msg;
  std::string problem;
  // Cheap checks first: size, then nesting depth (inside parseJson, before any
  // allocation), so a costly hostile datagram is dropped in microseconds.
  if (datagram.size() > kMaxDatagram) {
    problem = "datagram larger than 64 KiB";
  } else {
    std::string error;
    if (!parseJson(datagram, msg, &error, kMaxDatagramDepth)) problem = "not valid JSON: " + error;
    else if (!msg.is_object()) problem = std::string("message must be a JSON object, got ") + msg.type_name();
  }
  const json* cmd = problem.empty() ? &msg : nullptr;
  if (cmd) {
    auto it = msg.find("cmd");
    cmd = it == msg.end() ? nullptr : &*it;
  }
  if (!problem.empty() || !cmd) {
    // Undecodable input cannot name a reply address protocol, so treat it as legacy: count, log, no reply.
    if (problem.empty()) return handleLegacy(msg);
    ++stats_.legacyRejected;
    if (legacyLog_.allow())
      logWarn("api: rejected datagram (" + std::to_string(legacyLog_.count()) + " so far): " + clip(problem));
    return std::nullopt;
  }

  // Extended command: always exactly one reply.
  const json* id = nullptr;
  if (auto it = msg.find("id"); it != msg.end()) {
    if (!validId(*it)) {
      ++stats_.commandsFailed;
      return reply({{"ok", false}, {"error", "/id: must be a string of at most 64 characters or an integer"}}, nullptr);
    }
    id = &*it;
  }
  Current current{id, caller.later, nullptr};
  const CurrentScope scope(current_, &current);
  try {
    json body = run(msg);
    if (current.deferred) return std::nullopt;
    ++stats_.commandsOk;
    return reply(std::move(body), id);
  } catch (const ParseError& e) {
    ++stats_.commandsFailed;
    return reply({{"ok", false}, {"error", clip(e.what())}}, id);
  }
}

json Api::run(const json& msg) {
  const json& cmd = msg.at("cmd");
  if (!cmd.is_string()) throw ParseError("/cmd", "must be a string");
  const auto& name = cmd.get_ref<const std::string&>();
  auto c = commands_.find(name);
  if (c == commands_.end()) throw ParseError("/cmd", "unknown command " + quotedText(name, 32));
  if (auto pad = msg.find("pad"); pad != msg.end() && !pad->is_string())
    throw ParseError("/pad", "must be a string (its content is ignored)");
  for (const auto& [key, _] : msg.items()) {
    if (key == "cmd" || key == "id" || key == "pad") continue;
    if (std::find(c->second.keys.begin(), c->second.keys.end(), key) == c->second.keys.end())
      throw ParseError(jsonPath("", clip(key, 32)), "unknown key for " + quotedText(name, 32));
  }
  json body = c->second.handler(msg);
  body["ok"] = true;
  return body;
}

json Api::command(const json& request, SourceId source, std::function<void(const json&)> later) {
  const SourceScope scope(source_, source);
  Current current{nullptr, nullptr, &later};
  const CurrentScope currentScope(current_, &current);
  try {
    if (!request.is_object() || !request.contains("cmd")) throw ParseError("/cmd: missing");
    json body = run(request);
    if (current.deferred) return json{{"ok", true}, {"deferred", true}};
    ++stats_.commandsOk;
    return body;
  } catch (const ParseError& e) {
    ++stats_.commandsFailed;
    return json{{"ok", false}, {"error", clip(e.what())}};
  }
}

Api::Responder Api::deferReply() {
  if (!current_) throw std::logic_error("Api::deferReply outside a command");
  current_->deferred = true;
  if (current_->commandLater)
    return [this, later = *current_->commandLater](json fields) {
      json body = finishDeferred(std::move(fields));
      if (later) later(body);
    };
  std::function<void(std::string)> send = current_->route && *current_->route ? (*current_->route)() : nullptr;
  std::optional<json> id = current_->id ? std::optional<json>(*current_->id) : std::nullopt;
  return [this, send = std::move(send), id = std::move(id)](json fields) {
    json body = finishDeferred(std::move(fields));
    if (send) send(reply(std::move(body), id ? &*id : nullptr));
  };
}

json Api::finishDeferred(json fields) {
  if (auto e = fields.find("error"); e != fields.end()) {
    ++stats_.commandsFailed;
    return json{{"ok", false}, {"error", clip(e->is_string() ? e->get<std::string>() : e->dump())}};
  }
  ++stats_.commandsOk;
  fields["ok"] = true;
  return fields;
}

std::optional<std::string> Api::handleLegacy(const json& msg) {
  try {
    TargetRequest r;
    r.merge = false;  // OpenFACS: an AU not named is 0
    r.source = source_;
    for (const auto& [key, value] : msg.items())
      if (isSpeedKey(key)) r.speed = parseSpeed(value, jsonPath("", key));
    r.values = parseAus(msg, "", [](std::string_view k) { return isSpeedKey(k); });
    if (auto err = controller_.check(r); !err.empty()) throw ParseError(err);
    controller_.apply(r);
    ++stats_.legacyApplied;
  } catch (const ParseError& e) {
    ++stats_.legacyRejected;
    if (legacyLog_.allow())
      logWarn("api: rejected OpenFACS message (" + std::to_string(legacyLog_.count()) + " so far): " + clip(e.what()));
  }
  return std::nullopt;
}

void Api::registerCoreCommands() {
  addCommand("set", {"aus", "speed", "merge", "onset", "apex", "offset", "easing"},
             [this](const json& m) { return setCommand(m); });
  addCommand("get", {"all"}, [this](const json& m) { return getCommand(m); });
  addCommand("idle", {"blink", "mouth", "eyelids", "neck", "all"}, [this](const json& m) { return idleCommand(m); });
  addCommand("reset", {"speed"}, [this](const json& m) { return resetCommand(m); });
  addCommand("freeze", {"on"}, [this](const json& m) { return freezeCommand(m); });
  addCommand("preset", {"name", "intensity", "speed", "merge", "onset", "apex", "offset", "easing"},
             [this](const json& m) { return presetCommand(m); });
  addCommand("presets", {}, [this](const json& m) { return presetsCommand(m); });
  addCommand("help", {}, [this](const json& m) { return helpCommand(m); });
}

json Api::setCommand(const json& m) {
  TargetRequest r;
  r.source = source_;
  if (!m.contains("aus")) throw ParseError("/aus", "missing");
  r.values = parseAus(m["aus"], "/aus");
  if (m.contains("speed")) r.speed = parseSpeed(m["speed"], "/speed");
  if (m.contains("merge")) r.merge = parseBool(m["merge"], "/merge");
  if (auto timing = parseTiming(m, "")) {
    if (r.speed) throw ParseError("/speed", std::string(kTimedHasNoSpeed));
    r.envelope = timing;
    r.merge = m.contains("merge") ? r.merge : true;  // an envelope touches only its AUs unless told
  }
  if (auto err = controller_.check(r); !err.empty()) throw ParseError(err);
  controller_.apply(r);
  return json{{"tick", controller_.tickCount()}};
}

json Api::getCommand(const json& m) {
  const bool all = m.contains("all") && parseBool(m["all"], "/all");
  FaceState s = controller_.snapshot();
  json idle = json::object();
  for (std::size_t b = 0; b < kIdleBehaviourCount; ++b)
    idle[std::string(idleBehaviourName(IdleBehaviour(b)))] = s.idleEnabled[b];
  return json{{"tick", s.tick},
              {"target", channelValues(s.target, all)},
              {"current", channelValues(s.current, all)},
              {"idle", idle},
              {"frozen", controller_.frozen()}};
}

json Api::idleCommand(const json& m) {
  // Validate everything first, then apply.
  std::vector<std::pair<IdleBehaviour, bool>> changes;
  if (m.contains("all")) {
    const bool on = parseBool(m["all"], "/all");
    for (std::size_t b = 0; b < kIdleBehaviourCount; ++b) changes.emplace_back(IdleBehaviour(b), on);
  }
  for (std::size_t b = 0; b < kIdleBehaviourCount; ++b) {
    const std::string key(idleBehaviourName(IdleBehaviour(b)));
    if (m.contains(key)) changes.emplace_back(IdleBehaviour(b), parseBool(m[key], "/" + key));
  }
  for (auto [b, on] : changes) controller_.idle().setEnabled(b, on);
  json idle = json::object();
  for (std::size_t b = 0; b < kIdleBehaviourCount; ++b)
    idle[std::string(idleBehaviourName(IdleBehaviour(b)))] = controller_.idle().enabled(IdleBehaviour(b));
  return json{{"idle", idle}};
}

json Api::resetCommand(const json& m) {
  std::optional<double> speed;
  if (m.contains("speed")) speed = parseSpeed(m["speed"], "/speed");
  controller_.reset(speed, source_);
  return json{{"tick", controller_.tickCount()}};
}

json Api::freezeCommand(const json& m) {
  const bool on = m.contains("on") ? parseBool(m["on"], "/on") : true;
  controller_.setFrozen(on);
  return json{{"frozen", on}};
}

json Api::presetCommand(const json& m) {
  if (!m.contains("name") || !m["name"].is_string()) throw ParseError("/name", "missing preset name (see {\"cmd\":\"presets\"})");
  const Preset* p = findPreset(m["name"].get<std::string>());
  if (!p) throw ParseError("/name", "unknown preset " + quotedText(m["name"].get<std::string>(), 32));
  double intensity = 5.0;
  if (m.contains("intensity")) {
    auto v = parseIntensity(m["intensity"]);
    if (auto* err = std::get_if<std::string>(&v)) throw ParseError("/intensity", *err);
    intensity = std::get<double>(v);
  }
  json set = m;
  set.erase("name");
  set.erase("intensity");
  set["aus"] = json::object();
  for (const AuValue& v : presetValues(*p, intensity)) set["aus"][channel(v.channel).name] = v.value;
  // The preset's own speed, unless the request gives a speed or a timed envelope (easing included).
  if (!m.contains("speed") && p->speed && !hasTimingKeys(m)) set["speed"] = *p->speed;
  json r = commands_.at("set").handler(set);
  r["preset"] = p->name;
  return r;
}

json Api::presetsCommand(const json&) {
  json list = json::array();
  for (const Preset& p : presets()) list.push_back({{"name", p.name}, {"aus", p.description}});
  return json{{"presets", list}};
}

json Api::helpCommand(const json&) {
  json names = json::array();
  for (const auto& [name, _] : commands_) names.push_back(name);
  return json{{"commands", names}, {"version", FACSRIG_VERSION}};
}

}  // namespace facsrig::core
