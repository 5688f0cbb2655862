// GLSL 330 core sources: the surface shader (skin, eyes, cornea, mouth
// interior, hair, generic), the background and the FXAA post filter.
#pragma once

namespace facsrig::render::shaders {

extern const char* const kSurfaceVertex;
extern const char* const kSurfaceFragment;  // no #version line: compiled with a prefix (surface_programs.cpp)
extern const char* const kFullscreenVertex;
extern const char* const kBackgroundFragment;
extern const char* const kFxaaFragment;
extern const char* const kOverlayFragment;
extern const char* const kCopyFragment;

}  // namespace facsrig::render::shaders
