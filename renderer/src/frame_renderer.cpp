// The renderer proper: a scene's meshes and shaders on the GL, one frame
// drawn per call. GL objects live in owning handles (gl_objects.hpp) and
// frames leave through the read-back ring (readback_ring.hpp).
#include "versor/render/frame_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl_objects.hpp"
#include "readback_ring.hpp"
#include "shaders.hpp"
#include "versor/render/render_error.hpp"
#include "versor/scene/loader.hpp"

namespace versor::render {

static_assert(FrameRenderer::kFramesInFlight == ReadbackRing::kSlots);

namespace {

struct GpuMesh {
    GlVertexArray vao;
    GlBuffer vbo, ibo;
    GLsizei indexCount = 0;
};

GpuMesh upload(const GlFunctions& gl, const scene::Mesh& mesh) {
    GpuMesh g;
    g.vao = GlVertexArray(gl);
    gl.BindVertexArray(g.vao.id());
    g.vbo = GlBuffer(gl);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.vbo.id());
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(scene::Vertex)), mesh.vertices.data(),
                  GL_STATIC_DRAW);
    g.ibo = GlBuffer(gl);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo.id());
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(),
                  GL_STATIC_DRAW);
    const std::size_t offsets[3] = {offsetof(scene::Vertex, position), offsetof(scene::Vertex, normal),
                                    offsetof(scene::Vertex, color)};
    for (GLuint a = 0; a < 3; ++a) {
        gl.EnableVertexAttribArray(a);
        gl.VertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, sizeof(scene::Vertex), reinterpret_cast<const void*>(offsets[a]));
    }
    gl.BindVertexArray(0);
    g.indexCount = GLsizei(mesh.indices.size());
    return g;
}

// The sRGB transfer function, inverted: colours in scene files are sRGB.
glm::vec3 toLinear(const glm::dvec3& c) {
    glm::vec3 out;
    for (int i = 0; i < 3; ++i)
        out[i] = float(c[i] <= 0.04045 ? c[i] / 12.92 : std::pow((c[i] + 0.055) / 1.055, 2.4));
    return out;
}

// The multisample resolve pass: one triangle averaging the samples of the
// drawn texture into a single-sampled target.
struct Resolve {
    RenderTarget target;
    GlProgram program;
    GlVertexArray emptyVao;  // core profile draws need a bound VAO, even an empty one
};

void unpremultiply(Image& image) {
    std::uint8_t* p = image.pixels.data();
    for (std::size_t i = 0, n = image.byteCount(); i < n; i += 4) {
        const unsigned a = p[i + 3];
        if (a == 255) continue;
        for (std::size_t c = 0; c < 3; ++c) p[i + c] = a ? std::uint8_t(std::min(255u, (p[i + c] * 255u + a / 2) / a)) : 0;
    }
}
}  // namespace

struct FrameRenderer::Impl {
    // Members in the order they are made: if set-up throws, those already
    // made are deleted in reverse, with the context still current.
    const GlFunctions& gl;
    const scene::Scene& scene;
    FrameSize size;
    bool transparent = false;
    View view;
    Lighting lighting;
    std::vector<glm::vec3> albedo;  ///< each object's colour in linear light
    ReadbackRing readback;
    GlProgram program;
    std::map<const scene::Mesh*, GpuMesh> meshes;
    RenderTarget draw;
    std::optional<Resolve> resolve;  ///< with multisampling only
    struct Uniforms {
        GLint model, viewProjection, normalMatrix, albedo, useVertexColor, flat, orthographic, eye, forward, towardLight,
            radiance, ambient;
    } u{};

    static const FrameSize& checked(const FrameSize& size, const GlContextInfo& info) {
        if (size.samples > info.maxSamples)
            throw UnsupportedRequest(std::to_string(size.samples) + " samples asked for, but this OpenGL (" + info.renderer +
                                     ") offers at most " + std::to_string(info.maxSamples) + " per pixel");
        if (size.width > info.maxRenderbufferSize || size.height > info.maxRenderbufferSize)
            throw UnsupportedRequest("a " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                                     " frame is larger than this OpenGL's largest buffer (" +
                                     std::to_string(info.maxRenderbufferSize) + " pixels a side)");
        return size;
    }

