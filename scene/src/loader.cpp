// The scene loader: TOML text -> a validated Scene, or every error found.
#include "versor/scene/loader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "rotation_forms.hpp"
#include "toml_reader.hpp"
#include "versor/scene/file_access.hpp"
#include "versor/quat/rotation.hpp"
#include "versor/scene/animation.hpp"
#include "versor/scene/frames.hpp"

namespace versor::scene {

namespace {
using namespace detail;
constexpr double kDegree = std::numbers::pi / 180;

std::string indexed(std::string_view name, std::size_t i) { return std::string(name) + "[" + std::to_string(i) + "]"; }

// "#rrggbb" or "#rrggbbaa" -> components in 0..1.
std::optional<std::vector<double>> parseHexColor(const std::string& text, bool allowAlpha) {
    if (text.empty() || text[0] != '#' || !(text.size() == 7 || (allowAlpha && text.size() == 9))) return std::nullopt;
    std::vector<double> out;
    for (std::size_t i = 1; i < text.size(); i += 2) {
        unsigned value = 0;
        for (std::size_t j = i; j < i + 2; ++j) {
            const char c = char(std::tolower(static_cast<unsigned char>(text[j])));
            if (!std::isxdigit(static_cast<unsigned char>(c))) return std::nullopt;
            value = value * 16 + unsigned(std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : c - 'a' + 10);
        }
        out.push_back(value / 255.0);
    }
    return out;
}

class Loader {
public:
    Loader(LoadContext& context, std::string baseDirectory, const ReadPolicy& policy)
        : context_(context), base_(std::move(baseDirectory)), policy_(policy) {}

    std::optional<Scene> load(const toml::table& root) {
        const TableReader top(context_, root, "", {"output", "camera", "light", "object", "check"});
        if (const toml::table* t = top.subtable("check")) loadCheck(TableReader(context_, *t, "check",
            {"fail", "fail_percent", "hard_fail", "mean_fail"}));
        if (const toml::table* t = top.subtable("output")) loadOutput(TableReader(context_, *t, "output",
            {"size", "fps", "frames", "duration", "samples", "background"}));
        if (const toml::table* t = top.subtable("camera")) loadCamera(TableReader(context_, *t, "camera",
            {"position", "target", "up", "fov", "projection", "height"}));
        forEachTable(top, "light", [&](const TableReader& t) { loadLight(t); },
                     {"type", "direction", "color", "intensity"});
        forEachTable(top, "object", [&](const TableReader& t) { loadObject(t); },
                     {"name", "mesh", "color", "position", "scale", "pivot", "parent", "orient", "rotation", "spin",
                      "keys", "loop", "interp", "ease", "shading"});
        resolveParents();
        resolveFrameCount();
        if (context_.diagnostics.hasErrors()) return std::nullopt;
        return std::move(scene_);
    }

    Scene& scene() { return scene_; }

private:
    template <class Load>
    void forEachTable(const TableReader& parent, std::string_view key, Load load,
                      std::initializer_list<std::string_view> allowed) {
        const toml::node* n = parent.node(key);
        if (!n) return;
        const toml::array* array = n->as_array();
        if (!array || !array->is_array_of_tables()) {
            parent.error(key, "expected an array of tables ([[" + std::string(key) + "]]), found " + describe(*n));
            return;
        }
        if (key == "object" && array->size() > Limits::maxObjects) {
            parent.error(key, "at most " + std::to_string(Limits::maxObjects) + " objects in a scene, found " +
                                  std::to_string(array->size()));
            return;
        }
        for (std::size_t i = 0; i < array->size(); ++i)
            load(TableReader(context_, *array->get(i)->as_table(), parent.pathOf(indexed(key, i)), allowed));
    }

    std::optional<std::vector<double>> color(const TableReader& t, std::string_view key, bool allowAlpha) {
        const toml::node* n = t.node(key);
        if (!n) return std::nullopt;
        if (n->is_string()) {
            const auto c = parseHexColor(n->as_string()->get(), allowAlpha);
            if (!c) t.error(key, std::string("expected a colour \"#rrggbb\"") + (allowAlpha ? " or \"#rrggbbaa\"" : "") +
                                     ", found " + describe(*n));
            return c;
        }
        const auto c = allowAlpha ? t.numbers(key, {3, 4}) : t.numbers(key, {3});
        if (!c) return std::nullopt;
        for (double v : *c)
            if (v < 0 || v > 1) {
                t.error(key, "colour components lie in 0..1, found " + std::to_string(v));
                return std::nullopt;
            }
        return c;
    }

