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
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "versor/base/errors.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/io/scene_loader.hpp"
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

std::unique_ptr<PyScene> loadScene(const std::filesystem::path& file, const std::vector<std::filesystem::path>& allowRead,
                                   const std::optional<std::string>& animation, const std::optional<std::string>& camera,
                                   std::optional<double> fps) {
    const std::string path = file.string();
    std::vector<std::string> folders;
    for (const auto& folder : allowRead) folders.push_back(folder.string());
    io::LoadResult result = io::loadSceneFile(path, {folders, animation.value_or(""), camera.value_or(""), fps});
    if (!result.scene) raiseSceneError(path, result.diagnostics);
    for (const base::Diagnostic& d : result.diagnostics.all())
        if (d.severity == base::Severity::Warning && PyErr_WarnEx(PyExc_UserWarning, base::format(d).c_str(), 1) != 0)
            throw py::error_already_set();  // warnings turned into errors
    return std::make_unique<PyScene>(std::move(*result.scene));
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
        .def("__repr__", [](const PyScene& s) {
            return "<versor.Scene " + s.scene().file + ": " + std::to_string(s.sampled().size()) + " objects, " +
                   std::to_string(s.scene().output.frameCount) + " frames>";
        });

    m.def("load_scene", &python::loadScene, py::arg("path"), py::arg("allow_read") = std::vector<std::filesystem::path>{},
          py::arg("animation") = py::none(), py::arg("camera") = py::none(), py::arg("fps") = py::none(),
          "Loads and validates a scene: TOML (docs/scene-format.md) or a glTF asset (.gltf, .glb) played\n"
          "as one, with the command line's options: allow_read (folders the scene may read files from,\n"
          "besides its own; `--allow-read`), animation and camera (for a glTF asset: a name or index,\n"
          "camera also 'auto'; `--animation`, `--camera`), fps (frames a second instead of the scene's).\n\n"
          "Returns a versor.Scene. Raises versor.SceneError, carrying every message, when the scene has\n"
          "errors; each warning is issued as a UserWarning.");
}
