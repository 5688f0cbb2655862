// Mapping files: strict parsing. Every key is known, every reference
// resolves, nothing is applied from a file that has any error.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "input/gamepad_controls.hpp"
#include "core/input_file.hpp"
#include "core/strict_json.hpp"
#include "input/mapping.hpp"
#include "core/presets.hpp"

namespace facsrig::input {
namespace {

using nlohmann::json;

std::string p(const std::string& parent, std::string_view key) { return core::jsonPath(parent, key); }
std::string p(const std::string& parent, std::size_t i) { return core::jsonPath(parent, std::to_string(i)); }

double number(const json& v, const std::string& path, double lo, double hi) {
  if (!v.is_number() || !std::isfinite(v.get<double>())) throw core::ParseError(path, "must be a number");
  const double d = v.get<double>();
  if (d < lo || d > hi) {
    std::ostringstream s;
    s << "out of range " << lo << " to " << hi << ": " << d;
    throw core::ParseError(path, s.str());
  }
  return d;
}

int integer(const json& v, const std::string& path, int lo, int hi) {
  if (!v.is_number_integer()) throw core::ParseError(path, "must be an integer");
  const auto i = v.get<std::int64_t>();
  if (i < lo || i > hi)
    throw core::ParseError(path, "out of range " + std::to_string(lo) + "-" + std::to_string(hi) + ": " + std::to_string(i));
  return int(i);
}

bool boolean(const json& v, const std::string& path) {
  if (!v.is_boolean()) throw core::ParseError(path, "must be true or false");
  return v.get<bool>();
}

std::string string(const json& v, const std::string& path) {
  if (!v.is_string()) throw core::ParseError(path, "must be a string");
  return v.get<std::string>();
}

std::uint16_t hexId(const json& v, const std::string& path) {
  if (v.is_number_integer()) return std::uint16_t(integer(v, path, 0, 0xffff));
  std::string s = string(v, path);
  if (s.rfind("0x", 0) == 0 || s.rfind("0X", 0) == 0) s = s.substr(2);
  if (s.empty() || s.size() > 4 || !std::all_of(s.begin(), s.end(), [](char c) { return std::isxdigit((unsigned char)c); }))
    throw core::ParseError(path, "must be a 16-bit hex id like \"045e\"");
  return std::uint16_t(std::stoul(s, nullptr, 16));
}

std::vector<core::ChannelId> auKey(const json& v, const std::string& path) {
  const std::string k = string(v, path);
  auto ids = core::resolveAuKey(k);
  if (!ids) throw core::ParseError(path, "unknown AU \"" + k + "\" (write AU12, AU12L or AU12R)");
  return *ids;
}

const core::Preset& emotion(const json& v, const std::string& path) {
  const std::string name = string(v, path);
  const core::Preset* pr = core::findPreset(name);
  if (!pr) {
    std::string list;
    for (const core::Preset& x : core::presets()) list += (list.empty() ? "" : ", ") + std::string(x.name);
    throw core::ParseError(path, "unknown emotion or preset \"" + name + "\" (known: " + list + ")");
  }
  return *pr;
}

// What the controls of this mapping are and what shape their values have.
struct ControlTable {
  DeviceKind kind;
  std::map<std::string, ControlShape> hid;  // field name -> shape
  ControlShape shape(const std::string& c) const {
    if (kind == DeviceKind::Gamepad) return gamepadControlShape(c);
    return hid.at(c);
  }
  void check(const json& v, const std::string& path, std::string& out) const {
    out = string(v, path);
    if (kind == DeviceKind::Gamepad) {
      if (!isGamepadControl(out)) {
        std::string list;
        for (auto n : gamepadAxes()) list += std::string(n) + " ";
        for (auto n : gamepadButtons()) list += std::string(n) + " ";
        list.pop_back();
        throw core::ParseError(path, "unknown gamepad control \"" + out + "\" (SDL names: " + list + ")");
      }
    } else if (!hid.count(out)) {
      std::string list;
      for (const auto& [n, _] : hid) list += (list.empty() ? "" : ", ") + n;
      throw core::ParseError(path, "unknown control \"" + out + "\": not a field of /hid/reports (fields: " +
                                   (list.empty() ? "none" : list) + ")");
    }
  }
};

constexpr std::array<std::string_view, 7> kShapingKeys{"invert", "deadzone", "range", "curve", "smoothing", "latch", "hold"};

Shaping parseShaping(const json& o, const std::string& path) {
  Shaping s;
  if (o.contains("invert")) s.invert = boolean(o["invert"], p(path, "invert"));
  if (o.contains("deadzone")) s.deadzone = number(o["deadzone"], p(path, "deadzone"), 0.0, 0.95);
  if (o.contains("range")) {
    const json& r = o["range"];
    const std::string rp = p(path, "range");
    if (!r.is_array() || r.size() != 2) throw core::ParseError(rp, "must be [low, high] within 0..1");
    s.rangeLo = number(r[0], p(rp, 0), 0.0, 1.0);
    s.rangeHi = number(r[1], p(rp, 1), 0.0, 1.0);
    if (s.rangeHi <= s.rangeLo) throw core::ParseError(rp, "high must be above low");
  }
  if (o.contains("curve")) {
    const json& c = o["curve"];
    const std::string cp = p(path, "curve");
    if (c.is_number()) {
      s.curve.gamma = number(c, cp, 0.1, 10.0);
    } else if (c.is_array()) {
      if (c.size() < 2) throw core::ParseError(cp, "needs at least two [x, y] points");
      for (std::size_t i = 0; i < c.size(); ++i) {
        const std::string pp = p(cp, i);
        if (!c[i].is_array() || c[i].size() != 2) throw core::ParseError(pp, "must be [x, y] with x, y in 0..1");
        const double x = number(c[i][0], p(pp, 0), 0.0, 1.0), y = number(c[i][1], p(pp, 1), 0.0, 1.0);
        if (!s.curve.points.empty() && x <= s.curve.points.back().first) throw core::ParseError(p(pp, 0), "x must increase");
        s.curve.points.emplace_back(x, y);
      }
      if (s.curve.points.front().first != 0.0 || s.curve.points.back().first != 1.0)
        throw core::ParseError(cp, "points must start at x = 0 and end at x = 1");
    } else {
      throw core::ParseError(cp, "must be a gamma (number) or a list of [x, y] points");
    }
  }
  if (o.contains("smoothing")) s.smoothing = number(o["smoothing"], p(path, "smoothing"), 0.0, 10.0);
  if (o.contains("latch")) s.latch = boolean(o["latch"], p(path, "latch"));
  if (o.contains("hold")) s.hold = boolean(o["hold"], p(path, "hold"));
  if (s.latch && s.hold) throw core::ParseError(p(path, "hold"), "latch and hold exclude each other");
  return s;
}

// "au" + "max"/"min", or "aus": {"AU6": 3, ...}.
std::vector<AuDrive> parseDrives(const json& o, const std::string& path) {
  std::vector<AuDrive> out;
  const bool hasAu = o.contains("au"), hasAus = o.contains("aus");
  if (hasAu == hasAus) throw core::ParseError(path, "give exactly one of \"au\" (with \"max\") or \"aus\" ({\"AU6\": 3, ...})");
  if (hasAu) {
    const double mx = o.contains("max") ? number(o["max"], p(path, "max"), -5.0, 5.0) : 5.0;
    const double mn = o.contains("min") ? number(o["min"], p(path, "min"), -5.0, 5.0) : 0.0;
    const json& a = o["au"];
    std::vector<std::pair<json, std::string>> keys;
    if (a.is_array()) {
      if (a.empty()) throw core::ParseError(p(path, "au"), "names no AU");
      for (std::size_t i = 0; i < a.size(); ++i) keys.emplace_back(a[i], p(p(path, "au"), i));
    } else {
      keys.emplace_back(a, p(path, "au"));
    }
    for (auto& [k, kp] : keys)
      for (core::ChannelId c : auKey(k, kp)) out.push_back({c, mx, mn});
  } else {
    if (o.contains("max") || o.contains("min")) throw core::ParseError(p(path, "max"), "\"max\"/\"min\" go with \"au\"; \"aus\" gives each AU's level");
    const json& a = o["aus"];
    if (!a.is_object() || a.empty()) throw core::ParseError(p(path, "aus"), "must be an object of AU levels, e.g. {\"AU6\": 3}");
    for (const auto& [k, v] : a.items()) {
      const double lvl = number(v, p(p(path, "aus"), k), -5.0, 5.0);
      for (core::ChannelId c : auKey(json(k), p(p(path, "aus"), k))) out.push_back({c, lvl, 0.0});
    }
  }
  return out;
}

struct Parser {
  Mapping m;
  ControlTable controls;
  std::map<std::string, std::size_t> bankIndex;