    void loadOutput(const TableReader& t) {
        Output& out = scene_.output;
        if (const auto size = t.numbers("size", {2})) {
            const double w = (*size)[0], h = (*size)[1];
            if (w != std::floor(w) || h != std::floor(h) || w < 1 || h < 1 || w > Limits::maxSide || h > Limits::maxSide)
                t.error("size", "expected [width, height] in whole pixels from 1 to " + std::to_string(Limits::maxSide) +
                                    ", found [" + std::to_string(w) + ", " + std::to_string(h) + "]");
            else if (w * h > double(Limits::maxPixels))
                t.error("size", "at most " + std::to_string(Limits::maxPixels) + " pixels a frame (8192 x 8192)");
            else
                out.width = int(w), out.height = int(h);
        }
        if (const auto fps = t.number("fps", 0, Limits::maxFps, true)) out.fps = *fps;
        if (t.has("frames") && t.has("duration")) t.error("duration", "give frames or duration, not both");
        if (const auto frames = t.integer("frames", 1, Limits::maxFrames)) framesGiven_ = *frames;
        if (const auto duration = t.number("duration", 0, 1e7, true)) durationGiven_ = *duration;
        if (const auto samples = t.integer("samples", 1, Limits::maxSamples)) {
            if ((*samples & (*samples - 1)) != 0) t.error("samples", "expected 1, 2, 4, 8 or 16 samples, found " + std::to_string(*samples));
            else out.samples = int(*samples);
        }
        if (const auto bg = color(t, "background", true)) {
            for (std::size_t i = 0; i < bg->size(); ++i) out.background[i] = (*bg)[i];
            if (bg->size() == 3) out.background[3] = 1;
        }
    }

    void loadCheck(const TableReader& t) {
        CheckSettings& c = scene_.check;
        c.fail = t.number("fail", 0, 1);
        c.failPercent = t.number("fail_percent", 0, 100);
        c.hardFail = t.number("hard_fail", 0, 1);
        c.meanFail = t.number("mean_fail", 0, 1);
    }

    void loadCamera(const TableReader& t) {
        Camera camera;
        if (const auto v = t.vec3("position")) camera.position = *v;
        if (const auto v = t.vec3("target")) camera.target = *v;
        if (const auto v = t.vec3("up")) camera.up = *v;
        if (const auto fov = t.number("fov", 0, 180, true)) {
            if (*fov >= 180) t.error("fov", "the vertical field of view must be below 180 degrees");
            else camera.fovDegrees = *fov;
        }
        if (const auto p = t.choice("projection", {"perspective", "orthographic"}))
            camera.projection = *p == "orthographic" ? Projection::Orthographic : Projection::Perspective;
        if (const auto h = t.number("height", 0, 1e9, true)) camera.height = *h;
        if (t.has("height") && camera.projection != Projection::Orthographic)
            t.warning("height", "only applies with projection = \"orthographic\"");
        const Vec3 view = camera.target - camera.position;
        if (glm::length(view) < 1e-12) t.error("target", "the camera's target is its position; there is no view direction");
        else if (glm::length(camera.up) < 1e-12) t.error("up", "the up vector must not be zero");
        else if (glm::length(glm::cross(glm::normalize(view), glm::normalize(camera.up))) < 1e-9)
            t.warning("up", "up is parallel to the view direction; versor picks another up vector");
        scene_.camera = camera;
    }

