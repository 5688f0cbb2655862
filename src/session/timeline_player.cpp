#include "session/timeline_player.hpp"

#include "core/log.hpp"

namespace facsrig::session {

TimelinePlayer::TimelinePlayer(Timeline timeline, int tickHz, core::SourceId source)
    : timeline_(std::move(timeline)), tickHz_(tickHz), source_(source), endTick_(tickOf(timeline_.duration(), tickHz)) {
  for (const TimelineRow& r : timeline_.rows) rowTicks_.push_back(tickOf(r.time, tickHz_));
}

void TimelinePlayer::step(core::AuController& face) {
  if (!start_) start_ = face.tickCount();
  const std::uint64_t now = face.tickCount() - *start_;
  for (; next_ < timeline_.rows.size() && rowTicks_[next_] <= now; ++next_) {
    const TimelineRow& row = timeline_.rows[next_];
    const core::TargetRequest r = row.request(source_);
    if (std::string err = face.check(r); !err.empty()) {
      // Refuse the whole row, never half of it; tell the user once per row.
      refused_.push_back(placeOfRow(timeline_, row) + err);
      core::logWarn("timeline: " + refused_.back());
      continue;
    }
    face.apply(r);
    if (row.say && onSay_) onSay_(row);
  }
}

bool TimelinePlayer::finished(std::uint64_t controllerTick) const {
  return start_ && next_ == timeline_.rows.size() && controllerTick >= *start_ + endTick_;
}

}  // namespace facsrig::session
