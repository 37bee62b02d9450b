// The scene loader: TOML text -> a validated Scene, or every error found.
#include "versor/io/mesh_formats.hpp"
#include "versor/io/scene_loader.hpp"
#include "versor/io/scene_table.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <numbers>
#include <sstream>
#include <tuple>

#include "toml/rotation_forms.hpp"
#include "versor/io/key_file.hpp"
#include "versor/overlays/overlays.hpp"
#include "toml/toml_nesting.hpp"
#include "toml/toml_reader.hpp"
#include "gltf/gltf_scene.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/content_hash.hpp"
#include "versor/base/number_parsing.hpp"
#include "versor/quat/rotation.hpp"
#include "versor/scene/animation.hpp"
#include "versor/scene/frames.hpp"
#include "versor/scene/names.hpp"
#include "versor/sequence/frames.hpp"

namespace versor::io {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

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

// The scene's name, which is also its default output folder under out/: one
// plain path component. "...toml" has the stem "..", which would write into
// the current folder; leading dots and control characters are dropped.
}  // namespace

std::string detail::outputNameFor(const std::string& file) {
    std::string name = std::filesystem::path(file).stem().string();
    name.erase(0, name.find_first_not_of('.'));
    std::string clean;
    for (const char c : name) clean += static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? '_' : c;
    return clean.empty() ? "scene" : clean;
}

namespace {

class Loader {
public:
    Loader(LoadContext& context, std::string baseDirectory, const base::ReadPolicy& policy, std::optional<double> fps,
           const std::map<std::string, MeshArrays>& meshArrays)
        : context_(context), base_(std::move(baseDirectory)), policy_(policy), fpsOverride_(fps), meshArrays_(meshArrays) {}

    std::optional<Scene> load(const toml::table& root) {
        const TableReader top(context_, root, "", {"scene", "output", "camera", "light", "object", "check"});
        if (const toml::table* t = top.subtable("scene")) loadSceneTable(TableReader(context_, *t, "scene", {"frame", "body"}));
        if (const toml::table* t = top.subtable("check")) loadCheck(TableReader(context_, *t, "check",
            withMetricKeys({}, {"frames", "ignore", "ignore_mask", "region"})));
        if (const toml::table* t = top.subtable("output")) loadOutput(TableReader(context_, *t, "output",
            {"size", "fps", "frames", "duration", "samples", "background", "label", "label_corner"}));
        if (const toml::table* t = top.subtable("camera")) loadCamera(TableReader(context_, *t, "camera",
            {"position", "target", "up", "fov", "projection", "height", "fit", "parent", "follow", "target_point"}));
        forEachTable(top, "light", [&](const TableReader& t) { loadLight(t); },
                     {"type", "direction", "color", "intensity"});
        forEachTable(top, "object", [&](const TableReader& t) { loadObject(t); },
                     {"name", "mesh", "asset", "animation", "time_offset", "speed", "color", "position", "scale", "pivot",
                      "parent", "orient", "rotation", "spin", "keys", "loop", "interp", "ease", "shading", "show", "trail",
                      "position_interp", "frame", "body"});
        resolveParents();
        resolveLabel();
        applyFrames();
        resolveCameraObjects();
        resolveFrameCount();
        resolveCheckedFrames();
        warnOfRegionsPastTheEnd();
        if (!context_.diagnostics.hasErrors()) checkWorldExtent();
        if (context_.diagnostics.hasErrors()) return std::nullopt;
        overlays::addOverlayObjects(scene_);
        return std::move(scene_);
    }