    void loadLight(const TableReader& t) {
        Light light;
        if (const auto type = t.choice("type", {"directional", "ambient"}))
            light.type = *type == "ambient" ? LightType::Ambient : LightType::Directional;
        if (const auto d = t.vec3("direction")) {
            if (glm::length(*d) < 1e-12) t.error("direction", "a light direction must not be zero");
            light.direction = *d;
        }
        if (light.type == LightType::Ambient && t.has("direction")) t.warning("direction", "an ambient light has no direction");
        if (const auto c = t.numbers("color", {3})) {
            for (double v : *c)
                if (v < 0) t.error("color", "light colour components must not be negative");
            light.color = Vec3((*c)[0], (*c)[1], (*c)[2]);
        }
        if (const auto i = t.number("intensity", 0, 1e6)) light.intensity = *i;
        scene_.lights.push_back(light);
    }

    std::shared_ptr<const Mesh> loadMesh(const TableReader& t, std::string& written) {
        const toml::node* n = t.node("mesh");
        if (!n) {
            t.missing("mesh", "a built-in mesh (" + joinBuiltins() + ") or a mesh file path");
            return nullptr;
        }
        BuiltinParameters parameters;
        std::string name;
        if (n->is_table()) {
            const TableReader m(context_, *n->as_table(), t.pathOf("mesh"), {"shape", "subdivisions", "segments", "rings", "minor_radius"});
            const auto shape = m.choice("shape", builtinMeshNames());
            if (!m.has("shape")) m.missing("shape", "the built-in shape: " + joinBuiltins());
            if (!shape) return nullptr;
            name = *shape;
            if (const auto v = m.integer("subdivisions", 0, Limits::maxSubdivisions)) parameters.subdivisions = int(*v);
            if (const auto v = m.integer("segments", 3, Limits::maxSegments)) parameters.segments = int(*v);
            if (const auto v = m.integer("rings", 2, Limits::maxSegments)) parameters.rings = int(*v);
            if (const auto v = m.number("minor_radius", 0, 1, true)) parameters.minorRadius = *v;
        } else if (const auto s = t.string("mesh")) {
            name = *s;
        } else {
            return nullptr;
        }
        written = name;
        const bool builtin = isBuiltinMesh(name);
        std::string cacheKey = name;
        std::filesystem::path file;
        if (builtin) {
            cacheKey += "/" + std::to_string(parameters.subdivisions) + "/" + std::to_string(parameters.segments) + "/" +
                        std::to_string(parameters.rings) + "/" + std::to_string(parameters.minorRadius);
        } else {
            std::string error;
            const auto resolved = policy_.resolve(base_, name, error);
            if (!resolved) {
                std::string message = "no built-in mesh named \"" + printable(name) + "\", and as a mesh file: " + error;
                if (const auto guess = closestMatch(name, builtinMeshNames())) message += "; did you mean \"" + *guess + "\"?";
                t.error("mesh", message);
                return nullptr;
            }
            file = *resolved;
            cacheKey = file.string();
        }
        if (const auto it = meshes_.find(cacheKey); it != meshes_.end()) return countTriangles(t, it->second);
        std::shared_ptr<const Mesh> mesh;
        if (builtin) {
            mesh = std::make_shared<const Mesh>(makeBuiltinMesh(name, parameters));
        } else {
            std::string error;
            auto read = readMeshFile(file, policy_, Limits::maxTriangles - std::min(triangles_, Limits::maxTriangles), error);
            if (!read) {
                t.error("mesh", "cannot use mesh file " + printable(name) + ": " + error);
                return nullptr;
            }
            mesh = std::make_shared<const Mesh>(std::move(*read));
        }
        meshes_.emplace(cacheKey, mesh);
        return countTriangles(t, mesh);
    }

    std::shared_ptr<const Mesh> countTriangles(const TableReader& t, std::shared_ptr<const Mesh> mesh) {
        triangles_ += mesh->triangleCount();
        if (triangles_ > Limits::maxTriangles && !reportedTriangles_) {
            reportedTriangles_ = true;
            t.error("mesh", "the scene has more than " + std::to_string(Limits::maxTriangles) + " triangles");
        }
        return mesh;
    }

    static std::string joinBuiltins() {
        std::string out;
        for (const auto& n : builtinMeshNames()) out += (out.empty() ? "" : ", ") + n;
        return out;
    }

