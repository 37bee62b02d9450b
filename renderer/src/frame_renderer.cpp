#include "versor/render/frame_renderer.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <cmath>
#include <map>
#include <string>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl.hpp"
#include "versor/scene/loader.hpp"
#include "shaders.hpp"
#include "versor/render/render_error.hpp"

namespace versor::render {

void gl::check(const char* what) {
    const GLenum error = glGetError();
    if (error != GL_NO_ERROR) throw RenderError(std::string("OpenGL error ") + std::to_string(error) + " in " + what);
}

namespace {

// Throws with the GL's log when a shader or program object failed its step.
template <class GetParameter, class GetLog, class Delete>
void requireStatus(GLuint object, GLenum status, GetParameter getParameter, GetLog getLog, Delete destroy,
                   const char* what) {
    GLint ok = 0;
    getParameter(object, status, &ok);
    if (ok) return;
    char log[2048] = {};
    getLog(object, GLsizei(sizeof log), nullptr, log);
    destroy(object);
    throw RenderError(std::string("the GL could not ") + what + ": " + log);
}

GLuint compile(GLenum stage, const char* source) {
    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    requireStatus(shader, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, glDeleteShader,
                  "compile versor's shader");
    return shader;
}

GLuint link(const char* vertexSource, const char* fragmentSource) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertexSource), fs = compile(GL_FRAGMENT_SHADER, fragmentSource);
    const GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    requireStatus(program, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, glDeleteProgram,
                  "link versor's shaders");
    return program;
}

struct GpuMesh {
    GLuint vao = 0, vbo = 0, ibo = 0;
    GLsizei indexCount = 0;
};

// GL 3.3-style bind-to-edit calls throughout: libOSMesa exports the entry
// points up to GL 3.x statically, but not the 4.5 direct-state-access ones.
GpuMesh upload(const scene::Mesh& mesh) {
    GpuMesh g;
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    glGenBuffers(1, &g.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(scene::Vertex)), mesh.vertices.data(),
                 GL_STATIC_DRAW);
    glGenBuffers(1, &g.ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(),
                 GL_STATIC_DRAW);
    const std::size_t offsets[3] = {offsetof(scene::Vertex, position), offsetof(scene::Vertex, normal),
                                    offsetof(scene::Vertex, color)};
    for (GLuint a = 0; a < 3; ++a) {
        glEnableVertexAttribArray(a);
        glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, sizeof(scene::Vertex), reinterpret_cast<const void*>(offsets[a]));
    }
    glBindVertexArray(0);
    g.indexCount = GLsizei(mesh.indices.size());
    return g;
}

struct Framebuffer {
    GLuint fbo = 0, color = 0, colorTexture = 0, depth = 0;
};

GLuint makeRenderbuffer(GLenum format, int width, int height, int samples) {
    GLuint rb = 0;
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples > 1 ? samples : 0, format, width, height);
    return rb;
}

// The colour of a multisampled framebuffer is a texture, so the resolve pass
// can read its samples; a single-sampled one is a renderbuffer.
Framebuffer makeFramebuffer(int width, int height, int samples, bool withDepth) {
    Framebuffer f;
    glGenFramebuffers(1, &f.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, f.fbo);
    if (samples > 1) {
        glGenTextures(1, &f.colorTexture);
        glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, f.colorTexture);
        glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_RGBA8, width, height, GL_TRUE);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, f.colorTexture, 0);
    } else {
        f.color = makeRenderbuffer(GL_RGBA8, width, height, 1);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, f.color);
    }
    if (withDepth) {
        f.depth = makeRenderbuffer(GL_DEPTH_COMPONENT24, width, height, samples);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, f.depth);
    }
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw RenderError("the GL could not make a " + std::to_string(width) + "x" + std::to_string(height) + " framebuffer with " +
                          std::to_string(samples) + " samples (status " + std::to_string(status) + ")");
    return f;
}

