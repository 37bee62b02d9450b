// versor._versor: the Python module behind `import versor` (python/versor/).
// Scenes load through versor::io as the command line's do, samples come from
// scene::evaluateScene as `versor sample`'s, and frames from the renderer's
// own FrameRenderer and renderSequence as `versor render`'s, so Python sees
// the same numbers, messages and bytes.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>
#include <functional>
#include <limits>
#include <map>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "versor/base/errors.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/io/scene_loader.hpp"
#include "versor/io/scene_table.hpp"
#include "versor/io/check_policy.hpp"
#include "versor/pictures/check_sheet.hpp"
#include "versor/regression/golden_check.hpp"
#include "versor/regression/golden_manifest.hpp"
#include "versor/regression/golden_root.hpp"
#include "versor/regression/report.hpp"
#include "versor/regression/suite.hpp"
#include "versor/suite/suite_check.hpp"
#include "versor/base/shell_word.hpp"
#include "versor/base/limits.hpp"
#include "versor/render/frame_labels.hpp"
#include "versor/render/frame_renderer.hpp"
#include "versor/render/gl_context.hpp"
#include "versor/render/render_job.hpp"
#include "versor/scene/animation.hpp"
#include "versor/sequence/frames.hpp"

namespace py = pybind11;

namespace versor::python {

namespace {

// Set once the module is made; the types every function raises.
PyObject* gSceneError = nullptr;
PyObject* gSystemError = nullptr;

[[noreturn]] void raiseSceneError(const std::string& path, const base::Diagnostics& diagnostics) {
    std::ostringstream text;
    diagnostics.print(text);
    text << diagnostics.errorSummary(path);
    const base::Diagnostic first = diagnostics.firstError(path);
    py::object error = py::reinterpret_borrow<py::object>(gSceneError)(text.str());
    error.attr("file") = first.where.file;
    error.attr("line") = first.where.line;
    error.attr("column") = first.where.column;
    error.attr("path") = first.path;
    error.attr("message") = first.message;
    error.attr("error_count") = diagnostics.errorCount();
    PyErr_SetObject(gSceneError, error.ptr());
    throw py::error_already_set();
}

// A frame list: None (every frame), the command line's text ("3,7-9",
// "0-99:10") or a sequence of frame numbers; checked against the scene by
// sequence::selectFrameList, so the messages are `--frames`'.
std::vector<std::int64_t> selectFrames(const py::object& frames, std::int64_t frameCount) {
    std::string text;
    if (frames.is_none()) {
    } else if (py::isinstance<py::str>(frames)) {
        text = frames.cast<std::string>();
        if (text.empty()) throw py::value_error("frames: an empty text names no frame; give None for every frame");
    } else if (py::isinstance<py::int_>(frames)) {
        const auto f = frames.cast<std::int64_t>();
        if (f < 0) throw py::value_error("frames: expected frame numbers from 0, found " + std::to_string(f));
        text = std::to_string(f);
    } else {
        std::vector<std::int64_t> list;
        try {
            list = frames.cast<std::vector<std::int64_t>>();
        } catch (const py::cast_error&) {
            throw py::type_error("frames: expected None, a text such as \"3,7-9\", a frame number or a sequence of them");
        }
        if (list.empty()) throw py::value_error("frames: an empty sequence names no frame; give None for every frame");
        for (const std::int64_t f : list) {
            if (f < 0) throw py::value_error("frames: expected frame numbers from 0, found " + std::to_string(f));
            text += (text.empty() ? "" : ",") + std::to_string(f);
        }
    }
    auto selected = sequence::selectFrameList(text, frameCount);
    if (!selected) throw py::value_error("frames: " + selected.error().message);
    return std::move(*selected);
}

// VERSOR_BACKEND and the names of `--backend`, as the command line takes them.
render::Backend chooseBackend(const std::optional<std::string>& name) {
    const auto backend = render::chooseBackend(name.value_or(""));
    if (!backend) throw py::value_error(backend.error().message);
    return *backend;
}

std::string software() { return std::string("versor ") + VERSOR_VERSION; }

// A loaded scene and, once a frame is asked for, the GL context and renderer
// that drew it, kept for the next frame: a context and its shaders cost
// about as much as drawing a few frames on llvmpipe.
class PyScene {
public:
    explicit PyScene(scene::Scene s) : scene_(std::move(s)) {
        for (std::size_t i = 0; i < scene_.objects.size(); ++i)
            if (!scene_.objects[i].overlayOf) sampled_.push_back(i);  // an overlay's rotation is its object's
    }
    const scene::Scene& scene() const { return scene_; }
    const std::vector<std::size_t>& sampled() const { return sampled_; }

    struct Samples {
        py::array_t<std::int64_t> frames;
        py::array_t<double> times, quaternions, world;
        std::vector<std::string> objects;
    };

    Samples sample(const py::object& framesArgument) const {
        const auto frames = selectFrames(framesArgument, scene_.output.frameCount);
        const auto n = py::ssize_t(frames.size()), objects = py::ssize_t(sampled_.size());
        py::array_t<std::int64_t> frameArray(n);
        py::array_t<double> times(n);
        py::array_t<double> quaternions({n, objects, py::ssize_t(4)});
        py::array_t<double> world({n, objects, py::ssize_t(4), py::ssize_t(4)});
        auto f = frameArray.mutable_unchecked<1>();
        auto t = times.mutable_unchecked<1>();
        auto q = quaternions.mutable_unchecked<3>();
        auto m = world.mutable_unchecked<4>();
        std::vector<scene::ObjectState> states;
        for (py::ssize_t k = 0; k < n; ++k) {
            const double time = scene_.output.timeOfFrame(frames[std::size_t(k)]);
            scene::evaluateScene(scene_, time, states);
            f(k) = frames[std::size_t(k)];
            t(k) = time;
            for (py::ssize_t j = 0; j < objects; ++j) {
                const scene::ObjectState& state = states[sampled_[std::size_t(j)]];
                q(k, j, 0) = state.rotation.w(), q(k, j, 1) = state.rotation.x();
                q(k, j, 2) = state.rotation.y(), q(k, j, 3) = state.rotation.z();
                for (int r = 0; r < 4; ++r)
                    for (int c = 0; c < 4; ++c) m(k, j, r, c) = state.world[c][r];  // glm is column-major
            }
        }
        std::vector<std::string> names;
        for (const std::size_t i : sampled_) names.push_back(scene_.objects[i].name);
        return {frameArray, times, quaternions, world, names};
    }

