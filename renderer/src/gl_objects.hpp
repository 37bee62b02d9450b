#pragma once
// GL objects in owning handles: each deletes its object when it goes, so a
// failure halfway through setting up a renderer frees what was already made
// (the context must still be current then; every owner of these handles is
// destroyed before its context). Also the few builders versor needs: linked
// programs and render targets.
#include <string>
#include <utility>

#include "gl.hpp"

namespace versor::render {

/// Move-only owner of one GL object name. `Kind` says how such objects are
/// made and deleted.
template <class Kind>
class GlObject {
public:
    GlObject() = default;
    template <class... Args>
    explicit GlObject(const GlFunctions& gl, Args... args) : gl_(&gl), id_(Kind::create(gl, args...)) {}
    ~GlObject() { reset(); }
    GlObject(GlObject&& other) noexcept : gl_(other.gl_), id_(std::exchange(other.id_, 0)) {}
    GlObject& operator=(GlObject&& other) noexcept {
        if (this != &other) {
            reset();
            gl_ = other.gl_;
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }
    GlObject(const GlObject&) = delete;
    GlObject& operator=(const GlObject&) = delete;

    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset() {
        if (id_) Kind::destroy(*gl_, std::exchange(id_, 0));
    }

private:
    const GlFunctions* gl_ = nullptr;
    GLuint id_ = 0;
};

namespace gl_kind {
// The Gen*/Delete* families: names made and deleted n at a time.
#define VERSOR_GL_GENERATED_KIND(kind, gen, del)                                         \
    struct kind {                                                                        \
        static GLuint create(const GlFunctions& gl) {                                    \
            GLuint id = 0;                                                               \
            gl.gen(1, &id);                                                              \
            return id;                                                                   \
        }                                                                                \
        static void destroy(const GlFunctions& gl, GLuint id) { gl.del(1, &id); }        \
    };
VERSOR_GL_GENERATED_KIND(Buffer, GenBuffers, DeleteBuffers)
VERSOR_GL_GENERATED_KIND(VertexArray, GenVertexArrays, DeleteVertexArrays)
VERSOR_GL_GENERATED_KIND(Framebuffer, GenFramebuffers, DeleteFramebuffers)
VERSOR_GL_GENERATED_KIND(Renderbuffer, GenRenderbuffers, DeleteRenderbuffers)
VERSOR_GL_GENERATED_KIND(Texture, GenTextures, DeleteTextures)
#undef VERSOR_GL_GENERATED_KIND

struct Shader {
    static GLuint create(const GlFunctions& gl, GLenum stage) { return gl.CreateShader(stage); }
    static void destroy(const GlFunctions& gl, GLuint id) { gl.DeleteShader(id); }
};
struct Program {
    static GLuint create(const GlFunctions& gl) { return gl.CreateProgram(); }
    static void destroy(const GlFunctions& gl, GLuint id) { gl.DeleteProgram(id); }
};
}  // namespace gl_kind

using GlBuffer = GlObject<gl_kind::Buffer>;
using GlVertexArray = GlObject<gl_kind::VertexArray>;
using GlFramebuffer = GlObject<gl_kind::Framebuffer>;
using GlRenderbuffer = GlObject<gl_kind::Renderbuffer>;
using GlTexture = GlObject<gl_kind::Texture>;
using GlShader = GlObject<gl_kind::Shader>;
using GlProgram = GlObject<gl_kind::Program>;

/// Owner of a fence (a GLsync is a pointer, not a name).
class GlFence {
public:
    GlFence() = default;
    GlFence(const GlFunctions& gl, GLsync sync) : gl_(&gl), sync_(sync) {}
    ~GlFence() { reset(); }
    GlFence(GlFence&& other) noexcept : gl_(other.gl_), sync_(std::exchange(other.sync_, nullptr)) {}
    GlFence& operator=(GlFence&& other) noexcept {
        if (this != &other) {
            reset();
            gl_ = other.gl_;
            sync_ = std::exchange(other.sync_, nullptr);
        }
        return *this;
    }
    GlFence(const GlFence&) = delete;
    GlFence& operator=(const GlFence&) = delete;

    GLsync get() const { return sync_; }
    void reset() {
        if (sync_) gl_->DeleteSync(std::exchange(sync_, nullptr));
    }

private:
    const GlFunctions* gl_ = nullptr;
    GLsync sync_ = nullptr;
};

/// A program from versor's vertex and fragment shader sources. Throws
/// SystemFailure with the GL's log when one does not compile or link.
GlProgram linkProgram(const GlFunctions& gl, const char* vertexSource, const char* fragmentSource);

/// A framebuffer to draw into and its attachments. The colour of a
/// multisampled one is a texture, so the resolve pass can read its samples;
/// a single-sampled one's is a renderbuffer.
struct RenderTarget {
    GlFramebuffer fbo;
    GlRenderbuffer color;
    GlTexture colorTexture;
    GlRenderbuffer depth;
};

/// Throws SystemFailure when the GL cannot make the framebuffer complete.
RenderTarget makeRenderTarget(const GlFunctions& gl, int width, int height, int samples, bool withDepth);

}  // namespace versor::render