  Binding parseBinding(const json& o, const std::string& path, Half half = Half::Full) {
    Binding b;
    b.path = path;
    controls.check(o["control"], p(path, "control"), b.control);
    b.shaping = parseShaping(o, path);
    b.shaping.half = half;
    return b;
  }

  void parseBindingEntry(const json& o, const std::string& path, Bank& bank) {
    if (!o.is_object()) throw core::ParseError(path, "must be an object");
    if (o.contains("wheel")) return parseWheel(o, path, bank);
    if (!o.contains("control")) throw core::ParseError(p(path, "control"), "missing (or give \"wheel\" for polar use of a stick)");
    if (o.contains("split")) {
      checkKeysPlus(o, path, {"control", "split", "description"});
      const json& sp = o["split"];
      const std::string spp = p(path, "split");
      core::checkKeys(sp, spp, {"negative", "positive"});
      if (sp.empty()) throw core::ParseError(spp, "give \"negative\" and/or \"positive\"");
      for (const char* side : {"negative", "positive"}) {
        if (!sp.contains(side)) continue;
        Binding b = parseBinding(o, path, std::string_view(side) == "negative" ? Half::Negative : Half::Positive);
        if (controls.shape(b.control) != ControlShape::Bipolar)
          throw core::ParseError(p(path, "split"), "\"" + b.control + "\" is not a centred axis; only those split into two directions");
        const std::string hp = p(spp, side);
        core::checkKeys(sp[side], hp, {"au", "aus", "max", "min", "description"});
        b.drives = parseDrives(sp[side], hp);
        b.path = hp;
        bank.bindings.push_back(std::move(b));
      }
      return;
    }
    checkKeysPlus(o, path, {"control", "au", "aus", "max", "min", "description"});
    Binding b = parseBinding(o, path);
    b.drives = parseDrives(o, path);
    bank.bindings.push_back(std::move(b));
  }