    Scene& scene() { return scene_; }

private:
    template <class Load>
    void forEachTable(const TableReader& parent, std::string_view key, Load load,
                      const std::vector<std::string_view>& allowed) {
        const toml::node* n = parent.node(key);
        if (!n) return;
        const toml::array* array = n->as_array();
        if (!array || !array->is_array_of_tables()) {
            parent.error(key, "expected an array of tables ([[" + std::string(key) + "]]), found " + describe(*n));
            return;
        }
        const std::size_t limit = key == "object"   ? base::Limits::maxObjects
                                  : key == "light"  ? base::Limits::maxLights
                                  : key == "region" ? base::Limits::maxCheckRegions
                                                    : array->size();
        if (array->size() > limit) {
            parent.error(key, "at most " + std::to_string(limit) + " " + std::string(key) + "s in a scene, found " +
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
                t.error(key, "colour components lie in 0..1, found " + base::roundTripText(v));
                return std::nullopt;
            }
        return c;
    }

    void loadOutput(const TableReader& t) {
        Output& out = scene_.output;
        if (const auto size = t.numbers("size", {2})) {
            const double w = (*size)[0], h = (*size)[1];
            if (w != std::floor(w) || h != std::floor(h) || w < 1 || h < 1 || w > base::Limits::maxSide || h > base::Limits::maxSide)
                t.error("size", "expected [width, height] in whole pixels from 1 to " + std::to_string(base::Limits::maxSide) +
                                    ", found [" + std::to_string(w) + ", " + std::to_string(h) + "]");
            else if (w * h > double(base::Limits::maxPixels))
                t.error("size", "at most " + std::to_string(base::Limits::maxPixels) + " pixels a frame (8192 x 8192)");
            else
                out.width = int(w), out.height = int(h);
        }
        if (const auto fps = t.number("fps", 0, base::Limits::maxFps, true)) out.fps = *fps;
        keyFps_ = out.fps;
        if (t.has("frames") && t.has("duration")) t.error("duration", "give frames or duration, not both");
        if (const auto frames = t.integer("frames", 1, base::Limits::maxFrames)) {
            framesGiven_ = *frames;
            framesSetBy_ = {t.where("frames"), t.pathOf("frames"), "[output] frames at the scene's fps"};
        }
        if (const auto duration = t.number("duration", 0, 1e7, true)) {
            durationGiven_ = *duration;
            lengthSetBy_ = {t.where("duration"), t.pathOf("duration"), "[output] duration"};
        }
        if (const auto samples = t.integer("samples", 1, base::Limits::maxSamples)) {
            if ((*samples & (*samples - 1)) != 0) t.error("samples", "expected 1, 2, 4, 8 or 16 samples, found " + std::to_string(*samples));
            else out.samples = int(*samples);
        }
        if (const auto bg = color(t, "background", true)) {
            for (std::size_t i = 0; i < bg->size(); ++i) out.background[i] = (*bg)[i];
            if (bg->size() == 3) out.background[3] = 1;
        }
        loadLabel(t);
    }

    // [output] label and label_corner. The label's fields name objects, so
    // it is parsed once they are loaded (resolveLabel).
    void loadLabel(const TableReader& t) {
        const auto corner = t.choice("label_corner", {"top-left", "top-right", "bottom-left", "bottom-right"});
        if (t.has("label_corner") && !t.has("label")) t.warning("label_corner", "has no label to place; add label = \"...\"");
        const auto text = t.string("label");
        if (!text) return;
        labelSource_ = {t.where("label"), t.pathOf("label"), *text};
        const toml::source_region& region = t.node("label")->source();
        // A one-line string without escapes spans its text and its two
        // quotes: then a fault's column is exact, otherwise the string's start.
        labelExactColumns_ = region.begin.line == region.end.line && region.end.column - region.begin.column == text->size() + 2;
        FrameLabel& label = scene_.output.label.emplace();
        label.source = *text;
        if (corner) label.corner = *parseLabelCorner(*corner);
    }

    void resolveLabel() {
        if (!scene_.output.label) return;
        std::vector<std::string> names;
        for (const Object& o : scene_.objects) names.push_back(o.overlayOf ? std::string() : o.name);
        ParsedLabel parsed = parseLabel(labelSource_.text, names);
        for (const LabelProblem& p : parsed.problems) {
            base::SourceLocation at = labelSource_.where;
            if (labelExactColumns_) at.column += std::uint32_t(1 + p.offset);
            context_.diagnostics.error(at, labelSource_.path, p.message);
        }
        scene_.output.label->pieces = std::move(parsed.pieces);
    }

    // A [check] or [[check.region]] table's keys: `before`, the metrics', `after`.
    static std::vector<std::string_view> withMetricKeys(std::vector<std::string_view> before,
                                                        const std::vector<std::string_view>& after) {
        for (const CheckMetricInfo& info : kCheckMetrics) before.push_back(info.key);
        before.insert(before.end(), {"antialiasing", "metric"});
        before.insert(before.end(), after.begin(), after.end());
        return before;
    }

    // The tolerances of [check] or a [[check.region]], each with where it was written.
    template <class Settings>
    static ToleranceSources tolerancesOf(const TableReader& t, Settings& settings) {
        ToleranceSources sources;
        for (const CheckMetric m : kAllCheckMetrics) {
            const CheckMetricInfo& info = infoOf(m);
            fieldOf(settings, m) = t.number(info.key, info.low, info.high);
            if (t.has(info.key)) sources[std::size_t(m)] = t.where(info.key);
        }
        settings.antialiasing = t.choice("antialiasing", kAntialiasingModes);
        settings.metric = t.choice("metric", kCompareMetrics);
        if (t.has("antialiasing")) settings.antialiasingWhere = t.where("antialiasing");
        if (t.has("metric")) settings.metricWhere = t.where("metric");
        return sources;
    }

    void loadCheck(const TableReader& t) {
        CheckSettings& c = scene_.check;
        c.toleranceSources = tolerancesOf(t, c);
        if (const toml::node* n = t.node("frames")) {
            if (const auto* text = n->as_string()) {
                c.framesText = text->get();
                checkFramesWhere_ = t.where("frames");
            } else {
                t.error("frames", "expected a frame list such as \"0-119:10\" or \"0,12,24\", found " + describe(*n));
            }
        }
        if (const toml::node* n = t.node("ignore")) loadIgnore(t, *n);
        if (const auto mask = maskFile(t, "mask image", "ignore_mask")) {
            c.ignoreMask = *mask;
            c.ignoreMaskSource = {t.where("ignore_mask"), t.pathOf("ignore_mask")};
        }
        forEachTable(t, "region", [&](const TableReader& r) { loadRegion(r); },
                     withMetricKeys({"rect", "mask", "frames", "ignore"}, {}));
    }

    // [[check.region]]: a part of the frame (a rectangle, a mask, or all of
    // it) on some frames (or all), judged by its own tolerances or ignored.
    void loadRegion(const TableReader& t) {
        CheckRegion r;
        r.source = {t.where(), t.path()};
        if (const toml::node* n = t.node("rect")) r.rect = pixelRect(*n, t.pathOf("rect"));
        if (const auto mask = maskFile(t, "mask image", "mask")) {
            r.mask = *mask;
            r.maskSource = {t.where("mask"), t.pathOf("mask")};
        }
        if (t.has("rect") && t.has("mask")) t.error("mask", "give a region a rect or a mask, not both");
        if (const toml::node* n = t.node("frames")) {
            if (const auto* i = n->as_integer()) {
                if (i->get() < 0 || i->get() >= base::Limits::maxFrames) t.error("frames", "expected a frame number from 0, found " + describe(*n));
                else r.frames = std::vector<base::FrameRange>{{i->get(), i->get()}};
            } else if (const auto* text = n->as_string()) {
                // The grammar of `render --frames`, read before the scene's
                // length is known: frames past its end are a warning
                // (warnOfRegionsPastTheEnd), not an error.
                if (auto frames = sequence::parseFrameList(text->get())) r.frames = std::move(*frames);
                else t.error("frames", frames.error().message);
            } else {
                t.error("frames", "expected a frame number or a frame list such as \"40-47\" or \"0,12,24-30:2\", found " + describe(*n));
            }
        }
        r.ignore = t.boolean("ignore").value_or(false);
        r.toleranceSources = tolerancesOf(t, r);
        if (r.ignore)
            for (const std::string_view key : withMetricKeys({}, {}))
                if (t.has(key)) t.warning(key, "has no effect in a region with ignore = true");
        scene_.check.regions.push_back(std::move(r));
    }

    // [check] frames, read once the scene's length is known: the grammar of
    // `render --frames`, every frame within the scene. An empty list would
    // compare nothing, so it is refused.
    void resolveCheckedFrames() {
        CheckSettings& c = scene_.check;
        if (checkFramesWhere_.line == 0) return;
        std::string error;
        if (c.framesText.empty()) {
            context_.diagnostics.error(checkFramesWhere_, "check.frames",
                                       "expected a frame list such as \"0-119:10\"; an empty list would compare no frame");
            return;
        }
        auto frames = sequence::selectFrameList(c.framesText, scene_.output.frameCount);
        if (!frames) context_.diagnostics.error(checkFramesWhere_, "check.frames", frames.error().message);
        else c.frames = std::move(*frames);
    }

    void warnOfRegionsPastTheEnd() {
        for (const CheckRegion& r : scene_.check.regions)
            if (r.frames && !r.frames->empty() && r.frames->front().first >= scene_.output.frameCount)
                context_.diagnostics.warning(r.source.where, r.source.path + ".frames",
                                             "applies to no frame: the scene has frames 0 to " +
                                                 std::to_string(scene_.output.frameCount - 1));
    }

    // A mask image named by `key`, resolved as mesh files are (within the
    // folders the scene may read); it is decoded when frames are compared.
    std::optional<std::string> maskFile(const TableReader& t, std::string_view what, std::string_view key) {
        const auto name = t.string(key);
        if (!name) return std::nullopt;
        const auto resolved = policy_.resolve(base_, *name);
        if (!resolved) {
            t.error(key, std::string(what) + ": " + resolved.error().message);
            return std::nullopt;
        }
        return resolved->string();
    }

    // ignore = [[x, y, width, height], ...]: whole pixels, each rectangle
    // within the largest frame versor draws.
    void loadIgnore(const TableReader& t, const toml::node& n) {
        const toml::array* array = n.as_array();
        if (!array) {
            t.error("ignore", "expected an array of rectangles [[x, y, width, height], ...], found " + describe(n));
            return;
        }
        if (array->size() > base::Limits::maxCheckRegions) {
            t.error("ignore", "at most " + std::to_string(base::Limits::maxCheckRegions) + " rectangles, found " + std::to_string(array->size()));
            return;
        }
        for (std::size_t i = 0; i < array->size(); ++i)
            if (const auto rect = pixelRect(*array->get(i), t.pathOf(indexed("ignore", i)))) {
                scene_.check.ignore.push_back(*rect);
                scene_.check.ignoreSources.push_back({locate(context_, array->get(i)->source()), t.pathOf(indexed("ignore", i))});
            }
    }

    // [x, y, width, height] in whole pixels from the top left.
    std::optional<PixelRect> pixelRect(const toml::node& element, const std::string& path) {
        const auto v = readNumbers(context_, element, path, {4});
        if (!v) return std::nullopt;
        const base::SourceLocation where = locate(context_, element.source());
        const auto whole = [](double x) { return x == std::floor(x); };
        constexpr double kMaxPixels = 1 << 20;
        if (!std::all_of(v->begin(), v->end(), whole)) {
            context_.diagnostics.error(where, path, "expected whole pixels [x, y, width, height]");
            return std::nullopt;
        }
        if ((*v)[0] < 0 || (*v)[1] < 0 || (*v)[0] > kMaxPixels || (*v)[1] > kMaxPixels) {
            context_.diagnostics.error(where, path, "x and y are pixels from the top left, 0 to 1048576");
            return std::nullopt;
        }
        if ((*v)[2] < 1 || (*v)[3] < 1 || (*v)[2] > kMaxPixels || (*v)[3] > kMaxPixels) {
            context_.diagnostics.error(where, path, "width and height must be 1 to 1048576 pixels");
            return std::nullopt;
        }
        return PixelRect{std::int64_t((*v)[0]), std::int64_t((*v)[1]), std::int64_t((*v)[2]), std::int64_t((*v)[3])};
    }

    void loadCamera(const TableReader& t) {
        Camera camera;
        camera.automatic = t.has("fit");
        if (camera.automatic) {
            if (const auto fit = t.number("fit", 0, 1, true)) camera.fit = *fit;
            // versor places an automatic camera itself, so nothing that places it may be written too.
            for (const char* key : {"position", "target", "up", "height"})
                if (t.has(key))
                    t.error(key, std::string(key) +
                                     " places the camera, but fit asks versor to frame the scene; write one or the other");
        }
        if (const auto v = t.point("position")) camera.position = *v;
        if (!loadCameraFollowing(t, camera))
            if (const auto v = t.point("target")) camera.target = *v;
        if (const auto v = t.direction("up", "the up vector")) camera.up = *v;
        if (const auto fov = t.number("fov", 0, 180, true)) {
            if (*fov >= 180) t.error("fov", "the vertical field of view must be below 180 degrees");
            else camera.fovDegrees = *fov;
        }
        if (const auto p = t.choice("projection", kProjections)) camera.projection = *p;
        if (const auto h = t.number("height", 0, 1e9, true)) camera.height = *h;
        if (t.has("height") && camera.projection != Projection::Orthographic)
            t.warning("height", "only applies with projection = \"orthographic\"");
        if (camera.automatic && camera.projection == Projection::Orthographic && t.has("fov"))
            t.warning("fov", "only applies with projection = \"perspective\"");
        const Vec3 view = camera.target - camera.position;
        if (camera.automatic || camera.targetObject) {
            // placed when the bounds are known, or aimed at an object each frame
        } else if (glm::length(view) < 1e-12) {
            t.error("target", "the camera's target is its position; there is no view direction");
        } else if (glm::length(glm::cross(glm::normalize(view), camera.up)) < 1e-9) {
            t.warning("up", "up is parallel to the view direction; versor picks another up vector");
        }
        scene_.camera = camera;
    }

    // --- Frames of data and cameras that follow (frames.hpp) -------------------

    // [scene] frame and body: the defaults of every object without a parent.
    void loadSceneTable(const TableReader& t) {
        if (const auto f = t.choice("frame", kDataFrames)) sceneFrame_ = *f;
        if (const auto b = t.choice("body", kBodyAxes)) sceneBody_ = *b;
    }

    // An object's own `frame` and `body`; applied once parents are known.
    void readObjectFrame(const TableReader& t, std::size_t index) {
        FrameChoice& c = frameChoices_[index];
        c.frame = t.choice("frame", kDataFrames);
        c.body = t.choice("body", kBodyAxes);
        if (t.has("frame") && t.has("asset")) t.warning("frame", "a glTF asset is Y-up; frame turns the object that holds it, with its nodes");
    }

    // Each object's data into versor's axes. An object without a parent takes
    // the [scene] defaults; a child's data are in its parent's axes, so it
    // converts only what it names itself.
    void applyFrames() {
        for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
            Object& o = scene_.objects[i];
            const auto it = frameChoices_.find(i);
            const FrameChoice own = it != frameChoices_.end() ? it->second : FrameChoice{};
            const bool top = !o.parent;
            o.frame = own.frame.value_or(top ? sceneFrame_ : DataFrame::YUp);
            o.body = own.body ? own.body : top ? sceneBody_ : std::nullopt;
            applyFrame(o, worldFromFrame(o.frame), bodyFromModel(o.body));
        }
        // The scene's frame holds for what is placed in the world's axes: a
        // camera without a parent, a chase camera's offsets (follow =
        // "position"; one that turns with its parent is in the parent's axes)
        // and the lights. An up left unwritten is the world's up, whatever the frame.
        const glm::dmat3 w = worldFromFrame(sceneFrame_);
        if (Camera* c = scene_.camera ? &*scene_.camera : nullptr; c && !c->automatic && (!cameraHasParent_ || c->follow == CameraFollow::Position)) {
            c->position = w * c->position;
            c->target = w * c->target;
            if (cameraUpGiven_) c->up = w * c->up;
        }
        for (Light& l : scene_.lights) l.direction = w * l.direction;
    }

