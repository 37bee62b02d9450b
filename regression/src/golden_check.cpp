#include "versor/regression/golden_check.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cctype>
#include <filesystem>
#include <iterator>
#include <map>
#include <set>

#include "versor/base/number_text.hpp"
#include "versor/regression/golden_manifest.hpp"
#include "versor/regression/golden_root.hpp"
#include "versor/base/content_hash.hpp"
#include "versor/image/image_file.hpp"
#include "versor/base/errors.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/base/file_access.hpp"

namespace versor::regression {

namespace fs = std::filesystem;

std::string Environment::describe() const {
    const auto orUnknown = [](const std::string& s) { return s.empty() ? std::string("unknown") : s; };
    return orUnknown(software) + ", " + orUnknown(glRenderer) + ", GL " + orUnknown(glVersion);
}

Environment environmentOf(const image::ImageFile& image) {
    // Text from a file, shown on terminals and in reports: at most 200 bytes
    // of it (base::printable), every byte that is not a printable character visible as \xNN.
    const auto shown = [&](std::string_view name) { return base::printable(image.textValue(name)); };
    return {shown("Software"), shown("versor:gl_renderer"), shown("versor:gl_version"), shown("versor:gl_backend")};
}

Environment environmentOf(const std::string& imagePath) {
    const auto image = image::readImageFile(imagePath, image::FinalSymlink::Refuse, image::ImageContent::Header);
    return image ? environmentOf(*image) : Environment{};
}

std::vector<std::string> CheckOutcome::obsoleteFailing() const {
    std::vector<std::string> left;
    if (obsoleteAllowed) return left;
    for (const std::string& o : obsolete)
        if (std::find(removed.begin(), removed.end(), o) == removed.end()) left.push_back(o);
    return left;
}

bool CheckOutcome::allPassed() const {
    return recordProblems.empty() && obsoleteFailing().empty() &&
           std::all_of(frames.begin(), frames.end(), [](const FrameCheck& f) { return f.passed() || f.updated; });
}

bool CheckOutcome::anyGoldenUnreadable() const {
    return std::any_of(frames.begin(), frames.end(), [](const FrameCheck& f) { return f.goldenUnreadable() && !f.updated; });
}

namespace {
// Which placeholder of --golden-root gives each of two environments its own
// goldens, in words; "" when none does (versor's version, or the GL version
// of a driver that is not Mesa, is all that differs).
std::string separatingPlaceholder(const Environment& golden, const Environment& run) {
    const auto keepsApart = [](const std::string& placeholder, const std::string& what) {
        return "; the goldens were made with " + what + ": --golden-root goldens/" + placeholder +
               " (any root with " + placeholder + " in it) keeps the goldens of each apart";
    };
    std::string which;
    if (golden.glRenderer != run.glRenderer) {
        which = keepsApart("{renderer}", "renderer " + golden.glRenderer + " and this run uses " + run.glRenderer);
        if (!golden.glBackend.empty() && golden.glBackend != run.glBackend)
            which += " (so does {backend}: " + golden.glBackend + " and " + run.glBackend + ")";
    } else if (mesaVersion(golden.glVersion) != mesaVersion(run.glVersion)) {
        which = keepsApart("{mesa}", "Mesa " + mesaVersion(golden.glVersion) + " and this run uses Mesa " + mesaVersion(run.glVersion));
    }
    return which;
}
}  // namespace

std::optional<std::string> CheckOutcome::environmentNote() const {
    for (const FrameCheck& f : frames) {
        if (f.passed() || f.updated || f.goldenMissing || f.comparison.verdict == Verdict::Unreadable) continue;
        if (!f.comparison.passed() || f.comparison.verdict == Verdict::Mismatch) {
            if (!f.goldenEnvironment.recorded())
                return "the golden carries no environment record (no versor metadata" +
                       (f.goldenEnvironment.software.empty() ? std::string() : "; its software: " + f.goldenEnvironment.software) +
                       "): it was re-saved by another tool, or not made by versor; this run uses " + environment.describe();
            if (f.goldenEnvironment == environment)
                return "the goldens were made in this same environment (" + environment.describe() +
                       "): what changed is the scene or how versor draws it";
            return "the goldens were made in another environment (" + f.goldenEnvironment.describe() + "); this run uses " +
                   environment.describe() + ". A different renderer or Mesa release moves pixels: make goldens where they are checked" +
                   separatingPlaceholder(f.goldenEnvironment, environment);
        }
    }
    return std::nullopt;
}

std::string whatIsNotAnImage(const std::string& path, const std::string& decoderMessage) {
    const auto head = base::readWholeFile(path, image::kMaxImageFileBytes);
    if (!head) return decoderMessage;
    const std::string_view bytes(*head);
    if (bytes.empty()) return "an empty file (0 bytes), not an image";
    if (bytes.substr(0, 40).find("version https://git-lfs.github.com/spec/") == 0)
        return "a Git LFS pointer, not the image: run git lfs pull (and check out the goldens' LFS objects in CI)";
    const bool text = std::all_of(bytes.begin(), bytes.begin() + std::ptrdiff_t(std::min<std::size_t>(bytes.size(), 4096)),
                                  [](char c) { return c == '\n' || c == '\r' || c == '\t' || (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f); });
    if (text) return "a text file, not an image";
    return "not an image versor can read (cut short, or of another format): " + decoderMessage;
}

namespace {
std::string shown(const fs::path& p) { return base::printable(p.string(), 4096); }

[[noreturn]] void raise(const base::Error& problem) {
    if (problem.isBadInput()) throw base::UnsupportedRequest(problem.message);
    throw base::SystemFailure(problem.message);
}

void prepare(const fs::path& folder, std::string_view role) {
    if (const base::Status prepared = base::prepareOutputFolder(folder, role); !prepared) raise(prepared.error());
}

// Whether anything (a file, a symlink, a folder) has the name `path`.
bool present(const fs::path& path) {
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(path, ec);
    if (status.type() == fs::file_type::not_found) return false;
    if (ec) throw base::SystemFailure("cannot look for " + shown(path) + ": " + ec.message());
    return true;
}

image::ImageFile readFrame(const fs::path& path) {
    auto image = image::readImageFile(path.string(), image::FinalSymlink::Refuse, image::ImageContent::Pixels);
    if (!image) throw base::SystemFailure("cannot read back the frame just rendered: " + image.error().message);
    return std::move(image).value();
}

// The frames the scene compares: its [check] frames, or every frame.
std::vector<std::int64_t> framesTheSceneCompares(const scene::Scene& scene) {
    if (scene.check.frames) return *scene.check.frames;
    std::vector<std::int64_t> all(std::size_t(std::max<std::int64_t>(scene.output.frameCount, 0)));
    for (std::size_t f = 0; f < all.size(); ++f) all[f] = std::int64_t(f);
    return all;
}

// Files with the pattern's extension in the golden folder that no frame of
// `compared` has as its name. Other files (a README, the manifest) are left alone.
std::vector<fs::path> obsoleteGoldens(const fs::path& goldens, const std::vector<std::int64_t>& compared,
                                      const sequence::FramePattern& pattern) {
    std::error_code ec;
    std::vector<fs::path> found;
    if (!fs::is_directory(goldens, ec)) return found;
    std::set<fs::path> candidates;
    for (fs::directory_iterator it(goldens, ec), end; !ec && it != end; it.increment(ec)) {
        std::string ext = it->path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        std::error_code typeError;
        if (ext == pattern.extension() && !it->is_directory(typeError)) candidates.insert(it->path().filename());
    }
    if (ec) throw base::SystemFailure("cannot list the golden folder " + shown(goldens) + ": " + ec.message());
    // Each compared frame's name crosses one off: the frames are walked once,
    // and no further than there are files left to explain.
    for (std::size_t i = 0; i < compared.size() && !candidates.empty(); ++i) candidates.erase(pattern.fileName(compared[i]));
    for (const fs::path& name : candidates) found.push_back(goldens / name);
    return found;
}

// The share of a frame's pixels its partition leaves out, judged against
// the policy (bad input) and --max-ignored (a failing frame).
void judgeIgnoredShare(const CheckRequest& request, const PixelPartition& partition, FrameCheck& check) {
    Comparison& c = check.comparison;
    const std::int64_t total = c.compared + c.ignored;
    if (c.ignored == 0 || total == 0) return;
    const double share = double(c.ignored) / double(total);
    std::string by;
    for (const std::string& name : partition.ignoredBy) by += (by.empty() ? "" : ", ") + name;
    // The share as a percentage beside its limit, a fraction as the user
    // wrote it: the percentage has the digits it takes to differ from the
    // limit's (figuresBeside), and the limit reads back as itself.
    const auto percentBeside = [&](double limit) { return base::figuresBeside(100 * share, 100 * limit, 3).measured + "%"; };
    if (request.policyMaxIgnored && share > *request.policyMaxIgnored)
        throw base::UnsupportedRequest(base::format(
            {base::Severity::Error, partition.firstIgnoredAt, "check",
             "frame " + std::to_string(check.frame) + " leaves out " + percentBeside(*request.policyMaxIgnored) + " of its pixels (" +
                 by + "), more than the CI policy allows (max_ignored = " + base::roundTripText(*request.policyMaxIgnored) + ")"}));
    std::string why;
    if (c.compared == 0) why = "compares no pixel at all: every pixel is ignored by " + by;
    else if (share > request.maxIgnored)
        why = "ignores " + percentBeside(request.maxIgnored) + " of its pixels, more than --max-ignored " +
              base::roundTripText(request.maxIgnored) + " allows, by " + by;
    if (why.empty()) return;
    c.message = why + (c.message.empty() ? "" : "; " + c.message);
    c.verdict = Verdict::Fail;
}

// Compares frame `check.frame`'s golden with the frame just drawn, and the
// golden's bytes with what the manifest records.
void compareWithGolden(const CheckRequest& request, const fs::path& diffDir, bool scratch, const MaskImages& masks,
                       const std::optional<GoldenManifest>& manifest, FrameCheck& check) {
    // A golden is read only as the file in the golden folder: a symlink
    // there fails the check (and --update changed replaces it).
    const auto golden = image::readImageFile(check.goldenPath, image::FinalSymlink::Refuse, image::ImageContent::Pixels);
    if (!golden) {
        check.comparison.verdict = Verdict::Unreadable;
        check.comparison.message =
            "the golden " + shown(check.goldenPath) + " is " + whatIsNotAnImage(check.goldenPath, golden.error().message);
        return;
    }
    if (manifest) {
        const auto entry = manifest->goldens.find(check.frame);
        if (entry == manifest->goldens.end()) {
            check.recordProblem = std::string("the golden is not recorded in ") + kGoldenManifestName +
                                  " (added by hand? --update records the goldens it writes or finds passing)";
        } else {
            const auto hash = base::hashFile(check.goldenPath);
            if (!hash) throw base::SystemFailure("cannot read the golden: " + hash.error().message);
            if (*hash != entry->second.hash)
                check.recordProblem = std::string("the golden's bytes are not those ") + kGoldenManifestName +
                                      " records (replaced since --update wrote it?)";
        }
    }
    const image::ImageFile actual = readFrame(check.actualPath);
    const PixelPartition partition =
        partitionFor(request.pixels, request.tolerances, check.frame, actual.width, actual.height, masks);
    check.comparison = compareImages(*golden, actual, partition);
    check.goldenEnvironment = environmentOf(*golden);
    const bool comparable = check.comparison.verdict == Verdict::Pass || check.comparison.verdict == Verdict::Fail;
    if (comparable || check.comparison.verdict == Verdict::Exact) judgeIgnoredShare(request, partition, check);
    if (!scratch && comparable) {
        const fs::path diff = (diffDir / check.fileName).replace_extension(".png");
        // The images are comparable, so only the write can fail: the system's failure, whatever its kind.
        if (const base::Status written = writeDifferenceImage(*golden, actual, diff.string(), &partition); !written)
            throw base::SystemFailure(written.error().message);
        check.diffPath = diff.string();
    }
}

// The manifest after an --update run: the goldens it wrote, those it
// compared and found passing, and the records of frames it did not compare
// whose files are still there. A golden that failed and was not rewritten
// keeps the record it had (or none), so it fails again next time.
GoldenManifest updatedManifest(const scene::Scene& scene, const sequence::FramePattern& pattern, const std::string& patternText,
                               const fs::path& goldens, const std::vector<std::int64_t>& sceneFrames,
                               const std::optional<GoldenManifest>& before, const CheckOutcome& outcome) {
    GoldenManifest m;
    m.scene = scene.name;
    m.frameCount = scene.output.frameCount;
    m.pattern = patternText;
    std::map<std::int64_t, const FrameCheck*> checked;
    for (const FrameCheck& f : outcome.frames) checked[f.frame] = &f;
    for (const std::int64_t frame : sceneFrames) {
        const fs::path path = goldens / pattern.fileName(frame);
        const auto it = checked.find(frame);
        const bool vouched = it != checked.end() && (it->second->updated || (!it->second->goldenMissing && it->second->comparison.passed()));
        if (vouched) {
            const auto hash = base::hashFile(path);
            if (!hash) throw base::SystemFailure("cannot read the golden to record it: " + hash.error().message);
            m.goldens[frame] = {pattern.fileName(frame), *hash};
        } else if (before) {
            const auto old = before->goldens.find(frame);
            if (old != before->goldens.end() && old->second.fileName == pattern.fileName(frame) && present(path))
                m.goldens[frame] = old->second;
        }
    }
    return m;
}
}  // namespace

CheckOutcome runCheck(const scene::Scene& scene, const CheckRequest& request) {
    const fs::path goldens(request.goldenDirectory);
    const sequence::FramePattern& pattern = request.render.pattern;
    const std::vector<std::int64_t> sceneFrames = framesTheSceneCompares(scene);
    std::vector<std::int64_t> frames = sceneFrames;
    if (!request.frames.empty()) {
        std::vector<std::int64_t> narrowed;
        std::set_intersection(sceneFrames.begin(), sceneFrames.end(), request.frames.begin(), request.frames.end(),
                              std::back_inserter(narrowed));
        if (narrowed.empty())
            throw base::UnsupportedRequest("--frames " + sequence::frameListText(request.frames) +
                                             " selects none of the frames the scene compares ([check] frames = \"" +
                                             base::printable(scene.check.framesText, 200) + "\")");
        frames = std::move(narrowed);
    }
    const auto [first, end] = sequence::shardBounds(frames.size(), request.shard);
    frames = std::vector<std::int64_t>(frames.begin() + std::ptrdiff_t(first), frames.begin() + std::ptrdiff_t(end));

    const auto recorded = readGoldenManifest(goldens);
    if (!recorded) throw base::UnsupportedRequest(recorded.error().message);
    const std::optional<GoldenManifest>& manifest = *recorded;

    // Every folder that will be written is ready before anything is drawn.
    // Frames are rendered into the report (so it can show them) or a private
    // scratch folder.
    const bool updating = request.update != UpdateMode::None || request.removeObsolete;
    if (updating) prepare(goldens, "golden folder");
    const bool scratch = request.reportDirectory.empty();
    fs::path actualDir, diffDir;
    if (scratch) {
        const auto folder = base::makeScratchFolder("versor-check");
        if (!folder) throw base::SystemFailure("cannot make a scratch folder for the frames: " + folder.error().message);
        actualDir = *folder;
    } else {
        const fs::path report(request.reportDirectory);
        prepare(report, "report folder");
        actualDir = report / "actual";
        diffDir = report / "diff";
        std::error_code ec;
        fs::remove_all(actualDir, ec);  // the frames of an earlier report (a symlink there goes, not its target)
        if (ec) throw base::SystemFailure("cannot clear " + shown(actualDir) + ": " + ec.message());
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
    outcome.obsoleteAllowed = request.allowObsolete;
    using Clock = std::chrono::steady_clock;
    const auto secondsSince = [](Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); };
    double renderShare = 0;
    if (!frames.empty()) {
        const auto start = Clock::now();
        const render::RenderReport report = render::renderSequence(scene, renderRequest, {}, never);
        outcome.environment = {request.render.software, report.glRenderer, report.glVersion, report.glBackend};
        outcome.stamp = report.stamp.text();
        renderShare = secondsSince(start) / double(frames.size());
    }

    bool anyGolden = false;
    for (const std::int64_t f : frames) {
        const auto start = Clock::now();
        FrameCheck check;
        check.frame = f;
        check.fileName = pattern.fileName(f);
        check.goldenPath = (goldens / check.fileName).string();
        check.actualPath = (actualDir / check.fileName).string();
        check.goldenMissing = !present(check.goldenPath);
        anyGolden = anyGolden || !check.goldenMissing;
        if (check.goldenMissing && manifest && manifest->goldens.count(f))
            check.recordProblem = std::string(kGoldenManifestName) + " lists this golden, and it is gone";
        if (!check.goldenMissing) compareWithGolden(request, diffDir, scratch, masks, manifest, check);
        const bool write = request.update == UpdateMode::All ||
                           (request.update == UpdateMode::Missing && check.goldenMissing) ||
                           (request.update == UpdateMode::Changed && !check.passed());  // a missing golden fails too
        if (write) {
            // The frame's bytes, through a new file in the golden folder and a
            // rename: never through whatever has the golden's name.
            const auto bytes = base::readWholeFile(check.actualPath, image::kMaxImageFileBytes);
            if (!bytes) throw base::SystemFailure("cannot read back the frame just rendered: " + bytes.error().message);
            if (const base::Status written = base::replaceFile(check.goldenPath, *bytes); !written)
                throw base::SystemFailure("cannot write the golden: " + written.error().message);
            check.updated = true;
            outcome.written.push_back(check.goldenPath);
        }
        check.seconds = renderShare + secondsSince(start);
        outcome.frames.push_back(std::move(check));
    }

    // The folder as a whole: goldens the manifest lists that are gone (of
    // frames not compared in this run), and a folder of goldens with no manifest.
    if (manifest) {
        std::set<std::int64_t> checked(frames.begin(), frames.end());
        for (const auto& [frame, entry] : manifest->goldens)
            if (!checked.count(frame) && !present(goldens / entry.fileName))
                outcome.recordProblems.push_back(shown(goldens / entry.fileName) + ": " + kGoldenManifestName +
                                                 " lists this golden, and it is gone");
    } else if (anyGolden) {
        outcome.recordProblems.push_back(shown(goldens) + " has goldens but no " + kGoldenManifestName +
                                         " recording them: `--update missing` records those that pass");
    }

    for (const fs::path& p : obsoleteGoldens(goldens, sceneFrames, pattern)) {
        outcome.obsolete.push_back(shown(p));
        if (!request.removeObsolete) continue;
        std::error_code ec;
        if (!fs::remove(p, ec) && ec) throw base::SystemFailure("cannot remove the obsolete golden " + shown(p) + ": " + ec.message());
        outcome.removed.push_back(shown(p));
    }

    if (updating) {
        const GoldenManifest next =
            updatedManifest(scene, pattern, pattern.text(), goldens, sceneFrames, manifest, outcome);
        if (const base::Status written = writeGoldenManifest(goldens, next); !written) throw base::SystemFailure(written.error().message);
        outcome.manifestWritten = true;
        // The manifest now records what this run vouched for; what it could
        // not vouch for fails on as it did.
        outcome.recordProblems.clear();
        for (FrameCheck& f : outcome.frames)
            if (next.goldens.count(f.frame) && (f.updated || f.comparison.passed())) f.recordProblem.clear();
    }
    return outcome;
}

}  // namespace versor::regression
