// Offline frames rendered several at once: one OffscreenRenderer per lane,
// each with its own OSMesa context on a thread of its own. llvmpipe bins a
// frame (vertex work, triangle set-up) on the thread that draws it and
// rasterises on its own threads, and a flush waits for the rasteriser; so a
// single renderer leaves a core idle while it bins. With two lanes one frame
// is binned while the other is rasterised. Frames come out in the order they
// went in, the same pixels as one renderer gives (every lane renders the same
// model with the same settings). Used by `facsrig render` sequences and
// `facsrig bench`; the live window draws one frame at a time.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "core/au_controller.hpp"
#include "image/image.hpp"
#include "render/offscreen_renderer.hpp"

namespace facsrig::render {

class FramePipeline {
 public:
  static constexpr int kMaxLanes = 8;
  // Receives each finished frame, in order; false (with *error) stops the run.
  using FrameDone = std::function<bool(const image::Image& frame, std::string* error)>;

  // `lanes` (1-kMaxLanes) renderers of copies of the model, made on their
  // own threads at once. The first error of any lane is returned.
  static std::variant<std::unique_ptr<FramePipeline>, std::string> create(model::Model model, core::RigProfile profile,
                                                                         const OffscreenOptions& options, int lanes);
  ~FramePipeline();
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  int lanes() const { return int(lanes_.size()); }
  std::size_t inFlight() const { return order_.size(); }

  // Begins the face in `state` (or a pose given directly) on the next lane;
  // when every lane is busy, first waits for the oldest frame and passes it
  // to `done`. A failed frame stops there, with *error naming nothing but
  // the failure (the caller knows which frame it was waiting for).
  bool push(const core::FaceState& state, const FrameDone& done, std::string* error);
  bool pushPose(const ModelPose& pose, const FrameDone& done, std::string* error);
  // Waits for every frame in flight, passing each to `done` in order.
  bool drain(const FrameDone& done, std::string* error);
  // One frame, waited for (stills); an error while frames are in flight.
  bool render(const core::FaceState& state, image::Image& out, std::string* error);

  // Settings for every lane. Each waits for the frames in flight first.
  void setCamera(CameraView view);
  void setAntialiasing(Antialiasing aa);
  bool resize(int width, int height, std::string* error);
  void changeAppearance(const AppearanceRuntime& appearance, const AppearanceChange& change);
  // Runs `task` on lane `lane`'s thread (its context current) and waits: for
  // what needs the GL context, such as `bench --stages`.
  void runOn(int lane, const std::function<void(OffscreenRenderer&)>& task);

  // Read-only views of lane 0 (every lane holds the same).
  const model::Model& model() const { return lanes_[0]->renderer->model(); }
  const core::RigProfile& profile() const { return lanes_[0]->renderer->profile(); }
  const PoseBinding& binding() const { return lanes_[0]->renderer->binding(); }
  const OffscreenOptions& options() const { return lanes_[0]->renderer->options(); }
  std::string glVersion();

  // Blending and upload time summed over the frames since the last reset,
  // across lanes (for `bench`); read between runs, with nothing in flight.
  struct Totals {
    std::uint64_t frames = 0;
    double blendMs = 0, uploadMs = 0;
  };
  Totals totals() const;
  void resetTotals();

 private:
  // One renderer and its thread. The thread runs one task at a time; the
  // frame it rendered waits in `image` until the pipeline collects it.
  struct Lane {
    std::unique_ptr<OffscreenRenderer> renderer;
    std::thread thread;
    std::mutex mutex;
    std::condition_variable changed;
    std::function<void()> task;  // set: to run; cleared by the lane when done
    bool quit = false;
    image::Image image;
    bool ok = true;
    std::string error;
    Totals totals;
  };
  FramePipeline() = default;
  static void laneLoop(Lane& lane);
  void post(Lane& lane, std::function<void()> task);
  static void wait(Lane& lane);
  bool begin(const std::function<bool(OffscreenRenderer&, image::Image&, std::string*)>& frame, const FrameDone& done,
             std::string* error);
  bool collect(const FrameDone& done, std::string* error);
  void onEveryLane(const std::function<void(OffscreenRenderer&)>& task);

  std::vector<std::unique_ptr<Lane>> lanes_;
  std::deque<int> order_;  // lanes with a frame in flight, oldest first
  int next_ = 0;           // the lane the next frame goes to
};

}  // namespace facsrig::render
