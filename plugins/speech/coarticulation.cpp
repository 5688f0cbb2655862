#include "plugins/speech/coarticulation.hpp"

#include <algorithm>
#include <cmath>

namespace facsrig::plugins::speech {
namespace {

// Beyond this distance a segment's dominance is negligible (exp(-20 * 0.5) < 1e-4).
constexpr double kReach = 0.5;
constexpr double kLeadIn = 0.1;  // a rest segment before the first phoneme

}  // namespace

std::vector<VisemeSegment> visemeSegments(const std::vector<Phoneme>& phonemes, const VisemeTable& table, int* unknown) {
  std::vector<VisemeSegment> out;
  if (!phonemes.empty()) out.push_back({Viseme::sil, phonemes.front().start - kLeadIn, phonemes.front().start, ""});
  for (const Phoneme& p : phonemes) {
    const std::vector<Viseme> v = table.visemesOf(p.ipa);
    if (v.empty()) {
      if (unknown) ++*unknown;
      continue;
    }
    const double step = (p.end - p.start) / double(v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
      out.push_back({v[i], p.start + step * double(i), p.start + step * double(i + 1), p.ipa});
  }
  return out;
}

MouthTrack::MouthTrack(const VisemeTable& table, std::vector<VisemeSegment> segments, double duration)
    : table_(table), segments_(std::move(segments)), duration_(duration) {}

void MouthTrack::valuesAt(double t, std::vector<double>& out) const {
  const std::size_t n = table_.channels().size();
  thread_local std::vector<double> weight;
  out.assign(n, 0.0);
  weight.assign(n, 0.0);
  // Segments are in time order: start from the first that ends within reach.
  auto first = std::lower_bound(segments_.begin(), segments_.end(), t - kReach,
                                [](const VisemeSegment& s, double x) { return s.end < x; });
  for (auto it = first; it != segments_.end() && it->start <= t + kReach; ++it) {
    const VisemeShape& shape = table_.shape(it->viseme);
    const double distance = t < it->start ? it->start - t : t > it->end ? t - it->end : 0.0;
    const double fall = std::exp(-shape.falloff * distance);
    for (std::size_t c = 0; c < n; ++c) {
      const double d = shape.dominance[c] * fall;
      out[c] += d * shape.target[c];
      weight[c] += d;
    }
  }
  for (std::size_t c = 0; c < n; ++c) out[c] = weight[c] > 1e-12 ? out[c] / weight[c] : 0.0;
}

}  // namespace facsrig::plugins::speech
