// The renderer proper: a scene's meshes and shaders on the GL, one frame
// drawn per call. GL objects live in owning handles (gl_objects.hpp) and
// frames leave through the read-back ring (readback_ring.hpp).
#include "versor/render/frame_renderer.hpp"

#include <algorithm>
#include <chrono>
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
#include "texture_images.hpp"
#include "versor/base/errors.hpp"
#include "versor/base/limits.hpp"

namespace versor::render {

static_assert(FrameRenderer::kFramesInFlight == ReadbackRing::kSlots);

namespace {

struct GpuMesh {
    GlVertexArray vao;
    GlBuffer vbo, ibo, texcoords, skin;
    GLsizei indexCount = 0;
};

GpuMesh upload(const GlFunctions& gl, const scene::Mesh& mesh) {
    // Morphed meshes are rewritten every frame (FrameRenderer::Impl::morph).
    const GLenum usage = mesh.morphTargets.empty() ? GL_STATIC_DRAW : GL_STREAM_DRAW;
    GpuMesh g;
    g.vao = GlVertexArray(gl);
    gl.BindVertexArray(g.vao.id());
    g.vbo = GlBuffer(gl);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.vbo.id());
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(scene::Vertex)), mesh.vertices.data(), usage);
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
    // glTF parts: texcoords (location 3), joints and weights (4 and 5), in buffers of their own.
    if (!mesh.texcoords.empty()) {
        g.texcoords = GlBuffer(gl);
        gl.BindBuffer(GL_ARRAY_BUFFER, g.texcoords.id());
        gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.texcoords.size() * sizeof(mesh.texcoords[0])), mesh.texcoords.data(),
                      GL_STATIC_DRAW);
        gl.EnableVertexAttribArray(3);
        gl.VertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, sizeof(mesh.texcoords[0]), nullptr);
    }
    if (!mesh.skin.empty()) {
        g.skin = GlBuffer(gl);
        gl.BindBuffer(GL_ARRAY_BUFFER, g.skin.id());
        gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.skin.size() * sizeof(scene::VertexSkin)), mesh.skin.data(), GL_STATIC_DRAW);
        gl.EnableVertexAttribArray(4);
        gl.VertexAttribIPointer(4, 4, GL_UNSIGNED_SHORT, sizeof(scene::VertexSkin),
                                reinterpret_cast<const void*>(offsetof(scene::VertexSkin, joints)));
        gl.EnableVertexAttribArray(5);
        gl.VertexAttribPointer(5, 4, GL_FLOAT, GL_FALSE, sizeof(scene::VertexSkin),
                               reinterpret_cast<const void*>(offsetof(scene::VertexSkin, weights)));
    }
    gl.BindVertexArray(0);
    g.indexCount = GLsizei(mesh.indices.size());
    return g;
}

// A base colour image on the GL with its sampler's settings: sRGB-encoded
// texels, decoded to linear light by the GL when sampled; mipmaps made when
// the minification filter uses them.
GlTexture uploadTexture(const GlFunctions& gl, const scene::TextureImage& image, const scene::TextureSampler& sampler) {
    const base::Result<TexturePixels> decoded = decodeTextureImage(image);
    if (!decoded) throw base::UnsupportedRequest(decoded.error().message);  // exit 2: the asset's bytes
    const TexturePixels& pixels = *decoded;
    GlTexture texture(gl);
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_2D, texture.id());
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Rows top first: texture coordinate v = 0 is the image's top row, as glTF's is.
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, pixels.width, pixels.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                  pixels.rgba.data());
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, sampler.wrapS);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, sampler.wrapT);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, sampler.magFilter);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, sampler.minFilter);
    if (sampler.minFilter != GL_NEAREST && sampler.minFilter != GL_LINEAR) gl.GenerateMipmap(GL_TEXTURE_2D);
    gl.ActiveTexture(GL_TEXTURE0);
    return texture;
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

