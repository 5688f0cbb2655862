// The JSON API: one JSON object per datagram (UDP), OpenFACS-compatible.
//
// Legacy OpenFACS messages (no "cmd": {"AU1": 3, ..., "Speed": 0.05}) replace
// the whole expression and get no reply. Extended commands carry "cmd" and get
// exactly one small JSON reply; an "id" is echoed. Every request is validated
// completely before anything is applied: bad input changes nothing.
// Transport-free: the UDP server (src/net) feeds it bytes.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json_fwd.hpp>  // declared only: most files that include the API never touch a value (~2 s a file)
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/au_controller.hpp"
#include "core/limits.hpp"
#include "core/log.hpp"
#include "core/parse_error.hpp"

namespace facsrig::core {

inline constexpr std::size_t kMaxDatagram = kMaxDatagramBytes;
inline constexpr std::size_t kMaxReply = 4096;
inline constexpr std::size_t kMaxIdLength = 64;  // characters of a string id

struct ApiStats {
  std::uint64_t datagrams = 0;
  std::uint64_t legacyApplied = 0;
  std::uint64_t legacyRejected = 0;
  std::uint64_t commandsOk = 0;
  std::uint64_t commandsFailed = 0;
};

class Api {
 public:
  // A handler validates the whole request, applies it, and returns the reply
  // fields ("ok":true is added). It throws ParseError to refuse.
  using Handler = std::function<nlohmann::json(const nlohmann::json& request)>;

  explicit Api(AuController& controller);

  // Registers a command; `keys` are the request keys it accepts besides cmd, id and pad.
  void addCommand(const std::string& name, std::vector<std::string> keys, Handler handler);

  // A reply sent later, on the simulation thread, with the fields a handler
  // would return ({"error":"..."} refuses). Call it at most once.
  using Responder = std::function<void(nlohmann::json fields)>;
  // How a deferred reply reaches the sender of the datagram being handled
  // (the runtime's: back through the UDP socket); asked inside handle().
  using LaterRoute = std::function<std::function<void(std::string reply)>()>;

  // Who sent a datagram: what it changes is owned by `source` (the API's, or
  // a named source such as the control panel's, so owner tracking and
  // recordings show who), and a reply its handler defers goes by `later`
  // (without one, a deferred reply is dropped).
  struct Caller {
    SourceId source = kApiSource;
    const LaterRoute* later = nullptr;
  };
  // Handles one datagram; returns the reply to send, if any (never more than kMaxReply bytes).
  std::optional<std::string> handle(std::string_view datagram, const Caller& caller);
  std::optional<std::string> handle(std::string_view datagram) { return handle(datagram, Caller{}); }

  // Runs one extended command already parsed (the OSC address space enters
  // here), as `source`: the same keys, checks and handlers as a datagram.
  // Returns the reply object ({"ok":false,"error":...} when refused).
  // A deferred reply goes to `later` (the reply returned now is {"ok":true,"deferred":true}).
  nlohmann::json command(const nlohmann::json& request, SourceId source,
                         std::function<void(const nlohmann::json& reply)> later = {});
  // Inside a handler: no reply now; the returned Responder sends it later
  // (speech answers once synthesis is done, off the simulation thread). The
  // handler's return value is then ignored. Without a route it is dropped.
  Responder deferReply();
  // Runs after a command has been handled and before its reply is made: what
  // the reply acknowledges is durable by then (the recorder writes its rows).
  void addBeforeReply(std::function<void()> hook) { beforeReply_.push_back(std::move(hook)); }
  // Members added to every reply (and so to `get`), e.g. {"recording": "ok"}.
  void addReplyFields(std::function<nlohmann::json()> fields) { replyFields_.push_back(std::move(fields)); }

  const ApiStats& stats() const { return stats_; }
  AuController& controller() { return controller_; }

  // Helpers for command handlers (throw ParseError with the JSON path).
  // {"AU12": 3, "AU6L": "B"} -> channel values.
  // `skip` names keys that are not AUs (OpenFACS's "Speed").
  static std::vector<AuValue> parseAus(const nlohmann::json& aus, const std::string& path,
                                       bool (*skip)(std::string_view key) = nullptr);
  static double parseSpeed(const nlohmann::json& v, const std::string& path);
  static bool parseBool(const nlohmann::json& v, const std::string& path);
  // Every channel (or only non-zero ones) with values rounded for the wire.
  static nlohmann::json channelValues(const std::vector<double>& values, bool all);

 private:
  struct Command {
    std::vector<std::string> keys;
    Handler handler;
  };
  std::optional<std::string> handleLegacy(const nlohmann::json& msg);
  nlohmann::json run(const nlohmann::json& msg);  // throws ParseError
  std::string reply(nlohmann::json body, const nlohmann::json* id);
  nlohmann::json finishDeferred(nlohmann::json fields);  // counts it, adds "ok"
  // The command being run, for deferReply().
  struct Current {
    const nlohmann::json* id = nullptr;
    const LaterRoute* route = nullptr;
    const std::function<void(const nlohmann::json&)>* commandLater = nullptr;
    bool deferred = false;
  };
  Current* current_ = nullptr;
  void registerCoreCommands();
  // The core commands, one handler each (registered in registerCoreCommands).
  nlohmann::json setCommand(const nlohmann::json& request);
  nlohmann::json getCommand(const nlohmann::json& request);
  nlohmann::json idleCommand(const nlohmann::json& request);
  nlohmann::json resetCommand(const nlohmann::json& request);
  nlohmann::json freezeCommand(const nlohmann::json& request);
  nlohmann::json presetCommand(const nlohmann::json& request);
  nlohmann::json presetsCommand(const nlohmann::json& request);
  nlohmann::json helpCommand(const nlohmann::json& request);

  AuController& controller_;
  std::map<std::string, Command, std::less<>> commands_;
  ApiStats stats_;
  SourceId source_ = kApiSource;  // who the running command writes as
  LogLimiter legacyLog_;
  std::vector<std::function<void()>> beforeReply_;
  std::vector<std::function<nlohmann::json()>> replyFields_;
};

}  // namespace facsrig::core
