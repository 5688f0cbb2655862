// OpenFace 2.x output CSV (FeatureExtraction / FaceLandmarkVid) as a
// timeline, to retarget a recorded human performance onto the face.
//
// Header names are trimmed and columns found by name, in any order, extra
// columns ignored. Every usable row becomes one timeline row at its
// `timestamp`, setting each AU found: AUxx_r intensities (0-5, clamped) on
// both sides of lateral AUs; an AU with only a presence column (AU28_c in
// OpenFace 2.x) is set to `presenceIntensity` when present and 0 when not.
// Rows with success 0 or confidence below the threshold produce no row, so
// the face holds the last good values. When the file has several faces, the
// face_id of the first row is used.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "session/timeline.hpp"

namespace facsrig::session {

struct OpenFaceOptions {
  double minConfidence = 0.8;
  double speed = 1.0;               // per 1/60 s; 1 follows each frame exactly
  double presenceIntensity = 3.0;   // AU28_c = 1 -> 3 (FACS C, "marked"): OpenFace gives no AU28 intensity
};

struct OpenFaceStats {
  std::size_t rows = 0;           // data rows read
  std::size_t used = 0;           // became timeline rows
  std::size_t failed = 0;         // success 0
  std::size_t lowConfidence = 0;  // below the threshold
  std::size_t otherFaces = 0;     // another face_id
  std::vector<std::string> aus;   // the AU columns used, e.g. "AU01_r", "AU28_c"
};

TimelineResult parseOpenFace(std::string_view text, const std::string& name, const OpenFaceOptions& options,
                             OpenFaceStats* stats, std::vector<std::string>* warnings);
// Whether the first line is an OpenFace header (a timestamp column and AU columns).
bool looksLikeOpenFace(std::string_view text);

TimelineResult readOpenFace(const std::string& path, const OpenFaceOptions& options, OpenFaceStats* stats,
                            std::vector<std::string>* warnings);

}  // namespace facsrig::session
