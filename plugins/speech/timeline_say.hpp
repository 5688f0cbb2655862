// A timeline's say events, played live by `facsrig play`: each goes through
// the API's "say" command as the timeline's named source (the speech plug-in
// is the one implementation). They are prepared before the rig starts, so an
// unknown voice is an error naming file:line before anything plays, and each
// utterance starts on its row's tick without waiting for synthesis.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "runtime/rig_runtime.hpp"
#include "session/timeline_player.hpp"

namespace facsrig::plugins::speech {

// {"cmd":"say","text":...,"voice":...,"rate":...} for one event.
nlohmann::json sayCommandOf(const session::TimelineSay& say);

// Synthesises every say event now (before start); the first problem as
// "file:line: say: reason" (or "file: /rows/N: say: reason"), empty when all can play.
std::string prepareSayEvents(runtime::RigRuntime& rig, const session::Timeline& t, core::SourceId source);

// Makes `player` start each say event at its row's tick.
void playSayEvents(runtime::RigRuntime& rig, session::TimelinePlayer& player, core::SourceId source);

}  // namespace facsrig::plugins::speech
