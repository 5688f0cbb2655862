#include "plugins/speech/timeline_say.hpp"

#include <nlohmann/json.hpp>

#include "core/log.hpp"

namespace facsrig::plugins::speech {

using nlohmann::json;

json sayCommandOf(const session::TimelineSay& say) {
  json cmd = {{"cmd", "say"}, {"text", say.text}};
  if (!say.voice.empty()) cmd["voice"] = say.voice;
  if (say.rate) cmd["rate"] = *say.rate;
  return cmd;
}

std::string prepareSayEvents(runtime::RigRuntime& rig, const session::Timeline& t, core::SourceId source) {
  for (const session::TimelineRow& row : t.rows) {
    if (!row.say) continue;
    json cmd = sayCommandOf(*row.say);
    cmd["prepare"] = true;
    const json reply = rig.api().command(cmd, source);
    if (!reply.value("ok", false)) {
      std::string why = reply.value("error", std::string("refused"));
      if (why.find("unknown command") != std::string::npos) why = "speech is not available in this build";
      return placeOfRow(t, row) + "say: " + why;
    }
  }
  return {};
}

void playSayEvents(runtime::RigRuntime& rig, session::TimelinePlayer& player, core::SourceId source) {
  const session::TimelinePlayer* p = &player;
  player.onSay([&rig, source, p](const session::TimelineRow& row) {
    const std::string place = placeOfRow(p->timeline(), row);
    const auto refused = [place](const json& reply) {
      if (!reply.value("ok", false)) core::logWarn("timeline: " + place + "say: " + reply.value("error", std::string("refused")));
    };
    refused(rig.api().command(sayCommandOf(*row.say), source, refused));
  });
}

}  // namespace facsrig::plugins::speech