    py::array_t<std::uint8_t> renderFrame(std::int64_t frame, const std::optional<std::string>& backendName) {
        if (frame < 0 || frame >= scene_.output.frameCount)
            throw py::index_error("frame " + std::to_string(frame) + ": the scene has frames 0 to " +
                                  std::to_string(scene_.output.frameCount - 1));
        const render::Backend backend = chooseBackend(backendName);
        image::Image picture;
        {
            py::gil_scoped_release released;
            const std::lock_guard lock(gl_);
            startRenderer(backend);
            context_->makeCurrent();
            const double time = scene_.output.timeOfFrame(frame);
            scene::evaluateScene(scene_, time, states_);
            renderer_->draw(states_);
            renderer_->read(picture);
            // The label as `versor render` draws it.
            if (scene_.output.label) {
                const base::Result<std::string> font = render::prepareFrameLabels(scene_);
                if (!font) throw base::SystemFailure(font.error().message);
                if (const base::Status labelled = render::labelFrame(picture, scene_, frame, time, states_, *font); !labelled)
                    throw base::SystemFailure(labelled.error().message);
            }
        }
        // Top row first, as images are read; opaque frames get alpha 255, as their RGB files read back.
        py::array_t<std::uint8_t> out({py::ssize_t(picture.height), py::ssize_t(picture.width), py::ssize_t(4)});
        std::uint8_t* to = out.mutable_data();
        // The renderer reads opaque frames back as RGB (Image::channels 3).
        const std::size_t outRow = std::size_t(picture.width) * 4;
        for (int y = 0; y < picture.height; ++y) {
            std::uint8_t* row = to + std::size_t(y) * outRow;
            const std::uint8_t* from = picture.pixelFromTop(0, y);
            if (picture.channels == 4) {
                std::memcpy(row, from, outRow);
                if (!picture.alpha)
                    for (int x = 0; x < picture.width; ++x) row[std::size_t(x) * 4 + 3] = 255;
                continue;
            }
            for (int x = 0; x < picture.width; ++x) {
                std::memcpy(row + std::size_t(x) * 4, from + std::size_t(x) * 3, 3);
                row[std::size_t(x) * 4 + 3] = 255;
            }
        }
        return out;
    }

    std::vector<std::string> renderSequence(const std::filesystem::path& directory, const py::object& framesArgument,
                                            const std::string& patternText, int jobs, int pngCompression,
                                            const std::optional<std::string>& backendName, bool clean) {
        render::RenderRequest request;
        request.software = software();
        request.size = {scene_.output.width, scene_.output.height, scene_.output.samples};
        const auto pattern = sequence::FramePattern::parse(patternText);
        if (!pattern) throw py::value_error("pattern: " + pattern.error().message);
        request.pattern = *pattern;
        request.frames = selectFrames(framesArgument, scene_.output.frameCount);
        if (jobs < 1 || jobs > 256) throw py::value_error("jobs: expected 1 to 256, found " + std::to_string(jobs));
        request.jobs = jobs;
        if (pngCompression < 0 || pngCompression > 9)
            throw py::value_error("png_compression: expected 0 to 9, found " + std::to_string(pngCompression));
        request.encode.pngCompression = pngCompression;
        request.backend = chooseBackend(backendName);
        request.outputDirectory = directory.string();
        std::vector<std::string> written;
        {
            py::gil_scoped_release released;
            const std::lock_guard lock(gl_);
            if (const base::Status prepared = base::prepareOutputFolder(request.outputDirectory, "output folder"); !prepared) {
                if (prepared.error().isBadInput()) throw base::UnsupportedRequest(prepared.error().message);
                throw base::SystemFailure(prepared.error().message);
            }
            // A longer render's frames beyond this scene's, as `versor render` refuses or removes them.
            const auto cleared = sequence::clearFramesBeyond(request.outputDirectory, request.pattern, scene_.output.frameCount, clean,
                                                             patternText, "pattern", "clean=True");
            if (!cleared) {
                if (cleared.error().isBadInput()) throw base::UnsupportedRequest(cleared.error().message);
                throw base::SystemFailure(cleared.error().message);
            }
            if (!context_) context_ = render::createOffscreenContext(request.backend);
            request.context = context_.get();
            // Ctrl-C stops the render after the frame in hand, as SIGINT
            // stops `versor render`: the frames on disk stay whole and the
            // manifest lists them, then KeyboardInterrupt is raised. Signals
            // reach Python's handlers on the main thread alone, where the
            // first context draws (render::renderSequence).
            std::atomic<bool> stop{false};
            const auto checkSignals = [&stop](const render::RenderProgress&) {
                const py::gil_scoped_acquire held;
                if (PyErr_CheckSignals() != 0) stop = true;  // the exception stays set for the caller
            };
            const render::RenderReport report = render::renderSequence(scene_, request, checkSignals, stop);
            const render::ManifestFacts facts{scene_.file, patternText, scene_.output.frameCount, {}, request.frames};
            if (const base::Status manifest = render::writeRenderManifest(request, report, facts); !manifest)
                throw base::SystemFailure("the manifest: " + manifest.error().message);
            for (const auto& record : report.files) written.push_back((directory / record.fileName).string());
        }
        if (PyErr_Occurred()) throw py::error_already_set();
        return written;
    }

    ~PyScene() {
        if (renderer_) context_->makeCurrent();  // the renderer frees its GL objects in its context
    }
    PyScene(const PyScene&) = delete;
    PyScene& operator=(const PyScene&) = delete;

private:
    void startRenderer(render::Backend backend) {
        if (!context_) context_ = render::createOffscreenContext(backend);
        if (!renderer_) {
            context_->makeCurrent();
            renderer_ = std::make_unique<render::FrameRenderer>(
                scene_, render::FrameSize{scene_.output.width, scene_.output.height, scene_.output.samples}, *context_);
        }
    }

