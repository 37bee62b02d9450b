#include "gl_objects.hpp"

#include "versor/base/errors.hpp"

namespace versor::render {

namespace {
// The GL's log of a shader or program object that failed `status`, or
// nothing when it passed.
template <class GetParameter, class GetLog>
void requireStatus(GLuint object, GLenum status, GetParameter getParameter, GetLog getLog, const char* what) {
    GLint ok = 0;
    getParameter(object, status, &ok);
    if (ok) return;
    char log[2048] = {};
    getLog(object, GLsizei(sizeof log), nullptr, log);
    throw base::SystemFailure(std::string("the GL could not ") + what + ": " + log);
}

GlShader compile(const GlFunctions& gl, GLenum stage, const char* source) {
    GlShader shader(gl, stage);
    if (!shader) throw base::SystemFailure("the GL could not create a shader object");
    gl.ShaderSource(shader.id(), 1, &source, nullptr);
    gl.CompileShader(shader.id());
    requireStatus(shader.id(), GL_COMPILE_STATUS, gl.GetShaderiv, gl.GetShaderInfoLog, "compile versor's shader");
    return shader;
}

GlRenderbuffer makeRenderbuffer(const GlFunctions& gl, GLenum format, int width, int height, int samples) {
    GlRenderbuffer rb(gl);
    gl.BindRenderbuffer(GL_RENDERBUFFER, rb.id());
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples > 1 ? samples : 0, format, width, height);
    return rb;
}
}  // namespace

GlProgram linkProgram(const GlFunctions& gl, const char* vertexSource, const char* fragmentSource) {
    const GlShader vs = compile(gl, GL_VERTEX_SHADER, vertexSource);
    const GlShader fs = compile(gl, GL_FRAGMENT_SHADER, fragmentSource);
    GlProgram program(gl);
    if (!program) throw base::SystemFailure("the GL could not create a program object");
    gl.AttachShader(program.id(), vs.id());
    gl.AttachShader(program.id(), fs.id());
    gl.LinkProgram(program.id());
    // The shaders go when this returns; the program keeps what it linked.
    requireStatus(program.id(), GL_LINK_STATUS, gl.GetProgramiv, gl.GetProgramInfoLog, "link versor's shaders");
    return program;
}

// GL 3.3-style bind-to-edit calls throughout, the subset every backend has
// (no 4.5 direct state access needed).
RenderTarget makeRenderTarget(const GlFunctions& gl, int width, int height, int samples, bool withDepth) {
    RenderTarget t;
    t.fbo = GlFramebuffer(gl);
    gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo.id());
    if (samples > 1) {
        t.colorTexture = GlTexture(gl);
        gl.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, t.colorTexture.id());
        gl.TexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_RGBA8, width, height, GL_TRUE);
        gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, t.colorTexture.id(), 0);
    } else {
        t.color = makeRenderbuffer(gl, GL_RGBA8, width, height, 1);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.color.id());
    }
    if (withDepth) {
        t.depth = makeRenderbuffer(gl, GL_DEPTH_COMPONENT24, width, height, samples);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth.id());
    }
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw base::SystemFailure("the GL could not make a " + std::to_string(width) + "x" + std::to_string(height) +
                          " framebuffer with " + std::to_string(samples) + " samples (status " + std::to_string(status) + ")");
    return t;
}

}  // namespace versor::render
