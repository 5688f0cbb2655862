// The frame pipeline on real OSMesa frames: several renderers on their own
// threads give, in order, the bytes one renderer gives; settings reach every
// lane; a failed frame stops the run without losing the pipeline.
#include <gtest/gtest.h>

#include "model/gltf_loader.hpp"
#include "render/frame_pipeline.hpp"
#include "test_glb.hpp"

namespace facsrig::test {
using namespace facsrig::core;
using namespace facsrig::image;
namespace {

using render::FramePipeline;
using render::OffscreenOptions;
using render::OffscreenRenderer;

const char* const kShift = R"({"format": "facsrig-profile/1", "channels": {"AU26": {"targets": {"shift": 1}}}})";

model::Model panel() {
  auto m = model::loadModelFromMemory(panelGlb(PanelScene{}), "panel.glb", ".");
  if (auto* e = std::get_if<std::string>(&m)) throw std::runtime_error(*e);
  return std::get<model::Model>(std::move(m));
}

RigProfile shiftProfile() {
  auto p = RigProfile::parse(kShift, "shift.json");
  if (auto* e = std::get_if<std::string>(&p)) throw std::runtime_error(*e);
  return std::get<RigProfile>(std::move(p));
}

// Frame k: the jaw channel at a different intensity every frame, so frames
// out of order or from the wrong state cannot pass.
FaceState frame(int k) {
  FaceState f;
  f.target.assign(channelCount(), 0.0);
  f.current = f.output = f.target;
  const ChannelId au26 = *channelByName("AU26");
  f.target[au26] = f.current[au26] = f.output[au26] = 0.45 * k;
  return f;
}

std::unique_ptr<FramePipeline> pipeline(int lanes, const OffscreenOptions& o) {
  auto p = FramePipeline::create(panel(), shiftProfile(), o, lanes);
  if (auto* e = std::get_if<std::string>(&p)) throw std::runtime_error(*e);
  return std::move(std::get<std::unique_ptr<FramePipeline>>(p));
}

std::vector<Image> alone(int frames, const OffscreenOptions& o) {
  auto r = OffscreenRenderer::create(panel(), shiftProfile(), o);
  auto& one = *std::get<std::unique_ptr<OffscreenRenderer>>(r);
  std::vector<Image> out(static_cast<std::size_t>(frames));
  for (int k = 0; k < frames; ++k) EXPECT_TRUE(one.render(frame(k), out[std::size_t(k)]));
  return out;
}

const OffscreenOptions kOptions{64, 48, render::CameraView::Front, render::Antialiasing::Fxaa, false};

TEST(FramePipeline, FramesComeOutInOrderWithTheBytesOfOneRenderer) {
  const std::vector<Image> expected = alone(11, kOptions);
  for (int k = 1; k < 11; ++k) ASSERT_NE(expected[std::size_t(k)].rgba, expected[std::size_t(k - 1)].rgba) << k;
  for (int lanes : {1, 2, 3}) {
    auto p = pipeline(lanes, kOptions);
    EXPECT_EQ(p->lanes(), lanes);
    std::vector<Image> got;
    const FramePipeline::FrameDone keep = [&](const Image& f, std::string*) {
      got.push_back(f);
      return true;
    };
    std::string error;
    for (int k = 0; k < 11; ++k) {
      ASSERT_TRUE(p->push(frame(k), keep, &error)) << error;
      EXPECT_LE(p->inFlight(), std::size_t(lanes));
      EXPECT_EQ(got.size() + p->inFlight(), std::size_t(k + 1));  // nothing lost, nothing twice
    }
    ASSERT_TRUE(p->drain(keep, &error)) << error;
    EXPECT_EQ(p->inFlight(), 0u);
    ASSERT_EQ(got.size(), expected.size()) << lanes << " lanes";
    for (std::size_t k = 0; k < got.size(); ++k)
      EXPECT_EQ(got[k].rgba, expected[k].rgba) << "frame " << k << " of " << lanes << " lanes";
    // A still, once nothing is in flight: the frame asked for.
    Image still;
    ASSERT_TRUE(p->push(frame(2), keep, &error));
    EXPECT_FALSE(p->render(frame(7), still, &error));
    EXPECT_NE(error.find("frames in flight"), std::string::npos) << error;
    ASSERT_TRUE(p->drain(keep, &error));
    EXPECT_EQ(got.back().rgba, expected[2].rgba);
    ASSERT_TRUE(p->render(frame(7), still, &error)) << error;
    EXPECT_EQ(still.rgba, expected[7].rgba);
  }
}

TEST(FramePipeline, LaneCountOutOfRangeIsAnError) {
  for (int lanes : {0, -1, FramePipeline::kMaxLanes + 1}) {
    auto p = FramePipeline::create(panel(), shiftProfile(), kOptions, lanes);
    ASSERT_TRUE(std::holds_alternative<std::string>(p)) << lanes;
    EXPECT_NE(std::get<std::string>(p).find("out of range (1-8)"), std::string::npos) << std::get<std::string>(p);
  }
  OffscreenOptions huge = kOptions;
  huge.width = 9000;
  auto p = FramePipeline::create(panel(), shiftProfile(), huge, 2);
  ASSERT_TRUE(std::holds_alternative<std::string>(p));
  EXPECT_NE(std::get<std::string>(p).find("9000x48 is out of range"), std::string::npos) << std::get<std::string>(p);
}

TEST(FramePipeline, AFailedFrameStopsTheRunAndThePipelineGoesOn) {
  const std::vector<Image> expected = alone(8, kOptions);
  auto p = pipeline(2, kOptions);
  int delivered = 0;
  const FramePipeline::FrameDone failThird = [&](const Image&, std::string* e) {
    if (delivered == 2) {
      *e = "disk full";
      return false;
    }
    ++delivered;
    return true;
  };
  std::string error;
  bool ok = true;
  int pushed = 0;
  for (; ok && pushed < 8; ++pushed) ok = p->push(frame(pushed), failThird, &error);
  EXPECT_FALSE(ok);
  EXPECT_EQ(error, "disk full");
  EXPECT_EQ(delivered, 2);
  EXPECT_EQ(p->inFlight(), 0u);  // the frames after the failed one are dropped, not left half done
  // The lanes are still good: the next frames come out right.
  std::vector<Image> got;
  const FramePipeline::FrameDone keep = [&](const Image& f, std::string*) {
    got.push_back(f);
    return true;
  };
  for (int k = 4; k < 8; ++k) ASSERT_TRUE(p->push(frame(k), keep, &error)) << error;
  ASSERT_TRUE(p->drain(keep, &error)) << error;
  ASSERT_EQ(got.size(), 4u);
  for (int k = 4; k < 8; ++k) EXPECT_EQ(got[std::size_t(k - 4)].rgba, expected[std::size_t(k)].rgba) << k;
}

TEST(FramePipeline, SettingsReachEveryLane) {
  OffscreenOptions changed = kOptions;
  changed.width = 40;
  changed.height = 30;
  changed.camera = render::CameraView::Profile;
  changed.antialiasing = render::Antialiasing::None;
  const std::vector<Image> expected = alone(5, changed);
  auto p = pipeline(3, kOptions);
  std::vector<Image> got;
  const FramePipeline::FrameDone keep = [&](const Image& f, std::string*) {
    got.push_back(f);
    return true;
  };
  std::string error;
  ASSERT_TRUE(p->push(frame(0), keep, &error));  // a frame in flight while the settings change
  ASSERT_TRUE(p->resize(40, 30, &error)) << error;
  p->setCamera(render::CameraView::Profile);
  p->setAntialiasing(render::Antialiasing::None);
  EXPECT_EQ(p->options().width, 40);
  ASSERT_TRUE(p->drain(keep, &error));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].width, 64);  // rendered before the change
  got.clear();
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(p->push(frame(k), keep, &error)) << error;
  ASSERT_TRUE(p->drain(keep, &error)) << error;
  ASSERT_EQ(got.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(got[k].width, 40);
    EXPECT_EQ(got[k].rgba, expected[k].rgba) << k;
  }
  EXPECT_FALSE(p->resize(0, 30, &error));
  int ran = 0;
  for (int lane = 0; lane < p->lanes(); ++lane) p->runOn(lane, [&](OffscreenRenderer& r) { ran += r.options().width == 40; });
  EXPECT_EQ(ran, 3);
}

}  // namespace
}  // namespace facsrig::test