// The sRGB transfer function, inverted: colours in scene files are sRGB.
glm::vec3 toLinear(const glm::dvec3& c) {
    glm::vec3 out;
    for (int i = 0; i < 3; ++i)
        out[i] = float(c[i] <= 0.04045 ? c[i] / 12.92 : std::pow((c[i] + 0.055) / 1.055, 2.4));
    return out;
}

void destroy(Framebuffer& f) {
    glDeleteFramebuffers(1, &f.fbo);
    if (f.color) glDeleteRenderbuffers(1, &f.color);
    if (f.colorTexture) glDeleteTextures(1, &f.colorTexture);
    if (f.depth) glDeleteRenderbuffers(1, &f.depth);
}
}  // namespace

struct FrameRenderer::Impl {
    const scene::Scene& scene;
    FrameSize size;
    GLuint program = 0;
    GLuint resolveProgram = 0, emptyVao = 0;  // the multisample resolve pass
    std::map<const scene::Mesh*, GpuMesh> meshes;
    Framebuffer draw, resolve;  // resolve is unused (fbo 0) without multisampling
    View view;
    Lighting lighting;
    std::vector<glm::vec3> albedo;  ///< each object's colour in linear light
    // Frames on their way out: a ring of pixel buffers, each with its fence.
    GLuint pixelBuffers[FrameRenderer::kFramesInFlight] = {};
    GLsync fences[FrameRenderer::kFramesInFlight] = {};
    int oldest = 0, waiting = 0;
    bool transparent = false;
    struct Uniforms {
        GLint model, viewProjection, normalMatrix, albedo, useVertexColor, flat, orthographic, eye, forward, towardLight,
            radiance, ambient;
    } u{};

    Impl(const scene::Scene& s, const FrameSize& fs, const GlContextInfo& gl) : scene(s), size(fs) {
        if (size.samples > gl.maxSamples)
            throw UnsupportedRequest(std::to_string(size.samples) + " samples asked for, but this OpenGL (" + gl.renderer +
                                     ") offers at most " + std::to_string(gl.maxSamples) + " per pixel");
        if (size.width > gl.maxRenderbufferSize || size.height > gl.maxRenderbufferSize)
            throw UnsupportedRequest("a " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                                     " frame is larger than this OpenGL's largest buffer (" +
                                     std::to_string(gl.maxRenderbufferSize) + " pixels a side)");
        transparent = s.output.transparent();
        glGenBuffers(FrameRenderer::kFramesInFlight, pixelBuffers);
        for (GLuint buffer : pixelBuffers) {
            glBindBuffer(GL_PIXEL_PACK_BUFFER, buffer);
            glBufferData(GL_PIXEL_PACK_BUFFER, GLsizeiptr(std::size_t(size.width) * std::size_t(size.height) * 4), nullptr,
                         GL_STREAM_READ);
        }
        glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
        const double aspect = double(size.width) / double(size.height);
        view = makeView(s, animationBounds(s), aspect);
        lighting = makeLighting(s, view);
        // The loader refuses scenes with more lights than this; the shader
        // has a uniform slot for each.
        if (lighting.directional.size() > scene::Limits::maxLights)
            throw std::logic_error("FrameRenderer: more directional lights than scene::Limits::maxLights");
        program = link(shaders::kVertex, shaders::fragment(int(lighting.directional.size())).c_str());
        const auto loc = [&](const char* name) { return glGetUniformLocation(program, name); };
        u = {loc("uModel"), loc("uViewProjection"), loc("uNormalMatrix"), loc("uAlbedo"), loc("uUseVertexColor"),
             loc("uFlat"), loc("uOrthographic"), loc("uEye"), loc("uForward"), loc("uTowardLight"), loc("uRadiance"),
             loc("uAmbient")};
        for (const scene::Object& o : s.objects) albedo.push_back(toLinear(o.color));
        for (const scene::Object& o : s.objects)
            if (o.mesh && !meshes.count(o.mesh.get())) meshes.emplace(o.mesh.get(), upload(*o.mesh));
        draw = makeFramebuffer(size.width, size.height, size.samples, true);
        if (size.samples > 1) {
            resolve = makeFramebuffer(size.width, size.height, 1, false);
            resolveProgram = link(shaders::kResolveVertex, shaders::resolveFragment(size.samples).c_str());
            glUseProgram(resolveProgram);
            glUniform1i(glGetUniformLocation(resolveProgram, "uFrame"), 0);
            glGenVertexArrays(1, &emptyVao);  // core profile draws need a bound VAO, even an empty one
        }

        // Everything that does not change between frames is set once.
        glUseProgram(program);
        const glm::mat4 viewProjection(view.projection * view.view);
        glUniformMatrix4fv(u.viewProjection, 1, GL_FALSE, glm::value_ptr(viewProjection));
        glUniform1i(u.orthographic, view.orthographic ? 1 : 0);
        glUniform3fv(u.eye, 1, glm::value_ptr(glm::vec3(view.eye)));
        glUniform3fv(u.forward, 1, glm::value_ptr(glm::vec3(view.forward)));
        for (std::size_t i = 0; i < lighting.directional.size(); ++i) {
            glUniform3fv(u.towardLight + GLint(i), 1, glm::value_ptr(glm::vec3(lighting.directional[i].towardLight)));
            glUniform3fv(u.radiance + GLint(i), 1, glm::value_ptr(glm::vec3(lighting.directional[i].radiance)));
        }
        glUniform3fv(u.ambient, 1, glm::value_ptr(glm::vec3(lighting.ambient)));
        glViewport(0, 0, size.width, size.height);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        gl::check("setting up the renderer");
    }