    scene::Scene scene_;
    std::vector<std::size_t> sampled_;
    std::mutex gl_;  // one thread at a time draws with the context
    std::unique_ptr<render::GlContext> context_;
    std::unique_ptr<render::FrameRenderer> renderer_;  // declared after context_: destroyed first, while the GL lives
    std::vector<scene::ObjectState> states_;
};

// A load's result as Python sees it: SceneError for errors, a UserWarning for each warning.
std::unique_ptr<PyScene> finishLoad(const std::string& path, io::LoadResult result) {
    if (!result.scene) raiseSceneError(path, result.diagnostics);
    for (const base::Diagnostic& d : result.diagnostics.all())
        if (d.severity == base::Severity::Warning && PyErr_WarnEx(PyExc_UserWarning, base::format(d).c_str(), 1) != 0)
            throw py::error_already_set();  // warnings turned into errors
    return std::make_unique<PyScene>(std::move(*result.scene));
}

// Scene.build: Python values become the TOML table a scene file would hold,
// which io::loadSceneTable then checks by the file's rules, so a built scene
// and a file get the same messages (with key paths, as the table's own:
// object[0].keys[3].wxyz). Only what TOML cannot hold is handled here:
// meshes as numpy arrays, and keys as columns of arrays (one key a row).
class TableBuilder {
public:
    explicit TableBuilder(std::string file) : file_(std::move(file)) {}

    base::Diagnostics diagnostics;
    std::map<std::string, io::MeshArrays> meshes;

    // Sets `table[key]` to `value` converted; None leaves the key out.
    void put(toml::table& table, const std::string& key, py::handle value, const std::string& path, std::size_t depth = 1) {
        toml::array one;
        convert(value, path, depth, one);
        if (!one.empty()) table.insert_or_assign(key, std::move(*one.get(0)));
    }

    // A list of tables ([[light]], [[object]]); each element a dict.
    toml::array tables(py::handle list, const std::string& path, const std::function<void(toml::table&, py::dict, const std::string&)>& fill) {
        toml::array out;
        py::sequence items;
        if (!sequenceOf(list, path, "a list of dicts", items)) return out;
        const std::size_t n = items.size();
        for (std::size_t i = 0; i < n; ++i) {
            const std::string at = path + "[" + std::to_string(i) + "]";
            py::object item = items[i];
            if (!py::isinstance<py::dict>(item)) {
                error(at, "expected a dict of the table's keys, found " + typeName(item));
                continue;
            }
            toml::table table;
            fill(table, item.cast<py::dict>(), at);
            out.push_back(std::move(table));
        }
        return out;
    }

    // An [[object]]: its mesh may be arrays, its keys columns.
    void object(toml::table& table, py::dict object, const std::string& path, std::size_t index) {
        for (const auto& [keyHandle, value] : object) {
            const std::string key = keyOf(keyHandle, path);
            if (key.empty()) continue;
            if (key == "mesh" && py::isinstance<py::dict>(value) && value.cast<py::dict>().contains("vertices")) {
                meshArrays(table, value.cast<py::dict>(), path + ".mesh", index);
            } else if (key == "keys" && py::isinstance<py::dict>(value) && value.cast<py::dict>().contains("times")) {
                table.insert_or_assign("keys", keyColumns(value.cast<py::dict>(), path + ".keys"));
            } else {
                put(table, key, value, path + "." + key, 2);
            }
        }
    }

    void plain(toml::table& table, py::dict values, const std::string& path) {
        for (const auto& [keyHandle, value] : values) {
            const std::string key = keyOf(keyHandle, path);
            if (!key.empty()) put(table, key, value, path + "." + key, 2);
        }
    }

    void error(const std::string& path, std::string message) { diagnostics.error({file_, 0, 0}, path, std::move(message)); }

private:
    static std::string typeName(py::handle value) { return "a " + py::str(py::type::of(value).attr("__name__")).cast<std::string>(); }

    std::string keyOf(py::handle key, const std::string& path) {
        if (py::isinstance<py::str>(key)) return key.cast<std::string>();
        error(path, "keys are strings, found " + typeName(key));
        return {};
    }

    bool sequenceOf(py::handle value, const std::string& path, const char* expected, py::sequence& out) {
        if (py::isinstance<py::str>(value) || py::isinstance<py::dict>(value) || !py::isinstance<py::sequence>(value)) {
            error(path, std::string("expected ") + expected + ", found " + typeName(value));
            return false;
        }
        out = py::reinterpret_borrow<py::sequence>(value);
        return true;
    }

    // numpy's arrays and scalars as Python lists and numbers (their tolist()).
    static py::object plainValue(py::handle value) {
        if (py::hasattr(value, "tolist") && py::hasattr(value, "dtype")) return value.attr("tolist")();
        return py::reinterpret_borrow<py::object>(value);
    }

    // Appends `raw` converted to `out` (nothing for None, or when reported).
    void convert(py::handle raw, const std::string& path, std::size_t depth, toml::array& out) {
        if (depth > base::Limits::maxNesting) {
            error(path, "values nest more than " + std::to_string(base::Limits::maxNesting) + " levels deep");
            return;
        }
        const py::object value = plainValue(raw);
        if (value.is_none()) return;
        if (py::isinstance<py::bool_>(value)) {
            out.push_back(value.cast<bool>());
        } else if (py::isinstance<py::int_>(value)) {
            int overflow = 0;
            const long long v = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
            if (overflow != 0) error(path, "an integer beyond 64 bits");
            else out.push_back(std::int64_t(v));
        } else if (py::isinstance<py::float_>(value)) {
            out.push_back(value.cast<double>());
        } else if (py::isinstance<py::str>(value)) {
            out.push_back(value.cast<std::string>());
        } else if (py::isinstance<py::dict>(value)) {
            toml::table table;
            for (const auto& [keyHandle, item] : value.cast<py::dict>()) {
                const std::string key = keyOf(keyHandle, path);
                if (!key.empty()) put(table, key, item, path + "." + key, depth + 1);
            }
            out.push_back(std::move(table));
        } else if (py::isinstance<py::sequence>(value) && !py::isinstance<py::bytes>(value)) {
            toml::array array;
            const auto items = py::reinterpret_borrow<py::sequence>(value);
            const std::size_t n = items.size();
            for (std::size_t i = 0; i < n; ++i) convert(items[i], path + "[" + std::to_string(i) + "]", depth + 1, array);
            out.push_back(std::move(array));
        } else {
            error(path, "expected a number, a string, a boolean, a list or a dict, found " + typeName(value));
        }
    }

