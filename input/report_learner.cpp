#include "input/report_learner.hpp"

#include <bit>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace facsrig::input {

std::vector<ByteChange> diffReports(std::span<const std::uint8_t> before, std::span<const std::uint8_t> after, bool numbered) {
  std::vector<ByteChange> out;
  const int id = numbered && !after.empty() ? after[0] : 0;
  const std::size_t n = std::max(before.size(), after.size());
  for (std::size_t i = numbered ? 1 : 0; i < n; ++i) {
    const std::uint8_t a = i < before.size() ? before[i] : 0, b = i < after.size() ? after[i] : 0;
    if (a != b) out.push_back({id, int(i), a, b});
  }
  return out;
}

std::string describeChange(const ByteChange& c) {
  const unsigned bits = c.bits();
  const int lo = std::countr_zero(bits), hi = 7 - std::countl_zero(std::uint8_t(bits));
  char b[96];
  if (lo == hi)
    std::snprintf(b, sizeof b, "report %d byte %d: %02x -> %02x (bit %d)", c.report, c.byte, c.before, c.after, lo);
  else
    std::snprintf(b, sizeof b, "report %d byte %d: %02x -> %02x (bits %d-%d)", c.report, c.byte, c.before, c.after, lo, hi);
  return b;
}

std::vector<ByteChange> ReportLearner::feed(std::span<const std::uint8_t> report) {
  if (report.empty()) return {};
  ++seen_;
  const int id = numbered_ ? report[0] : 0;
  auto [it, fresh] = ids_.try_emplace(id);
  PerId& p = it->second;
  std::vector<std::uint8_t> now(report.begin(), report.end());
  if (fresh) {
    p.first = p.last = now;
    p.changed.assign(now.size(), 0);
    p.together.assign(now.size(), 0);
    p.multi.assign(now.size(), false);
    p.size = now.size();
    return {};
  }
  auto d = diffReports(p.last, now, numbered_);
  p.size = std::max(p.size, now.size());
  p.changed.resize(p.size, 0);
  p.first.resize(p.size, 0);
  p.together.resize(p.size, 0);
  p.multi.resize(p.size, false);
  for (const ByteChange& c : d)
    if (std::popcount(c.bits()) > 1) p.multi[std::size_t(c.byte)] = true;
  for (std::size_t k = 0; k + 1 < d.size(); ++k)
    if (d[k + 1].byte == d[k].byte + 1) ++p.together[std::size_t(d[k].byte)];
  for (std::size_t i = numbered_ ? 1 : 0; i < now.size(); ++i) p.changed[i] |= std::uint8_t(p.first[i] ^ now[i]);
  p.last = std::move(now);
  return d;
}

std::vector<HidField> ReportLearner::fields() const {
  std::vector<HidField> out;
  int n = 0;
  for (const auto& [id, p] : ids_) {
    for (std::size_t i = 0; i < p.changed.size(); ++i) {
      const std::uint8_t c = p.changed[i];
      if (!c) continue;
      HidField f;
      f.report = id;
      f.byte = int(i);
      if (!p.multi[i] && p.together[i] == 0) {
        // Buttons: one 1-bit field per bit that moved.
        for (int b = 0; b < 8; ++b) {
          if (!(c & (1u << b))) continue;
          HidField btn = f;
          btn.bit = b;
          btn.bits = 1;
          btn.logicalMin = 0;
          btn.logicalMax = 1;
          btn.name = "button" + std::to_string(++n);
          out.push_back(btn);
        }
        continue;
      }
      const bool wide = i + 1 < p.changed.size() && p.together[i] > 0 && std::popcount(p.changed[i + 1]) > 1;
      f.bits = wide ? 16 : 8;
      f.logicalMin = 0;
      f.logicalMax = wide ? 65535 : 255;
      f.name = (wide ? "axis" : "fader") + std::to_string(++n);
      out.push_back(f);
      if (wide) ++i;
    }
  }
  return out;
}

nlohmann::json ReportLearner::skeleton(std::uint16_t vid, std::uint16_t pid, const std::string& name) const {
  using nlohmann::json;
  char v[8], pr[8];
  std::snprintf(v, sizeof v, "%04x", vid);
  std::snprintf(pr, sizeof pr, "%04x", pid);
  json reports = json::array();
  json bindings = json::array();
  const auto fs = fields();
  for (const auto& [id, p] : ids_) {
    json fields = json::object();
    for (const HidField& f : fs) {
      if (f.report != id) continue;
      fields[f.name] = {{"byte", f.byte}, {"bit", f.bit}, {"bits", f.bits}, {"signed", false},
                        {"logical", {f.logicalMin, f.logicalMax}}};
      bindings.push_back({{"control", f.name}, {"au", "AU1"}, {"max", 5},
                          {"description", "placeholder: choose the AU this control drives"}});
    }
    if (fields.empty()) continue;
    reports.push_back({{"id", id}, {"size", p.size}, {"fields", fields}});
  }
  return {{"facsrig_mapping", 1},
          {"name", name},
          {"description", "skeleton written by facsrig hid-learn: check the fields, then set each binding's AU"},
          {"kind", "hid"},
          {"match", {{"vid", v}, {"pid", pr}}},
          {"hid", {{"reports", reports}}},
          {"banks", json::array({{{"name", "main"}, {"bindings", bindings}}})}};
}

}  // namespace facsrig::input
