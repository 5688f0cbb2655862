#include "devices/replay_source.hpp"

#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "input/gamepad_controls.hpp"
#include "core/input_file.hpp"
#include "core/strict_json.hpp"
#include "core/log.hpp"

namespace facsrig::devices {
namespace {

using nlohmann::json;

std::uint16_t hexId(const json& o, const char* key) {
  if (!o.contains(key)) return 0;
  const json& v = o[key];
  if (v.is_number_integer() && v.get<std::int64_t>() >= 0 && v.get<std::int64_t>() <= 0xffff) return std::uint16_t(v.get<int>());
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (!s.empty() && s.size() <= 4 && s.find_first_not_of("0123456789abcdefABCDEF") == std::string::npos)
      return std::uint16_t(std::stoul(s, nullptr, 16));
  }
  throw core::ParseError{std::string("/add/") + key, "must be a 16-bit hex id like \"045e\""};
}

std::string str(const json& o, const char* key, const std::string& path) {
  if (!o.contains(key)) return {};
  if (!o[key].is_string()) throw core::ParseError{path + "/" + key, "must be a string"};
  return o[key].get<std::string>();
}

std::vector<std::uint8_t> hexBytes(const json& v) {
  if (!v.is_string()) throw core::ParseError{"/report", "must be a string of hex bytes, e.g. \"01 7f 00\""};
  std::string digits;
  for (char c : v.get<std::string>()) {
    if (c == ' ' || c == ':') continue;
    if (!std::isxdigit(static_cast<unsigned char>(c)))
      throw core::ParseError{"/report", std::string("not a hex digit: '") + c + "'"};
    digits += c;
  }
  if (digits.empty() || digits.size() % 2) throw core::ParseError{"/report", "needs whole bytes (an even number of hex digits)"};
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i < digits.size(); i += 2) out.push_back(std::uint8_t(std::stoul(digits.substr(i, 2), nullptr, 16)));
  return out;
}

// Reads a replay's lines in order, keeping what the file has said so far:
// which devices are plugged in, their kinds, the last time. Throws ParseError.
class ReplayReader {
 public:
  TimedEvent line(const json& o) {
    if (!o.is_object()) throw core::ParseError{"/", "each line is one JSON object"};
    core::checkKeys(o, "", {"t", "device", "add", "remove", "control", "value", "report"});
    TimedEvent te;
    if (!o.contains("t")) throw core::ParseError{"/t", "missing: the time in seconds"};
    te.time = core::boundedNumber(o["t"], "/t", 0.0, core::kMaxTimelineSeconds, core::kTimelineSecondsRule);
    if (te.time < lastT_)
      throw core::ParseError{"/t", "goes back in time (the previous line was at " + std::to_string(lastT_) + " s)"};
    lastT_ = te.time;
    if (!o.contains("device") || !o["device"].is_string() || o["device"].get<std::string>().empty())
      throw core::ParseError{"/device", "missing: the name this file gives the device"};
    const std::string dev = o["device"].get<std::string>();
    te.event.device = "replay:" + dev;
    const int given = int(o.contains("add")) + int(o.contains("remove")) + int(o.contains("control")) +
                      int(o.contains("report"));
    if (given != 1) throw core::ParseError{"/", "give exactly one of add, remove, control (with value) or report"};
    if (o.contains("value") && !o.contains("control")) throw core::ParseError{"/value", "goes with \"control\""};
    if (o.contains("add")) {
      added(o["add"], dev, te);
      return te;
    }
    if (!present_.count(dev))
      throw core::ParseError{"/device", "\"" + dev + "\" is not plugged in at this point (add it first)"};
    if (o.contains("remove")) {
      if (o["remove"] != true) throw core::ParseError{"/remove", "must be true"};
      te.event.type = input::DeviceEvent::Type::Removed;
      present_.erase(dev);
    } else if (o.contains("control")) {
      control(o, dev, te);
    } else {
      if (kinds_[dev] != input::DeviceKind::Hid) throw core::ParseError{"/report", "a gamepad sends \"control\" lines"};
      te.event.type = input::DeviceEvent::Type::Report;
      te.event.report = hexBytes(o["report"]);
    }
    return te;
  }

