#include "plugins/streams/stream_sources.hpp"

#include <algorithm>

#include "runtime/rig_runtime.hpp"

namespace facsrig::plugins::streams {

std::optional<core::SourceId> StreamSources::heard(const std::string& peer, Clock::time_point now) {
  for (Sender& s : senders_)
    if (s.peer == peer) {
      s.last = now;
      return s.id;
    }
  if (senders_.size() >= kMaxSenders) {
    ++refused_;
    return std::nullopt;
  }
  const core::SourceId id = rig_.registerSource(sourceName(peer));
  senders_.push_back({peer, id, now});
  core::logInfo(prefix_ + ": " + peer + " started sending");
  return id;
}

std::string StreamSources::sourceName(const std::string& peer) {
  if (named_.count(peer) || named_.size() < kMaxNames) {
    named_.insert(peer);
    return prefix_ + ":" + peer;
  }
  return prefix_ + ":others";
}

void StreamSources::releaseSilent(core::AuController& c, Clock::time_point now) {
  auto silent = [&](const Sender& s) { return now - s.last >= kSilence; };
  for (const Sender& s : senders_)
    if (silent(s)) {
      c.release(s.id);
      core::logInfo(prefix_ + ": " + s.peer + " fell silent; its AUs are released");
    }
  senders_.erase(std::remove_if(senders_.begin(), senders_.end(), silent), senders_.end());
}

void BadPackets::count(const std::string& peer, const std::string& why) {
  if (log_.allow())
    core::logWarn(stream_ + ": refused a packet from " + peer + " (" + std::to_string(log_.count()) + " so far): " + why);
}

}  // namespace facsrig::plugins::streams
