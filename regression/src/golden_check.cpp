#include "versor/regression/golden_check.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <unistd.h>

#include "versor/render/render_error.hpp"

namespace versor::regression {

namespace fs = std::filesystem;

std::string Environment::describe() const {
    const auto orUnknown = [](const std::string& s) { return s.empty() ? std::string("unknown") : s; };
    return orUnknown(software) + ", " + orUnknown(glRenderer) + ", GL " + orUnknown(glVersion);
}

Environment environmentOf(const std::string& imagePath) {
    Environment e;
    auto in = OIIO::ImageInput::open(imagePath);
    if (!in) {
        OIIO::geterror();
        return e;
    }
    const OIIO::ImageSpec& spec = in->spec();
    e.software = spec.get_string_attribute("Software");
    e.glRenderer = spec.get_string_attribute("versor:gl_renderer");
    e.glVersion = spec.get_string_attribute("versor:gl_version");
    return e;
}

bool CheckOutcome::allPassed() const {
    return std::all_of(frames.begin(), frames.end(), [](const FrameCheck& f) { return f.passed() || f.updated; });
}

std::optional<std::string> CheckOutcome::environmentNote() const {
    for (const FrameCheck& f : frames) {
        if (f.passed() || f.updated || f.goldenMissing) continue;
        if (f.goldenEnvironment == environment)
            return "the goldens were made in this same environment (" + environment.describe() +
                   "): what changed is the scene or how versor draws it";
        return "the goldens were made in another environment (" + f.goldenEnvironment.describe() + "); this run uses " +
               environment.describe() + ". A different renderer or Mesa release moves pixels: make goldens where they are checked";
    }
    return std::nullopt;
}

std::vector<std::int64_t> sampleFrames(std::int64_t n) {
    std::vector<std::int64_t> frames = {0, n / 3, (2 * n) / 3, n - 1};
    std::sort(frames.begin(), frames.end());
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
    return frames;
}

CheckOutcome runCheck(const scene::Scene& scene, const CheckRequest& request) {
    const fs::path goldens(request.goldenDirectory);
    const render::FramePattern& pattern = request.render.pattern;
    std::vector<std::int64_t> frames = request.frames;
    if (frames.empty()) {
        for (std::int64_t f = 0; f < scene.output.frameCount; ++f)
            if (fs::exists(goldens / pattern.fileName(f))) frames.push_back(f);
        if (frames.empty() && request.update != UpdateMode::None) frames = sampleFrames(scene.output.frameCount);
    }

    // Render into the report (so it can show the frames) or a scratch folder.
    const bool scratch = request.reportDirectory.empty();
    const fs::path actualDir = scratch ? fs::temp_directory_path() / ("versor-check-" + std::to_string(::getpid()))
                                       : fs::path(request.reportDirectory) / "actual";
    fs::remove_all(actualDir);
    fs::create_directories(actualDir);
    struct Cleanup {
        fs::path dir;
        bool active;
        ~Cleanup() {
            std::error_code ec;
            if (active) fs::remove_all(dir, ec);
        }
    } cleanup{actualDir, scratch};

    render::RenderRequest renderRequest = request.render;
    renderRequest.frames = frames;
    renderRequest.outputDirectory = actualDir.string();
    renderRequest.resume = false;
    const std::atomic<bool> never{false};
    CheckOutcome outcome;
    outcome.sequenceLength = scene.output.frameCount;
    if (!frames.empty()) {
        const render::RenderReport report = render::renderSequence(scene, renderRequest, {}, never);
        outcome.environment = {request.render.software, report.glRenderer, report.glVersion};
    }

    if (request.update != UpdateMode::None) fs::create_directories(goldens);
    if (!request.reportDirectory.empty()) fs::create_directories(fs::path(request.reportDirectory) / "diff");
    for (const std::int64_t f : frames) {
        FrameCheck check;
        check.frame = f;
        check.fileName = pattern.fileName(f);
        check.goldenPath = (goldens / check.fileName).string();
        check.actualPath = (actualDir / check.fileName).string();
        check.goldenMissing = !fs::exists(check.goldenPath);
        if (!check.goldenMissing) {
            check.comparison = compareFiles(check.goldenPath, check.actualPath, request.tolerances);
            check.goldenEnvironment = environmentOf(check.goldenPath);
            const bool comparable = check.comparison.verdict == Verdict::Pass || check.comparison.verdict == Verdict::Fail;
            if (!request.reportDirectory.empty() && comparable) {
                const fs::path diff = (fs::path(request.reportDirectory) / "diff" / check.fileName).replace_extension(".png");
                if (!writeDifferenceImage(check.goldenPath, check.actualPath, diff.string()))
                    check.diffPath = diff.string();
            }
        }
        const bool write = request.update == UpdateMode::All ||
                           (request.update == UpdateMode::Missing && check.goldenMissing) ||
                           (request.update == UpdateMode::Changed && !check.passed());  // a missing golden fails too
        if (write) {
            std::error_code ec;
            fs::copy_file(check.actualPath, check.goldenPath, fs::copy_options::overwrite_existing, ec);
            if (ec) throw render::RenderError("cannot write the golden " + check.goldenPath + ": " + ec.message());
            check.updated = true;
            outcome.written.push_back(check.goldenPath);
        }
        outcome.frames.push_back(std::move(check));
    }
    return outcome;
}

}  // namespace versor::regression
