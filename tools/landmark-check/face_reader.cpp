#include "tools/landmark-check/face_reader.hpp"

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>

#include <fstream>

namespace facsrig::landmark_check {

struct FaceReader::Impl {
  dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  dlib::shape_predictor predictor;
};

FaceReader::FaceReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FaceReader::~FaceReader() = default;

std::variant<std::unique_ptr<FaceReader>, std::string> FaceReader::create(const std::string& predictorPath) {
  if (!std::ifstream(predictorPath))
    return predictorPath + ": cannot open the 68-point model (Debian: apt-get install libdlib-data)";
  auto impl = std::make_unique<Impl>();
  try {
    dlib::deserialize(predictorPath) >> impl->predictor;
  } catch (const std::exception& e) {
    return predictorPath + ": not a dlib shape predictor: " + e.what();
  }
  if (impl->predictor.num_parts() != 68)
    return predictorPath + ": has " + std::to_string(impl->predictor.num_parts()) + " parts, expected 68";
  return std::unique_ptr<FaceReader>(new FaceReader(std::move(impl)));
}

std::optional<FaceFound> FaceReader::read(const image::Image& image) {
  // Grey, as dlib's HOG detector and the predictor work on intensity.
  dlib::array2d<unsigned char> grey(image.height, image.width);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = &image.rgba[(std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 4];
      grey[y][x] = static_cast<unsigned char>((299 * p[0] + 587 * p[1] + 114 * p[2] + 500) / 1000);
    }
  std::vector<dlib::rect_detection> found;
  impl_->detector(grey, found);
  if (found.empty()) return std::nullopt;
  const auto largest = std::max_element(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return a.rect.area() < b.rect.area();
  });
  FaceFound out;
  out.faces = int(found.size());
  out.confidence = largest->detection_confidence;
  out.boxX = int(largest->rect.left()), out.boxY = int(largest->rect.top());
  out.boxW = int(largest->rect.width()), out.boxH = int(largest->rect.height());
  const dlib::full_object_detection shape = impl_->predictor(grey, largest->rect);
  for (unsigned i = 0; i < 68; ++i) out.shape.p[i] = glm::vec2(float(shape.part(i).x()), float(shape.part(i).y()));
  return out;
}

image::Image markLandmarks(const image::Image& image, const FaceFound& face) {
  image::Image out = image;
  const image::Rgba8 point{40, 255, 60, 255}, box{255, 200, 0, 200};
  fillRect(out, face.boxX, face.boxY, face.boxW, 2, box);
  fillRect(out, face.boxX, face.boxY + face.boxH - 2, face.boxW, 2, box);
  fillRect(out, face.boxX, face.boxY, 2, face.boxH, box);
  fillRect(out, face.boxX + face.boxW - 2, face.boxY, 2, face.boxH, box);
  for (const glm::vec2& p : face.shape.p) fillRect(out, int(p.x) - 1, int(p.y) - 1, 3, 3, point);
  return out;
}

}  // namespace facsrig::landmark_check