    // An (N, columns) array as a list of N rows, or nothing (reported) when it is not one.
    std::optional<py::list> rowsOf(py::handle value, const std::string& path, std::size_t columns) {
        py::object array;
        try {
            array = py::module_::import("numpy").attr("asarray")(value);
        } catch (const py::error_already_set&) {
            error(path, "expected an array of numbers");
            return std::nullopt;
        }
        const auto shape = array.attr("shape").cast<std::vector<py::ssize_t>>();
        const bool fits = columns == 0 ? shape.size() == 1 : shape.size() == 2 && shape[1] == py::ssize_t(columns);
        if (!fits || array.attr("dtype").attr("kind").cast<std::string>().find_first_of("biuf") != 0) {
            std::string found = "(";
            for (std::size_t i = 0; i < shape.size(); ++i) found += (i ? ", " : "") + std::to_string(shape[i]);
            found += shape.size() == 1 ? ",)" : ")";
            error(path, std::string("expected an array of numbers of shape ") + (columns == 0 ? "(N,)" : "(N, " + std::to_string(columns) + ")") +
                            ", found one of shape " + found + " and dtype " + py::str(array.attr("dtype")).cast<std::string>());
            return std::nullopt;
        }
        return array.attr("tolist")().cast<py::list>();
    }

    void meshArrays(toml::table& table, py::dict mesh, const std::string& path, std::size_t index) {
        for (const auto& [keyHandle, value] : mesh) {
            const std::string key = keyOf(keyHandle, path);
            if (!key.empty() && key != "vertices" && key != "triangles")
                error(path + "." + key, "a mesh given as arrays has `vertices` (N, 3) and `triangles` (M, 3), nothing else");
        }
        if (!mesh.contains("triangles")) {
            error(path, "missing `triangles`: an (M, 3) array of vertex indices from 0, counter-clockwise outside");
            return;
        }
        const auto vertices = rowsOf(mesh["vertices"], path + ".vertices", 3);
        const auto triangles = rowsOf(mesh["triangles"], path + ".triangles", 3);
        if (!vertices || !triangles) return;
        io::MeshArrays arrays;
        const py::object numpy = py::module_::import("numpy");
        arrays.positions = numpy.attr("ascontiguousarray")(mesh["vertices"], "float64").attr("ravel")().cast<std::vector<double>>();
        const py::object indices = numpy.attr("asarray")(mesh["triangles"]);
        if (indices.attr("dtype").attr("kind").cast<std::string>() == "f") {
            error(path + ".triangles", "expected integer vertex indices, found an array of dtype " + py::str(indices.attr("dtype")).cast<std::string>());
            return;
        }
        // Beyond int64 (uint64's top half) is past any vertex; clipped so the loader says so.
        arrays.triangles = numpy.attr("clip")(indices, std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max())
                               .attr("astype")("int64").attr("ravel")().cast<std::vector<std::int64_t>>();
        const std::string name = "arrays of object[" + std::to_string(index) + "]";
        meshes[name] = std::move(arrays);
        table.insert_or_assign("mesh", name);
    }

    // keys = {"times": (N,), "wxyz": (N, 4), ...}: N [[object.keys]] tables.
    toml::array keyColumns(py::dict keys, const std::string& path) {
        toml::array out;
        const auto times = rowsOf(keys["times"], path + ".times", 0);
        if (!times) return out;
        // Past the loader's limit by one at most, so that it reports the limit and no more is built.
        const std::size_t n = std::min(times->size(), base::Limits::maxKeysPerObject + 1);
        struct Column {
            std::string key;
            py::list rows;
        };
        std::vector<Column> columns;
        std::vector<std::pair<std::string, py::handle>> shared;
        for (const auto& [keyHandle, value] : keys) {
            const std::string key = keyOf(keyHandle, path);
            if (key.empty() || key == "times") continue;
            const auto width = key == "wxyz" || key == "xyzw" ? 4 : key == "euler" || key == "axis" || key == "position" ? 3
                               : key == "angle" || key == "turns" || key == "time" || key == "frame"                ? 0
                                                                                                                      : -1;
            if (width < 0) {  // the same on every key: order, convention, interp, ease, ...
                shared.emplace_back(key, value);
                continue;
            }
            if (key == "time" || key == "frame") {
                error(path + "." + key, "the keys' times are `times`, seconds, one a key");
                continue;
            }
            auto rows = rowsOf(value, path + "." + key, std::size_t(width));
            if (!rows) continue;
            if (rows->size() != times->size()) {
                error(path + "." + key, std::to_string(rows->size()) + " rows, and `times` has " + std::to_string(times->size()) +
                                            ": one row a key");
                continue;
            }
            columns.push_back({key, std::move(*rows)});
        }
        for (std::size_t i = 0; i < n; ++i) {
            const std::string at = path + "[" + std::to_string(i) + "]";
            toml::table key;
            put(key, "time", (*times)[i], at + ".time", 3);
            for (const Column& c : columns) put(key, c.key, c.rows[i], at + "." + c.key, 3);
            for (const auto& [k, v] : shared) put(key, k, v, at + "." + k, 3);
            out.push_back(std::move(key));
        }
        return out;
    }

