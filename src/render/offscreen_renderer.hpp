// Headless rendering of a character: model + rig profile + size + camera ->
// render(FaceState) -> RGBA image. Used by `facsrig render`, `facsrig bench`
// and anything that renders a timeline offline. Owns an OSMesa context and
// makes it current for each frame, so several may live on one thread; use
// each from one thread only.
#pragma once

#include <memory>
#include <string>
#include <variant>

#include "core/au_controller.hpp"
#include "render/colour_depth_target.hpp"
#include "render/appearance.hpp"
#include "render/camera.hpp"
#include "image/image.hpp"
#include "model/model.hpp"
#include "render/osmesa_context.hpp"
#include "render/pose_binding.hpp"
#include "render/renderer.hpp"
#include "core/rig_profile.hpp"

namespace facsrig::render {

struct OffscreenOptions {
  int width = 1024, height = 1024;
  CameraView camera = CameraView::Front;
  Antialiasing antialiasing = Antialiasing::Fxaa;
  // Profile targets or nodes the model lacks: an error unless allowed (then
  // they drive nothing and problems() lists them).
  bool allowMissing = false;
};

class OffscreenRenderer {
 public:
  static std::variant<std::unique_ptr<OffscreenRenderer>, std::string> create(model::Model model, core::RigProfile profile,
                                                                             const OffscreenOptions& options);
  ~OffscreenRenderer();

  // The face in `state` (AU outputs and idle values, through the profile).
  // With `next`, the state of the frame after this one: see renderPose.
  bool render(const core::FaceState& state, image::Image& out, std::string* error = nullptr,
              const core::FaceState* next = nullptr);
  // A pose given directly (bypassing the profile). With `next`, the pose of
  // the frame after this one, its morph blending runs while this frame is
  // drawn (Renderer::blendAhead); the image is the same either way.
  bool renderPose(const ModelPose& pose, image::Image& out, std::string* error = nullptr,
                  const ModelPose* next = nullptr);

  void setCamera(CameraView view);
  void setAntialiasing(Antialiasing aa) { options_.antialiasing = aa; }
  // Applies an identity, skin or iris change to the model it owns, and
  // re-uploads the rest geometry when that changed (between frames).
  void changeAppearance(const AppearanceRuntime& appearance, const AppearanceChange& change);
  // A different output size (framebuffers are remade on the next frame).
  bool resize(int width, int height, std::string* error);

  const model::Model& model() const { return *model_; }
  const core::RigProfile& profile() const { return profile_; }
  const PoseBinding& binding() const { return *binding_; }
  const OffscreenOptions& options() const { return options_; }
  Renderer& renderer() { return *renderer_; }
  std::string glVersion() const { return context_->version(); }
  const GlApi& glApi() const { return context_->gl(); }

 private:
  OffscreenRenderer(core::RigProfile profile) : profile_(std::move(profile)) {}
  bool makeOutput(std::string* error);
  void freeOutput();

  std::unique_ptr<model::Model> model_;
  core::RigProfile profile_;
  OffscreenOptions options_;
  std::unique_ptr<OsMesaContext> context_;
  std::unique_ptr<PoseBinding> binding_;
  std::unique_ptr<Renderer> renderer_;
  Camera camera_;
  core::RigPose rigPose_;
  ModelPose modelPose_, nextPose_;
  ColourDepthTarget output_;
};

}  // namespace facsrig::render
