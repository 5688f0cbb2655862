// The OSC address space: each address is a JSON API command (docs/api.md),
// translated strictly so behaviour is the same as over UDP JSON.
//
//   /facsrig/au/AU12 f [speed]        {"cmd":"set","aus":{"AU12":f},"merge":true}
//   /facsrig/set s f [s f ...]        {"cmd":"set","aus":{...}}; the names
//                                     "speed" and "merge" set those keys
//   /facsrig/preset s [f [speed]]     {"cmd":"preset","name":s,"intensity":f}
//   /facsrig/reset [speed]            {"cmd":"reset"}
//   /facsrig/idle/blink i|T|F         {"cmd":"idle","blink":bool} (mouth, eyelids, neck, all)
//   /facsrig/freeze [i|T|F]           {"cmd":"freeze","on":bool}
//   /facsrig/get [i|T|F]              {"cmd":"get","all":bool}, answered to the sender
//   /facsrig/say s [s [i]]            {"cmd":"say","text":s,"voice":s,"rate":i} (alone, not in a bundle)
//   /facsrig/say/stop                 {"cmd":"say","stop":true}
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>

#include "plugins/streams/osc_codec.hpp"

namespace facsrig::plugins::osc {

// The JSON command for one message, or the reason it is refused
// ("/facsrig/au/AU12: expected f [f], got s").
std::optional<nlohmann::json> oscToCommand(const streams::OscMessage& m, std::string* error);

// The reply to /facsrig/get: "/facsrig/reply s JSON" and one
// "/facsrig/current/AU12L f" per channel in the reply's "current".
std::vector<streams::OscMessage> oscReply(const nlohmann::json& reply);

}  // namespace facsrig::plugins::osc