    Impl(const scene::Scene& s, const FrameSize& fs, const GlContext& context)
        : gl(context.gl()), scene(s), size(checked(fs, context.info())), transparent(s.output.transparent()),
          readback(gl, size.width, size.height) {
        const double aspect = double(size.width) / double(size.height);
        view = makeView(s, animationBounds(s), aspect);
        lighting = makeLighting(s, view);
        // The loader refuses scenes with more lights than this; the shader
        // has a uniform slot for each.
        if (lighting.directional.size() > scene::Limits::maxLights)
            throw std::logic_error("FrameRenderer: more directional lights than scene::Limits::maxLights");
        program = linkProgram(gl, shaders::kVertex, shaders::fragment(int(lighting.directional.size())).c_str());
        const auto loc = [&](const char* name) { return gl.GetUniformLocation(program.id(), name); };
        u = {loc("uModel"), loc("uViewProjection"), loc("uNormalMatrix"), loc("uAlbedo"), loc("uUseVertexColor"),
             loc("uFlat"), loc("uOrthographic"), loc("uEye"), loc("uForward"), loc("uTowardLight"), loc("uRadiance"),
             loc("uAmbient")};
        for (const scene::Object& o : s.objects) albedo.push_back(toLinear(o.color));
        for (const scene::Object& o : s.objects)
            if (o.mesh && !meshes.count(o.mesh.get())) meshes.emplace(o.mesh.get(), upload(gl, *o.mesh));
        draw = makeRenderTarget(gl, size.width, size.height, size.samples, true);
        if (size.samples > 1) {
            Resolve r;
            r.target = makeRenderTarget(gl, size.width, size.height, 1, false);
            r.program = linkProgram(gl, shaders::kResolveVertex, shaders::resolveFragment(size.samples).c_str());
            gl.UseProgram(r.program.id());
            gl.Uniform1i(gl.GetUniformLocation(r.program.id(), "uFrame"), 0);
            r.emptyVao = GlVertexArray(gl);
            resolve = std::move(r);
        }

        // Everything that does not change between frames is set once.
        gl.UseProgram(program.id());
        const glm::mat4 viewProjection(view.projection * view.view);
        gl.UniformMatrix4fv(u.viewProjection, 1, GL_FALSE, glm::value_ptr(viewProjection));
        gl.Uniform1i(u.orthographic, view.orthographic ? 1 : 0);
        gl.Uniform3fv(u.eye, 1, glm::value_ptr(glm::vec3(view.eye)));
        gl.Uniform3fv(u.forward, 1, glm::value_ptr(glm::vec3(view.forward)));
        for (std::size_t i = 0; i < lighting.directional.size(); ++i) {
            gl.Uniform3fv(u.towardLight + GLint(i), 1, glm::value_ptr(glm::vec3(lighting.directional[i].towardLight)));
            gl.Uniform3fv(u.radiance + GLint(i), 1, glm::value_ptr(glm::vec3(lighting.directional[i].radiance)));
        }
        gl.Uniform3fv(u.ambient, 1, glm::value_ptr(glm::vec3(lighting.ambient)));
        gl.Viewport(0, 0, size.width, size.height);
        gl.Enable(GL_DEPTH_TEST);
        gl.DepthFunc(GL_LESS);
        gl.check("setting up the renderer");
    }

    void drawFrame(const std::vector<scene::ObjectState>& states) {
        if (readback.waiting() >= kFramesInFlight)
            throw std::logic_error("FrameRenderer::draw(): every pixel buffer holds an unread frame");
        gl.BindFramebuffer(GL_FRAMEBUFFER, draw.fbo.id());
        const auto& bg = scene.output.background;
        // Premultiplied: edge samples then average correctly against a
        // transparent background; read() divides alpha back out.
        gl.ClearColor(float(bg[0] * bg[3]), float(bg[1] * bg[3]), float(bg[2] * bg[3]), float(bg[3]));
        gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        gl.UseProgram(program.id());
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            const scene::Object& object = scene.objects[i];
            if (!object.mesh) continue;
            const glm::dmat4& world = states[i].world;
            const glm::mat4 model(world);
            const glm::mat3 normalMatrix(glm::inverseTranspose(glm::dmat3(world)));
            // A mirroring transform reverses the winding; keep "front" the outside.
            const bool mirrored = glm::determinant(glm::dmat3(world)) < 0;
            gl.FrontFace(mirrored ? GL_CW : GL_CCW);
            if (object.mesh->closed) gl.Enable(GL_CULL_FACE);
            else gl.Disable(GL_CULL_FACE);
            gl.UniformMatrix4fv(u.model, 1, GL_FALSE, glm::value_ptr(model));
            gl.UniformMatrix3fv(u.normalMatrix, 1, GL_FALSE, glm::value_ptr(normalMatrix));
            gl.Uniform3fv(u.albedo, 1, glm::value_ptr(albedo[i]));
            gl.Uniform1i(u.useVertexColor, object.mesh->hasVertexColors ? 1 : 0);
            gl.Uniform1i(u.flat, object.shading == scene::Shading::Flat ? 1 : 0);
            const GpuMesh& g = meshes.at(object.mesh.get());
            gl.BindVertexArray(g.vao.id());
            gl.DrawElements(GL_TRIANGLES, g.indexCount, GL_UNSIGNED_INT, nullptr);
        }
        GLuint finished = draw.fbo.id();
        if (resolve) {
            gl.BindFramebuffer(GL_FRAMEBUFFER, resolve->target.fbo.id());
            gl.Disable(GL_DEPTH_TEST);
            gl.Disable(GL_CULL_FACE);
            gl.UseProgram(resolve->program.id());
            gl.ActiveTexture(GL_TEXTURE0);
            gl.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, draw.colorTexture.id());
            gl.BindVertexArray(resolve->emptyVao.id());
            gl.DrawArrays(GL_TRIANGLES, 0, 3);
            gl.Enable(GL_DEPTH_TEST);
            finished = resolve->target.fbo.id();
        }
        gl.check("drawing a frame");
        readback.start(finished);
    }

    void readFrame(Image& image) {
        if (readback.waiting() == 0) throw std::logic_error("FrameRenderer::read(): no frame has been drawn");
        image.width = size.width;
        image.height = size.height;
        image.alpha = transparent;
        image.pixels.resize(image.byteCount());
        readback.finish(image.pixels.data());
        if (transparent) unpremultiply(image);
    }
};

FrameRenderer::FrameRenderer(const scene::Scene& scene, const FrameSize& size, const GlContext& context)
    : impl_(std::make_unique<Impl>(scene, size, context)) {}
FrameRenderer::~FrameRenderer() = default;
void FrameRenderer::draw(const std::vector<scene::ObjectState>& states) { impl_->drawFrame(states); }
void FrameRenderer::read(Image& image) { impl_->readFrame(image); }
bool FrameRenderer::alpha() const { return impl_->transparent; }

}  // namespace versor::render