  // Shaping keys are allowed with every binding form.
  void checkKeysPlus(const json& o, const std::string& path, std::initializer_list<std::string_view> extra) {
    std::vector<std::string_view> all(extra);
    all.insert(all.end(), kShapingKeys.begin(), kShapingKeys.end());
    for (const auto& [k, _] : o.items())
      if (std::find(all.begin(), all.end(), k) == all.end()) {
        std::string list;
        for (auto a : all) list += (list.empty() ? "" : ", ") + std::string(a);
        throw core::ParseError(p(path, k), "unknown key (expected " + list + ")");
      }
  }

  void parseWheel(const json& o, const std::string& path, Bank& bank) {
    checkKeysPlus(o, path, {"stick", "x", "y", "wheel", "intensity", "description"});
    if (o.contains("latch") || o.contains("hold")) {
      // hold works on the radius; latch makes no sense for a stick
      if (o.contains("latch")) throw core::ParseError(p(path, "latch"), "a wheel cannot latch");
    }
    Wheel w;
    w.path = path;
    if (o.contains("stick")) {
      if (o.contains("x") || o.contains("y")) throw core::ParseError(p(path, "stick"), "give \"stick\" or \"x\" and \"y\", not both");
      const std::string s = string(o["stick"], p(path, "stick"));
      if (s != "left" && s != "right") throw core::ParseError(p(path, "stick"), "must be \"left\" or \"right\"");
      if (controls.kind != DeviceKind::Gamepad) throw core::ParseError(p(path, "stick"), "\"stick\" is for gamepads; give \"x\" and \"y\" fields");
      w.x = s + "x";
      w.y = s + "y";
      w.yDown = true;
    } else {
      if (!o.contains("x") || !o.contains("y")) throw core::ParseError(path, "a wheel needs \"stick\" or both \"x\" and \"y\"");
      controls.check(o["x"], p(path, "x"), w.x);
      controls.check(o["y"], p(path, "y"), w.y);
      w.yDown = controls.kind == DeviceKind::Gamepad;
      for (const char* k : {"x", "y"})
        if (controls.shape(k[0] == 'x' ? w.x : w.y) != ControlShape::Bipolar)
          throw core::ParseError(p(path, k), "a wheel needs centred axes");
    }
    w.shaping = parseShaping(o, path);
    if (o.contains("intensity")) w.intensity = number(o["intensity"], p(path, "intensity"), 0.0, 5.0);
    const json& pts = o["wheel"];
    const std::string wp = p(path, "wheel");
    if (!pts.is_array() || pts.size() < 2) throw core::ParseError(wp, "must list at least two points");
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const std::string pp = p(wp, i);
      core::checkKeys(pts[i], pp, {"angle", "emotion", "aus", "description"});
      WheelPoint pt;
      if (!pts[i].contains("angle")) throw core::ParseError(p(pp, "angle"), "missing (degrees, 0 = right, 90 = up)");
      pt.angle = number(pts[i]["angle"], p(pp, "angle"), 0.0, 359.999);
      const bool hasE = pts[i].contains("emotion"), hasA = pts[i].contains("aus");
      if (hasE == hasA) throw core::ParseError(pp, "give exactly one of \"emotion\" or \"aus\"");
      if (hasE) {
        const core::Preset& pr = emotion(pts[i]["emotion"], p(pp, "emotion"));
        pt.levels = presetValues(pr, 5.0);
        pt.label = pr.name;
      } else {
        for (const AuDrive& d : parseDrives(pts[i], pp)) {
          if (d.atFull < 0) throw core::ParseError(p(pp, "aus"), "wheel levels must be 0-5");
          pt.levels.push_back({d.channel, d.atFull});
        }
        pt.label = "point " + std::to_string(i);
      }
      for (const WheelPoint& q : w.points)
        if (q.angle == pt.angle) throw core::ParseError(p(pp, "angle"), "two points at the same angle");
      w.points.push_back(std::move(pt));
    }
    std::sort(w.points.begin(), w.points.end(), [](const auto& a, const auto& b) { return a.angle < b.angle; });
    bank.wheels.push_back(std::move(w));
  }