    std::string file_;
};

std::unique_ptr<PyScene> buildScene(const py::object& objects, const py::object& output, const py::object& camera,
                                    const py::object& lights, const py::object& check, const std::string& name,
                                    const std::filesystem::path& baseDirectory, const std::vector<std::filesystem::path>& allowRead) {
    TableBuilder builder(name);
    toml::table root;
    const auto section = [&](const char* key, const py::object& value) {
        if (value.is_none()) return;
        if (!py::isinstance<py::dict>(value)) {
            builder.error(key, "expected a dict of the [" + std::string(key) + "] table's keys");
            return;
        }
        toml::table table;
        builder.plain(table, value.cast<py::dict>(), key);
        root.insert_or_assign(key, std::move(table));
    };
    section("output", output);
    section("camera", camera);
    section("check", check);
    if (!lights.is_none())
        root.insert_or_assign("light", builder.tables(lights, "light", [&](toml::table& t, py::dict d, const std::string& at) {
            builder.plain(t, d, at);
        }));
    std::size_t index = 0;
    root.insert_or_assign("object", builder.tables(objects, "object", [&](toml::table& t, py::dict d, const std::string& at) {
        builder.object(t, d, at, index++);
    }));
    if (builder.diagnostics.hasErrors()) raiseSceneError(name, builder.diagnostics);
    io::LoadOptions options;
    for (const auto& folder : allowRead) options.allowRead.push_back(folder.string());
    return finishLoad(name, io::loadSceneTable(root, name, baseDirectory.string(), options, builder.meshes));
}

std::unique_ptr<PyScene> loadScene(const std::filesystem::path& file, const std::vector<std::filesystem::path>& allowRead,
                                   const std::optional<std::string>& animation, const std::optional<std::string>& camera,
                                   std::optional<double> fps) {
    const std::string path = file.string();
    std::vector<std::string> folders;
    for (const auto& folder : allowRead) folders.push_back(folder.string());
    io::LoadOptions options;
    options.allowRead = std::move(folders);
    options.animation = animation.value_or("");
    options.camera = camera.value_or("");
    options.fps = fps;
    return finishLoad(path, io::loadSceneFile(path, options));
}

// versor.check: `versor check` from Python. The scenes, the goldens, the
// report, JUnit and summary are those of the command for the same options
// (the suite's helpers are regression/suite.hpp's, the report's writers
// regression/report.hpp's, the contact sheet pictures'), and the result is
// returned as Python values instead of printed.
enum Status : int { kPassed = 0, kDiffer = 1, kBadInput = 2, kSystemFailure = 3 };

const char* frameStatus(const regression::FrameCheck& f) {
    if (f.updated) return "updated";
    if (f.goldenMissing) return "missing";
    if (!f.recordProblem.empty()) return "unrecorded";
    switch (f.comparison.verdict) {
        case regression::Verdict::Exact: return "exact";
        case regression::Verdict::Pass: return "pass";
        case regression::Verdict::Fail: return "fail";
        case regression::Verdict::Mismatch: return "mismatch";
        case regression::Verdict::Unreadable: return "unreadable";
    }
    return "fail";
}

py::dict frameDict(const regression::FrameCheck& f, const regression::Tolerances& tolerances) {
    py::dict d;
    const regression::Comparison& c = f.comparison;
    d["frame"] = f.frame;
    d["status"] = frameStatus(f);
    d["passed"] = f.passed() || f.updated;
    d["message"] = regression::frameMessage(f, tolerances);
    d["golden"] = f.goldenPath;
    d["actual"] = f.actualPath;
    d["diff"] = f.diffPath;
    d["max_error"] = c.maxError;
    d["mean_error"] = c.meanError;
    d["max_at"] = py::make_tuple(c.maxX, c.maxY, c.maxChannel);
    d["differing"] = c.differing;
    d["differing_percent"] = c.differingPercent;
    d["compared"] = c.compared;
    d["ignored"] = c.ignored;
    d["width"] = c.width;
    d["height"] = c.height;
    return d;
}

py::dict sceneDict(const regression::SceneCheck& r) {
    py::dict d;
    d["name"] = r.name;
    d["file"] = r.file;
    d["problem"] = r.problem;
    d["line"] = r.line;
    d["passed"] = r.passed();
    d["orphan_folder"] = r.orphanFolder;
    d["accept_command"] = r.acceptCommand;
    d["sheet"] = r.sheetPath;
    d["failure_summary"] = regression::failureSummary(r);
    py::list frames;
    for (const regression::FrameCheck& f : r.outcome.frames) frames.append(frameDict(f, r.tolerances));
    d["frames"] = frames;
    d["failing"] = r.failing();
    d["written"] = r.outcome.written;
    d["removed"] = r.outcome.removed;
    d["obsolete"] = r.outcome.obsolete;
    d["obsolete_failing"] = r.outcome.obsoleteFailing();
    d["record_problems"] = r.outcome.recordProblems;
    d["manifest_written"] = r.outcome.manifestWritten;
    d["environment_note"] = r.outcome.environmentNote().value_or("");
    py::dict t;
    t["fail"] = r.tolerances.fail;
    t["fail_percent"] = r.tolerances.failPercent;
    t["hard_fail"] = r.tolerances.hardFail;
    t["mean_fail"] = r.tolerances.meanFail;
    d["tolerances"] = t;
    return d;
}

// The tolerance overrides: a dict of [check]'s metric keys (fail, fail_percent, hard_fail, mean_fail).
regression::ToleranceOverrides toleranceOverrides(const py::object& given) {
    regression::ToleranceOverrides o;
    if (given.is_none()) return o;
    for (const auto& [key, value] : given.cast<py::dict>()) {
        const std::string name = py::str(key).cast<std::string>();
        bool known = false;
        for (const scene::CheckMetric m : scene::kAllCheckMetrics) {
            const scene::CheckMetricInfo& info = scene::infoOf(m);
            if (name != info.key) continue;
            known = true;
            const double v = value.cast<double>();
            if (!(v >= info.low && v <= info.high))
                throw py::value_error("tolerances: " + name + ": expected a number from " + info.rangeText() + ", found " +
                                      py::repr(value).cast<std::string>());
            scene::fieldOf(o, m) = v;
        }
        if (!known) {
            std::string names;
            for (const auto& info : scene::kCheckMetrics) names += (names.empty() ? "" : ", ") + std::string(info.key);
            throw py::value_error("tolerances: no tolerance named \"" + name + "\"; they are " + names);
        }
    }
    return o;
}

// A check's scenes as the report writers take them, kept for a report written later.
struct SceneChecks {
    std::shared_ptr<const std::vector<regression::SceneCheck>> scenes;
};

py::tuple checkScenes(const py::object& scenesArgument, const std::optional<std::string>& golden,
                      const std::optional<std::string>& goldenRoot, const std::optional<std::string>& report,
                      const std::optional<std::string>& summary, const std::optional<std::string>& updateText,
                      const std::optional<std::string>& framesText, bool allowObsolete, std::optional<double> maxIgnoredGiven,
                      const py::object& tolerancesGiven, const std::optional<std::string>& policyFile, const std::string& patternText,
                      std::optional<int> jobs, const std::optional<std::string>& backendName,
                      const std::vector<std::filesystem::path>& allowReadGiven, const std::optional<std::string>& animation,
                      const std::optional<std::string>& camera, std::optional<double> fps,
                      const std::string& reportImagesText, bool wholeReport) {
    namespace fs = std::filesystem;
    // The scenes: paths (files, folders, globs, as the command takes them) and Scene objects.
    struct Entry {
        std::string path;                   ///< a file to load
        const PyScene* built = nullptr;     ///< or a scene already loaded or built
    };
    std::vector<Entry> entries;
    std::vector<std::string> wholeSuite;
    bool enumerated = false;
    std::vector<py::object> items;  // holds the Scenes while they are checked
    {
        if (py::isinstance<PyScene>(scenesArgument) || py::isinstance<py::str>(scenesArgument) ||
            py::hasattr(scenesArgument, "__fspath__"))
            items.push_back(scenesArgument);
        else
            for (const py::handle item : scenesArgument) items.push_back(py::reinterpret_borrow<py::object>(item));
        if (items.empty()) throw py::value_error("scenes: expected one or more scene files or Scenes");
        for (const py::object& item : items) {
            if (py::isinstance<PyScene>(item)) {
                entries.push_back({"", &item.cast<const PyScene&>()});
                wholeSuite.push_back(entries.back().built->scene().file);
                continue;
            }
            const std::string path = item.cast<fs::path>().string();
            const auto expanded = regression::expandScenes({path});
            if (!expanded) throw py::value_error("scenes: " + expanded.error().message);
            enumerated = enumerated || expanded->enumerated;
            for (const std::string& file : expanded->scenes) {
                entries.push_back({file, nullptr});
                wholeSuite.push_back(file);
            }
        }
    }
    if (golden.has_value() == goldenRoot.has_value())
        throw py::value_error("give either golden (the folder of one scene) or golden_root (ROOT/<scene name>/ for each scene)");
    if (golden && entries.size() != 1)
        throw py::value_error("golden is the folder of one scene, and " + std::to_string(entries.size()) +
                              " were given: use golden_root for ROOT/<scene>/");
    const auto pattern = sequence::FramePattern::parse(patternText);
    if (!pattern) throw py::value_error("pattern: " + pattern.error().message);
    const render::Backend backend = chooseBackend(backendName);
    const auto updateWords = regression::parseUpdateWords(updateText.value_or(""));
    if (!updateWords) throw py::value_error("update: " + updateWords.error().message);
    const regression::ToleranceOverrides tolerances = toleranceOverrides(tolerancesGiven);
    if (maxIgnoredGiven && !(*maxIgnoredGiven >= scene::kMaxIgnored.low && *maxIgnoredGiven <= scene::kMaxIgnored.high))
        throw py::value_error("max_ignored: expected a number from " + scene::kMaxIgnored.rangeText());
    if (jobs && (*jobs < 1 || *jobs > 256)) throw py::value_error("jobs: expected 1 to 256, found " + std::to_string(*jobs));
    std::optional<io::CheckPolicy> policy;
    if (policyFile) {
        base::Diagnostics diagnostics;
        policy = io::loadCheckPolicy(*policyFile, diagnostics);
        if (!policy) raiseSceneError(*policyFile, diagnostics);
    }
    const auto reportImages = regression::parseReportImages(reportImagesText);
    if (!reportImages) throw py::value_error("report_images: expected 'failed' or 'all', found " + py::repr(py::str(reportImagesText)).cast<std::string>());
    if (goldenRoot)
        if (const auto rootTemplate = regression::GoldenRootTemplate::parse(*goldenRoot); !rootTemplate)
            throw py::value_error("golden_root: " + rootTemplate.error().message);

    // The suite check the command runs (versor/suite/suite_check.hpp), with its files and statuses.
    suite::SuiteRequest request;
    for (const Entry& entry : entries) request.scenes.push_back({entry.path, entry.built ? &entry.built->scene() : nullptr});
    request.wholeSuite = wholeSuite;
    request.enumerated = enumerated;
    request.golden = golden.value_or("");
    request.goldenRoot = goldenRoot.value_or("");
    request.report = report.value_or("");
    request.wholeReport = wholeReport;
    request.reportImages = *reportImages;
    request.summary = summary.value_or("");
    request.frames = framesText.value_or("");
    request.update = *updateWords;
    request.allowObsolete = allowObsolete;
    request.tolerances.overrides = tolerances;
    request.tolerances.maxIgnored = maxIgnoredGiven.value_or(regression::kDefaultMaxIgnored);
    request.tolerances.policy = std::move(policy);
    request.pattern = patternText;
    request.jobs = jobs.value_or(int(std::max(1u, std::thread::hardware_concurrency())));
    request.backend = backend;
    request.backendName = backendName.value_or("");
    for (const auto& folder : allowReadGiven) request.input.allowRead.push_back(folder.string());
    request.input.animation = animation.value_or("");
    request.input.camera = camera.value_or("");
    request.input.fps = fps;
    request.software = software();
    suite::SuiteResult run;
    {
        py::gil_scoped_release released;
        run = suite::checkSuite(request);
    }
    if (!run.stopped.empty()) {
        if (run.status == suite::kBadInput) throw base::UnsupportedRequest(run.stopped);
        throw base::SystemFailure(run.stopped);
    }
    if (!run.failures.empty()) throw base::SystemFailure(run.failures.front());
    const int status = run.status;
    std::vector<regression::SceneCheck> results = std::move(run.scenes);
    py::list scenes;
    for (const regression::SceneCheck& r : results) scenes.append(sceneDict(r));
    return py::make_tuple(status, scenes, SceneChecks{std::make_shared<const std::vector<regression::SceneCheck>>(std::move(results))});
}

// Several checks' scenes in one report (the pytest plugin's --versor-report:
// one check a test, one report a run), as writeReports writes a suite's.
void writeCombinedReport(const std::string& directory, const std::vector<SceneChecks>& checks, const std::optional<std::string>& summary) {
    std::vector<regression::SceneCheck> all;
    for (const SceneChecks& c : checks) all.insert(all.end(), c.scenes->begin(), c.scenes->end());
    const py::gil_scoped_release released;
    if (const base::Status prepared = base::prepareOutputFolder(directory, "report folder"); !prepared) {
        if (prepared.error().isBadInput()) throw base::UnsupportedRequest(prepared.error().message);
        throw base::SystemFailure(prepared.error().message);
    }
    if (auto problem = regression::writeReports(directory, all)) throw base::SystemFailure(*problem);
    if (summary)
        if (const base::Status written = base::replaceFile(*summary, regression::markdownSummary(all)); !written)
            throw base::SystemFailure("summary: " + written.error().message);
}

}  // namespace

}  // namespace versor::python

