#include "core/arkit_retarget.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/intensity.hpp"

namespace facsrig::core {
namespace {

constexpr int kCurveSamples = 100;  // intensity steps of 0.05 for the curve table
constexpr double kParallel = 1e-9;  // |cos| within this of 1: the same direction

// One channel's factor (what multiplies its target coefficients) at intensity
// `i`, measured through the profile itself so any curve is honoured.
double factorAt(const RigProfile& profile, ChannelId c, std::size_t target, double coef, double i, FaceState& probe) {
  std::fill(probe.output.begin(), probe.output.end(), 0.0);
  probe.output[c] = i;
  return profile.evaluate(probe).weights[target] / coef;
}

double cosine(const std::vector<std::pair<std::size_t, double>>& a, const std::vector<std::pair<std::size_t, double>>& b,
              std::size_t targets) {
  std::vector<double> x(targets, 0.0), y(targets, 0.0);
  for (auto [t, w] : a) x[t] += w;
  for (auto [t, w] : b) y[t] += w;
  double xy = 0, xx = 0, yy = 0;
  for (std::size_t t = 0; t < targets; ++t) xy += x[t] * y[t], xx += x[t] * x[t], yy += y[t] * y[t];
  return xx > 0 && yy > 0 ? xy / std::sqrt(xx * yy) : 0.0;
}

bool sameColumn(const std::vector<std::pair<std::size_t, double>>& a, const std::vector<std::pair<std::size_t, double>>& b) {
  if (a.size() != b.size()) return false;
  auto x = a, y = b;
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  for (std::size_t k = 0; k < x.size(); ++k)
    if (x[k].first != y[k].first || std::abs(x[k].second - y[k].second) > 1e-12) return false;
  return true;
}

}  // namespace

std::string arkitKey(std::string_view name) {
  std::string s;
  for (char c : name) s += char(std::tolower(static_cast<unsigned char>(c)));
  auto ends = [&](std::string_view suffix) {
    return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends("_l")) s.replace(s.size() - 2, 2, "left");
  else if (ends("_r")) s.replace(s.size() - 2, 2, "right");
  return s;
}

ArkitRetarget::ArkitRetarget(const RigProfile& profile) : profile_(profile), targetNames_(profile.targetNames()) {
  for (const auto& n : targetNames_) canonical_.push_back(arkitKey(n));
  const std::size_t targets = targetNames_.size();
  FaceState probe;
  probe.output.assign(channelCount(), 0.0);

  // Candidate unknowns in catalog order; the L and R halves of one AU with
  // the same column become one unknown.
  std::vector<Unknown> candidates;
  driven_.assign(channelCount(), false);
  for (const Channel& ch : channels()) {
    const auto& m = profile.mapping(ch.id);
    if (!m || m->targets.empty()) continue;
    driven_[ch.id] = true;
    if (ch.side == Side::Right && !candidates.empty()) {
      Unknown& left = candidates.back();
      if (channel(left.channels.front()).code == ch.code && sameColumn(left.column, m->targets)) {
        left.channels.push_back(ch.id);
        for (auto& [t, w] : left.column) w *= 2.0;  // both halves add up
        continue;
      }
    }
    Unknown u;
    u.channels = {ch.id};
    u.column = m->targets;
    candidates.push_back(std::move(u));
  }

  // Measure each unknown's curve, then drop columns parallel to a stronger one.
  std::vector<std::vector<double>> tables;
  for (Unknown& u : candidates) {
    auto top = std::max_element(u.column.begin(), u.column.end(),
                                [](auto a, auto b) { return std::abs(a.second) < std::abs(b.second); });
    const double coef = top->second / double(u.channels.size());  // per channel
    std::vector<double> table(kCurveSamples + 1);
    for (int k = 0; k <= kCurveSamples; ++k)
      table[k] = factorAt(profile, u.channels.front(), top->first, coef, kMaxIntensity * k / kCurveSamples, probe);
    u.upper = table.back();
    double n2 = 0;
    for (auto [t, w] : u.column) n2 += w * w;
    u.norm = std::sqrt(n2) * std::max(u.upper, 1e-9);
    tables.push_back(std::move(table));
  }
  std::vector<bool> dropped(candidates.size(), false);
  for (std::size_t a = 0; a < candidates.size(); ++a)
    for (std::size_t b = 0; b < candidates.size(); ++b) {
      if (a == b || dropped[b] || candidates[a].channels.size() != candidates[b].channels.size()) continue;
      if (cosine(candidates[a].column, candidates[b].column, targets) < 1.0 - kParallel) continue;
      // Keep the one reaching further (AU43 over AU41); ties: catalog order.
      if (candidates[b].norm > candidates[a].norm || (candidates[b].norm == candidates[a].norm && b < a)) {
        dropped[a] = true;
        for (std::size_t k = 0; k < candidates[a].channels.size(); ++k)
          aliases_.push_back({candidates[a].channels[k], candidates[b].channels[k]});
        break;
      }
    }
  tied_.assign(channelCount(), false);
  for (std::size_t k = 0; k < candidates.size(); ++k)
    if (!dropped[k]) {
      if (candidates[k].channels.size() > 1)
        for (ChannelId c : candidates[k].channels) tied_[c] = true;
      unknowns_.push_back(std::move(candidates[k]));
      curveTables_.push_back(std::move(tables[k]));
    }

  const std::size_t n = unknowns_.size();
  gram_.assign(n * n, 0.0);
  std::vector<double> x(targets), y(targets);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) {
      std::fill(x.begin(), x.end(), 0.0);
      std::fill(y.begin(), y.end(), 0.0);
      for (auto [t, w] : unknowns_[a].column) x[t] += w;
      for (auto [t, w] : unknowns_[b].column) y[t] += w;
      double s = 0;
      for (std::size_t t = 0; t < targets; ++t) s += x[t] * y[t];
      gram_[a * n + b] = s;
    }
}