  Action parseAction(const json& o, const std::string& path, const Bank* bank) {
    if (!o.is_object()) throw core::ParseError(path, "must be an object");
    Action a;
    a.path = path;
    if (!o.contains("control")) throw core::ParseError(p(path, "control"), "missing");
    controls.check(o["control"], p(path, "control"), a.control);
    if (!o.contains("action")) throw core::ParseError(p(path, "action"), "missing");
    const std::string kind = string(o["action"], p(path, "action"));
    if (kind == "neutral") {
      core::checkKeys(o, path, {"control", "action", "description"});
      a.kind = Action::Kind::Neutral;
    } else if (kind == "preset") {
      core::checkKeys(o, path, {"control", "action", "preset", "intensity", "description"});
      a.kind = Action::Kind::Preset;
      if (!o.contains("preset")) throw core::ParseError(p(path, "preset"), "missing");
      a.preset = std::string(emotion(o["preset"], p(path, "preset")).name);
      if (o.contains("intensity")) a.intensity = number(o["intensity"], p(path, "intensity"), 0.0, 5.0);
    } else if (kind == "freeze") {
      core::checkKeys(o, path, {"control", "action", "while_held", "description"});
      a.kind = Action::Kind::Freeze;
      if (o.contains("while_held")) a.whileHeld = boolean(o["while_held"], p(path, "while_held"));
    } else if (kind == "idle") {
      core::checkKeys(o, path, {"control", "action", "behaviours", "description"});
      a.kind = Action::Kind::Idle;
      const json& b = o.contains("behaviours") ? o["behaviours"] : json("all");
      const std::string bp = p(path, "behaviours");
      auto add = [&](const json& v, const std::string& vp) {
        const std::string n = string(v, vp);
        if (n == "all") {
          for (std::size_t i = 0; i < core::kIdleBehaviourCount; ++i) a.idle.push_back(core::IdleBehaviour(i));
          return;
        }
        for (std::size_t i = 0; i < core::kIdleBehaviourCount; ++i)
          if (idleBehaviourName(core::IdleBehaviour(i)) == n) {
            a.idle.push_back(core::IdleBehaviour(i));
            return;
          }
        throw core::ParseError(vp, "unknown idle behaviour \"" + n + "\" (blink, mouth, eyelids, neck, all)");
      };
      if (b.is_array()) {
        if (b.empty()) throw core::ParseError(bp, "names no behaviour");
        for (std::size_t i = 0; i < b.size(); ++i) add(b[i], p(bp, i));
      } else {
        add(b, bp);
      }
    } else if (kind == "bank") {
      core::checkKeys(o, path, {"control", "action", "bank", "description"});
      a.kind = Action::Kind::Bank;
      if (!o.contains("bank")) throw core::ParseError(p(path, "bank"), "missing");
      const std::string n = string(o["bank"], p(path, "bank"));
      auto it = bankIndex.find(n);
      if (it == bankIndex.end()) throw core::ParseError(p(path, "bank"), "no bank named \"" + n + "\"");
      a.bank = it->second;
    } else if (kind == "next-bank" || kind == "previous-bank") {
      core::checkKeys(o, path, {"control", "action", "description"});
      a.kind = kind == "next-bank" ? Action::Kind::NextBank : Action::Kind::PreviousBank;
    } else if (kind == "emotion") {
      core::checkKeys(o, path, {"control", "action", "emotion", "description"});
      a.kind = Action::Kind::Emotion;
      if (!bank || bank->mode != BankMode::EmotionModify)
        throw core::ParseError(p(path, "action"), "\"emotion\" selects the emotion of an emotion-modify bank; use it in such a bank's actions");
      if (!o.contains("emotion")) throw core::ParseError(p(path, "emotion"), "missing");
      a.emotion = std::string(emotion(o["emotion"], p(path, "emotion")).name);
    } else {
      throw core::ParseError(p(path, "action"),
                         "unknown action \"" + kind + "\" (neutral, preset, freeze, idle, bank, next-bank, previous-bank, emotion)");
    }
    return a;
  }

