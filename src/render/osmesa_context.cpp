#include "osmesa_context.hpp"

// osmesa.h pulls in GL/gl.h; only this file sees it, the rest of the
// renderer uses glcorearb.h typedefs and the loaded table.
#include <GL/osmesa.h>

#include <cstdlib>

namespace facsrig::render {

namespace {
void* osmesaProc(const char* name, void*) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }
}  // namespace

std::unique_ptr<OsMesaContext> OsMesaContext::create(std::string* error) {
  // Two rasteriser threads are ~1.6x faster than one on two cores; a user's setting wins.
  setenv("LP_NUM_THREADS", "2", 0);
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx) {
    if (error) *error = "OSMesa: cannot create an OpenGL 3.3 core context";
    return nullptr;
  }
  std::unique_ptr<OsMesaContext> c(new OsMesaContext());
  c->context_ = ctx;
  if (!OSMesaMakeCurrent(ctx, c->buffer_, GL_UNSIGNED_BYTE, 4, 4)) {
    if (error) *error = "OSMesa: cannot make the context current";
    return nullptr;
  }
  if (!c->gl_.load(&osmesaProc, nullptr, error)) return nullptr;
  return c;
}

OsMesaContext::~OsMesaContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

std::string OsMesaContext::version() const {
  const auto* v = gl_.GetString(GL_VERSION);
  const auto* r = gl_.GetString(GL_RENDERER);
  return std::string(v ? reinterpret_cast<const char*>(v) : "?") + ", " + (r ? reinterpret_cast<const char*>(r) : "?");
}

}  // namespace facsrig::render