    // [camera] parent, follow, target = "name" and target_point; true when
    // `target` names an object (so it is not a point).
    bool loadCameraFollowing(const TableReader& t, Camera& camera) {
        cameraHasParent_ = t.has("parent");
        cameraUpGiven_ = t.has("up");
        if (const auto p = t.string("parent")) cameraRefs_.push_back({0, *p, t.where("parent"), "camera.parent"});
        if (const auto f = t.choice("follow", kCameraFollows)) camera.follow = *f;
        if (t.has("follow") && !t.has("parent")) t.error("follow", "follow says how the camera rides with its parent; give parent = \"name\" too");
        const toml::node* target = t.node("target");
        const bool named = target && target->is_string();
        if (named) cameraRefs_.push_back({1, target->as_string()->get(), t.where("target"), "camera.target"});
        if (const auto v = t.point("target_point")) camera.targetPoint = *v;
        if (t.has("target_point") && !named)
            t.error("target_point", "target_point is a point on the object target names; write target = \"name\" too (or target = [x, y, z])");
        if (camera.automatic)
            for (const char* key : {"parent", "follow", "target_point"})
                if (t.has(key)) t.error(key, std::string(key) + " places the camera, but fit asks versor to frame the scene; write one or the other");
        return named;
    }

    void resolveCameraObjects() {
        std::vector<std::string> names;
        for (const auto& [name, index] : names_) names.push_back(name);
        for (const ParentReference& ref : cameraRefs_) {
            const auto it = names_.find(ref.name);
            if (it == names_.end()) {
                std::string message = "no object is named \"" + base::printable(ref.name) + "\"";
                if (const auto guess = closestMatch(ref.name, names)) message += "; did you mean \"" + *guess + "\"?";
                context_.diagnostics.error(ref.where, ref.path, message);
                continue;
            }
            if (!scene_.camera) continue;
            if (ref.child == 0) scene_.camera->parent = it->second;
            else scene_.camera->targetObject = it->second;
        }
    }

    void loadLight(const TableReader& t) {
        Light light;
        if (const auto type = t.choice("type", kLightTypes)) light.type = *type;
        if (const auto d = t.direction("direction", "a light direction")) light.direction = *d;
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
        if (!n) return nullptr;  // a group: a transform for its children, drawing nothing
        BuiltinParameters parameters;
        std::string name;
        if (n->is_table()) {
            const TableReader m(context_, *n->as_table(), t.pathOf("mesh"), {"shape", "subdivisions", "segments", "rings", "minor_radius"});
            const auto shape = m.choice("shape", builtinMeshNames());
            if (!m.has("shape")) m.missing("shape", "the built-in shape: " + joinBuiltins());
            if (!shape) return nullptr;
            name = *shape;
            if (const auto v = m.integer("subdivisions", 0, base::Limits::maxSubdivisions)) parameters.subdivisions = int(*v);
            if (const auto v = m.integer("segments", 3, base::Limits::maxSegments)) parameters.segments = int(*v);
            if (const auto v = m.integer("rings", 2, base::Limits::maxSegments)) parameters.rings = int(*v);
            if (const auto v = m.number("minor_radius", 0, 1, true)) parameters.minorRadius = *v;
        } else if (const auto s = t.string("mesh")) {
            name = *s;
        } else {
            return nullptr;
        }
        written = name;
        if (const auto arrays = meshArrays_.find(name); arrays != meshArrays_.end()) {
            // A scene built in code: the mesh came as arrays, under this name.
            std::string error;
            auto made = meshFromArrays(arrays->second.positions, arrays->second.triangles, "the arrays",
                                       base::Limits::maxTriangles - std::min(triangles_, base::Limits::maxTriangles), error);
            if (!made) {
                t.error("mesh", error);
                return nullptr;
            }
            auto mesh = std::make_shared<const Mesh>(std::move(*made));
            return withinBudget(t, mesh->triangleCount()) ? mesh : nullptr;
        }
        const bool builtin = isBuiltinMesh(name);
        std::string cacheKey = name;
        std::filesystem::path file;
        if (builtin) {
            // Keyed by what shapes it alone, so a cube with segments = 7 is the one cube.
            parameters = relevantParameters(name, parameters);
            cacheKey += "/" + std::to_string(parameters.subdivisions) + "/" + std::to_string(parameters.segments) + "/" +
                        std::to_string(parameters.rings) + "/" + base::roundTripText(parameters.minorRadius);
            // Counted before it is generated: thirty large spheres must not be made to learn they are too many.
            if (!withinBudget(t, builtinTriangleCount(name, parameters))) return nullptr;
        } else {
            const auto resolved = policy_.resolve(base_, name);
            if (!resolved) {
                std::string message = "no built-in mesh named \"" + base::printable(name) + "\", and as a mesh file: " + resolved.error().message;
                if (const auto guess = closestMatch(name, builtinMeshNames())) message += "; did you mean \"" + *guess + "\"?";
                t.error("mesh", message);
                return nullptr;
            }
            file = *resolved;
            cacheKey = file.string();
        }
        if (const auto it = meshes_.find(cacheKey); it != meshes_.end())
            return builtin || withinBudget(t, it->second->triangleCount()) ? it->second : nullptr;
        std::shared_ptr<const Mesh> mesh;
        if (builtin) {
            mesh = std::make_shared<const Mesh>(makeBuiltinMesh(name, parameters));
        } else {
            std::string error;
            auto read = readMeshFile(file, policy_, base::Limits::maxTriangles - std::min(triangles_, base::Limits::maxTriangles), error);
            if (!read) {
                t.error("mesh", "cannot use the mesh file: " + error);  // the reader's message names the file
                return nullptr;
            }
            mesh = std::make_shared<const Mesh>(std::move(*read));
            if (!withinBudget(t, mesh->triangleCount())) return nullptr;
        }
        meshes_.emplace(cacheKey, mesh);
        return mesh;
    }

