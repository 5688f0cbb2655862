// dlib as an independent reader of rendered faces: its HOG frontal face
// detector and the 68-point shape predictor (Debian's libdlib-data model).
// The only file that includes dlib (its headers are slow to compile).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <variant>

#include "image/image.hpp"
#include "tools/landmark-check/au_reading.hpp"

namespace facsrig::landmark_check {

// Debian's libdlib-data path of the 68-point model.
constexpr const char* kDefaultPredictor = "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";

struct FaceFound {
  int faces = 0;            // detections in the image
  double confidence = 0;    // the largest face's detector score
  int boxX = 0, boxY = 0, boxW = 0, boxH = 0;
  Shape68 shape;            // the largest face's landmarks
};

class FaceReader {
 public:
  // Loads the predictor; an error names the file.
  static std::variant<std::unique_ptr<FaceReader>, std::string> create(const std::string& predictorPath);
  ~FaceReader();
  // nullopt when no face is detected.
  std::optional<FaceFound> read(const image::Image& image);

 private:
  struct Impl;
  explicit FaceReader(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Draws the 68 points (and the face box) into a copy of the image, for looking.
image::Image markLandmarks(const image::Image& image, const FaceFound& face);

}  // namespace facsrig::landmark_check