std::optional<std::size_t> ArkitRetarget::target(std::string_view name) const {
  const std::string key = arkitKey(name);
  for (std::size_t t = 0; t < canonical_.size(); ++t)
    if (canonical_[t] == key) return t;
  return std::nullopt;
}

// Projected coordinate descent on 1/2 f'Gf - rhs'f over the box
// 0 <= f <= upper, moving only the coordinates in `support`; keeps `grad`
// (= Gf - rhs) current for every coordinate.
void ArkitRetarget::coordinateDescent(std::vector<double>& f, std::vector<double>& grad,
                                      const std::vector<std::size_t>& support) const {
  const std::size_t n = unknowns_.size();
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    double moved = 0.0;
    for (std::size_t a : support) {
      const double h = gram_[a * n + a];
      const double next = std::clamp(f[a] - grad[a] / h, 0.0, unknowns_[a].upper);
      const double d = next - f[a];
      if (d == 0.0) continue;
      f[a] = next;
      for (std::size_t b = 0; b < n; ++b) grad[b] += d * gram_[b * n + a];
      moved = std::max(moved, std::abs(d));
    }
    if (moved < 1e-10) break;
  }
}

double ArkitRetarget::intensityFor(std::size_t unknown, double factor) const {
  // Invert the measured, non-decreasing curve table by linear interpolation.
  const auto& table = curveTables_[unknown];
  if (factor <= table.front()) return 0.0;
  for (int k = 1; k <= kCurveSamples; ++k) {
    if (factor <= table[k]) {
      const double span = table[k] - table[k - 1];
      const double frac = span > 0 ? (factor - table[k - 1]) / span : 0.0;
      return kMaxIntensity * (k - 1 + frac) / kCurveSamples;
    }
  }
  return kMaxIntensity;
}

std::vector<double> ArkitRetarget::solve(const std::vector<double>& weights) const {
  std::vector<double> out;
  solve(weights, out);
  return out;
}

void ArkitRetarget::solve(const std::vector<double>& weights, std::vector<double>& intensities) const {
  const std::size_t n = unknowns_.size();
  std::vector<double> rhs(n, 0.0), f(n, 0.0);
  for (std::size_t a = 0; a < n; ++a)
    for (auto [t, w] : unknowns_[a].column)
      if (t < weights.size() && std::isfinite(weights[t])) rhs[a] += w * std::clamp(weights[t], 0.0, 1.0);
  // Non-negative orthogonal matching pursuit: add the unknown whose shapes
  // best match what is left unexplained (correlation over column length),
  // re-solve the bounded least squares on the chosen ones, repeat. A pattern
  // one AU explains exactly is taken by that AU, not by a sum of others.
  std::vector<double> grad(n);
  for (std::size_t a = 0; a < n; ++a) grad[a] = -rhs[a];
  double yy = 0;
  for (double w : weights) yy += std::isfinite(w) ? std::clamp(w, 0.0, 1.0) * std::clamp(w, 0.0, 1.0) : 0.0;
  std::vector<std::size_t> support;
  std::vector<bool> chosen(n, false);
  for (std::size_t step = 0; step < kMaxSupport; ++step) {
    std::size_t best = n;
    double bestScore = kMinCorrelation;
    for (std::size_t a = 0; a < n; ++a) {
      if (chosen[a] || gram_[a * n + a] <= 0.0) continue;
      const double score = -grad[a] / std::sqrt(gram_[a * n + a]);
      if (score > bestScore) best = a, bestScore = score;
    }
    if (best == n) break;
    chosen[best] = true;
    support.push_back(best);
    coordinateDescent(f, grad, support);
    double residual = yy;  // |y - A f|^2 = y'y - 2 rhs'f + f'Gf = y'y + f'(grad - rhs)
    for (std::size_t a = 0; a < n; ++a) residual += f[a] * (grad[a] - rhs[a]);
    if (residual < kResidual) break;
  }
  intensities.assign(channelCount(), 0.0);
  for (std::size_t a = 0; a < n; ++a) {
    const double i = std::clamp(intensityFor(a, f[a]), 0.0, kMaxIntensity);
    for (ChannelId c : unknowns_[a].channels) intensities[c] = i;
  }
}

}  // namespace facsrig::core