    // Adds an object's triangles to the scene's count; false (reported once)
    // when the scene goes past Limits::maxTriangles.
    bool withinBudget(const TableReader& t, std::size_t triangles) {
        triangles_ += triangles;
        if (triangles_ <= base::Limits::maxTriangles) return true;
        if (!reportedTriangles_) {
            reportedTriangles_ = true;
            t.error("mesh", "the scene has more than " + std::to_string(base::Limits::maxTriangles) + " triangles (" +
                                std::to_string(triangles_) + " with this object's " + std::to_string(triangles) + ")");
        }
        return false;
    }

    static std::string joinBuiltins() {
        std::string out;
        for (const auto& n : builtinMeshNames()) out += (out.empty() ? "" : ", ") + n;
        return out;
    }

    std::optional<Interpolation> interpolation(const TableReader& t) {
        return t.choice("interp", kInterpolations);
    }

    std::optional<Easing> easing(const TableReader& t) {
        const auto s = t.string("ease");
        if (!s) return std::nullopt;
        auto e = Easing::parse(*s);
        if (!e) {
            t.error("ease", e.error().message + ", found \"" + *s + "\"");
            return std::nullopt;
        }
        return *std::move(e);
    }

    void loadObject(const TableReader& t) {
        Object object;
        const std::size_t index = scene_.objects.size();
        objectWhere_.push_back(t.where());
        objectPath_.push_back(t.path());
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
        if (const auto p = t.point("position")) object.position = *p;
        if (const toml::node* s = t.node("scale")) {
            if (s->is_number()) {
                if (const auto v = t.number("scale")) object.scale = Vec3(*v);
            } else if (const auto v = t.vec3("scale")) {
                object.scale = *v;
            }
            if (object.scale.x == 0 || object.scale.y == 0 || object.scale.z == 0) {
                t.error("scale", "a scale of 0 flattens the object to nothing");
                object.scale = Vec3(1);
            }
            for (int i = 0; i < 3; ++i)
                if (std::abs(object.scale[i]) > base::Limits::maxScale || std::abs(object.scale[i]) < 1 / base::Limits::maxScale) {
                    t.error("scale", "scale factors lie within 1e-06 to 1e+06 in size, found " + std::to_string(object.scale[i]));
                    object.scale = Vec3(1);
                    break;
                }
        }
        if (const toml::node* p = t.node("pivot")) {
            if (p->is_string()) {
                if (p->as_string()->get() != "center") t.error("pivot", "expected [x, y, z] or \"center\", found " + describe(*p));
                else if (object.mesh) object.pivot = object.mesh->bounds.center();
                else if (!t.has("mesh")) t.error("pivot", "an object without a mesh has no centre; give the pivot as [x, y, z]");
            } else if (const auto v = t.point("pivot")) {
                object.pivot = *v;
            }
        }
        if (const auto parent = t.string("parent")) parents_.push_back({index, *parent, t.where("parent"), t.pathOf("parent")});
        if (t.has("orient"))
            if (const auto r = readRotationTable(context_, t, "orient")) object.orient = r->rotation;
        if (const auto s = t.choice("shading", kShadings)) object.shading = *s;
        if (const auto l = t.choice("loop", kLoopModes)) object.track.loop = *l;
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
            const auto axis = s.direction("axis", "a spin axis");
            const auto speed = s.number("speed");
            if (axis && speed) object.track.spin = Spin{*axis, *speed * kDegree};
            if (speed) spinSpeeds_.push_back({index, s.where("speed"), s.pathOf("speed")});
        }
        if (const toml::node* k = t.node("keys"); k && k->is_table()) loadKeyFile(t, object, interp);
        else if (k) loadKeys(t, object, interp, ease);
        if (t.has("position_interp") && !(t.node("keys") && t.node("keys")->is_array()))
            t.warning("position_interp", "only applies to [[object.keys]] with positions (a data file takes it in keys = { ... })");
        for (std::string_view key : {"loop", "interp", "ease"})
            if (t.has(key) && !t.has("keys")) t.warning(key, "only applies to keys; this object has none");
        if (t.has("asset") && t.has("mesh")) t.error("asset", "give an object a mesh or an asset, not both");
        for (std::string_view key : {"animation", "time_offset", "speed"})
            if (t.has(key) && !t.has("asset")) t.warning(key, "only applies to an asset; this object has none");
        readObjectFrame(t, index);
        if (t.has("show")) loadShow(t, object);
        if (const toml::table* trail = t.subtable("trail")) {
            const TableReader tr(context_, *trail, t.pathOf("trail"), {"point"});
            if (!tr.has("point")) tr.missing("point", "the traced point [x, y, z], in the mesh's coordinates");
            else if (const auto p = tr.point("point")) object.trailPoint = *p;
            if (!object.showTrail) t.warning("trail", "only applies with show = [\"trail\"]");
        }
        scene_.objects.push_back(std::move(object));
        if (t.has("asset") && !t.has("mesh")) placeAsset(t, index);
    }

    // asset = "robot.glb": the glTF asset's node tree as this object's
    // children, named "<object>/<node>", its animation (`animation`, else the
    // first) starting at `time_offset` seconds and played at `speed`.
    void placeAsset(const TableReader& t, std::size_t group) {
        const auto written = t.string("asset");
        const double start = t.number("time_offset", -1e9, 1e9).value_or(0);
        const double speed = t.number("speed", 0, 1e6, true).value_or(1);
        const std::string animation = t.string("animation").value_or("");
        if (!written) return;
        const auto file = policy_.resolve(base_, *written);
        if (!file) {
            t.error("asset", "the glTF asset: " + file.error().message);
            return;
        }
        std::string extension = file->extension().string();
        std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (extension != ".gltf" && extension != ".glb") {
            t.error("asset", "expected a glTF asset, a .gltf or .glb file (a mesh of another format goes in `mesh`)");
            return;
        }
        const auto bytes = base::readWholeFile(*file, base::kMaxAssetFileBytes);
        if (!bytes) {
            t.error("asset", bytes.error().message);
            return;
        }
        base::Diagnostics inner;
        const MeshSource source{.name = file->filename().string(), .folder = file->parent_path(), .policy = &policy_};
        auto imported = detail::importGltfObjects(*bytes, extension == ".glb", source, animation, start, speed,
                                                  base::Limits::maxTriangles - std::min(triangles_, base::Limits::maxTriangles), inner);
        // The asset's messages at the scene's line, each with the asset's own JSON path.
        for (const base::Diagnostic& d : inner.all()) {
            const std::string message = base::printable(*written) + ": " + (d.path.empty() ? "" : d.path + ": ") + d.message;
            if (d.severity == base::Severity::Error) t.error("asset", message);
            else t.warning("asset", message);
        }
        if (!imported) return;
        triangles_ += imported->triangles;
        if (scene_.objects.size() + imported->objects.size() > base::Limits::maxObjects) {
            t.error("asset", "its " + std::to_string(imported->objects.size()) + " nodes would make the scene more than " +
                                 std::to_string(base::Limits::maxObjects) + " objects");
            return;
        }
        const std::size_t base = scene_.objects.size();
        const std::string prefix = scene_.objects[group].name + "/";
        for (Object& o : imported->objects) {
            o.name = prefix + o.name;
            o.parent = o.parent ? base + *o.parent : group;
            if (o.skin) {  // its joints, numbered within the asset, are now the scene's objects from `base`
                auto skin = std::make_shared<Skin>(*o.skin);
                for (std::size_t& j : skin->joints) j += base;
                o.skin = std::move(skin);
            }
            names_.emplace(o.name, scene_.objects.size());  // the first of equal names can be a parent
            objectWhere_.push_back(t.where("asset"));
            objectPath_.push_back(t.pathOf("asset"));
            scene_.objects.push_back(std::move(o));
        }
        if (imported->end > assetEnd_) {
            assetEnd_ = imported->end;
            assetEndSource_ = {t.where("asset"), t.pathOf("asset"), "the asset's last key"};
        }
    }

