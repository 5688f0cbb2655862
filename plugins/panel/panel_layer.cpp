#include "plugins/panel/panel_layer.hpp"

#include <SDL.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "render/gl_program.hpp"

namespace facsrig::plugins::panel {

namespace {

const char* const kVertex = R"(#version 330 core
void main() {
  // One triangle over the whole framebuffer; the scissor keeps it to the panel.
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

const char* const kFragment = R"(#version 330 core
uniform sampler2D uPanel;
out vec4 fragColor;
void main() { fragColor = texelFetch(uPanel, ivec2(gl_FragCoord.xy), 0); }
)";

void* sdlProc(const char* name, void*) { return SDL_GL_GetProcAddress(name); }

template <class T>
void append(std::vector<std::uint8_t>& out, const T& value) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
  out.insert(out.end(), p, p + sizeof(T));
}

template <class T>
void appendAll(std::vector<std::uint8_t>& out, const ImVector<T>& v) {
  append(out, v.Size);
  const auto* p = reinterpret_cast<const std::uint8_t*>(v.Data);
  out.insert(out.end(), p, p + std::size_t(v.Size) * sizeof(T));
}

}  // namespace

bool PanelLayer::open(std::string* error) {
  if (!gl_.load(&sdlProc, nullptr, error)) return false;
  program_ = render::compileProgram(gl_, kVertex, kFragment, "panel layer", error);
  if (!program_) return false;
  gl_.GenVertexArrays(1, &vao_);
  gl_.GenFramebuffers(1, &fbo_);
  gl_.GenTextures(1, &texture_);
  open_ = true;
  return true;
}

void PanelLayer::close() {
  if (!open_) return;
  gl_.DeleteTextures(1, &texture_);
  gl_.DeleteFramebuffers(1, &fbo_);
  gl_.DeleteVertexArrays(1, &vao_);
  gl_.DeleteProgram(program_);
  program_ = vao_ = fbo_ = texture_ = 0;
  width_ = height_ = 0;
  valid_ = open_ = false;
  drawn_.clear();
}

bool PanelLayer::resize(int width, int height) {
  gl_.BindTexture(GL_TEXTURE_2D, texture_);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  const bool ok = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  width_ = ok ? width : 0;
  height_ = ok ? height : 0;
  return ok;
}

void PanelLayer::draw(ImDrawData* data, std::uint64_t fontGeneration) {
  if (!data) return;
  const int fbWidth = int(data->DisplaySize.x * data->FramebufferScale.x);
  const int fbHeight = int(data->DisplaySize.y * data->FramebufferScale.y);
  if (!open_ || !reuse_) {  // drawn straight onto the frame
    ImGui_ImplOpenGL3_RenderDrawData(data);
    ++renders_;
    return;
  }
  if (fbWidth <= 0 || fbHeight <= 0) return;

  // This frame's draw data, byte for byte, and the pixels its vertices cover.
  next_.clear();
  append(next_, data->DisplayPos);
  append(next_, data->DisplaySize);
  append(next_, data->FramebufferScale);
  append(next_, fontGeneration);
  float lx = 1e30f, ly = 1e30f, hx = -1e30f, hy = -1e30f;
  for (int n = 0; n < data->CmdListsCount; ++n) {
    const ImDrawList* list = data->CmdLists[n];
    appendAll(next_, list->VtxBuffer);
    appendAll(next_, list->IdxBuffer);
    append(next_, list->CmdBuffer.Size);
    for (const ImDrawCmd& c : list->CmdBuffer) {
      append(next_, c.ClipRect);
      append(next_, c.TextureId);
      append(next_, c.VtxOffset);
      append(next_, c.IdxOffset);
      append(next_, c.ElemCount);
      append(next_, c.UserCallback);
      append(next_, c.UserCallbackData);
    }
    for (const ImDrawVert& v : list->VtxBuffer) {
      lx = std::min(lx, v.pos.x);
      ly = std::min(ly, v.pos.y);
      hx = std::max(hx, v.pos.x);
      hy = std::max(hy, v.pos.y);
    }
  }
  if (hx < lx) return;  // nothing to draw

  if (!valid_ || next_ != drawn_ || width_ != fbWidth || height_ != fbHeight) {
    GLint drawFbo = 0, readFbo = 0;
    gl_.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFbo);
    gl_.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFbo);
    GLint texture = 0;
    gl_.GetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
    valid_ = (width_ == fbWidth && height_ == fbHeight) || resize(fbWidth, fbHeight);
    if (valid_) {
      gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
      GLfloat clear[4] = {0, 0, 0, 0};
      gl_.GetFloatv(GL_COLOR_CLEAR_VALUE, clear);
      const bool scissor = gl_.IsEnabled(GL_SCISSOR_TEST);
      gl_.Disable(GL_SCISSOR_TEST);
      gl_.ClearColor(0, 0, 0, 0);
      gl_.Clear(GL_COLOR_BUFFER_BIT);
      gl_.ClearColor(clear[0], clear[1], clear[2], clear[3]);
      if (scissor) gl_.Enable(GL_SCISSOR_TEST);
      ImGui_ImplOpenGL3_RenderDrawData(data);  // restores the state it changes
      ++renders_;
      std::swap(drawn_, next_);
    }
    gl_.BindTexture(GL_TEXTURE_2D, GLuint(texture));
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(drawFbo));
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(readFbo));
    if (!valid_) {  // no texture here: draw straight onto the frame
      ImGui_ImplOpenGL3_RenderDrawData(data);
      ++renders_;
      return;
    }
    // Display points to framebuffer pixels, GL's rows bottom first, a pixel
    // of margin for the antialiased edges.
    const ImVec2 s = data->FramebufferScale, o = data->DisplayPos;
    x0_ = std::clamp(int(std::floor((lx - o.x) * s.x)) - 1, 0, fbWidth);
    x1_ = std::clamp(int(std::ceil((hx - o.x) * s.x)) + 1, 0, fbWidth);
    y0_ = std::clamp(fbHeight - int(std::ceil((hy - o.y) * s.y)) - 1, 0, fbHeight);
    y1_ = std::clamp(fbHeight - int(std::floor((ly - o.y) * s.y)) + 1, 0, fbHeight);
  }
  composite(fbWidth, fbHeight);
}