void unpremultiply(image::Image& image) {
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
    BoundingSphere bounds;  ///< of the whole animation, for a camera that follows an object
    double aspect = 1;
    std::vector<glm::vec3> albedo;  ///< each object's colour in linear light
    ReadbackRing readback;
    struct Uniforms {
        GLint model, viewProjection, normalMatrix, albedo, useVertexColor, flat, orthographic, eye, forward, towardLight,
            radiance, ambient;
        // The materials variant's own (-1 in the plain program).
        GLint skinned, hasTexture, alpha, alphaMode, alphaCutoff, unlit;
    };
    /// The plain program draws meshes without parts or skin, exactly as
    /// before glTF materials; the materials program draws glTF parts.
    GlProgram program, materialProgram;
    Uniforms u{}, mu{};
    std::map<const scene::Mesh*, GpuMesh> meshes;
    /// Objects whose mesh has morph targets: each its own copy, rewritten
    /// every frame from its weights.
    std::map<std::size_t, GpuMesh> morphed;
    std::vector<scene::Vertex> morphScratch;
    std::map<std::pair<const scene::TextureImage*, scene::TextureSampler>, GlTexture> textures;
    GlBuffer joints;  ///< the Joints uniform block: one skinned object's matrices at a time
    std::vector<glm::mat4> jointMatrices;
    RenderTarget draw;
    std::optional<Resolve> resolve;  ///< with multisampling only
    std::vector<TimedStep> steps;    ///< how long set-up took, for --timings

    static const FrameSize& checked(const FrameSize& size, const GlContextInfo& info) {
        if (size.samples > info.maxSamples)
            throw base::UnsupportedRequest(std::to_string(size.samples) + " samples asked for, but this OpenGL (" + info.renderer +
                                     ") offers at most " + std::to_string(info.maxSamples) + " per pixel");
        if (size.width > info.maxRenderbufferSize || size.height > info.maxRenderbufferSize)
            throw base::UnsupportedRequest("a " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                                     " frame is larger than this OpenGL's largest buffer (" +
                                     std::to_string(info.maxRenderbufferSize) + " pixels a side)");
        return size;
    }

    // glTF meshes of a scene have parts (a skin comes only with them).
    static bool drawnWithMaterials(const scene::Object& o) { return o.mesh && !o.mesh->parts.empty(); }

    Uniforms locate(const GlProgram& p) {
        const auto loc = [&](const char* name) { return gl.GetUniformLocation(p.id(), name); };
        return {loc("uModel"), loc("uViewProjection"), loc("uNormalMatrix"), loc("uAlbedo"), loc("uUseVertexColor"),
                loc("uFlat"), loc("uOrthographic"), loc("uEye"), loc("uForward"), loc("uTowardLight"), loc("uRadiance"),
                loc("uAmbient"), loc("uSkinned"), loc("uHasTexture"), loc("uAlpha"), loc("uAlphaMode"), loc("uAlphaCutoff"),
                loc("uUnlit")};
    }

    // Everything that does not change between frames, set once per program.
    void setConstants(const GlProgram& p, const Uniforms& v) {
        gl.UseProgram(p.id());
        const glm::mat4 viewProjection(view.projection * view.view);
        gl.UniformMatrix4fv(v.viewProjection, 1, GL_FALSE, glm::value_ptr(viewProjection));
        gl.Uniform1i(v.orthographic, view.orthographic ? 1 : 0);
        gl.Uniform3fv(v.eye, 1, glm::value_ptr(glm::vec3(view.eye)));
        gl.Uniform3fv(v.forward, 1, glm::value_ptr(glm::vec3(view.forward)));
        for (std::size_t i = 0; i < lighting.directional.size(); ++i) {
            gl.Uniform3fv(v.towardLight + GLint(i), 1, glm::value_ptr(glm::vec3(lighting.directional[i].towardLight)));
            gl.Uniform3fv(v.radiance + GLint(i), 1, glm::value_ptr(glm::vec3(lighting.directional[i].radiance)));
        }
        gl.Uniform3fv(v.ambient, 1, glm::value_ptr(glm::vec3(lighting.ambient)));
    }

    Impl(const scene::Scene& s, const FrameSize& fs, const GlContext& context)
        : gl(context.gl()), scene(s), size(checked(fs, context.info())), transparent(s.output.transparent()),
          // Opaque frames come back as RGB: their files hold no alpha.
          readback(gl, size.width, size.height, transparent ? 4 : 3) {
        aspect = double(size.width) / double(size.height);
        bounds = animationBounds(s);
        view = makeView(s, bounds, aspect);
        lighting = makeLighting(s, view);
        // The loader refuses scenes with more lights than this; the shader
        // has a uniform slot for each.
        if (lighting.directional.size() > base::Limits::maxLights)
            throw std::logic_error("FrameRenderer: more directional lights than base::Limits::maxLights");
        const int lights = int(lighting.directional.size());
        constexpr int kJoints = int(base::Limits::maxJoints);
        auto t0 = std::chrono::steady_clock::now();
        const auto step = [&](const char* name) {
            const auto now = std::chrono::steady_clock::now();
            steps.push_back({name, t0, now});
            t0 = now;
        };
        program = linkProgram(gl, shaders::vertex(false, kJoints).c_str(), shaders::fragment(lights).c_str());
        u = locate(program);
        const bool materials = std::any_of(s.objects.begin(), s.objects.end(), drawnWithMaterials);
        if (materials) {
            materialProgram = linkProgram(gl, shaders::vertex(true, kJoints).c_str(), shaders::fragment(lights, true).c_str());
            mu = locate(materialProgram);
            joints = GlBuffer(gl);
            gl.BindBuffer(GL_UNIFORM_BUFFER, joints.id());
            gl.BufferData(GL_UNIFORM_BUFFER, GLsizeiptr(kJoints * sizeof(glm::mat4)), nullptr, GL_DYNAMIC_DRAW);
            gl.BindBufferBase(GL_UNIFORM_BUFFER, 0, joints.id());
        }
        step("shaders compiled and linked");
        for (const scene::Object& o : s.objects) albedo.push_back(toLinear(o.color));
        for (std::size_t i = 0; i < s.objects.size(); ++i) {
            const scene::Object& o = s.objects[i];
            if (!o.mesh) continue;
            if (!o.mesh->morphTargets.empty()) morphed.emplace(i, upload(gl, *o.mesh));
            else if (!meshes.count(o.mesh.get())) meshes.emplace(o.mesh.get(), upload(gl, *o.mesh));
            for (const scene::MeshPart& part : o.mesh->parts)
                if (part.texture && !textures.count({part.texture.get(), part.sampler}))
                    textures.emplace(std::pair{part.texture.get(), part.sampler}, uploadTexture(gl, *part.texture, part.sampler));
        }
        draw = makeRenderTarget(gl, size.width, size.height, size.samples, true);
        step("meshes uploaded, framebuffer made");
        if (size.samples > 1) {
            Resolve r;
            r.target = makeRenderTarget(gl, size.width, size.height, 1, false);
            r.program = linkProgram(gl, shaders::kResolveVertex, shaders::resolveFragment(size.samples).c_str());
            step("multisample resolve pass made");
            gl.UseProgram(r.program.id());
            gl.Uniform1i(gl.GetUniformLocation(r.program.id(), "uFrame"), 0);
            r.emptyVao = GlVertexArray(gl);
            resolve = std::move(r);
        }

        setConstants(program, u);
        if (materials) setConstants(materialProgram, mu);
        gl.Viewport(0, 0, size.width, size.height);
        gl.Enable(GL_DEPTH_TEST);
        gl.DepthFunc(GL_LESS);
        gl.check("setting up the renderer");
        step("uniforms and state set");
    }

    // The object's transform and colour uniforms, in the program in use.
    void setObject(const Uniforms& v, std::size_t i, const std::vector<scene::ObjectState>& states) {
        const scene::Object& object = scene.objects[i];
        const glm::dmat4& world = states[i].world;
        const glm::mat4 model(world);
        const glm::mat3 normalMatrix(glm::inverseTranspose(glm::dmat3(world)));
        // A mirroring transform reverses the winding; keep "front" the outside.
        const bool mirrored = !object.skin && glm::determinant(glm::dmat3(world)) < 0;
        gl.FrontFace(mirrored ? GL_CW : GL_CCW);
        gl.UniformMatrix4fv(v.model, 1, GL_FALSE, glm::value_ptr(model));
        gl.UniformMatrix3fv(v.normalMatrix, 1, GL_FALSE, glm::value_ptr(normalMatrix));
        gl.Uniform3fv(v.albedo, 1, glm::value_ptr(albedo[i]));
        gl.Uniform1i(v.useVertexColor, object.mesh->hasVertexColors ? 1 : 0);
        gl.Uniform1i(v.flat, object.shading == scene::Shading::Flat ? 1 : 0);
    }

    // A skinned object's joint matrices, world(joint) · inverseBind, into the uniform block.
    void setSkin(const scene::Object& object, const std::vector<scene::ObjectState>& states) {
        gl.Uniform1i(mu.skinned, object.skin ? 1 : 0);
        if (!object.skin) return;
        const scene::Skin& skin = *object.skin;
        jointMatrices.resize(skin.joints.size());
        for (std::size_t j = 0; j < skin.joints.size(); ++j)
            jointMatrices[j] = glm::mat4(states[skin.joints[j]].world * skin.inverseBind[j]);
        gl.BindBuffer(GL_UNIFORM_BUFFER, joints.id());
        gl.BufferSubData(GL_UNIFORM_BUFFER, 0, GLsizeiptr(jointMatrices.size() * sizeof(glm::mat4)), jointMatrices.data());
    }

    void drawPart(const scene::MeshPart& part) {
        if (part.doubleSided) gl.Disable(GL_CULL_FACE);
        else gl.Enable(GL_CULL_FACE);
        gl.Uniform1f(mu.alpha, part.alpha);
        gl.Uniform1i(mu.alphaMode, part.alphaMode == scene::AlphaMode::Opaque ? 0 : part.alphaMode == scene::AlphaMode::Mask ? 1 : 2);
        gl.Uniform1f(mu.alphaCutoff, part.alphaCutoff);
        gl.Uniform1i(mu.unlit, part.unlit ? 1 : 0);
        gl.Uniform1i(mu.hasTexture, part.texture ? 1 : 0);
        if (part.texture) {
            gl.ActiveTexture(GL_TEXTURE1);
            gl.BindTexture(GL_TEXTURE_2D, textures.at({part.texture.get(), part.sampler}).id());
            gl.ActiveTexture(GL_TEXTURE0);
        }
        gl.DrawElements(GL_TRIANGLES, GLsizei(part.indexCount), GL_UNSIGNED_INT,
                        reinterpret_cast<const void*>(part.firstIndex * sizeof(std::uint32_t)));
    }

    // The object's mesh on the GL; a morphed one first displaced by its
    // targets at this frame's weights (glTF 2.0, "Morph Targets": position
    // + Σ wᵢ · targetᵢ, the same for normals, before any skinning).
    const GpuMesh& gpuMesh(std::size_t i, const std::vector<scene::ObjectState>& states) {
        const scene::Object& o = scene.objects[i];
        const auto m = morphed.find(i);
        if (m == morphed.end()) return meshes.at(o.mesh.get());
        const scene::Mesh& mesh = *o.mesh;
        morphScratch = mesh.vertices;
        const std::vector<double>& weights = states[i].morphWeights;
        for (std::size_t t = 0; t < mesh.morphTargets.size() && t < weights.size(); ++t) {
            const float w = float(weights[t]);
            if (w == 0) continue;
            const scene::MorphTarget& target = mesh.morphTargets[t];
            for (std::size_t v = 0; v < morphScratch.size(); ++v) {
                for (int c = 0; c < 3; ++c) {
                    morphScratch[v].position[c] += w * target.positions[v][std::size_t(c)];
                    morphScratch[v].normal[c] += w * target.normals[v][std::size_t(c)];
                }
            }
        }
        gl.BindBuffer(GL_ARRAY_BUFFER, m->second.vbo.id());
        gl.BufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(morphScratch.size() * sizeof(scene::Vertex)), morphScratch.data());
        return m->second;
    }

    // How far along the view an object's mesh centre is, to order blended parts.
    double viewDepth(std::size_t i, const std::vector<scene::ObjectState>& states) const {
        const scene::Object& o = scene.objects[i];
        const glm::dmat4& world = o.skin ? states[o.skin->joints.front()].world : states[i].world;
        const glm::dvec3 centre(world * glm::dvec4(o.skin ? glm::dvec3(0) : o.mesh->bounds.center(), 1.0));
        return glm::dot(centre - view.eye, view.forward);
    }

    // A camera that follows an object: this frame's view, and the default
    // light rig, which is placed relative to the view.
    void placeCamera(const std::vector<scene::ObjectState>& states) {
        view = makeView(scene, bounds, aspect, &states);
        lighting = makeLighting(scene, view);
        setConstants(program, u);
        if (materialProgram.id()) setConstants(materialProgram, mu);
    }

    void drawFrame(const std::vector<scene::ObjectState>& states) {
        if (readback.waiting() >= kFramesInFlight)
            throw std::logic_error("FrameRenderer::draw(): every pixel buffer holds an unread frame");
        if (scene.camera && scene.camera->follows()) placeCamera(states);
        gl.BindFramebuffer(GL_FRAMEBUFFER, draw.fbo.id());
        const auto& bg = scene.output.background;
        // Premultiplied: edge samples then average correctly against a
        // transparent background; read() divides alpha back out.
        gl.ClearColor(float(bg[0] * bg[3]), float(bg[1] * bg[3]), float(bg[2] * bg[3]), float(bg[3]));
        gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        // Opaque and masked parts first, in object order; blended parts
        // after them (glTF 2.0, "Alpha Coverage"), back to front by object.
        std::vector<std::pair<double, std::size_t>> blended;
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            const scene::Object& object = scene.objects[i];
            if (!object.mesh) continue;
            const GpuMesh& g = gpuMesh(i, states);
            if (!drawnWithMaterials(object)) {
                gl.UseProgram(program.id());
                setObject(u, i, states);
                if (object.mesh->closed) gl.Enable(GL_CULL_FACE);
                else gl.Disable(GL_CULL_FACE);
                gl.BindVertexArray(g.vao.id());
                gl.DrawElements(GL_TRIANGLES, g.indexCount, GL_UNSIGNED_INT, nullptr);
                continue;
            }
            bool blends = false, setUp = false;
            for (const scene::MeshPart& part : object.mesh->parts) {
                if (part.alphaMode == scene::AlphaMode::Blend) {
                    blends = true;
                    continue;
                }
                if (!setUp) {
                    gl.UseProgram(materialProgram.id());
                    setObject(mu, i, states);
                    setSkin(object, states);
                    gl.BindVertexArray(g.vao.id());
                    setUp = true;
                }
                drawPart(part);
            }
            if (blends) blended.emplace_back(viewDepth(i, states), i);
        }
        if (!blended.empty()) {
            std::stable_sort(blended.begin(), blended.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
            gl.UseProgram(materialProgram.id());
            gl.Enable(GL_BLEND);
            gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
            gl.DepthMask(GL_FALSE);
            for (const auto& [depth, i] : blended) {
                const scene::Object& object = scene.objects[i];
                setObject(mu, i, states);
                setSkin(object, states);
                const GpuMesh& g = morphed.count(i) ? morphed.at(i) : meshes.at(object.mesh.get());  // morphed already
                gl.BindVertexArray(g.vao.id());
                for (const scene::MeshPart& part : object.mesh->parts)
                    if (part.alphaMode == scene::AlphaMode::Blend) drawPart(part);
            }
            gl.DepthMask(GL_TRUE);
            gl.Disable(GL_BLEND);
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

    void readFrame(image::Image& image) {
        if (readback.waiting() == 0) throw std::logic_error("FrameRenderer::read(): no frame has been drawn");
        image.width = size.width;
        image.height = size.height;
        image.alpha = transparent;
        image.channels = transparent ? 4 : 3;
        image.pixels.resize(image.byteCount());
        readback.finish(image.pixels.data());
        if (transparent) unpremultiply(image);
    }
};

FrameRenderer::FrameRenderer(const scene::Scene& scene, const FrameSize& size, const GlContext& context)
    : impl_(std::make_unique<Impl>(scene, size, context)) {}
FrameRenderer::~FrameRenderer() = default;
void FrameRenderer::draw(const std::vector<scene::ObjectState>& states) { impl_->drawFrame(states); }
void FrameRenderer::read(image::Image& image) { impl_->readFrame(image); }
bool FrameRenderer::alpha() const { return impl_->transparent; }
const std::vector<TimedStep>& FrameRenderer::setupSteps() const { return impl_->steps; }

}  // namespace versor::render
