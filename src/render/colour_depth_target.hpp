// A framebuffer with an RGBA8 colour and a 24-bit depth renderbuffer: what
// frames are drawn in (the offscreen output, the window's frame, the MSAA
// target) and what tests draw into.
#pragma once

#include "render/gl_api.hpp"

namespace facsrig::render {

struct ColourDepthTarget {
  unsigned fbo = 0, colour = 0, depth = 0;
  bool colourIsTexture = false;  // `colour` names a texture, not a renderbuffer
};

// Makes one of width x height (`samples` > 0: multisampled) and leaves it
// bound; false when it is not complete. The objects are made either way:
// freeColourDepthTarget deletes them. `sampled` (single-sampled only) makes
// the colour a texture with nearest filtering, for a frame that is drawn
// on into another framebuffer (the window's).
bool makeColourDepthTarget(const GlApi& gl, int width, int height, int samples, ColourDepthTarget& target,
                           bool sampled = false);

// An RGBA8 texture of width x height, one level, clamped at its edges,
// sampled with `filter`; left bound to GL_TEXTURE_2D of the active unit.
unsigned makeFrameTexture(const GlApi& gl, int width, int height, GLenum filter);

// Deletes what `target` names (nothing when empty) and empties it.
void freeColourDepthTarget(const GlApi& gl, ColourDepthTarget& target);

// A framebuffer with the RGBA8 colour renderbuffer alone (the backdrops),
// left bound; when it is not complete both are deleted and zeroed, so the
// next frame tries again, and the result is false.
bool makeColourTarget(const GlApi& gl, int width, int height, int samples, unsigned& fbo, unsigned& colour);

}  // namespace facsrig::render
