#include "render/colour_depth_target.hpp"

namespace facsrig::render {

namespace {

void storage(const GlApi& gl, int samples, GLenum format, int width, int height) {
  if (samples > 0) gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  else gl.RenderbufferStorage(GL_RENDERBUFFER, format, width, height);
}

}  // namespace

unsigned makeFrameTexture(const GlApi& gl, int width, int height, GLenum filter) {
  unsigned texture = 0;
  gl.GenTextures(1, &texture);
  gl.BindTexture(GL_TEXTURE_2D, texture);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(filter));
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(filter));
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return texture;
}

bool makeColourDepthTarget(const GlApi& gl, int width, int height, int samples, ColourDepthTarget& t, bool sampled) {
  t.colourIsTexture = sampled && samples == 0;
  if (t.colourIsTexture) {
    t.colour = makeFrameTexture(gl, width, height, GL_NEAREST);
  } else {
    gl.GenRenderbuffers(1, &t.colour);
    gl.BindRenderbuffer(GL_RENDERBUFFER, t.colour);
    storage(gl, samples, GL_RGBA8, width, height);
  }
  gl.GenRenderbuffers(1, &t.depth);
  gl.BindRenderbuffer(GL_RENDERBUFFER, t.depth);
  storage(gl, samples, GL_DEPTH_COMPONENT24, width, height);
  gl.GenFramebuffers(1, &t.fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  if (t.colourIsTexture) gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.colour, 0);
  else gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.colour);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth);
  return gl.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

bool makeColourTarget(const GlApi& gl, int width, int height, int samples, unsigned& fbo, unsigned& colour) {
  gl.GenRenderbuffers(1, &colour);
  gl.BindRenderbuffer(GL_RENDERBUFFER, colour);
  storage(gl, samples, GL_RGBA8, width, height);
  gl.GenFramebuffers(1, &fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE) return true;
  gl.DeleteFramebuffers(1, &fbo);
  gl.DeleteRenderbuffers(1, &colour);
  fbo = colour = 0;
  return false;
}

void freeColourDepthTarget(const GlApi& gl, ColourDepthTarget& t) {
  if (t.fbo) gl.DeleteFramebuffers(1, &t.fbo);
  if (t.colour && t.colourIsTexture) gl.DeleteTextures(1, &t.colour);
  else if (t.colour) gl.DeleteRenderbuffers(1, &t.colour);
  if (t.depth) gl.DeleteRenderbuffers(1, &t.depth);
  t = {};
}

}  // namespace facsrig::render