    // show = ["axes", "axis", "trail", "ghosts"]: the overlays drawn with the object (overlays.hpp).
    void loadShow(const TableReader& t, Object& object) {
        static constexpr const char* kAllowed = "\"axes\", \"axis\", \"trail\" or \"ghosts\"";
        const toml::array* list = t.node("show")->as_array();
        if (!list) {
            t.error("show", std::string("expected a list of overlay names such as [\"axes\", \"trail\"], found ") + describe(*t.node("show")));
            return;
        }
        for (std::size_t i = 0; i < list->size(); ++i) {
            const toml::node& item = *list->get(i);
            const std::string path = t.pathOf("show") + "[" + std::to_string(i) + "]";
            const base::SourceLocation where = locate(context_, item.source());
            const auto* name = item.as_string();
            if (!name) {
                context_.diagnostics.error(where, path, std::string("expected the name of an overlay, ") + kAllowed + ", found " + describe(item));
            } else if (name->get() == "axes") {
                if (!object.showAxes && withinBudget(t, builtinTriangleCount("axes", {}))) object.showAxes = true;
            } else if (name->get() == "axis") {
                object.showAxis = true;
            } else if (name->get() == "trail") {
                object.showTrail = true;
            } else if (name->get() == "ghosts") {
                object.showGhosts = true;
            } else {
                context_.diagnostics.error(where, path, "unknown overlay \"" + base::printable(name->get()) + "\"; expected " + kAllowed);
            }
        }
    }

    void loadKeys(const TableReader& t, Object& object, Interpolation interp, const Easing& ease) {
        const toml::node* n = t.node("keys");
        const toml::array* array = n->as_array();
        if (!array || !array->is_array_of_tables() || array->empty()) {
            t.error("keys", "expected one or more [[object.keys]] tables, found " + describe(*n));
            return;
        }
        if (array->size() > base::Limits::maxKeysPerObject) {
            t.error("keys", "at most " + std::to_string(base::Limits::maxKeysPerObject) + " keys an object");
            return;
        }
        bool ok = true;
        std::vector<Vec3> positions;
        std::optional<std::size_t> firstWithPosition, firstWithoutPosition;
        for (std::size_t i = 0; i < array->size(); ++i) {
            const TableReader k(context_, *array->get(i)->as_table(), t.pathOf(indexed("keys", i)),
                                {"time", "frame", "interp", "ease", "turns", "position", VERSOR_ROTATION_KEYS});
            Key key;
            key.path = k.path();
            key.where = k.where();
            key.interp = interp;
            key.ease = ease;
            if (k.has("time") && k.has("frame")) k.error("frame", "give time or frame, not both");
            else if (!k.has("time") && !k.has("frame")) k.missing("time", "the key's time in seconds (or frame = N)");
            std::optional<double> time = k.number("time", -1e9, 1e9);
            if (const auto frame = k.integer("frame", 0, base::Limits::maxFrames)) time = double(*frame) / keyFps_;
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
            if (k.has("position")) {
                const auto p = k.point("position");
                if (!p) ok = false;
                positions.push_back(p.value_or(Vec3{}));
                if (!firstWithPosition) firstWithPosition = i;
            } else if (!firstWithoutPosition) {
                firstWithoutPosition = i;
            }
            if (time && !object.track.keys.empty() && ok && key.time <= object.track.keys.back().time) {
                const Key& previous = object.track.keys.back();
                context_.diagnostics.error(k.where(k.has("time") ? "time" : "frame"), key.path,
                                           "time " + base::roundTripText(key.time) + " s is not after the time " +
                                               base::roundTripText(previous.time) + " s of " + previous.path +
                                               "; key times must strictly increase");
                ok = false;
            }
            object.track.keys.push_back(std::move(key));
        }
        // Positions on keys: the object moves along them as it turns, so
        // every key gives one (or none does); they play once, as a path
        // from a data file does.
        if (firstWithPosition) {
            const std::string firstPath = t.pathOf(indexed("keys", *firstWithPosition));
            const auto firstError = [&](const std::string& message) {
                const toml::node* position = array->get(*firstWithPosition)->as_table()->get("position");
                context_.diagnostics.error(locate(context_, position->source()), firstPath + ".position", message);
                ok = false;
            };
            if (firstWithoutPosition) {
                context_.diagnostics.error(locate(context_, array->get(*firstWithoutPosition)->source()), t.pathOf(indexed("keys", *firstWithoutPosition)),
                                           "missing position; " + firstPath + " gives one, so every key must (the object moves along them)");
                ok = false;
            }
            if (t.has("position")) firstError("the keys give the object's position; remove the object's own position");
            if (object.track.loop != LoopMode::Hold)
                firstError("a path on keys plays once; loop = \"" + std::string(nameOf(object.track.loop)) +
                           "\" applies to rotations alone, so remove loop or the keys' positions");
        }
        Interpolation positionInterp = Interpolation::Linear;
        if (const auto i = t.choice("position_interp", {"linear", "cubic", "step"}))
            positionInterp = *i == "cubic" ? Interpolation::Cubic : *i == "step" ? Interpolation::Step : Interpolation::Linear;
        if (t.has("position_interp") && !firstWithPosition) t.warning("position_interp", "only applies to keys with a position");
        if (ok && firstWithPosition) {
            std::vector<double> times;
            for (const Key& key : object.track.keys) times.push_back(key.time);
            object.translationCurve = std::make_shared<const Vec3Curve>(pathCurve(times, positions, positionInterp, t.pathOf("keys")));
        }
        if (ok) prepareTrack(object.track, context_.diagnostics);
        else object.track.keys.clear();
    }

