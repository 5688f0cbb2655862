// AU activation maps (the OpenFACS paper's Fig. 5 comparison): one row per
// AU, time along x, each cell the AU's intensity (0-5) as the face shows it,
// and the 2-D correlation coefficient between two maps.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/au_controller.hpp"
#include "session/timeline.hpp"

namespace facsrig::session {

struct ActivationMap {
  std::vector<int> aus;        // AU codes, one row each, in FACS order
  std::size_t columns = 0;
  double duration = 0.0;       // seconds the columns span
  std::vector<double> values;  // row-major, aus.size() x columns, 0-5

  double at(std::size_t row, std::size_t column) const { return values[row * columns + column]; }
};

// The AUs a map shows by default: the 18 of OpenFACS / OpenFace (1 2 4 5 6 7
// 9 10 12 14 15 17 20 23 25 26 28 45) plus every other AU any of the
// timelines sets above 0, in FACS order.
std::vector<int> defaultMapAus(const std::vector<const Timeline*>& timelines);

// Simulates the timeline on a fresh controller (idle motion off) and samples
// the current intensities at `columnsPerSecond` (frame k at k / rate, as the
// frame stepper does). A lateral AU's row is the mean of its two sides.
ActivationMap buildActivationMap(const Timeline& t, core::ControllerConfig config, double columnsPerSecond,
                                 const std::vector<int>& aus);

// Why a map of `t` would be too costly to build (longer than kMaxMapSeconds,
// more than kMaxMapCells cells), as "name: reason"; empty when it is not.
std::string checkActivationMapSize(const Timeline& t, double columnsPerSecond, std::size_t rows);

// Resamples every row to `columns` over the same duration, by linear
// interpolation between column centres.
ActivationMap resampleColumns(const ActivationMap& m, std::size_t columns);

// Pearson's r over all cells (MATLAB's corr2) after resampling both maps to
// the larger column count; both must have the same AU rows. Nothing when a
// map is constant (the coefficient is undefined) or the rows differ.
std::optional<double> correlation2d(const ActivationMap& a, const ActivationMap& b);

}  // namespace facsrig::session