  void parseHid(const json& h, const std::string& path) {
    core::checkKeys(h, path, {"reports", "description"});
    const json& rs = h.contains("reports") ? h["reports"] : json();
    const std::string rp = p(path, "reports");
    if (!rs.is_array() || rs.empty()) throw core::ParseError(rp, "must list the input reports the fields are in");
    for (std::size_t i = 0; i < rs.size(); ++i) {
      const std::string ip = p(rp, i);
      core::checkKeys(rs[i], ip, {"id", "size", "fields", "description"});
      HidReportLayout r;
      if (!rs[i].contains("id")) throw core::ParseError(p(ip, "id"), "missing (0 when the device does not number its reports)");
      r.id = integer(rs[i]["id"], p(ip, "id"), 0, 255);
      if (!rs[i].contains("size")) throw core::ParseError(p(ip, "size"), "missing (bytes, as hid_read returns them)");
      r.size = integer(rs[i]["size"], p(ip, "size"), 1, 4096);
      for (const auto& q : m.reports)
        if (q.id == r.id) throw core::ParseError(p(ip, "id"), "report " + std::to_string(r.id) + " is described twice");
      if ((r.id == 0 && !m.reports.empty()) || (r.id != 0 && !m.reports.empty() && m.reports.front().id == 0))
        throw core::ParseError(p(ip, "id"), "a device with unnumbered reports (id 0) has exactly one report");
      m.reports.push_back(r);
      const json& fs = rs[i].contains("fields") ? rs[i]["fields"] : json();
      const std::string fp = p(ip, "fields");
      if (!fs.is_object() || fs.empty()) throw core::ParseError(fp, "must be an object of named fields");
      std::vector<HidField> inReport;
      for (const auto& [name, fo] : fs.items()) {
        const std::string np = p(fp, name);
        core::checkKeys(fo, np, {"byte", "bit", "bits", "signed", "logical", "bipolar", "description"});
        HidField f;
        f.name = name;
        f.report = r.id;
        if (isGamepadControl(name)) throw core::ParseError(np, "field names must differ from SDL gamepad names");
        if (controls.hid.count(name)) throw core::ParseError(np, "a field of this name exists in another report");
        if (!fo.contains("byte")) throw core::ParseError(p(np, "byte"), "missing");
        f.byte = integer(fo["byte"], p(np, "byte"), 0, 4095);
        if (fo.contains("bit")) f.bit = integer(fo["bit"], p(np, "bit"), 0, 7);
        if (fo.contains("bits")) f.bits = integer(fo["bits"], p(np, "bits"), 1, 32);
        if (fo.contains("signed")) f.isSigned = boolean(fo["signed"], p(np, "signed"));
        if (fo.contains("bipolar")) f.bipolar = boolean(fo["bipolar"], p(np, "bipolar"));
        const double rawMin = f.isSigned ? -std::ldexp(1.0, f.bits - 1) : 0.0;
        const double rawMax = f.isSigned ? std::ldexp(1.0, f.bits - 1) - 1 : std::ldexp(1.0, f.bits) - 1;
        f.logicalMin = rawMin;
        f.logicalMax = rawMax;
        if (fo.contains("logical")) {
          const json& l = fo["logical"];
          const std::string lp = p(np, "logical");
          if (!l.is_array() || l.size() != 2) throw core::ParseError(lp, "must be [minimum, maximum]");
          f.logicalMin = number(l[0], p(lp, 0), rawMin, rawMax);
          f.logicalMax = number(l[1], p(lp, 1), rawMin, rawMax);
          if (f.logicalMax == f.logicalMin) throw core::ParseError(lp, "minimum and maximum are equal");
        }
        if (f.bits == 1 && fo.contains("signed") && f.isSigned) throw core::ParseError(p(np, "signed"), "a 1-bit field cannot be signed");
        if (r.id != 0 && f.firstBit() < 8)
          throw core::ParseError(p(np, "byte"), "byte 0 of a numbered report is the report id");
        if (f.endBit() > r.size * 8)
          throw core::ParseError(np, "out of range: bits " + std::to_string(f.firstBit()) + "-" + std::to_string(f.endBit() - 1) +
                                     " but report " + std::to_string(r.id) + " is " + std::to_string(r.size) + " bytes (bits 0-" +
                                     std::to_string(r.size * 8 - 1) + ")");
        for (const HidField& g : inReport)
          if (f.firstBit() < g.endBit() && g.firstBit() < f.endBit())
            throw core::ParseError(np, "overlaps field \"" + g.name + "\" (bits " + std::to_string(g.firstBit()) + "-" +
                                       std::to_string(g.endBit() - 1) + " of report " + std::to_string(r.id) + ")");
        inReport.push_back(f);
        controls.hid[name] = f.bipolar ? ControlShape::Bipolar : ControlShape::Unipolar;
      }
      m.fields.insert(m.fields.end(), inReport.begin(), inReport.end());
    }
  }

