#pragma once
// The OpenGL entry points versor's drawing code uses, as one table of
// function pointers filled through the context's GetProcAddress
// (OSMesaGetProcAddress, eglGetProcAddress). Nothing in versor links a gl*
// symbol: which library answers a call is decided by the backend that made
// the context, so OSMesa, Mesa's EGL and a vendor's EGL all work from the
// same binary, and a system without libOSMesa still builds.
//
// The list is only what versor calls. Adding a call means adding its line
// here; a function the GL does not offer fails context creation by name.
#include <GL/glcorearb.h>  // types and PFNGL...PROC typedefs; no prototypes

namespace versor::render {

// X(pointer type, name without the "gl" prefix)
#define VERSOR_GL_FUNCTIONS(X)                                           \
    X(PFNGLGETERRORPROC, GetError)                                       \
    X(PFNGLGETGRAPHICSRESETSTATUSPROC, GetGraphicsResetStatus)           \
    X(PFNGLGETSTRINGPROC, GetString)                                     \
    X(PFNGLGETINTEGERVPROC, GetIntegerv)                                 \
    X(PFNGLCREATESHADERPROC, CreateShader)                               \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                               \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                             \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                                 \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                       \
    X(PFNGLDELETESHADERPROC, DeleteShader)                               \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                             \
    X(PFNGLATTACHSHADERPROC, AttachShader)                               \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                                 \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                               \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                     \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                             \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                                   \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                   \
    X(PFNGLUNIFORM1IPROC, Uniform1i)                                     \
    X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                   \
    X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)                       \
    X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                       \
    X(PFNGLGENBUFFERSPROC, GenBuffers)                                   \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                             \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                   \
    X(PFNGLBUFFERDATAPROC, BufferData)                                   \
    X(PFNGLMAPBUFFERRANGEPROC, MapBufferRange)                           \
    X(PFNGLUNMAPBUFFERPROC, UnmapBuffer)                                 \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                         \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                   \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                         \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)         \
    X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                 \
    X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                         \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                   \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                         \
    X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)               \
    X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)         \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)           \
    X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                       \
    X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                 \
    X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                       \
    X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
    X(PFNGLGENTEXTURESPROC, GenTextures)                                 \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures)                           \
    X(PFNGLBINDTEXTUREPROC, BindTexture)                                 \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                             \
    X(PFNGLTEXIMAGE2DMULTISAMPLEPROC, TexImage2DMultisample)             \
    X(PFNGLVIEWPORTPROC, Viewport)                                       \
    X(PFNGLENABLEPROC, Enable)                                           \
    X(PFNGLDISABLEPROC, Disable)                                         \
    X(PFNGLDEPTHFUNCPROC, DepthFunc)                                     \
    X(PFNGLFRONTFACEPROC, FrontFace)                                     \
    X(PFNGLPIXELSTOREIPROC, PixelStorei)                                 \
    X(PFNGLCLEARCOLORPROC, ClearColor)                                   \
    X(PFNGLCLEARPROC, Clear)                                             \
    X(PFNGLDRAWELEMENTSPROC, DrawElements)                               \
    X(PFNGLDRAWARRAYSPROC, DrawArrays)                                   \
    X(PFNGLREADPIXELSPROC, ReadPixels)                                   \
    X(PFNGLFLUSHPROC, Flush)                                             \
    X(PFNGLFENCESYNCPROC, FenceSync)                                     \
    X(PFNGLCLIENTWAITSYNCPROC, ClientWaitSync)                           \
    X(PFNGLDELETESYNCPROC, DeleteSync)                                   \
    X(PFNGLVERTEXATTRIBIPOINTERPROC, VertexAttribIPointer)               \
    X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                             \
    X(PFNGLBINDBUFFERBASEPROC, BindBufferBase)                           \
    X(PFNGLGETUNIFORMBLOCKINDEXPROC, GetUniformBlockIndex)               \
    X(PFNGLUNIFORMBLOCKBINDINGPROC, UniformBlockBinding)                 \
    X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                   \
    X(PFNGLTEXPARAMETERIPROC, TexParameteri)                             \
    X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap)                           \
    X(PFNGLBLENDFUNCPROC, BlendFunc)                                     \
    X(PFNGLDEPTHMASKPROC, DepthMask)                                     \
    X(PFNGLUNIFORM1FPROC, Uniform1f)

/// One context's GL: call `gl.Clear(...)` where GL code says `glClear(...)`.
struct GlFunctions {
#define VERSOR_GL_MEMBER(type, name) type name = nullptr;
    VERSOR_GL_FUNCTIONS(VERSOR_GL_MEMBER)
#undef VERSOR_GL_MEMBER

    /// Throws SystemFailure naming `what` if the GL has recorded an error.
    void check(const char* what) const;
};

/// A GetProcAddress: OSMesaGetProcAddress and eglGetProcAddress both have
/// this shape.
using GlProc = void (*)();
using GlProcLoader = GlProc (*)(const char* name);

/// Every entry of the table through `load`. Throws SystemFailure naming each
/// function `load` does not give and `backend` ("OSMesa", "EGL").
GlFunctions loadGlFunctions(GlProcLoader load, const char* backend);

}  // namespace versor::render