    std::optional<Interpolation> interpolation(const TableReader& t) {
        const auto s = t.choice("interp", {"step", "linear", "cubic"});
        if (!s) return std::nullopt;
        return *s == "step" ? Interpolation::Step : *s == "cubic" ? Interpolation::Cubic : Interpolation::Linear;
    }

    std::optional<Easing> easing(const TableReader& t) {
        const auto s = t.string("ease");
        if (!s) return std::nullopt;
        std::string error;
        auto e = Easing::parse(*s, error);
        if (!e) t.error("ease", error + ", found \"" + *s + "\"");
        return e;
    }

    void loadObject(const TableReader& t) {
        Object object;
        const std::size_t index = scene_.objects.size();
        if (!t.has("name")) t.missing("name", "a name for the object, unique in the scene");
        if (const auto name = t.string("name")) {
            if (name->empty()) t.error("name", "an object's name must not be empty");
            if (const auto it = names_.find(*name); it != names_.end())
                t.error("name", "\"" + *name + "\" is already the name of object[" + std::to_string(it->second) + "]");
            else names_.emplace(*name, index);
            object.name = *name;
        }
        object.mesh = loadMesh(t, object.meshName);
        if (const auto c = color(t, "color", false)) object.color = Vec3((*c)[0], (*c)[1], (*c)[2]);
        if (const auto p = t.vec3("position")) object.position = *p;
        if (const toml::node* s = t.node("scale")) {
            if (s->is_number()) {
                if (const auto v = t.number("scale")) object.scale = Vec3(*v);
            } else if (const auto v = t.vec3("scale")) {
                object.scale = *v;
            }
            if (object.scale.x == 0 || object.scale.y == 0 || object.scale.z == 0)
                t.error("scale", "a scale of 0 flattens the object to nothing");
        }
        if (const toml::node* p = t.node("pivot")) {
            if (p->is_string()) {
                if (p->as_string()->get() != "center") t.error("pivot", "expected [x, y, z] or \"center\", found " + describe(*p));
                else if (object.mesh) object.pivot = object.mesh->bounds.center();
            } else if (const auto v = t.vec3("pivot")) {
                object.pivot = *v;
            }
        }
        if (const auto parent = t.string("parent")) parents_.push_back({index, *parent, t.where("parent"), t.pathOf("parent")});
        if (t.has("orient"))
            if (const auto r = readRotationTable(context_, t, "orient")) object.orient = r->rotation;
        if (const auto s = t.choice("shading", {"smooth", "flat"})) object.shading = *s == "flat" ? Shading::Flat : Shading::Smooth;
        if (const auto l = t.choice("loop", {"hold", "repeat", "pingpong", "continue"}))
            object.track.loop = *l == "repeat" ? LoopMode::Repeat : *l == "pingpong" ? LoopMode::PingPong
                              : *l == "continue" ? LoopMode::Continue : LoopMode::Hold;
        const Interpolation interp = interpolation(t).value_or(Interpolation::Linear);
        const Easing ease = easing(t).value_or(Easing());

        int motions = 0;
        for (std::string_view key : {"rotation", "spin", "keys"}) motions += t.has(key) ? 1 : 0;
        if (motions > 1) t.error(t.has("keys") ? "keys" : "spin", "give one of rotation, spin or keys");
        if (t.has("rotation"))
            if (const auto r = readRotationTable(context_, t, "rotation")) object.track.rotation = r->rotation;
        if (const toml::table* spin = t.subtable("spin")) {
            const TableReader s(context_, *spin, t.pathOf("spin"), {"axis", "speed"});
            if (!s.has("axis")) s.missing("axis", "the spin axis [x, y, z]");
            if (!s.has("speed")) s.missing("speed", "the spin speed in degrees per second");
            const auto axis = s.vec3("axis");
            const auto speed = s.number("speed");
            if (axis && glm::length(*axis) < 1e-12) s.error("axis", "a spin axis must not be zero");
            else if (axis && speed) object.track.spin = Spin{glm::normalize(*axis), *speed * kDegree};
        }
        if (t.has("keys")) loadKeys(t, object, interp, ease);
        for (std::string_view key : {"loop", "interp", "ease"})
            if (t.has(key) && !t.has("keys")) t.warning(key, "only applies to keys; this object has none");
        scene_.objects.push_back(std::move(object));
    }

