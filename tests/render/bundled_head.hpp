// The repository's assets for render tests: where they are (FACSRIG_ASSETS
// overrides, as for the installed rig) and the bundled head, loaded once;
// and a frame drawn through Renderer::draw, the live window's path.
#pragma once

#include <memory>
#include <string>

#include "model/model.hpp"
#include "render/offscreen_renderer.hpp"

namespace facsrig::test {

std::string assetsDir();
// The bundled head (assets/face/face.glb), loaded on first use; null when
// the file is absent (the caller skips). Throws when it does not load.
const model::Model* bundledHead();
std::string bundledHeadPath();

// An offscreen renderer of `m` with the permissive profile (missing targets
// allowed); throws when it cannot be made.
std::unique_ptr<render::OffscreenRenderer> offscreenRenderer(const model::Model& m, int width, int height,
                                                             render::CameraView view, render::Antialiasing aa);

// `head` at rest with its first mesh's targets at spread weights, (t *
// stride) % 10 tenths for target t: a pose that moves every part, the same each run.
render::ModelPose posedHead(const model::Model& head, int stride);

// The renderer's current pose drawn by Renderer::draw (as the window draws,
// FXAA by the GL pass) with `camera` into a width x height framebuffer of
// its own, read back top row first. The renderer's context must be current
// (it is after a renderPose).
image::Image drawnByRenderer(render::OffscreenRenderer& r, const render::Camera& camera, int width, int height,
                             render::Antialiasing aa);

}  // namespace facsrig::test
