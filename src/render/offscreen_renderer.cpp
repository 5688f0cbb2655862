#include "render/offscreen_renderer.hpp"

namespace facsrig::render {

std::variant<std::unique_ptr<OffscreenRenderer>, std::string> OffscreenRenderer::create(
    model::Model model, core::RigProfile profile, const OffscreenOptions& options) {
  if (options.width <= 0 || options.height <= 0 || options.width > 8192 || options.height > 8192)
    return "image size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
           " is out of range (1-8192 per side)";
  std::unique_ptr<OffscreenRenderer> r(new OffscreenRenderer(std::move(profile)));
  r->options_ = options;
  r->model_ = std::make_unique<model::Model>(std::move(model));
  r->binding_ = std::make_unique<PoseBinding>(*r->model_, r->profile_);
  if (!options.allowMissing && !r->binding_->problems().empty()) {
    std::string all;
    for (const auto& p : r->binding_->problems()) all += (all.empty() ? "" : "\n") + p;
    return all;
  }
  std::string error;
  r->context_ = OsMesaContext::create(&error);
  if (!r->context_) return error;
  auto created = Renderer::create(r->context_->gl(), *r->model_);
  if (auto* e = std::get_if<std::string>(&created)) return *e;
  r->renderer_ = std::move(std::get<std::unique_ptr<Renderer>>(created));
  if (!r->makeOutput(&error)) return error;
  r->setCamera(options.camera);
  r->modelPose_ = r->nextPose_ = restPose(*r->model_);
  return r;
}

OffscreenRenderer::~OffscreenRenderer() {
  if (context_) context_->makeCurrent();  // GL objects are deleted in their own context
  renderer_.reset();  // GL objects go while the context is alive
  if (context_) freeOutput();
}

void OffscreenRenderer::freeOutput() { freeColourDepthTarget(context_->gl(), output_); }

bool OffscreenRenderer::makeOutput(std::string* error) {
  const GlApi& gl = context_->gl();
  freeOutput();
  if (!makeColourDepthTarget(gl, options_.width, options_.height, 0, output_)) {
    if (error)
      *error = "OSMesa: cannot create a " + std::to_string(options_.width) + "x" + std::to_string(options_.height) +
               " framebuffer";
    return false;
  }
  return true;
}

bool OffscreenRenderer::resize(int width, int height, std::string* error) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192) {
    if (error) *error = "image size out of range";
    return false;
  }
  options_.width = width;
  options_.height = height;
  setCamera(options_.camera);
  context_->makeCurrent();
  return makeOutput(error);
}

void OffscreenRenderer::changeAppearance(const AppearanceRuntime& appearance, const AppearanceChange& change) {
  context_->makeCurrent();
  renderer_->finishAhead();  // its job reads the geometry apply() rewrites
  if (appearance.apply(*model_, change)) renderer_->restChanged();
}

void OffscreenRenderer::setCamera(CameraView view) {
  options_.camera = view;
  camera_ = frameBounds(model_->framingBounds(), view, float(options_.width) / float(options_.height));
}

bool OffscreenRenderer::render(const core::FaceState& state, image::Image& out, std::string* error,
                               const core::FaceState* next) {
  profile_.evaluate(state, rigPose_);
  binding_->apply(rigPose_, modelPose_);
  if (!next) return renderPose(modelPose_, out, error);
  profile_.evaluate(*next, rigPose_);
  binding_->apply(rigPose_, nextPose_);
  return renderPose(modelPose_, out, error, &nextPose_);
}

bool OffscreenRenderer::renderPose(const ModelPose& pose, image::Image& out, std::string* error,
                                   const ModelPose* next) {
  if (!context_->makeCurrent()) {
    if (error) *error = "OSMesa: cannot make the context current";
    return false;
  }
  renderer_->setPose(pose);
  return renderer_->drawImage(camera_, options_.width, options_.height, output_.fbo, options_.antialiasing, out, error, next);
}

}  // namespace facsrig::render
