// The OpenGL 3.3 core entry points facsrig uses, loaded at run time through
// the context provider (OSMesaGetProcAddress or SDL_GL_GetProcAddress), so
// one renderer code path serves the window and offscreen rendering with no
// loader library. Only <GL/glcorearb.h> typedefs are used; no prototypes.
#pragma once

#include <GL/glcorearb.h>

#include <string>

namespace facsrig::render {

#define FACSRIG_GL_FUNCTIONS(X)                                             \
  X(PFNGLGETERRORPROC, GetError)                                            \
  X(PFNGLGETSTRINGPROC, GetString)                                          \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                      \
  X(PFNGLCLEARPROC, Clear)                                                  \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                        \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                                        \
  X(PFNGLVIEWPORTPROC, Viewport)                                            \
  X(PFNGLSCISSORPROC, Scissor)                                              \
  X(PFNGLENABLEPROC, Enable)                                                \
  X(PFNGLDISABLEPROC, Disable)                                              \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                          \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                          \
  X(PFNGLCOLORMASKPROC, ColorMask)                                          \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                          \
  X(PFNGLCULLFACEPROC, CullFace)                                            \
  X(PFNGLFRONTFACEPROC, FrontFace)                                          \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                      \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                        \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                                        \
  X(PFNGLDRAWBUFFERPROC, DrawBuffer)                                        \
  X(PFNGLFINISHPROC, Finish)                                                \
  X(PFNGLFLUSHPROC, Flush)                                                  \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                        \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                  \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                        \
  X(PFNGLBUFFERDATAPROC, BufferData)                                        \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                                  \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                              \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                        \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                              \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)              \
  X(PFNGLDISABLEVERTEXATTRIBARRAYPROC, DisableVertexAttribArray)            \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                      \
  X(PFNGLVERTEXATTRIB4FPROC, VertexAttrib4f)                                \
  X(PFNGLCREATESHADERPROC, CreateShader)                                    \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                    \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                  \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                      \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                            \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                    \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                  \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                    \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                        \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                      \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                    \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                          \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                        \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                  \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                        \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                          \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                          \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                          \
  X(PFNGLUNIFORM2IPROC, Uniform2i)                                          \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                          \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                          \
  X(PFNGLUNIFORM1FVPROC, Uniform1fv)                                        \
  X(PFNGLUNIFORM1IVPROC, Uniform1iv)                                        \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                        \
  X(PFNGLUNIFORM4FVPROC, Uniform4fv)                                        \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)                            \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                            \
  X(PFNGLGENTEXTURESPROC, GenTextures)                                      \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                                      \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                  \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                        \
  X(PFNGLTEXSUBIMAGE2DPROC, TexSubImage2D)                                  \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                  \
  X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap)                                \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                              \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                        \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                              \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)                    \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)              \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                              \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                            \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                      \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                            \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                      \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                                    \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)

struct GlApi {
#define FACSRIG_GL_MEMBER(type, name) type name = nullptr;
  FACSRIG_GL_FUNCTIONS(FACSRIG_GL_MEMBER)
#undef FACSRIG_GL_MEMBER

  using ProcLoader = void* (*)(const char* name, void* user);
  // Fills every entry; false with the missing function's name in *error.
  bool load(ProcLoader loader, void* user, std::string* error);
};

}  // namespace facsrig::render
