#include "session/activation_map.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "session/frame_stepper.hpp"
#include "core/limits.hpp"

namespace facsrig::session {

std::vector<int> defaultMapAus(const std::vector<const Timeline*>& timelines) {
  std::set<int> codes{1, 2, 4, 5, 6, 7, 9, 10, 12, 14, 15, 17, 20, 23, 25, 26, 28, 45};
  for (const Timeline* t : timelines)
    for (const TimelineRow& r : t->rows)
      for (const core::AuValue& v : r.values)
        if (v.value > 0.0) codes.insert(core::channel(v.channel).code);
  std::vector<int> out;
  for (const core::AuInfo& au : core::auCatalog())
    if (codes.count(au.code)) out.push_back(au.code);
  return out;
}

ActivationMap buildActivationMap(const Timeline& t, core::ControllerConfig config, double columnsPerSecond,
                                 const std::vector<int>& aus) {
  core::AuController face(config);
  face.idle().setAllEnabled(false);
  TimelinePlayer player(t, config.tickHz);
  FrameStepper frames(face, player, columnsPerSecond);

  std::vector<std::vector<core::ChannelId>> rowChannels;
  for (int code : aus) rowChannels.push_back(core::resolveAuKey("AU" + std::to_string(code)).value_or(std::vector<core::ChannelId>{}));

  ActivationMap m;
  m.aus = aus;
  m.columns = frames.frames();
  m.duration = double(m.columns) / columnsPerSecond;
  m.values.assign(aus.size() * m.columns, 0.0);
  core::FaceState s;
  for (std::size_t col = 0; frames.next(s); ++col) {
    for (std::size_t r = 0; r < aus.size(); ++r) {
      double sum = 0.0;
      for (core::ChannelId c : rowChannels[r]) sum += s.current[c];
      m.values[r * m.columns + col] = rowChannels[r].empty() ? 0.0 : sum / double(rowChannels[r].size());
    }
  }
  return m;
}

std::string checkActivationMapSize(const Timeline& t, double columnsPerSecond, std::size_t rows) {
  const double seconds = t.duration();
  if (seconds > core::kMaxMapSeconds)
    return t.name + ": lasts " + std::to_string(std::llround(seconds)) + " s; an activation map covers at most " +
           std::to_string(std::llround(core::kMaxMapSeconds)) + " s";
  const double cells = std::ceil(seconds * columnsPerSecond) * double(std::max<std::size_t>(rows, 1));
  if (cells > double(core::kMaxMapCells))
    return t.name + ": " + std::to_string(std::llround(cells)) + " map cells (AUs x columns) exceed the limit of " +
           std::to_string(core::kMaxMapCells) + "; lower --rate or give fewer --aus";
  return {};
}

ActivationMap resampleColumns(const ActivationMap& m, std::size_t columns) {
  if (columns == m.columns || m.columns == 0) return m;
  ActivationMap out;
  out.aus = m.aus;
  out.columns = columns;
  out.duration = m.duration;
  out.values.resize(m.aus.size() * columns);
  const double scale = double(m.columns) / double(columns);
  for (std::size_t j = 0; j < columns; ++j) {
    // Centre of output column j in input column coordinates.
    const double x = std::clamp((double(j) + 0.5) * scale - 0.5, 0.0, double(m.columns - 1));
    const std::size_t i0 = std::size_t(std::floor(x));
    const std::size_t i1 = std::min(i0 + 1, m.columns - 1);
    const double f = x - double(i0);
    for (std::size_t r = 0; r < m.aus.size(); ++r)
      out.values[r * columns + j] = m.at(r, i0) * (1.0 - f) + m.at(r, i1) * f;
  }
  return out;
}

std::optional<double> correlation2d(const ActivationMap& a0, const ActivationMap& b0) {
  if (a0.aus != b0.aus || a0.values.empty() || b0.values.empty()) return std::nullopt;
  const std::size_t columns = std::max(a0.columns, b0.columns);
  const ActivationMap a = resampleColumns(a0, columns), b = resampleColumns(b0, columns);
  const double n = double(a.values.size());
  double ma = 0.0, mb = 0.0;
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    ma += a.values[i];
    mb += b.values[i];
  }
  ma /= n;
  mb /= n;
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    const double da = a.values[i] - ma, db = b.values[i] - mb;
    sab += da * db;
    saa += da * da;
    sbb += db * db;
  }
  if (saa <= 0.0 || sbb <= 0.0) return std::nullopt;
  return std::clamp(sab / std::sqrt(saa * sbb), -1.0, 1.0);
}

}  // namespace facsrig::session