PYBIND11_MODULE(_versor, m) {
    using namespace versor;
    using python::PyScene;
    m.doc() = "versor's scenes, samples and frames (the package versor re-exports them)";
    m.attr("__version__") = VERSOR_VERSION;

    python::gSceneError = PyErr_NewExceptionWithDoc(
        "versor.SceneError",
        "A scene that did not load: bad input, as `versor validate` reports it (exit status 2).\n\n"
        "str() is every message, one a line, as the command line prints them, then 'FILE: N errors'.\n"
        "The attributes describe the first error: file, line and column (1-based; 0 where not known),\n"
        "path (the key, e.g. 'object[0].keys[1].angle'), message; error_count counts them all.",
        PyExc_ValueError, nullptr);
    python::gSystemError = PyErr_NewExceptionWithDoc(
        "versor.SystemFailure", "A failure of the system (the GL, the disk), with the system's own message (exit status 3).",
        PyExc_RuntimeError, nullptr);
    if (!python::gSceneError || !python::gSystemError) throw py::error_already_set();
    m.add_object("SceneError", py::handle(python::gSceneError));
    m.add_object("SystemFailure", py::handle(python::gSystemError));
    // Requests the renderer cannot honour (a size the GL cannot draw, a
    // format it cannot write, an output path that is not a folder) are the
    // caller's to fix: ValueError. The GL and the disk failing: SystemFailure.
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const base::UnsupportedRequest& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const base::SystemFailure& e) {
            PyErr_SetString(python::gSystemError, e.what());
        }
    });

    py::class_<PyScene::Samples>(m, "Samples",
                                 "Every object's evaluated state at each sampled frame, as `versor sample` prints it.\n\n"
                                 "frames: (N,) int64, times: (N,) seconds, quaternions: (N, objects, 4) w, x, y, z,\n"
                                 "world: (N, objects, 4, 4) the world matrices (world[n, j] @ [x, y, z, 1] is a point\n"
                                 "of object j moved; `versor sample`'s \"world\" lists the same 16 numbers column by\n"
                                 "column), objects: the objects' names in the order of the second axis.")
        .def_readonly("frames", &PyScene::Samples::frames, "The frame numbers, (N,) int64.")
        .def_readonly("times", &PyScene::Samples::times, "Each frame's time in seconds, (N,).")
        .def_readonly("quaternions", &PyScene::Samples::quaternions, "Unit rotations, (N, objects, 4), w first.")
        .def_readonly("world", &PyScene::Samples::world, "World matrices, (N, objects, 4, 4), parents included.")
        .def_readonly("objects", &PyScene::Samples::objects, "The objects' names, in the order of the second axis.")
        .def("__repr__", [](const PyScene::Samples& s) {
            return "<versor.Samples " + std::to_string(s.frames.size()) + " frames, " + std::to_string(s.objects.size()) + " objects>";
        });

    py::class_<PyScene>(m, "Scene",
                        "A scene loaded and validated, ready to sample and to render.\n\n"
                        "Made by versor.load_scene(). Its objects are those of the scene file in file order,\n"
                        "overlays left out, as `versor sample` lists them. The first render() starts a GL\n"
                        "context and compiles the shaders; later frames reuse them.")
        .def_property_readonly("file", [](const PyScene& s) { return s.scene().file; }, "The file it was loaded from, as given.")
        .def_property_readonly("name", [](const PyScene& s) { return s.scene().name; }, "The file's stem.")
        .def_property_readonly("frame_count", [](const PyScene& s) { return s.scene().output.frameCount; },
                               "How many frames the scene has: 0 to frame_count - 1.")
        .def_property_readonly("fps", [](const PyScene& s) { return s.scene().output.fps; }, "Frames a second.")
        .def_property_readonly("width", [](const PyScene& s) { return s.scene().output.width; }, "Frame width in pixels.")
        .def_property_readonly("height", [](const PyScene& s) { return s.scene().output.height; }, "Frame height in pixels.")
        .def_property_readonly("samples", [](const PyScene& s) { return s.scene().output.samples; }, "Anti-aliasing samples per pixel.")
        .def_property_readonly(
            "objects",
            [](const PyScene& s) {
                std::vector<std::string> names;
                for (const std::size_t i : s.sampled()) names.push_back(s.scene().objects[i].name);
                return names;
            },
            "The names of the objects sample() returns, in its order.")
        .def("sample", &PyScene::sample, py::arg("frames") = py::none(),
             "Every object's rotation and world matrix at each frame, as versor.Samples: the numbers\n"
             "`versor sample` prints, to the last bit (it prints -0 as 0).\n\n"
             "frames: None for every frame, a frame number, a sequence of them, or `--frames`' text\n"
             "('3,7-9', '0-99:10'). A frame outside the scene raises ValueError.")
        .def("render", &PyScene::renderFrame, py::arg("frame"), py::arg("backend") = py::none(),
             "Draws one frame and returns its pixels: a (height, width, 4) uint8 RGBA array, top row\n"
             "first, the pixels `versor render` writes for that frame (alpha 255 where the background\n"
             "is opaque and the file is RGB). The GIL is released while it draws.\n\n"
             "backend: 'auto', 'egl', 'egl-device' or 'osmesa'; None: $VERSOR_BACKEND, else auto. The\n"
             "scene's first frame starts the GL on it, and later calls draw there.")
        .def("render_sequence", &PyScene::renderSequence, py::arg("directory"), py::arg("frames") = py::none(),
             py::arg("pattern") = "frame_####.png", py::arg("jobs") = 1,
             py::arg("png_compression") = image::EncodeOptions{}.pngCompression, py::arg("backend") = py::none(),
             py::arg("clean") = false,
             "Renders frames into `directory` (made if missing) as `versor render -o directory` does: the\n"
             "same files, byte for byte, and its manifest. Returns the paths written, in frame order.\n"
             "The GIL is released while it draws and encodes.\n\n"
             "frames: as sample()'s. pattern: file names, # runs the zero-padded frame number; the\n"
             "extension picks the format. jobs: encoder threads. png_compression: 0 to 9. backend: as\n"
             "render()'s (the context render() started is used if there is one). clean: remove the\n"
             "pattern's frames in `directory` numbered beyond the scene's last (a longer render's);\n"
             "without it such frames raise ValueError before anything is drawn, as with `--clean`.")
        .def_static("build", &python::buildScene, py::arg("objects"), py::kw_only(), py::arg("output") = py::none(),
                    py::arg("camera") = py::none(), py::arg("lights") = py::none(), py::arg("check") = py::none(),
                    py::arg("name") = "scene", py::arg("base_directory") = std::filesystem::path("."),
                    py::arg("allow_read") = std::vector<std::filesystem::path>{},
                    "Builds a scene in code and validates it as a scene file with the same tables would be\n"
                    "(docs/scene-format.md), with the same messages: the values are a scene file's, as\n"
                    "Python values (dicts for tables, lists or numpy arrays for arrays).\n\n"
                    "objects: a list of dicts, each an [[object]] table (`name`, `mesh`, `rotation`, `keys`, ...).\n"
                    "  mesh: a built-in name ('cube'), a dict of a built-in's parameters, a mesh file's path\n"
                    "  (relative to base_directory), or {'vertices': (N, 3) floats, 'triangles': (M, 3) ints}.\n"
                    "  keys: a list of key dicts, a data file's dict ({'file': ...}), or columns of arrays:\n"
                    "  {'times': (N,) seconds, and one of 'wxyz'/'xyzw' (N, 4), 'euler' (N, 3) with 'order'\n"
                    "  (and 'convention'), 'axis' (N, 3) with 'angle' (N,) degrees; optional 'position' (N, 3),\n"
                    "  'turns' (N,); any other entry ('interp', 'ease', 'order') applies to every key}.\n"
                    "output, camera, check: dicts of the [output], [camera] and [check] tables. lights: a list of\n"
                    "dicts, each a [[light]]. name: names the scene in messages and is its name (the golden\n"
                    "folder versor.check compares with). base_directory: where relative mesh and data file paths\n"
                    "lead, and the folder the scene may read from; allow_read: more such folders.\n\n"
                    "Raises versor.SceneError, carrying every message (paths as in a file: object[0].keys[3].wxyz),\n"
                    "when the scene has errors; each warning is issued as a UserWarning.")
        .def("__repr__", [](const PyScene& s) {
            return "<versor.Scene " + s.scene().file + ": " + std::to_string(s.sampled().size()) + " objects, " +
                   std::to_string(s.scene().output.frameCount) + " frames>";
        });

    m.def("_check", &python::checkScenes, py::arg("scenes"), py::arg("golden"), py::arg("golden_root"), py::arg("report"),
          py::arg("summary"), py::arg("update"), py::arg("frames"), py::arg("allow_obsolete"), py::arg("max_ignored"),
          py::arg("tolerances"), py::arg("policy"), py::arg("pattern"), py::arg("jobs"), py::arg("backend"), py::arg("allow_read"),
          py::arg("animation"), py::arg("camera"), py::arg("fps"), py::arg("report_images") = "failed", py::arg("whole_report") = true,
          "versor.check's work (python/versor/checking.py): (status, a dict for each scene, the scenes for a report).\n"
          "whole_report=False writes each scene's frames into report/scenes/ but neither clears that folder first\n"
          "nor writes index.html: _write_report writes one for several checks.");
    py::class_<python::SceneChecks>(m, "_SceneChecks", "A check's scenes, for _write_report.");
    m.def("_write_report", &python::writeCombinedReport, py::arg("directory"), py::arg("checks"), py::arg("summary") = py::none(),
          "Writes one report (index.html, junit.xml) and optionally a Markdown summary of several checks' scenes.");
    m.def("load_scene", &python::loadScene, py::arg("path"), py::arg("allow_read") = std::vector<std::filesystem::path>{},
          py::arg("animation") = py::none(), py::arg("camera") = py::none(), py::arg("fps") = py::none(),
          "Loads and validates a scene: TOML (docs/scene-format.md) or a glTF asset (.gltf, .glb) played\n"
          "as one, with the command line's options: allow_read (folders the scene may read files from,\n"
          "besides its own; `--allow-read`), animation and camera (for a glTF asset: a name or index,\n"
          "camera also 'auto'; `--animation`, `--camera`), fps (frames a second instead of the scene's).\n\n"
          "Returns a versor.Scene. Raises versor.SceneError, carrying every message, when the scene has\n"
          "errors; each warning is issued as a UserWarning.");
}