void PanelLayer::composite(int fbWidth, int fbHeight) {
  if (x1_ <= x0_ || y1_ <= y0_) return;
  // What this changes goes back as it was: the window draws the next frame
  // with its own state.
  GLint program = 0, vao = 0, active = 0, texture = 0, viewport[4] = {}, box[4] = {};
  GLint srcRgb = 0, dstRgb = 0, srcAlpha = 0, dstAlpha = 0;
  gl_.GetIntegerv(GL_CURRENT_PROGRAM, &program);
  gl_.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
  gl_.GetIntegerv(GL_ACTIVE_TEXTURE, &active);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.GetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
  gl_.GetIntegerv(GL_VIEWPORT, viewport);
  gl_.GetIntegerv(GL_SCISSOR_BOX, box);
  gl_.GetIntegerv(GL_BLEND_SRC_RGB, &srcRgb);
  gl_.GetIntegerv(GL_BLEND_DST_RGB, &dstRgb);
  gl_.GetIntegerv(GL_BLEND_SRC_ALPHA, &srcAlpha);
  gl_.GetIntegerv(GL_BLEND_DST_ALPHA, &dstAlpha);
  const bool blend = gl_.IsEnabled(GL_BLEND), scissor = gl_.IsEnabled(GL_SCISSOR_TEST);
  const bool depth = gl_.IsEnabled(GL_DEPTH_TEST), cull = gl_.IsEnabled(GL_CULL_FACE);

  gl_.UseProgram(program_);
  gl_.Uniform1i(gl_.GetUniformLocation(program_, "uPanel"), 0);
  gl_.BindVertexArray(vao_);
  gl_.BindTexture(GL_TEXTURE_2D, texture_);
  gl_.Viewport(0, 0, fbWidth, fbHeight);
  gl_.Enable(GL_SCISSOR_TEST);
  gl_.Scissor(x0_, y0_, x1_ - x0_, y1_ - y0_);
  gl_.Enable(GL_BLEND);
  gl_.BlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied over
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Disable(GL_CULL_FACE);
  gl_.DrawArrays(GL_TRIANGLES, 0, 3);

  gl_.UseProgram(GLuint(program));
  gl_.BindVertexArray(GLuint(vao));
  gl_.BindTexture(GL_TEXTURE_2D, GLuint(texture));
  gl_.ActiveTexture(GLenum(active));
  gl_.Viewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  gl_.Scissor(box[0], box[1], box[2], box[3]);
  gl_.BlendFuncSeparate(GLenum(srcRgb), GLenum(dstRgb), GLenum(srcAlpha), GLenum(dstAlpha));
  if (!scissor) gl_.Disable(GL_SCISSOR_TEST);
  if (!blend) gl_.Disable(GL_BLEND);
  if (depth) gl_.Enable(GL_DEPTH_TEST);
  if (cull) gl_.Enable(GL_CULL_FACE);
}

}  // namespace facsrig::plugins::panel