  void parseMatch(const json& o, const std::string& path) {
    core::checkKeys(o, path, {"gamepad", "vid", "pid", "name", "guid", "serial", "usage_page", "usage"});
    DeviceMatch& d = m.match;
    if (o.contains("gamepad")) {
      if (string(o["gamepad"], p(path, "gamepad")) != "any") throw core::ParseError(p(path, "gamepad"), "must be \"any\"");
      if (m.kind != DeviceKind::Gamepad) throw core::ParseError(p(path, "gamepad"), "only for \"kind\": \"gamepad\"");
      d.anyGamepad = true;
    }
    if (o.contains("vid")) d.vendorId = hexId(o["vid"], p(path, "vid"));
    if (o.contains("pid")) d.productId = hexId(o["pid"], p(path, "pid"));
    if (d.productId && !d.vendorId) throw core::ParseError(p(path, "pid"), "a product id needs its vendor id (\"vid\")");
    if (o.contains("name")) d.name = string(o["name"], p(path, "name"));
    if (o.contains("guid")) d.guid = string(o["guid"], p(path, "guid"));
    if (o.contains("serial")) d.serial = string(o["serial"], p(path, "serial"));
    if (o.contains("usage_page")) d.usagePage = hexId(o["usage_page"], p(path, "usage_page"));
    if (o.contains("usage")) d.usage = hexId(o["usage"], p(path, "usage"));
    if (!d.anyGamepad && !d.vendorId && d.name.empty() && d.guid.empty() && !d.usagePage)
      throw core::ParseError(path, "says no device: give \"vid\"/\"pid\", \"name\", \"guid\", \"usage_page\" or \"gamepad\": \"any\"");
  }

