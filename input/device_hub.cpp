#include "input/device_hub.hpp"

#include "core/log.hpp"

namespace facsrig::input {

DeviceHub::DeviceHub(std::vector<Mapping> mappings, int tickHz) : mappings_(std::move(mappings)), tickHz_(tickHz) {}

void DeviceHub::addSource(std::unique_ptr<DeviceSource> source) { sources_.push_back(std::move(source)); }

const MappingEngine* DeviceHub::engine(const std::string& key) const {
  auto it = attached_.find(key);
  return it == attached_.end() ? nullptr : it->second.engine.get();
}

void DeviceHub::tick(core::AuController& c) {
  const double time = double(c.tickCount()) / tickHz_;
  events_.clear();
  for (auto& s : sources_) s->poll(time, events_);
  for (const DeviceEvent& e : events_) handle(e, c);
  for (auto& [_, a] : attached_) a.engine->tick(c);
  if (!statusDevice_.empty()) {
    auto it = attached_.find(statusDevice_);
    publishStatus(it == attached_.end() ? nullptr : &it->second);
  }
}

static std::string describe(const DeviceInfo& d) {
  std::string s = std::string(deviceKindName(d.kind)) + " \"" + d.name + "\" " + vidPidString(d.vendorId, d.productId);
  if (!d.serial.empty()) s += " serial " + d.serial;
  return s;
}

void DeviceHub::handle(const DeviceEvent& e, core::AuController& c) {
  using T = DeviceEvent::Type;
  if (e.type == T::Added) {
    if (attached_.count(e.device)) return;  // already attached (a source announcing twice)
    const Mapping* m = findMapping(mappings_, e.info);
    if (!m) {
      ++stats_.unmatched;
      core::logInfo("devices: " + describe(e.info) + " plugged in; no mapping matches it (see `facsrig devices`)");
      return;
    }
    auto idIt = sourceIds_.find(e.device);
    const bool fresh = idIt == sourceIds_.end();
    if (fresh)
      idIt = sourceIds_.emplace(e.device, namer_ ? namer_(e.device) : kFirstDeviceSource + core::SourceId(sourceIds_.size())).first;
    ++stats_.plugged;
    Attached a{e.info, std::make_unique<MappingEngine>(*m, idIt->second, tickHz_)};
    core::logInfo("devices: " + describe(e.info) + (fresh ? " plugged in" : " plugged in again") + "; mapping \"" + m->name + "\" (" +
            m->file + "), bank " + a.engine->bank().name);
    if (fresh) {
      std::string missing;
      for (core::ChannelId ch : a.engine->unsupported(c)) missing += (missing.empty() ? "" : " ") + core::channel(ch).name;
      if (!missing.empty()) core::logWarn("devices: this face cannot show " + missing + " (mapping \"" + m->name + "\"); those are skipped");
    }
    statusDevice_ = e.device;
    attached_[e.device] = std::move(a);
    return;
  }
  auto it = attached_.find(e.device);
  if (it == attached_.end()) {
    ++stats_.strayEvents;
    return;
  }
  MappingEngine& en = *it->second.engine;
  switch (e.type) {
    case T::Removed:
      ++stats_.unplugged;
      core::logInfo("devices: " + describe(it->second.info) + " unplugged; releasing its AUs");
      en.release(c);
      attached_.erase(it);
      if (statusDevice_ == e.device) {
        statusDevice_.clear();
        if (!attached_.empty()) statusDevice_ = attached_.begin()->first;
        publishStatus(attached_.empty() ? nullptr : &attached_.begin()->second);
      }
      break;
    case T::Control:
      statusDevice_ = e.device;  // the overlay shows the device last played
      en.setControl(e.control, e.value);
      break;
    case T::Report: {
      statusDevice_ = e.device;
      const auto r = en.onReport(e.report);
      if (r != MappingEngine::ReportResult::Ok) {
        const auto& st = en.stats();
        const std::uint64_t bad = st.shortReports + st.unknownReports;
        if (bad <= 3 || bad % 1000 == 0)
          core::logWarn("devices: " + describe(it->second.info) + ": ignored a " +
                  (r == MappingEngine::ReportResult::Short ? "short report (" + std::to_string(e.report.size()) + " bytes)"
                                                           : "report with an undescribed id " +
                                                                 (e.report.empty() ? std::string("?") : std::to_string(e.report[0]))) +
                  " (" + std::to_string(bad) + " so far)");
      }
      break;
    }
    case T::Added: break;
  }
}

void DeviceHub::releaseAll(core::AuController& c) {
  for (auto& [_, a] : attached_) a.engine->release(c);
}

void DeviceHub::publishStatus(const Attached* a) {
  std::string bank = "-", mode = "-";
  if (a) {
    bank = a->engine->bank().name;
    mode = std::string(bankModeName(a->engine->bank().mode));
    if (!a->engine->emotion().empty()) mode += " (" + a->engine->emotion() + ")";
  }
  if (bank == lastBank_ && mode == lastMode_) return;
  lastBank_ = bank;
  lastMode_ = mode;
  if (status_) {
    status_("bank", bank);
    status_("mode", mode);
  }
}

}  // namespace facsrig::input
