#include "versor/regression/golden_check.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <filesystem>
#include <set>

#include "versor/render/image_file.hpp"
#include "versor/render/render_error.hpp"
#include "versor/render/safe_files.hpp"
#include "versor/scene/file_access.hpp"

namespace versor::regression {

namespace fs = std::filesystem;

std::string Environment::describe() const {
    const auto orUnknown = [](const std::string& s) { return s.empty() ? std::string("unknown") : s; };
    return orUnknown(software) + ", " + orUnknown(glRenderer) + ", GL " + orUnknown(glVersion);
}

Environment environmentOf(const render::ImageFile& image) {
    // Text from a file, shown on terminals and in reports: at most 200 bytes
    // of it (scene::printable), every byte that is not a printable character visible as \xNN.
    const auto shown = [&](std::string_view name) { return scene::printable(image.textValue(name)); };
    return {shown("Software"), shown("versor:gl_renderer"), shown("versor:gl_version")};
}

Environment environmentOf(const std::string& imagePath) {
    std::string error;
    const auto image = render::readImageFile(imagePath, render::FinalSymlink::Refuse, render::ImageContent::Header, error);
    return image ? environmentOf(*image) : Environment{};
}

bool CheckOutcome::allPassed() const {
    return std::all_of(frames.begin(), frames.end(), [](const FrameCheck& f) { return f.passed() || f.updated; });
}

std::optional<std::string> CheckOutcome::environmentNote() const {
    for (const FrameCheck& f : frames) {
        if (f.passed() || f.updated || f.goldenMissing || f.comparison.verdict == Verdict::Unreadable) continue;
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

namespace {
std::string shown(const fs::path& p) { return scene::printable(p.string(), 4096); }

[[noreturn]] void raise(const render::FolderProblem& problem) {
    if (problem.badPath) throw render::UnsupportedRequest(problem.message);
    throw render::RenderError(problem.message);
}

void prepare(const fs::path& folder, std::string_view role) {
    if (const auto problem = render::prepareOutputFolder(folder, role)) raise(*problem);
}

// Whether anything (a file, a symlink, a folder) has the name `path`.
bool present(const fs::path& path) {
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(path, ec);
    if (status.type() == fs::file_type::not_found) return false;
    if (ec) throw render::RenderError("cannot look for " + shown(path) + ": " + ec.message());
    return true;
}

render::ImageFile readFrame(const fs::path& path) {
    std::string error;
    auto image = render::readImageFile(path.string(), render::FinalSymlink::Refuse, render::ImageContent::Pixels, error);
    if (!image) throw render::RenderError("cannot read back the frame just rendered: " + error);
    return std::move(*image);
}
// Files with the pattern's extension in the golden folder that no frame of
// the scene has as its name. Other files (a README) are left alone.
void findObsolete(const fs::path& goldens, const scene::Scene& scene, const render::FramePattern& pattern, bool remove,
                  CheckOutcome& outcome) {
    std::error_code ec;
    if (!fs::is_directory(goldens, ec)) return;
    std::set<fs::path> candidates;
    for (fs::directory_iterator it(goldens, ec), end; !ec && it != end; it.increment(ec)) {
        std::string ext = it->path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        std::error_code typeError;
        if (ext == pattern.extension() && !it->is_directory(typeError)) candidates.insert(it->path().filename());
    }
    // Each frame's name crosses one off: a sequence is walked once, and no
    // further than there are files left to explain.
    for (std::int64_t f = 0; f < scene.output.frameCount && !candidates.empty(); ++f) candidates.erase(pattern.fileName(f));
    std::vector<fs::path> found;
    for (const fs::path& name : candidates) found.push_back(goldens / name);
    if (ec) throw render::RenderError("cannot list the golden folder " + shown(goldens) + ": " + ec.message());
    std::sort(found.begin(), found.end());
    for (const fs::path& p : found) {
        outcome.obsolete.push_back(shown(p));
        if (!remove) continue;
        if (!fs::remove(p, ec) && ec) throw render::RenderError("cannot remove the obsolete golden " + shown(p) + ": " + ec.message());
        outcome.removed.push_back(shown(p));
    }
}
}  // namespace

CheckOutcome runCheck(const scene::Scene& scene, const CheckRequest& request) {
    const fs::path goldens(request.goldenDirectory);
    const render::FramePattern& pattern = request.render.pattern;
    std::vector<std::int64_t> frames = request.frames;
    if (frames.empty()) {
        for (std::int64_t f = 0; f < scene.output.frameCount; ++f)
            if (present(goldens / pattern.fileName(f))) frames.push_back(f);
        if (frames.empty() && request.update != UpdateMode::None) frames = sampleFrames(scene.output.frameCount);
    }
    const auto [first, end] = scene::shardBounds(frames.size(), request.shard);
    frames = std::vector<std::int64_t>(frames.begin() + std::ptrdiff_t(first), frames.begin() + std::ptrdiff_t(end));

    // Every folder that will be written is ready before anything is drawn.
    // Frames are rendered into the report (so it can show them) or a private
    // scratch folder.
    if (request.update != UpdateMode::None) prepare(goldens, "golden folder");
    const bool scratch = request.reportDirectory.empty();
    fs::path actualDir, diffDir;
    if (scratch) {
        std::string error;
        const auto folder = render::makeScratchFolder("versor-check", error);
        if (!folder) throw render::RenderError("cannot make a scratch folder for the frames: " + error);
        actualDir = *folder;
    } else {
        const fs::path report(request.reportDirectory);
        prepare(report, "report folder");
        actualDir = report / "actual";
        diffDir = report / "diff";
        std::error_code ec;
        fs::remove_all(actualDir, ec);  // the frames of an earlier report (a symlink there goes, not its target)
        if (ec) throw render::RenderError("cannot clear " + shown(actualDir) + ": " + ec.message());
        prepare(actualDir, "report folder");
        prepare(diffDir, "report folder");
    }
    struct Cleanup {
        fs::path dir;
        bool active;
        ~Cleanup() {
            std::error_code ec;
            if (active) fs::remove_all(dir, ec);
        }
    } cleanup{actualDir, scratch};

    // Masks are read (and their size checked) before anything is drawn: a bad one is bad input.
    const MaskImages masks = readMasks(request.pixels, request.render.size.width, request.render.size.height);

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

    for (const std::int64_t f : frames) {
        FrameCheck check;
        check.frame = f;
        check.fileName = pattern.fileName(f);
        check.goldenPath = (goldens / check.fileName).string();
        check.actualPath = (actualDir / check.fileName).string();
        check.goldenMissing = !present(check.goldenPath);
        if (!check.goldenMissing) {
            // A golden is read only as the file in the golden folder: a symlink
            // there fails the check (and --update changed replaces it).
            std::string error;
            const auto golden =
                render::readImageFile(check.goldenPath, render::FinalSymlink::Refuse, render::ImageContent::Pixels, error);
            if (!golden) {
                check.comparison.verdict = Verdict::Unreadable;
                check.comparison.message = "the golden: " + error;
            } else {
                const render::ImageFile actual = readFrame(check.actualPath);
                const PixelPartition partition =
                    partitionFor(request.pixels, request.tolerances, f, actual.width, actual.height, masks);
                check.comparison = compareImages(*golden, actual, partition);
                check.goldenEnvironment = environmentOf(*golden);
                const bool comparable = check.comparison.verdict == Verdict::Pass || check.comparison.verdict == Verdict::Fail;
                if (!scratch && comparable) {
                    const fs::path diff = (diffDir / check.fileName).replace_extension(".png");
                    if (const auto problem = writeDifferenceImage(*golden, actual, diff.string(), &partition))
                        throw render::RenderError(*problem);
                    check.diffPath = diff.string();
                }
            }
        }
        const bool write = request.update == UpdateMode::All ||
                           (request.update == UpdateMode::Missing && check.goldenMissing) ||
                           (request.update == UpdateMode::Changed && !check.passed());  // a missing golden fails too
        if (write) {
            // The frame's bytes, through a new file in the golden folder and a
            // rename: never through whatever has the golden's name.
            std::string error;
            const auto bytes = scene::readWholeFile(check.actualPath, render::kMaxImageFileBytes, error);
            if (!bytes) throw render::RenderError("cannot read back the frame just rendered: " + error);
            if (const auto problem = render::replaceFile(check.goldenPath, *bytes))
                throw render::RenderError("cannot write the golden: " + *problem);
            check.updated = true;
            outcome.written.push_back(check.goldenPath);
        }
        outcome.frames.push_back(std::move(check));
    }
    findObsolete(goldens, scene, pattern, request.update == UpdateMode::All, outcome);
    return outcome;
}

}  // namespace versor::regression