    // keys = { file = "imu.csv", time = "t", wxyz = ["qw", "qx", "qy", "qz"], ... }
    void loadKeyFile(const TableReader& object, Object& target, Interpolation interp) {
        const TableReader t(context_, *object.node("keys")->as_table(), object.pathOf("keys"),
                            {"file", "format", "time", "time_unit", "rate", "wxyz", "xyzw", "euler", "order", "convention",
                             "axis", "angle", "unit", "signs", "interp", "time_offset", "time_scale", "time_origin", "range", "where",
                             "position", "position_scale", "position_interp"});
        KeyFileSpec spec;
        spec.interp = interp;
        bool ok = true;
        const auto fail = [&](std::string_view key, const std::string& message) {
            t.error(key, message);
            ok = false;
        };
        const auto file = t.string("file");
        if (!t.has("file")) t.missing("file", "the data file's path, relative to the scene");
        if (!file) ok = false;
        // The format follows the extension unless given.
        std::string format = "csv";
        if (file) {
            std::string extension = std::filesystem::path(*file).extension().string();
            std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
            if (extension == ".tsv" || extension == ".tab") format = "tsv";
            else if (extension == ".jsonl" || extension == ".ndjson") format = "jsonl";
        }
        if (const auto f = t.choice("format", {"csv", "tsv", "jsonl"})) format = *f;
        else if (t.has("format")) ok = false;
        spec.format = format == "tsv" ? KeyFileFormat::Tsv : format == "jsonl" ? KeyFileFormat::JsonLines : KeyFileFormat::Csv;

        if (t.has("time") == t.has("rate")) fail(t.has("time") ? "rate" : "time", "give a time column (time = \"t\") or a sample rate (rate = 100, in Hz), one of them");
        if (const auto c = t.string("time")) spec.timeColumn = *c;
        if (const auto r = t.number("rate", 0, 1e9, true)) spec.rate = *r;
        else if (t.has("rate")) ok = false;
        if (const auto u = t.choice("time_unit", {"s", "ms", "us", "ns"}))
            spec.unitsPerSecond = *u == "ms" ? 1e3 : *u == "us" ? 1e6 : *u == "ns" ? 1e9 : 1;
        else if (t.has("time_unit")) ok = false;
        if (t.has("time_unit") && t.has("rate")) t.warning("time_unit", "only applies to a time column");

        std::vector<std::string_view> forms;
        for (std::string_view form : {"wxyz", "xyzw", "euler", "axis"})
            if (t.has(form)) forms.push_back(form);
        if (forms.size() != 1) {
            fail(forms.empty() ? "wxyz" : forms[1], forms.empty() ? "name the rotation's columns: wxyz = [4 names], xyzw = [4 names], "
                                                                   "euler = [3 names] with order, or axis = [3 names] with angle = \"name\""
                                                                 : "give one rotation form; found both " + std::string(forms[0]) + " and " + std::string(forms[1]));
        } else {
            const std::string_view form = forms[0];
            spec.form = form == "wxyz" ? KeyColumns::Wxyz : form == "xyzw" ? KeyColumns::Xyzw : form == "euler" ? KeyColumns::Euler : KeyColumns::AxisAngle;
            const std::size_t count = form == "wxyz" || form == "xyzw" ? 4 : 3;
            if (const auto names = columnNames(t, form, count)) spec.columns = *names;
            else ok = false;
            if (form == "axis") {
                if (const auto a = t.string("angle")) spec.columns.push_back(*a);
                else if (!t.has("angle")) fail("angle", "missing; expected the name of the angle's column, which goes with axis");
                else ok = false;
            } else if (t.has("angle")) {
                fail("angle", "only applies with axis");
            }
            if (form == "euler") {
                if (!t.has("order")) fail("order", "missing; expected the Euler sequence of the columns, e.g. order = \"ZYX\"");
                else if (const auto text = t.string("order")) {
                    if (const auto order = parseEulerOrder(*text)) spec.order = *order;
                    else fail("order", "expected one of the 12 Euler sequences in upper case (XYZ ... ZYZ), with convention = \"intrinsic\" or \"extrinsic\"; found " + describe(*t.node("order")));
                }
                if (const auto c = t.choice("convention", {"intrinsic", "extrinsic"})) spec.convention = *parseEulerConvention(*c);
                else if (t.has("convention")) ok = false;
            } else {
                for (std::string_view key : {"order", "convention"})
                    if (t.has(key)) fail(key, "only applies with euler");
            }
            if (const auto u = t.choice("unit", {"deg", "rad"})) spec.radiansPerUnit = *u == "rad" ? 1.0 : kDegree;
            else if (t.has("unit")) ok = false;
            if (t.has("unit") && form != "euler" && form != "axis") t.warning("unit", "only applies to angles (euler or axis + angle)");
        }
        if (const auto s = t.choice("signs", {"shortest", "as-given"})) spec.keepSigns = *s == "as-given";
        else if (t.has("signs")) ok = false;
        if (const auto i = interpolation(t)) spec.interp = *i;
        if (const auto o = t.number("time_offset", -1e12, 1e12)) {
            spec.timeOffset = *o;
            spec.exactOffset = writtenNumber(*t.node("time_offset"), *o);
        }
        if (const auto origin = t.choice("time_origin", {"log", "first"})) spec.origin = *origin == "first" ? TimeOrigin::First : TimeOrigin::Log;
        else if (t.has("time_origin")) ok = false;
        if (t.has("time_origin") && !t.has("time")) t.warning("time_origin", "only applies to a time column");
        if (const auto s = t.number("time_scale", 0, 1e6, true)) spec.timeScale = *s;
        else if (t.has("time_scale")) ok = false;
        if (const auto r = t.numbers("range", {2})) {
            if (!((*r)[0] < (*r)[1])) fail("range", "expected [start, end] in the log's seconds with start before end");
            else spec.range = std::array<double, 2>{(*r)[0], (*r)[1]};
        }
        if (const toml::node* w = t.node("where")) {
            const toml::table* table = w->as_table();
            if (!table || table->empty()) fail("where", "expected a table of column = value, e.g. where = { vehicle = 2 }, found " + describe(*w));
            else ok = rowFilters(TableReader(context_, *table, t.pathOf("where"), keysOf(*table)), "", spec.where) && ok;
        }
        Interpolation positionInterp = Interpolation::Linear;
        if (t.has("position")) {
            if (const auto names = columnNames(t, "position", 3)) spec.positionColumns = *names;
            else ok = false;
            if (object.has("position")) fail("position", "the data file gives the object's position; remove the object's own position");
            // A path from a file plays once, as glTF's channels do: a loop would repeat the turning but not the path.
            if (target.track.loop != LoopMode::Hold)
                fail("position", "a path from a data file plays once; loop = \"" + std::string(nameOf(target.track.loop)) +
                                     "\" applies to rotations alone, so remove loop or the position columns");
        }
        if (const auto scale = t.number("position_scale", 0, 1e12, true)) spec.positionScale = *scale;
        else if (t.has("position_scale")) ok = false;
        if (const auto i = t.choice("position_interp", {"linear", "cubic", "step"}))
            positionInterp = *i == "cubic" ? Interpolation::Cubic : *i == "step" ? Interpolation::Step : Interpolation::Linear;
        else if (t.has("position_interp")) ok = false;
        for (std::string_view key : {"position_scale", "position_interp"})
            if (t.has(key) && !t.has("position")) t.warning(key, "only applies with position columns");
        if (object.has("ease")) object.warning("ease", "keys from a file are not eased");
        if (!ok) return;

        const auto resolved = policy_.resolve(base_, *file);
        if (!resolved) {
            t.error("file", "cannot use the data file: " + resolved.error().message);
            return;
        }
        const base::SourceLocation at = t.where("file");
        const KeyFileReport report{context_.diagnostics, base::printable(*file),
                                   t.pathOf("file") + " (" + at.file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ")"};
        auto samples = readKeyFile(*resolved, spec, report);
        if (!samples) return;
        samples->file = *file;
        if (!samples->positions.empty())
            target.translationCurve = std::make_shared<const Vec3Curve>(pathCurve(samples->times, samples->positions, positionInterp, t.pathOf("position")));
        samples->positions = {};
        target.track.samples = std::make_shared<const SampledRotations>(std::move(*samples));
        dataFiles_[scene_.objects.size()] = {at, t.pathOf("file"), "the data file's last sample time"};
    }

