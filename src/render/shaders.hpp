// GLSL 330 core sources: the surface shader (skin, eyes, cornea, mouth
// interior, hair, generic), the background, the FXAA post filter, the
// overlay and the window's copy of its frame.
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
