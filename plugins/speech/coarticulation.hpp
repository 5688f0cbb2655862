// Coarticulation in the manner of Cohen and Massaro (1993): each viseme
// segment has, per mouth channel, a target and a dominance that is flat over
// the segment and falls off exponentially outside it; the channel's value at
// time t is the dominance-weighted mean of all targets,
//     v(t) = sum_s D_s(t) T_s / sum_s D_s(t),  D_s(t) = d_s exp(-f_s * dist(t, segment s)).
// So a strongly dominant bilabial closes the lips even in a short segment,
// a weakly dominant one lets the next vowel's rounding start early (the lips
// round ahead of "oo"), and speech is a smooth curve, not snapshots.
#pragma once

#include <vector>

#include "plugins/speech/espeak_synth.hpp"
#include "plugins/speech/viseme_table.hpp"

namespace facsrig::plugins::speech {

struct VisemeSegment {
  Viseme viseme;
  double start, end;  // seconds
  std::string phoneme;
};

// Phonemes to viseme segments (a diphthong's two visemes split its time);
// phonemes the table does not know are counted in *unknown and left to
// their neighbours.
std::vector<VisemeSegment> visemeSegments(const std::vector<Phoneme>& phonemes, const VisemeTable& table,
                                          int* unknown = nullptr);

class MouthTrack {
 public:
  MouthTrack(const VisemeTable& table, std::vector<VisemeSegment> segments, double duration);

  // The mouth channels' values (table.channels() order) at `t` seconds.
  void valuesAt(double t, std::vector<double>& out) const;
  double duration() const { return duration_; }
  const std::vector<VisemeSegment>& segments() const { return segments_; }
  const std::vector<core::ChannelId>& channels() const { return table_.channels(); }

 private:
  const VisemeTable& table_;
  std::vector<VisemeSegment> segments_;
  double duration_;
};

}  // namespace facsrig::plugins::speech