    ~Impl() {
        for (auto& [mesh, g] : meshes) {
            glDeleteVertexArrays(1, &g.vao);
            glDeleteBuffers(1, &g.vbo);
            glDeleteBuffers(1, &g.ibo);
        }
        for (GLsync fence : fences)
            if (fence) glDeleteSync(fence);
        glDeleteBuffers(FrameRenderer::kFramesInFlight, pixelBuffers);
        destroy(draw);
        if (resolve.fbo) {
            destroy(resolve);
            glDeleteProgram(resolveProgram);
            glDeleteVertexArrays(1, &emptyVao);
        }
        glDeleteProgram(program);
    }

    void drawFrame(const std::vector<scene::ObjectState>& states) {
        glBindFramebuffer(GL_FRAMEBUFFER, draw.fbo);
        const auto& bg = scene.output.background;
        // Premultiplied: edge samples then average correctly against a
        // transparent background; read() divides alpha back out.
        glClearColor(float(bg[0] * bg[3]), float(bg[1] * bg[3]), float(bg[2] * bg[3]), float(bg[3]));
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glUseProgram(program);
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            const scene::Object& object = scene.objects[i];
            if (!object.mesh) continue;
            const glm::dmat4& world = states[i].world;
            const glm::mat4 model(world);
            const glm::mat3 normalMatrix(glm::inverseTranspose(glm::dmat3(world)));
            // A mirroring transform reverses the winding; keep "front" the outside.
            const bool mirrored = glm::determinant(glm::dmat3(world)) < 0;
            glFrontFace(mirrored ? GL_CW : GL_CCW);
            if (object.mesh->closed) glEnable(GL_CULL_FACE);
            else glDisable(GL_CULL_FACE);
            glUniformMatrix4fv(u.model, 1, GL_FALSE, glm::value_ptr(model));
            glUniformMatrix3fv(u.normalMatrix, 1, GL_FALSE, glm::value_ptr(normalMatrix));
            glUniform3fv(u.albedo, 1, glm::value_ptr(albedo[i]));
            glUniform1i(u.useVertexColor, object.mesh->hasVertexColors ? 1 : 0);
            glUniform1i(u.flat, object.shading == scene::Shading::Flat ? 1 : 0);
            const GpuMesh& g = meshes.at(object.mesh.get());
            glBindVertexArray(g.vao);
            glDrawElements(GL_TRIANGLES, g.indexCount, GL_UNSIGNED_INT, nullptr);
        }
        if (size.samples > 1) {
            glBindFramebuffer(GL_FRAMEBUFFER, resolve.fbo);
            glDisable(GL_DEPTH_TEST);
            glDisable(GL_CULL_FACE);
            glUseProgram(resolveProgram);
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, draw.colorTexture);
            glBindVertexArray(emptyVao);
            glDrawArrays(GL_TRIANGLES, 0, 3);
            glEnable(GL_DEPTH_TEST);
        }
        startRead();
        gl::check("drawing a frame");
    }

    // Starts the copy of the finished frame into the next pixel buffer and
    // fences it, so read() waits only for that copy.
    void startRead() {
        if (waiting >= FrameRenderer::kFramesInFlight)
            throw std::logic_error("FrameRenderer::draw(): every pixel buffer holds an unread frame");
        const int slot = (oldest + waiting) % FrameRenderer::kFramesInFlight;
        glBindFramebuffer(GL_READ_FRAMEBUFFER, size.samples > 1 ? resolve.fbo : draw.fbo);
        glBindBuffer(GL_PIXEL_PACK_BUFFER, pixelBuffers[slot]);
        glReadPixels(0, 0, size.width, size.height, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
        fences[slot] = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
        glFlush();
        ++waiting;
        gl::check("starting to read a frame back");
    }

    void readFrame(Image& image) {
        if (waiting == 0) throw std::logic_error("FrameRenderer::read(): no frame has been drawn");
        const int slot = oldest;
        image.width = size.width;
        image.height = size.height;
        image.alpha = transparent;
        image.pixels.resize(image.byteCount());
        const GLenum waited = glClientWaitSync(fences[slot], GL_SYNC_FLUSH_COMMANDS_BIT, ~GLuint64(0));
        glDeleteSync(fences[slot]);
        fences[slot] = nullptr;
        if (waited == GL_WAIT_FAILED) throw RenderError("the GL failed while finishing a frame");
        glBindBuffer(GL_PIXEL_PACK_BUFFER, pixelBuffers[slot]);
        const void* mapped = glMapBufferRange(GL_PIXEL_PACK_BUFFER, 0, GLsizeiptr(image.byteCount()), GL_MAP_READ_BIT);
        if (!mapped) throw RenderError("the GL could not map a frame's pixel buffer");
        std::memcpy(image.pixels.data(), mapped, image.byteCount());
        glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
        glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
        oldest = (oldest + 1) % FrameRenderer::kFramesInFlight;
        --waiting;
        gl::check("reading a frame back");
        if (transparent) unpremultiply(image);
    }

    static void unpremultiply(Image& image) {
        std::uint8_t* p = image.pixels.data();
        for (std::size_t i = 0, n = image.byteCount(); i < n; i += 4) {
            const unsigned a = p[i + 3];
            if (a == 255) continue;
            for (int c = 0; c < 3; ++c) p[i + std::size_t(c)] = a ? std::uint8_t(std::min(255u, (p[i + std::size_t(c)] * 255u + a / 2) / a)) : 0;
        }
    }
};

FrameRenderer::FrameRenderer(const scene::Scene& scene, const FrameSize& size, const GlContextInfo& gl)
    : impl_(std::make_unique<Impl>(scene, size, gl)) {}
FrameRenderer::~FrameRenderer() = default;
void FrameRenderer::draw(const std::vector<scene::ObjectState>& states) { impl_->drawFrame(states); }
void FrameRenderer::read(Image& image) { impl_->readFrame(image); }
bool FrameRenderer::alpha() const { return impl_->transparent; }

}  // namespace versor::render
