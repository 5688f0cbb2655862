#include "render/gl_program.hpp"

namespace facsrig::render {

namespace {

// Whether shader or program `id` compiled or linked (`status`); else its GL
// log after `what` in *error.
template <class GetIv, class GetLog>
bool passed(GetIv getiv, GetLog getLog, unsigned id, GLenum status, const std::string& what, std::string* error) {
  GLint ok = 0;
  getiv(id, status, &ok);
  if (ok) return true;
  char log[2048] = {};
  getLog(id, sizeof log, nullptr, log);
  *error = what + log;
  return false;
}

}  // namespace

unsigned compileProgram(const GlApi& gl, const char* vs, const char* fs, const std::string& name, std::string* error) {
  auto stage = [&](GLenum type, const char* src) -> unsigned {
    const unsigned s = gl.CreateShader(type);
    gl.ShaderSource(s, 1, &src, nullptr);
    gl.CompileShader(s);
    const std::string what = name + (type == GL_VERTEX_SHADER ? " vertex" : " fragment") + " shader: ";
    if (passed(gl.GetShaderiv, gl.GetShaderInfoLog, s, GL_COMPILE_STATUS, what, error)) return s;
    gl.DeleteShader(s);
    return 0;
  };
  const unsigned v = stage(GL_VERTEX_SHADER, vs);
  if (!v) return 0;
  const unsigned f = stage(GL_FRAGMENT_SHADER, fs);
  if (!f) {
    gl.DeleteShader(v);
    return 0;
  }
  const unsigned p = gl.CreateProgram();
  gl.AttachShader(p, v);
  gl.AttachShader(p, f);
  gl.LinkProgram(p);
  gl.DeleteShader(v);
  gl.DeleteShader(f);
  if (passed(gl.GetProgramiv, gl.GetProgramInfoLog, p, GL_LINK_STATUS, name + " program: ", error)) return p;
  gl.DeleteProgram(p);
  return 0;
}

}  // namespace facsrig::render