    // Positions at key or sample times as the object's translation curve: glTF's
    // LINEAR or STEP on the samples, or for cubic its CUBICSPLINE with
    // Catmull-Rom velocities (central differences over uneven times,
    // one-sided at the ends), which passes through every sample with a
    // continuous velocity.
    static Vec3Curve pathCurve(const std::vector<double>& times, const std::vector<Vec3>& p, Interpolation interp, std::string channel) {
        Vec3Curve curve;
        curve.times = times;
        curve.channel = std::move(channel);
        const std::size_t n = p.size();
        if (interp != Interpolation::Cubic || n < 2) {
            curve.interp = interp == Interpolation::Step ? CurveInterpolation::Step : CurveInterpolation::Linear;
            curve.values = p;
            return curve;
        }
        curve.interp = CurveInterpolation::CubicSpline;
        curve.values.reserve(3 * n);
        const auto& t = times;
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == n ? k : k + 1;
            const Vec3 velocity = (p[b] - p[a]) / (t[b] - t[a]);
            curve.values.insert(curve.values.end(), {velocity, p[k], velocity});
        }
        return curve;
    }

    static std::vector<std::string_view> keysOf(const toml::table& table) {
        std::vector<std::string_view> keys;
        for (const auto& [key, value] : table) keys.push_back(key.str());
        return keys;
    }

    // where = { vehicle = 2, mode = "auto", header.frame = "map" }: one
    // filter a value; a dotted key (a table in TOML) names a nested JSON
    // field by its path, as the rotation's columns do.
    bool rowFilters(const TableReader& w, const std::string& prefix, std::vector<RowFilter>& filters) {
        bool ok = true;
        for (const auto& [key, value] : w.table()) {
            const std::string column = prefix + std::string(key.str());
            RowFilter filter;
            filter.column = column;
            if (const auto* i = value.as_integer()) {
                filter.kind = RowFilter::Kind::Integer, filter.integer = i->get();
            } else if (const auto* f = value.as_floating_point()) {
                if (!std::isfinite(f->get())) {
                    w.error(key.str(), "expected a finite number for the column's cells to equal, found " + describe(value));
                    ok = false;
                    continue;
                }
                filter.kind = RowFilter::Kind::Number, filter.number = f->get();
            } else if (const auto* text = value.as_string()) {
                filter.kind = RowFilter::Kind::Text, filter.text = text->get();
            } else if (const auto* flag = value.as_boolean()) {
                filter.kind = RowFilter::Kind::Boolean, filter.text = flag->get() ? "true" : "false";
            } else if (const auto* nested = value.as_table(); nested && !nested->empty()) {
                ok = rowFilters(TableReader(context_, *nested, w.pathOf(key.str()), keysOf(*nested)), column + ".", filters) && ok;
                continue;
            } else {
                w.error(key.str(), "expected a number, a string, or true or false for the column's cells to equal, found " + describe(value));
                ok = false;
                continue;
            }
            filters.push_back(std::move(filter));
        }
        return ok;
    }

    // A number's digits as the scene wrote them, whole and fraction apart: a
    // double keeps -1700000000.123456789 only to 1.2e-7, its text exactly.
    // The value read when the text cannot be found again (or disagrees).
    ExactNumber writtenNumber(const toml::node& node, double value) const {
        const double whole = std::trunc(value);
        const ExactNumber fromValue{std::int64_t(whole), value - whole};
        const auto& begin = node.source().begin;
        std::string_view text = context_.text;
        for (std::uint32_t line = 1; line < begin.line && !text.empty(); ++line) {
            const auto newline = text.find('\n');
            text = newline == std::string_view::npos ? std::string_view() : text.substr(newline + 1);
        }
        if (begin.column < 1 || begin.column > text.size()) return fromValue;
        text = text.substr(begin.column - 1);
        std::string digits;
        for (const char c : text) {
            if (c == '_') continue;  // TOML's digit separator
            if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E')) break;
            digits += c;
        }
        if (!digits.empty() && digits.front() == '+') digits.erase(0, 1);  // from_chars takes no '+'
        const auto exact = parseExactNumber(digits);
        const std::optional<double> check = base::parseDouble(digits);
        if (!exact || !check || *check != value) return fromValue;
        return *exact;
    }

    std::optional<std::vector<std::string>> columnNames(const TableReader& t, std::string_view key, std::size_t count) {
        const toml::array* array = t.node(key)->as_array();
        if (!array || array->size() != count) {
            t.error(key, "expected an array of " + std::to_string(count) + " column names, found " + describe(*t.node(key)));
            return std::nullopt;
        }
        std::vector<std::string> names;
        for (std::size_t i = 0; i < count; ++i) {
            const toml::node& n = *array->get(i);
            if (!n.is_string() || n.as_string()->get().empty()) {
                context_.diagnostics.error(locate(context_, n.source()), t.pathOf(key) + "[" + std::to_string(i) + "]",
                                           "expected a column name, found " + describe(n));
                return std::nullopt;
            }
            names.push_back(n.as_string()->get());
        }
        return names;
    }

    struct ParentReference {
        std::size_t child;
        std::string name;
        base::SourceLocation where;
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

    // Where the animation's length comes from, for the message when it is too long.
    struct LengthSource {
        base::SourceLocation where;
        std::string path, what;
    };

    void resolveFrameCount() {
        Output& out = scene_.output;
        bool anyAnimated = false, allEndless = true;
        double lastKey = 0, slowestTurn = 0;
        LengthSource lastKeySource, slowestSpinSource;
        for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
            const Object& o = scene_.objects[i];
            if (!o.track.animated()) continue;
            anyAnimated = true;
            allEndless = allEndless && o.track.endless();
            if (!o.track.keys.empty() && o.track.keys.back().time > lastKey) {
                lastKey = o.track.keys.back().time;
                lastKeySource = {o.track.keys.back().where, o.track.keys.back().path, "the last key's time"};
            }
            if (o.track.samples && o.track.samples->times.back() > lastKey) {
                lastKey = o.track.samples->times.back();
                lastKeySource = dataFiles_.at(i);
            }
            if (o.track.spin && o.track.spin->speed != 0) {
                const double turn = 2 * std::numbers::pi / std::abs(o.track.spin->speed);
                if (turn > slowestTurn) {
                    slowestTurn = turn;
                    for (const SpinSpeed& sp : spinSpeeds_)
                        if (sp.object == i) slowestSpinSource = {sp.where, sp.path, "one turn of the slowest spin"};
                }
            }
        }
        if (assetEnd_ > 0) {  // a glTF animation plays once
            anyAnimated = true;
            allEndless = false;
            if (assetEnd_ > lastKey) lastKey = assetEnd_, lastKeySource = assetEndSource_;
        }
        const bool seamless = anyAnimated && allEndless;
        // A spin of 1e-300 degrees a second asks for more frames than any
        // integer holds; it meets the same limit as one of 1e-3.
        double frames = 1;
        LengthSource source;
        const auto count = [&](double duration, bool loops) { return frameCountForDuration(duration, out.fps, loops); };
        std::optional<double> end;  // the duration the count was derived from
        if (fpsOverride_) {
            // --fps: the same seconds at another rate; `frames = N` spans N
            // frames' worth of seconds at the scene's own rate.
            out.fps = *fpsOverride_;
            if (framesGiven_) {
                durationGiven_ = double(seamless ? *framesGiven_ : *framesGiven_ - 1) / keyFps_;
                lengthSetBy_ = framesSetBy_;
                if (*durationGiven_ > 0) framesGiven_.reset();
            }
        }
        if (framesGiven_) frames = double(*framesGiven_);
        else if (durationGiven_) frames = count(*durationGiven_, seamless), source = lengthSetBy_, end = *durationGiven_;
        else if (lastKey > 0) frames = count(lastKey, seamless), source = lastKeySource, end = lastKey;
        else if (slowestTurn > 0) frames = count(slowestTurn, true), source = slowestSpinSource;
        if (!(frames <= double(base::Limits::maxFrames))) {
            std::ostringstream n;
            if (frames < 1e15) n << std::llround(frames);
            else n << std::setprecision(3) << frames;
            // A log of epoch times starts long after 0 and lasts a short while.
            std::string hint;
            for (const auto& [i, file] : dataFiles_) {
                if (i >= scene_.objects.size() || !scene_.objects[i].track.samples) continue;  // an object that failed to load
                const auto& times = scene_.objects[i].track.samples->times;
                if (file.path == source.path && times.front() > times.back() - times.front())
                    hint = "; its times start at " + base::roundTripText(times.front()) +
                           " s, like epoch timestamps: time_origin = \"first\" counts them from the first row";
            }
            context_.diagnostics.error(source.where, source.path,
                                       source.what + " makes the animation " + n.str() + " frames long at " +
                                           std::to_string(std::llround(out.fps)) + " fps; at most " +
                                           std::to_string(base::Limits::maxFrames) +
                                           " are allowed (set [output] frames or duration to render part of it)" + hint);
            return;
        }
        out.frameCount = std::max<std::int64_t>(1, std::llround(frames));
        // ceil(D·fps) + 1 frames reach D or a little past it: the last shows the pose at D.
        if (end && !seamless) out.endTime = *end;
        // A log whose samples all come after the last frame never moves in
        // the render: epoch times without an offset, most often.
        const double lastFrameTime = out.timeOfFrame(out.frameCount - 1);
        for (const auto& [i, file] : dataFiles_) {
            if (i >= scene_.objects.size() || !scene_.objects[i].track.samples) continue;  // an object that failed to load
            const auto& times = scene_.objects[i].track.samples->times;
            if (times.size() > 1 && times.front() > lastFrameTime)
                context_.diagnostics.error(file.where, file.path,
                                           "every frame (t = 0 to " + base::roundTripText(lastFrameTime) +
                                               " s) falls before the data file's first sample, at " + base::roundTripText(times.front()) +
                                               " s, so the object never moves; set time_origin = \"first\" to count the log's "
                                               "times from its first row, or a time_offset that moves them into the render");
        }
    }

    // Every vertex must stay within maxWorldExtent of the origin in every
    // frame. Rotations keep lengths, so a bound over the hierarchy's scales
    // and offsets holds for the whole animation: an object's world transform
    // maps a point within r of its origin to within reach + scale·r.
    void checkWorldExtent() {
        struct Reach {
            double scale = 1, offset = 0;
        };
        std::vector<Reach> reach(scene_.objects.size());
        for (const std::size_t i : scene_.evaluationOrder) {
            const Object& o = scene_.objects[i];
            const Reach parent = o.parent ? reach[*o.parent] : Reach{};
            const LocalReach local = localReach(o);
            reach[i].scale = parent.scale * local.scale;
            reach[i].offset = parent.offset + parent.scale * local.offset;
            double meshRadius = 0;
            if (o.mesh)
                for (const glm::dvec3& corner : {o.mesh->bounds.min, o.mesh->bounds.max}) meshRadius = std::max(meshRadius, glm::length(corner));
            const double extent = reach[i].offset + reach[i].scale * meshRadius;
            if (!(extent <= base::Limits::maxWorldExtent) || !(reach[i].scale <= base::Limits::maxWorldExtent)) {
                // Digits enough that a reach a hair past the bound never reads as the bound.
                const base::FiguresBeside shown = base::figuresBeside(extent, base::Limits::maxWorldExtent, 3);
                context_.diagnostics.error(objectWhere_[i], objectPath_[i],
                                           "with its parents' scales and positions, \"" + base::printable(o.name) + "\" reaches " +
                                               shown.measured + " units from the origin; versor draws scenes within " + shown.limit);
                return;
            }
        }
    }

    LoadContext& context_;
    std::string base_;
    const base::ReadPolicy& policy_;
    Scene scene_;
    std::optional<std::int64_t> framesGiven_;
    std::optional<double> durationGiven_;
    std::optional<double> fpsOverride_;  ///< --fps
    double keyFps_ = 30;                 ///< the scene's own fps, for keys written as frame = N
    std::map<std::string, std::shared_ptr<const Mesh>> meshes_;
    const std::map<std::string, MeshArrays>& meshArrays_;
    std::map<std::string, std::size_t> names_;
    std::vector<ParentReference> parents_;
    struct FrameChoice {
        std::optional<DataFrame> frame;
        std::optional<BodyAxes> body;
    };
    std::map<std::size_t, FrameChoice> frameChoices_;  ///< by object index
    DataFrame sceneFrame_ = DataFrame::YUp;
    std::optional<BodyAxes> sceneBody_;
    std::vector<ParentReference> cameraRefs_;  ///< child 0: camera.parent, 1: camera.target
    bool cameraHasParent_ = false, cameraUpGiven_ = false;
    struct SpinSpeed {
        std::size_t object;
        base::SourceLocation where;
        std::string path;
    };
    std::vector<SpinSpeed> spinSpeeds_;
    LengthSource lengthSetBy_, framesSetBy_;
    struct LabelSource {
        base::SourceLocation where;
        std::string path, text;
    } labelSource_;
    bool labelExactColumns_ = false;  ///< a fault in the label can be placed at its own column
    std::map<std::size_t, LengthSource> dataFiles_;  ///< by object index
    base::SourceLocation checkFramesWhere_;  ///< where [check] frames was written; line 0: absent
    std::vector<base::SourceLocation> objectWhere_;  ///< each object's table, for messages about it as a whole
    std::vector<std::string> objectPath_;
    std::size_t triangles_ = 0;
    bool reportedTriangles_ = false;
    double assetEnd_ = 0;  ///< the scene time of the last key of any placed asset
    LengthSource assetEndSource_;
};

