#include "render/frame_pipeline.hpp"

#include <algorithm>

namespace facsrig::render {

std::variant<std::unique_ptr<FramePipeline>, std::string> FramePipeline::create(model::Model model, core::RigProfile profile,
                                                                                const OffscreenOptions& options, int lanes) {
  if (lanes < 1 || lanes > kMaxLanes)
    return "frames in flight: " + std::to_string(lanes) + " is out of range (1-" + std::to_string(kMaxLanes) + ")";
  std::unique_ptr<FramePipeline> p(new FramePipeline());
  for (int i = 0; i < lanes; ++i) {
    p->lanes_.push_back(std::make_unique<Lane>());
    Lane& lane = *p->lanes_.back();
    lane.thread = std::thread([&lane] { laneLoop(lane); });
  }
  // Each renderer is made on its lane's thread (its context belongs there),
  // all at once, from a model and profile of its own.
  std::vector<model::Model> models(std::size_t(lanes - 1), model);
  models.push_back(std::move(model));
  std::vector<core::RigProfile> profiles(std::size_t(lanes - 1), profile);
  profiles.push_back(std::move(profile));
  std::vector<std::string> errors(static_cast<std::size_t>(lanes));
  for (std::size_t i = 0; i < std::size_t(lanes); ++i) {
    Lane& lane = *p->lanes_[i];
    p->post(lane, [&lane, &errors, &models, &profiles, &options, i] {
      auto created = OffscreenRenderer::create(std::move(models[i]), std::move(profiles[i]), options);
      if (auto* e = std::get_if<std::string>(&created))
        errors[i] = *e;
      else
        lane.renderer = std::move(std::get<std::unique_ptr<OffscreenRenderer>>(created));
    });
  }
  for (auto& lane : p->lanes_) wait(*lane);
  for (const std::string& e : errors)
    if (!e.empty()) return e;  // the destructor stops the lanes and frees what was made
  return p;
}

FramePipeline::~FramePipeline() {
  for (auto& lane : lanes_) {
    post(*lane, [&lane] { lane->renderer.reset(); });  // GL objects go on their context's thread
    wait(*lane);
    {
      std::lock_guard<std::mutex> lock(lane->mutex);
      lane->quit = true;
    }
    lane->changed.notify_all();
    lane->thread.join();
  }
}

void FramePipeline::laneLoop(Lane& lane) {
  std::unique_lock<std::mutex> lock(lane.mutex);
  for (;;) {
    lane.changed.wait(lock, [&] { return lane.quit || lane.task; });
    if (!lane.task) return;  // quit, and nothing left to run
    lock.unlock();
    lane.task();  // post() and wait() leave it alone while it is set
    lock.lock();
    lane.task = nullptr;
    lane.changed.notify_all();
  }
}

// Hands the lane its next task, once it has finished the last one.
void FramePipeline::post(Lane& lane, std::function<void()> task) {
  {
    std::unique_lock<std::mutex> lock(lane.mutex);
    lane.changed.wait(lock, [&] { return !lane.task; });
    lane.task = std::move(task);
  }
  lane.changed.notify_all();
}

// Waits until the lane has finished its task (the task is cleared only
// after it ran, so an empty task means idle).
void FramePipeline::wait(Lane& lane) {
  std::unique_lock<std::mutex> lock(lane.mutex);
  lane.changed.wait(lock, [&] { return !lane.task; });
}

bool FramePipeline::begin(const std::function<bool(OffscreenRenderer&, image::Image&, std::string*)>& frame,
                          const FrameDone& done, std::string* error) {
  // The next lane may still hold a frame: everything older than it goes out first.
  while (std::find(order_.begin(), order_.end(), next_) != order_.end())
    if (!collect(done, error)) return false;
  Lane& lane = *lanes_[std::size_t(next_)];
  order_.push_back(next_);
  next_ = (next_ + 1) % lanes();
  post(lane, [&lane, frame] {
    lane.error.clear();
    lane.ok = frame(*lane.renderer, lane.image, &lane.error);
    const auto& s = lane.renderer->renderer().stats();
    ++lane.totals.frames;
    lane.totals.blendMs += s.blendMs;
    lane.totals.uploadMs += s.uploadMs;
  });
  return true;
}

bool FramePipeline::collect(const FrameDone& done, std::string* error) {
  Lane& lane = *lanes_[std::size_t(order_.front())];
  order_.pop_front();
  wait(lane);
  if (!lane.ok && error) *error = lane.error;
  if (lane.ok && done(lane.image, error)) return true;
  // A failed run leaves nothing in flight: the frames after it are dropped.
  while (!order_.empty()) {
    wait(*lanes_[std::size_t(order_.front())]);
    order_.pop_front();
  }
  return false;
}

bool FramePipeline::push(const core::FaceState& state, const FrameDone& done, std::string* error) {
  return begin([state](OffscreenRenderer& r, image::Image& out, std::string* e) { return r.render(state, out, e); }, done,
               error);
}

bool FramePipeline::pushPose(const ModelPose& pose, const FrameDone& done, std::string* error) {
  return begin([pose](OffscreenRenderer& r, image::Image& out, std::string* e) { return r.renderPose(pose, out, e); }, done,
               error);
}

bool FramePipeline::drain(const FrameDone& done, std::string* error) {
  while (!order_.empty())
    if (!collect(done, error)) return false;
  return true;
}

bool FramePipeline::render(const core::FaceState& state, image::Image& out, std::string* error) {
  if (!order_.empty()) {
    if (error) *error = "a still was asked for with frames in flight (drain them first)";
    return false;
  }
  return push(state, [](const image::Image&, std::string*) { return true; }, error) &&
         drain([&out](const image::Image& frame, std::string*) {
           out = frame;
           return true;
         }, error);
}

void FramePipeline::onEveryLane(const std::function<void(OffscreenRenderer&)>& task) {
  for (int i = 0; i < lanes(); ++i) runOn(i, task);
}

void FramePipeline::runOn(int lane, const std::function<void(OffscreenRenderer&)>& task) {
  Lane& l = *lanes_.at(std::size_t(lane));
  wait(l);  // a frame in flight on this lane finishes first; its image stays for collect()
  post(l, [&l, &task] { task(*l.renderer); });
  wait(l);
}

void FramePipeline::setCamera(CameraView view) {
  onEveryLane([view](OffscreenRenderer& r) { r.setCamera(view); });
}

void FramePipeline::setAntialiasing(Antialiasing aa) {
  onEveryLane([aa](OffscreenRenderer& r) { r.setAntialiasing(aa); });
}

bool FramePipeline::resize(int width, int height, std::string* error) {
  bool ok = true;
  onEveryLane([&](OffscreenRenderer& r) {
    if (ok && !r.resize(width, height, error)) ok = false;
  });
  return ok;
}

void FramePipeline::changeAppearance(const AppearanceRuntime& appearance, const AppearanceChange& change) {
  onEveryLane([&](OffscreenRenderer& r) { r.changeAppearance(appearance, change); });
}

std::string FramePipeline::glVersion() {
  std::string v;
  runOn(0, [&v](OffscreenRenderer& r) { v = r.glVersion(); });
  return v;
}

FramePipeline::Totals FramePipeline::totals() const {
  Totals t;
  for (const auto& lane : lanes_) {
    t.frames += lane->totals.frames;
    t.blendMs += lane->totals.blendMs;
    t.uploadMs += lane->totals.uploadMs;
  }
  return t;
}

void FramePipeline::resetTotals() {
  for (auto& lane : lanes_) lane->totals = {};
}

}  // namespace facsrig::render
