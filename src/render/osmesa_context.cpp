#include "render/osmesa_context.hpp"

#include "render/rasteriser_threads.hpp"

// osmesa.h pulls in GL/gl.h; only this file sees it, the rest of the
// renderer uses glcorearb.h typedefs and the loaded table.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdlib>

namespace facsrig::render {

namespace {

// libOSMesa (and the LLVM it pulls in, whose start-up is not free) is opened
// only when an offscreen context is made, so `facsrig` runs that never
// render headless do not pay for it.
struct OsMesaLibrary {
  decltype(&OSMesaCreateContextAttribs) createContextAttribs = nullptr;
  decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
  decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;
  decltype(&OSMesaDestroyContext) destroyContext = nullptr;
  std::string error;
};

const OsMesaLibrary& library() {
  static const OsMesaLibrary lib = [] {
    OsMesaLibrary l;
    void* h = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!h) h = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      const char* e = dlerror();
      l.error = std::string("OSMesa: cannot load libOSMesa (") + (e ? e : "?") + "); install libosmesa6";
      return l;
    }
    l.createContextAttribs = reinterpret_cast<decltype(l.createContextAttribs)>(dlsym(h, "OSMesaCreateContextAttribs"));
    l.makeCurrent = reinterpret_cast<decltype(l.makeCurrent)>(dlsym(h, "OSMesaMakeCurrent"));
    l.getProcAddress = reinterpret_cast<decltype(l.getProcAddress)>(dlsym(h, "OSMesaGetProcAddress"));
    l.destroyContext = reinterpret_cast<decltype(l.destroyContext)>(dlsym(h, "OSMesaDestroyContext"));
    if (!l.createContextAttribs || !l.makeCurrent || !l.getProcAddress || !l.destroyContext)
      l.error = "OSMesa: libOSMesa lacks OSMesaCreateContextAttribs (need Mesa 11.2 or later)";
    return l;  // the library stays loaded for the process's life
  }();
  return lib;
}

void* osmesaProc(const char* name, void*) { return reinterpret_cast<void*>(library().getProcAddress(name)); }

thread_local const void* currentContext = nullptr;  // the context this thread last made current

}  // namespace

std::unique_ptr<OsMesaContext> OsMesaContext::create(std::string* error) {
  chooseRasteriserThreads();  // a no-op after main's; tests and tools skip main
  const OsMesaLibrary& lib = library();
  if (!lib.error.empty()) {
    if (error) *error = lib.error;
    return nullptr;
  }
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext ctx = lib.createContextAttribs(attribs, nullptr);
  if (!ctx) {
    if (error) *error = "OSMesa: cannot create an OpenGL 3.3 core context";
    return nullptr;
  }
  std::unique_ptr<OsMesaContext> c(new OsMesaContext());
  c->context_ = ctx;
  if (!c->makeCurrent()) {
    if (error) *error = "OSMesa: cannot make the context current";
    return nullptr;
  }
  if (!c->gl_.load(&osmesaProc, nullptr, error)) return nullptr;
  return c;
}

bool OsMesaContext::makeCurrent() {
  if (currentContext == context_) return true;
  if (!library().makeCurrent(static_cast<OSMesaContext>(context_), buffer_, GL_UNSIGNED_BYTE, 4, 4)) return false;
  currentContext = context_;
  return true;
}

OsMesaContext::~OsMesaContext() {
  if (currentContext == context_) currentContext = nullptr;
  if (context_) library().destroyContext(static_cast<OSMesaContext>(context_));
}

std::string OsMesaContext::version() const {
  const auto* v = gl_.GetString(GL_VERSION);
  const auto* r = gl_.GetString(GL_RENDERER);
  return std::string(v ? reinterpret_cast<const char*>(v) : "?") + ", " + (r ? reinterpret_cast<const char*>(r) : "?");
}

}  // namespace facsrig::render