void loadParsed(const toml::table& root, std::string_view text, LoadContext& context, const base::ReadPolicy& policy,
                const std::string& baseDirectory, const LoadOptions& options, const std::map<std::string, MeshArrays>& meshArrays,
                LoadResult& result);
bool allowReading(const std::string& file, const std::string& baseDirectory, const LoadOptions& options,
                  base::ReadPolicy& policy, LoadResult& result);
}  // namespace

LoadResult loadSceneText(std::string_view text, const std::string& file, const std::string& baseDirectory,
                         const LoadOptions& options) {
    LoadResult result;
    LoadContext context{file, result.diagnostics, text};
    base::ReadPolicy policy;
    if (!allowReading(file, baseDirectory, options, policy, result)) return result;
    if (const auto problem = findTextProblem(text, base::Limits::maxNesting)) {
        result.diagnostics.error({file, problem->where.line, problem->where.column}, "",
                                 problem->kind == TextProblem::TooDeep
                                     ? "tables, keys and arrays nest more than " + std::to_string(base::Limits::maxNesting) +
                                           " levels deep here; a scene needs at most 6"
                                 : problem->kind == TextProblem::NonAsciiOutsideString
                                     ? "not valid TOML: a non-ASCII character outside a string or comment (keys that "
                                       "are not plain ASCII must be quoted)"
                                     : "a non-ASCII character right after a backslash in a string; versor's TOML "
                                       "parser cannot read it there (put a plain character first)");
        return result;
    }
    toml::table root;
    try {
        root = toml::parse(text, file);
    } catch (const toml::parse_error& e) {
        result.diagnostics.error(locate(context, e.source()), "", "not valid TOML: " + base::printable(e.description(), 300));
        return result;
    }
    loadParsed(root, text, context, policy, baseDirectory, options, {}, result);
    return result;
}

namespace {
// A scene's table, parsed from text or built in code, loaded into `result`.
void loadParsed(const toml::table& root, std::string_view text, LoadContext& context, const base::ReadPolicy& policy,
                const std::string& baseDirectory, const LoadOptions& options, const std::map<std::string, MeshArrays>& meshArrays,
                LoadResult& result) {
    const std::string& file = context.file;
    // A TOML scene chooses its animations and camera itself: the options
    // for an asset given as the scene would do nothing here.
    for (const auto& [option, value, instead] :
         {std::tuple<const char*, const std::string&, const char*>{"--animation", options.animation, "animation = NAME in the [[object]] that places an asset"},
          {"--camera", options.camera, "its [camera] table"}})
        if (!value.empty())
            result.diagnostics.error({file, 0, 0}, "",
                                     std::string(option) + " applies to a glTF asset given as the scene (.gltf, .glb); this TOML "
                                                           "scene chooses with " + instead);
    if (options.fps && !(*options.fps > 0 && *options.fps <= base::Limits::maxFps))
        result.diagnostics.error({file, 0, 0}, "", "--fps expects frames a second above 0 and at most " + base::roundTripText(base::Limits::maxFps));
    if (result.diagnostics.hasErrors()) return;
    Loader loader(context, baseDirectory, policy, options.fps, meshArrays);
    auto scene = loader.load(root);
    if (scene) {
        scene->file = file;
        scene->name = detail::outputNameFor(file);
        scene->source = std::string(text);
        scene->inputFiles = policy.resolvedFiles();
        result.scene = std::move(scene);
    }
}

// The folders a scene may read from: `options.allowRead` and its own.
bool allowReading(const std::string& file, const std::string& baseDirectory, const LoadOptions& options,
                  base::ReadPolicy& policy, LoadResult& result) {
    for (const std::string& folder : options.allowRead)
        if (const base::Status allowed = policy.allow(folder); !allowed) result.diagnostics.error({file, 0, 0}, "", allowed.error().message);
    // The scene's own folder; a folder that does not exist simply allows nothing.
    (void)policy.allow(baseDirectory);
    return !result.diagnostics.hasErrors();
}
}  // namespace

LoadResult loadSceneTable(const toml::table& root, const std::string& file, const std::string& baseDirectory,
                          const LoadOptions& options, const std::map<std::string, MeshArrays>& meshArrays) {
    LoadResult result;
    // What the scene is, for a render's stamp: the table as TOML, and the meshes given as arrays.
    std::ostringstream source;
    source << toml::toml_formatter(root) << "\n";
    for (const auto& [name, arrays] : meshArrays) {
        const auto bytes = [](const auto& v) { return std::string_view(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(v[0])); };
        source << "# mesh arrays " << base::printable(name) << ": " << base::hashBytes(bytes(arrays.positions)) << " "
               << base::hashBytes(bytes(arrays.triangles)) << "\n";
    }
    const std::string text = source.str();
    LoadContext context{file, result.diagnostics, {}};
    base::ReadPolicy policy;
    if (!allowReading(file, baseDirectory, options, policy, result)) return result;
    loadParsed(root, text, context, policy, baseDirectory, options, meshArrays, result);
    return result;
}

LoadResult loadSceneFile(const std::string& path, const LoadOptions& options) {
    std::string error;
    // The user named this file, so it is read wherever it is; symlinks are
    // followed to it, but it must be a regular file of bounded size.
    std::error_code ec;
    const std::filesystem::path canonical = std::filesystem::canonical(path, ec);
    std::optional<std::string> text;
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    const bool gltf = extension == ".gltf" || extension == ".glb";
    if (ec) error = "cannot open the scene file: " + ec.message();
    else if (auto read = base::readWholeFile(canonical, gltf ? base::kMaxAssetFileBytes : base::kMaxSceneFileBytes)) text = std::move(read).value();
    else error = read.error().message;
    if (!text) {
        LoadResult result;
        result.diagnostics.error({path, 0, 0}, "", error);
        return result;
    }
    const std::string parent = std::filesystem::path(path).parent_path().string();
    if (gltf) return detail::loadGltfScene(*text, extension == ".glb", path, parent.empty() ? "." : parent, options);
    return loadSceneText(*text, path, parent.empty() ? "." : parent, options);
}

}  // namespace versor::io
