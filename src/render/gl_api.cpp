#include "render/gl_api.hpp"

namespace facsrig::render {

bool GlApi::load(ProcLoader loader, void* user, std::string* error) {
#define FACSRIG_GL_LOAD(type, name)                                                   \
  name = reinterpret_cast<type>(loader("gl" #name, user));                            \
  if (!name) {                                                                        \
    if (error) *error = "OpenGL entry point gl" #name " is missing (need OpenGL 3.3)"; \
    return false;                                                                     \
  }
  FACSRIG_GL_FUNCTIONS(FACSRIG_GL_LOAD)
#undef FACSRIG_GL_LOAD
  return true;
}

}  // namespace facsrig::render