    void loadKeys(const TableReader& t, Object& object, Interpolation interp, const Easing& ease) {
        const toml::node* n = t.node("keys");
        const toml::array* array = n->as_array();
        if (!array || !array->is_array_of_tables() || array->empty()) {
            t.error("keys", "expected one or more [[object.keys]] tables, found " + describe(*n));
            return;
        }
        if (array->size() > Limits::maxKeysPerObject) {
            t.error("keys", "at most " + std::to_string(Limits::maxKeysPerObject) + " keys an object");
            return;
        }
        bool ok = true;
        for (std::size_t i = 0; i < array->size(); ++i) {
            const TableReader k(context_, *array->get(i)->as_table(), t.pathOf(indexed("keys", i)),
                                {"time", "frame", "interp", "ease", "turns", VERSOR_ROTATION_KEYS});
            Key key;
            key.path = k.path();
            key.where = k.where();
            key.interp = interp;
            key.ease = ease;
            if (k.has("time") && k.has("frame")) k.error("frame", "give time or frame, not both");
            else if (!k.has("time") && !k.has("frame")) k.missing("time", "the key's time in seconds (or frame = N)");
            std::optional<double> time = k.number("time", -1e9, 1e9);
            if (const auto frame = k.integer("frame", 0, Limits::maxFrames)) time = double(*frame) / scene_.output.fps;
            if (time) key.time = *time;
            if (const auto i2 = interpolation(k)) key.interp = *i2;
            if (const auto e = easing(k)) key.ease = *e;
            if (const auto turns = k.integer("turns", 0, 1'000'000)) key.turns = int(*turns);
            const auto rotation = readRotation(k);
            if (rotation) {
                key.rotation = rotation->rotation;
                key.axis = rotation->axis;
                key.angle = rotation->angle;
            }
            if (!time || !rotation) ok = false;
            if (time && !object.track.keys.empty() && ok && key.time <= object.track.keys.back().time) {
                const Key& previous = object.track.keys.back();
                context_.diagnostics.error(k.where(k.has("time") ? "time" : "frame"), key.path,
                                           "time " + std::to_string(key.time) + " s is not after the time " +
                                               std::to_string(previous.time) + " s of " + previous.path +
                                               "; key times must strictly increase");
                ok = false;
            }
            object.track.keys.push_back(std::move(key));
        }
        if (ok) prepareTrack(object.track, context_.diagnostics);
        else object.track.keys.clear();
    }

    struct ParentReference {
        std::size_t child;
        std::string name;
        SourceLocation where;
        std::string path;
    };

    void resolveParents() {
        std::vector<std::string> names;
        for (const auto& [name, index] : names_) names.push_back(name);
        for (const ParentReference& ref : parents_) {
            const auto it = names_.find(ref.name);
            if (it == names_.end()) {
                std::string message = "no object is named \"" + ref.name + "\"";
                if (const auto guess = closestMatch(ref.name, names)) message += "; did you mean \"" + *guess + "\"?";
                context_.diagnostics.error(ref.where, ref.path, message);
                continue;
            }
            scene_.objects[ref.child].parent = it->second;
        }
        // Order every parent before its children; a cycle is an error at each member.
        const std::size_t n = scene_.objects.size();
        std::vector<int> state(n, 0);  // 0 new, 1 on the current path, 2 done
        for (std::size_t start = 0; start < n; ++start) {
            std::vector<std::size_t> chain;
            std::size_t i = start;
            while (state[i] == 0) {
                state[i] = 1;
                chain.push_back(i);
                if (!scene_.objects[i].parent) break;
                i = *scene_.objects[i].parent;
            }
            if (state[i] == 1 && scene_.objects[i].parent && std::find(chain.begin(), chain.end(), i) != chain.end()) {
                std::string cycle;
                std::size_t j = i;
                do {
                    cycle += "\"" + scene_.objects[j].name + "\" -> ";
                    j = *scene_.objects[j].parent;
                } while (j != i);
                cycle += "\"" + scene_.objects[i].name + "\"";
                for (const ParentReference& ref : parents_)
                    if (ref.child == i) context_.diagnostics.error(ref.where, ref.path, "parents form a cycle: " + cycle);
                for (std::size_t c : chain) scene_.objects[c].parent.reset();  // evaluate nothing circular
            }
            for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
                state[*it] = 2;
                scene_.evaluationOrder.push_back(*it);
            }
        }
    }

