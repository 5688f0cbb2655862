// Compiling and linking one GLSL program, with the GL log on failure.
#pragma once

#include <string>

#include "render/gl_api.hpp"

namespace facsrig::render {

// The linked program of vertex source `vs` and fragment source `fs`; 0 with
// "<name> vertex shader: <log>" (or fragment, or program) in *error.
unsigned compileProgram(const GlApi& gl, const char* vs, const char* fs, const std::string& name, std::string* error);

}  // namespace facsrig::render