  void parse(const json& root) {
    core::checkKeys(root, "", {"facsrig_mapping", "name", "description", "kind", "match", "speed", "release_speed", "hid", "actions", "banks", "initial_bank"});
    if (!root.contains("facsrig_mapping")) throw core::ParseError("/facsrig_mapping", "missing (the format version, 1)");
    if (integer(root["facsrig_mapping"], "/facsrig_mapping", 1, 1000) != 1)
      throw core::ParseError("/facsrig_mapping", "unsupported version (this facsrig reads version 1)");
    if (root.contains("name")) m.name = string(root["name"], "/name");
    if (root.contains("description")) m.description = string(root["description"], "/description");
    if (!root.contains("kind")) throw core::ParseError("/kind", "missing (\"gamepad\" or \"hid\")");
    const std::string kind = string(root["kind"], "/kind");
    if (kind == "gamepad") m.kind = DeviceKind::Gamepad;
    else if (kind == "hid") m.kind = DeviceKind::Hid;
    else throw core::ParseError("/kind", "must be \"gamepad\" or \"hid\"");
    controls.kind = m.kind;
    if (!root.contains("match")) throw core::ParseError("/match", "missing: which devices this mapping is for");
    parseMatch(root["match"], "/match");
    if (root.contains("speed")) m.speed = number(root["speed"], "/speed", 0.001, 1.0);
    if (root.contains("release_speed")) m.releaseSpeed = number(root["release_speed"], "/release_speed", 0.001, 1.0);
    if (m.kind == DeviceKind::Hid) {
      if (!root.contains("hid")) throw core::ParseError("/hid", "missing: a HID mapping describes its reports and fields");
      parseHid(root["hid"], "/hid");
    } else if (root.contains("hid")) {
      throw core::ParseError("/hid", "only for \"kind\": \"hid\" (gamepad controls have SDL names)");
    }
    const json& banks = root.contains("banks") ? root["banks"] : json();
    if (!banks.is_array() || banks.empty()) throw core::ParseError("/banks", "must list at least one bank");
    // Names first, so actions may refer to banks listed after them.
    for (std::size_t i = 0; i < banks.size(); ++i) {
      const std::string bp = p("/banks", i);
      if (!banks[i].is_object()) throw core::ParseError(bp, "must be an object");
      if (!banks[i].contains("name")) throw core::ParseError(p(bp, "name"), "missing");
      const std::string n = string(banks[i]["name"], p(bp, "name"));
      if (n.empty()) throw core::ParseError(p(bp, "name"), "is empty");
      if (!bankIndex.emplace(n, i).second) throw core::ParseError(p(bp, "name"), "two banks named \"" + n + "\"");
    }
    for (std::size_t i = 0; i < banks.size(); ++i) m.banks.push_back(parseBank(banks[i], p("/banks", i)));
    if (root.contains("actions")) {
      const json& a = root["actions"];
      if (!a.is_array()) throw core::ParseError("/actions", "must be a list");
      for (std::size_t i = 0; i < a.size(); ++i) {
        Action act = parseAction(a[i], p("/actions", i), nullptr);
        m.actions.push_back(std::move(act));
      }
    }
    if (root.contains("initial_bank")) {
      const std::string n = string(root["initial_bank"], "/initial_bank");
      auto it = bankIndex.find(n);
      if (it == bankIndex.end()) throw core::ParseError("/initial_bank", "no bank named \"" + n + "\"");
      m.initialBank = it->second;
    }
    checkControlUse();
  }