 private:
  void added(const json& a, const std::string& dev, TimedEvent& te) {
    if (!a.is_object()) throw core::ParseError{"/add", "must be an object (kind, name, vid, pid, ...)"};
    core::checkKeys(a, "/add", {"kind", "name", "manufacturer", "vid", "pid", "guid", "serial", "usage_page", "usage"});
    if (present_.count(dev)) throw core::ParseError{"/add", "device \"" + dev + "\" is already plugged in"};
    const std::string kind = str(a, "kind", "/add");
    input::DeviceInfo& i = te.event.info;
    if (kind == "gamepad") i.kind = input::DeviceKind::Gamepad;
    else if (kind == "hid") i.kind = input::DeviceKind::Hid;
    else throw core::ParseError{"/add/kind", "must be \"gamepad\" or \"hid\""};
    i.key = te.event.device;
    i.name = str(a, "name", "/add");
    i.manufacturer = str(a, "manufacturer", "/add");
    i.guid = str(a, "guid", "/add");
    i.serial = str(a, "serial", "/add");
    i.path = "replay:" + dev;
    i.vendorId = hexId(a, "vid");
    i.productId = hexId(a, "pid");
    i.usagePage = hexId(a, "usage_page");
    i.usage = hexId(a, "usage");
    te.event.type = input::DeviceEvent::Type::Added;
    present_.insert(dev);
    kinds_[dev] = i.kind;
  }

  void control(const json& o, const std::string& dev, TimedEvent& te) {
    if (kinds_[dev] != input::DeviceKind::Gamepad) throw core::ParseError{"/control", "a HID device sends \"report\" lines"};
    if (!o["control"].is_string() || !input::isGamepadControl(o["control"].get<std::string>()))
      throw core::ParseError{"/control", "not an SDL gamepad control name (leftx, lefty, ..., a, b, dpup, ...)"};
    if (!o.contains("value") || !o["value"].is_number() || !std::isfinite(o["value"].get<double>()) ||
        std::abs(o["value"].get<double>()) > 1.0)
      throw core::ParseError{"/value", "missing or not a number in -1..1"};
    te.event.type = input::DeviceEvent::Type::Control;
    te.event.control = o["control"].get<std::string>();
    te.event.value = o["value"].get<double>();
  }

  std::set<std::string> present_;
  std::map<std::string, input::DeviceKind> kinds_;
  double lastT_ = 0.0;
};

}  // namespace

std::variant<std::vector<TimedEvent>, std::string> parseReplay(std::string_view text, const std::string& source) {
  std::vector<TimedEvent> out;
  ReplayReader reader;
  std::size_t lineNo = 0, pos = 0;
  while (pos <= text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++lineNo;
    const auto first = line.find_first_not_of(" \t\r");
    if (first != std::string_view::npos && line[first] != '#') {
      const std::string where = source + ":" + std::to_string(lineNo);
      json o;
      std::string err;
      if (!core::parseJson(line, o, &err)) return where + ": " + err;
      try {
        out.push_back(reader.line(o));
      } catch (const core::ParseError& e) {
        return where + ": " + e.what();
      }
    }
    if (eol == text.size()) break;
  }
  return out;
}

std::variant<std::unique_ptr<ReplaySource>, std::string> ReplaySource::load(const std::string& path) {
  std::string error;
  auto text = core::readInputFile(path, core::kMaxReplayBytes, "a device replay", &error);
  if (!text) return error;
  auto r = parseReplay(*text, path);
  if (auto* e = std::get_if<std::string>(&r)) return *e;
  auto& ev = std::get<std::vector<TimedEvent>>(r);
  if (ev.empty()) return path + ": no events in the file";
  return std::make_unique<ReplaySource>(std::move(ev), path);
}

void ReplaySource::poll(double time, std::vector<input::DeviceEvent>& out) {
  if (start_ < 0.0) start_ = time;
  const bool wasDone = finished();
  while (next_ < events_.size() && events_[next_].time <= time - start_ + 1e-9) out.push_back(events_[next_++].event);
  if (!wasDone && finished()) core::logInfo("devices: replay " + label_ + " finished (" + std::to_string(events_.size()) + " events)");
}

}  // namespace facsrig::devices