    void resolveFrameCount() {
        Output& out = scene_.output;
        bool anyAnimated = false, allEndless = true;
        double lastKey = 0, slowestTurn = 0;
        for (const Object& o : scene_.objects) {
            if (!o.track.animated()) continue;
            anyAnimated = true;
            allEndless = allEndless && o.track.endless();
            if (!o.track.keys.empty()) lastKey = std::max(lastKey, o.track.keys.back().time);
            if (o.track.spin && o.track.spin->speed != 0)
                slowestTurn = std::max(slowestTurn, 2 * std::numbers::pi / std::abs(o.track.spin->speed));
        }
        const bool seamless = anyAnimated && allEndless;
        double frames = 1;
        if (framesGiven_) frames = double(*framesGiven_);
        else if (durationGiven_) frames = double(frameCountForDuration(*durationGiven_, out.fps, seamless));
        else if (lastKey > 0) frames = double(frameCountForDuration(lastKey, out.fps, seamless));
        else if (slowestTurn > 0) frames = double(frameCountForDuration(slowestTurn, out.fps, true));
        if (frames > double(Limits::maxFrames)) {
            context_.diagnostics.error({context_.file, 0, 0}, "output",
                                       "the animation would have " + std::to_string(std::llround(frames)) +
                                           " frames; at most " + std::to_string(Limits::maxFrames) + " are allowed");
            return;
        }
        out.frameCount = std::max<std::int64_t>(1, std::llround(frames));
    }

    LoadContext& context_;
    std::string base_;
    const ReadPolicy& policy_;
    Scene scene_;
    std::optional<std::int64_t> framesGiven_;
    std::optional<double> durationGiven_;
    std::map<std::string, std::shared_ptr<const Mesh>> meshes_;
    std::map<std::string, std::size_t> names_;
    std::vector<ParentReference> parents_;
    std::size_t triangles_ = 0;
    bool reportedTriangles_ = false;
};
}  // namespace

LoadResult loadSceneText(std::string_view text, const std::string& file, const std::string& baseDirectory,
                         const LoadOptions& options) {
    LoadResult result;
    LoadContext context{file, result.diagnostics};
    ReadPolicy policy;
    for (const std::string& folder : options.allowRead)
        if (auto problem = policy.allow(folder)) result.diagnostics.error({file, 0, 0}, "", *problem);
    // The scene's own folder; a folder that does not exist simply allows nothing.
    (void)policy.allow(baseDirectory);
    if (result.diagnostics.hasErrors()) return result;
    toml::table root;
    try {
        root = toml::parse(text, file);
    } catch (const toml::parse_error& e) {
        result.diagnostics.error(locate(context, e.source()), "", "not valid TOML: " + std::string(e.description()));
        return result;
    }
    Loader loader(context, baseDirectory, policy);
    auto scene = loader.load(root);
    if (scene) {
        scene->file = file;
        scene->name = std::filesystem::path(file).stem().string();
        result.scene = std::move(scene);
    }
    return result;
}

LoadResult loadSceneFile(const std::string& path, const LoadOptions& options) {
    std::string error;
    // The user named this file, so it is read wherever it is; symlinks are
    // followed to it, but it must be a regular file of bounded size.
    std::error_code ec;
    const std::filesystem::path canonical = std::filesystem::canonical(path, ec);
    std::optional<std::string> text;
    if (ec) error = "cannot open the scene file: " + ec.message();
    else text = readWholeFile(canonical, kMaxSceneFileBytes, error);
    if (!text) {
        LoadResult result;
        result.diagnostics.error({path, 0, 0}, "", error);
        return result;
    }
    const std::string parent = std::filesystem::path(path).parent_path().string();
    return loadSceneText(*text, path, parent.empty() ? "." : parent, options);
}

}  // namespace versor::scene