  Bank parseBank(const json& o, const std::string& path) {
    core::checkKeys(o, path, {"name", "description", "mode", "on_leave", "bindings", "actions", "emotion", "intensity"});
    Bank b;
    b.path = path;
    b.name = o["name"].get<std::string>();
    if (o.contains("mode")) {
      const std::string md = string(o["mode"], p(path, "mode"));
      if (md == "direct") b.mode = BankMode::Direct;
      else if (md == "emotion-blend") b.mode = BankMode::EmotionBlend;
      else if (md == "emotion-modify") b.mode = BankMode::EmotionModify;
      else throw core::ParseError(p(path, "mode"), "must be \"direct\", \"emotion-blend\" or \"emotion-modify\"");
    }
    if (o.contains("on_leave")) {
      const std::string ol = string(o["on_leave"], p(path, "on_leave"));
      if (ol == "keep") b.releaseOnLeave = false;
      else if (ol == "release") b.releaseOnLeave = true;
      else throw core::ParseError(p(path, "on_leave"), "must be \"keep\" or \"release\"");
    }
    if (b.mode == BankMode::EmotionModify) {
      if (!o.contains("emotion")) throw core::ParseError(p(path, "emotion"), "missing: the emotion an emotion-modify bank starts with");
      EmotionModify em;
      em.emotion = std::string(emotion(o["emotion"], p(path, "emotion")).name);
      em.emotions.push_back(em.emotion);
      if (o.contains("intensity")) {
        const std::string ip = p(path, "intensity");
        checkKeysPlus(o["intensity"], ip, {"control", "description"});
        if (!o["intensity"].contains("control")) throw core::ParseError(p(ip, "control"), "missing");
        em.intensity = parseBinding(o["intensity"], ip);
      }
      b.modify = std::move(em);
    } else {
      for (const char* k : {"emotion", "intensity"})
        if (o.contains(k)) throw core::ParseError(p(path, k), "only for \"mode\": \"emotion-modify\"");
    }
    if (o.contains("bindings")) {
      const json& bs = o["bindings"];
      if (!bs.is_array()) throw core::ParseError(p(path, "bindings"), "must be a list");
      for (std::size_t i = 0; i < bs.size(); ++i) parseBindingEntry(bs[i], p(p(path, "bindings"), i), b);
    }
    if (o.contains("actions")) {
      const json& as = o["actions"];
      if (!as.is_array()) throw core::ParseError(p(path, "actions"), "must be a list");
      for (std::size_t i = 0; i < as.size(); ++i) {
        b.actions.push_back(parseAction(as[i], p(p(path, "actions"), i), &b));
        if (b.actions.back().kind == Action::Kind::Emotion) b.modify->emotions.push_back(b.actions.back().emotion);
      }
    }
    if (b.mode == BankMode::EmotionBlend &&
        std::none_of(b.wheels.begin(), b.wheels.end(), [](const Wheel& w) {
          return std::any_of(w.points.begin(), w.points.end(), [](const WheelPoint& q) { return q.label.rfind("point ", 0) != 0; });
        }))
      throw core::ParseError(p(path, "bindings"), "an emotion-blend bank needs a wheel of emotions ({\"stick\": ..., \"wheel\": [{\"angle\": 90, \"emotion\": \"happiness\"}, ...]})");
    return b;
  }

  // A control fires an action or drives AUs, never both at once; a global
  // action's control is reserved in every bank.
  void checkControlUse() {
    std::map<std::string, std::string> global;
    for (const Action& a : m.actions) {
      if (!global.emplace(a.control, a.path).second)
        throw core::ParseError(p(a.path, "control"), "\"" + a.control + "\" already fires " + global[a.control]);
    }
    for (const Bank& b : m.banks) {
      std::map<std::string, std::string> used = global;
      auto claim = [&](const std::string& c, const std::string& path, bool isAction) {
        auto it = used.find(c);
        if (it == used.end()) {
          used.emplace(c, path);
          return;
        }
        // Several bindings may share a control (a split axis has two halves); actions may not.
        const bool otherIsAction = it->second.find("/actions/") != std::string::npos;
        if (isAction || otherIsAction)
          throw core::ParseError(p(path, "control"), "\"" + c + "\" is already used by " + it->second);
      };
      for (const Action& a : b.actions) claim(a.control, a.path, true);
      for (const Binding& x : b.bindings) claim(x.control, x.path, false);
      for (const Wheel& w : b.wheels) {
        claim(w.x, w.path, false);
        claim(w.y, w.path, false);
      }
      if (b.modify && b.modify->intensity) claim(b.modify->intensity->control, b.modify->intensity->path, false);
    }
  }
};

}  // namespace

std::string_view bankModeName(BankMode m) {
  switch (m) {
    case BankMode::Direct: return "direct";
    case BankMode::EmotionBlend: return "emotion-blend";
    case BankMode::EmotionModify: return "emotion-modify";
  }
  return "direct";
}

std::variant<Mapping, std::string> parseMapping(std::string_view text, const std::string& source) {
  json root;
  std::string err;
  if (!core::parseJson(text, root, &err)) return source + ": " + err;
  Parser parser;
  parser.m.file = source;
  try {
    parser.parse(root);
  } catch (const core::ParseError& e) {
    return source + ": " + e.what();
  } catch (const json::exception& e) {
    return source + ": " + core::printable(core::describeJsonError(e), 200);
  }
  if (parser.m.name.empty()) parser.m.name = source;
  return std::move(parser.m);
}

std::variant<Mapping, std::string> loadMapping(const std::string& path) {
  std::string error;
  auto text = core::readInputFile(path, core::kMaxMappingBytes, "a mapping", &error);
  if (!text) return error;
  return parseMapping(*text, path);
}

}  // namespace facsrig::input
