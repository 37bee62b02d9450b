// versor accept DIR [--scene NAME ...] [--frames LIST]: copy the actual
// frames a check kept in its report over their goldens, and record them in
// each golden folder's manifest, as `check --update changed,obsolete` would,
// without drawing anything again.
//
// The report is hostile input (a CI artifact): every write goes to a golden
// folder it names as goldenRoot/<scene name> (or --golden), to a file name
// the scene's pattern gives one of the scene's frames; nothing is written
// before every scene asked for has been checked against the scene file and
// versor as they are now.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "commands.hpp"
#include "scene_input.hpp"
#include "versor/base/content_hash.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/image/image_file.hpp"
#include "versor/regression/golden_manifest.hpp"
#include "versor/regression/report_record.hpp"
#include "versor/sequence/frame_pattern.hpp"
#include "versor/sequence/frames.hpp"
#include "versor/sequence/render_stamp.hpp"

namespace versor::cli {

namespace {
namespace fs = std::filesystem;

std::string shown(const std::string& s) { return base::printable(s, 4096); }

// Refusal with a message: bad input (exit 2) or a failing system (exit 3).
struct Refusal {
    int status;
    std::string message;
};

struct Copy {
    std::int64_t frame;
    fs::path actual, golden;
    std::string hash;  ///< of the actual, as the report recorded it
};

// What accepting one scene will do, worked out before anything is written.
struct Plan {
    const regression::SceneRecord* scene = nullptr;
    fs::path goldens;
    std::string patternText;
    std::int64_t frameCount = 0;
    std::vector<std::int64_t> sceneFrames;  ///< the frames the scene compares
    std::vector<Copy> copies;
    /// Frames the report found passing (and in the --frames list), with the golden hash it compared.
    std::map<std::int64_t, std::string> vouched;
    std::vector<fs::path> obsolete;
};

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

// Why the scene cannot be accepted from this report, or nothing.
std::optional<std::string> whyNotAcceptable(const regression::SceneRecord& s) {
    if (!s.check.problem.empty()) return "it was not checked (" + s.check.problem + ")";
    if (s.check.orphanFolder) return "it is a golden folder with no scene; remove it with: " + s.check.acceptCommand;
    for (const regression::FrameCheck& f : s.check.outcome.frames)
        if (f.goldenUnreadable() && !f.updated)
            return "its golden " + f.goldenPath + " is no image: fix it where it came from (git lfs pull), never accept over it";
    return std::nullopt;
}

Plan planScene(const regression::ReportRecord& record, const regression::SceneRecord& s, const fs::path& directory,
               const std::optional<std::string>& framesOption, const sequence::FramePattern& pattern) {
    const std::string name = s.check.name;
    Plan plan;
    plan.scene = &s;
    plan.patternText = record.pattern;
    // The golden folder as check makes it from the options the record names,
    // never a path the record gives for the scene on its own.
    plan.goldens = !record.goldenRoot.empty() ? fs::path(record.goldenRoot) / name : fs::path(record.golden);
    if (record.goldenRoot.empty() == record.golden.empty())
        throw Refusal{kBadInput, "the report names no golden folder (neither golden_root nor golden, or both)"};
    if (s.goldenFolder != plan.goldens.string())
        throw Refusal{kBadInput, "scene " + shown(name) + ": the report's golden folder " + shown(s.goldenFolder) + " is not " +
                                     shown(plan.goldens.string()) + ", the folder its golden options name for the scene"};

    SceneInputOptions input;
    input.allowRead = record.allowRead;
    input.animation = record.animation;
    input.camera = record.camera;
    input.fps = record.fps;
    const auto scene = loadSceneReporting(s.check.file, input);
    if (!scene)
        throw Refusal{kBadInput, "scene " + shown(name) + ": " + shown(s.check.file) +
                                     " no longer loads (above): it changed since the report was made; check it again"};
    if (scene->name != name)
        throw Refusal{kBadInput, "scene " + shown(name) + ": its file " + shown(s.check.file) + " is now the scene " + shown(scene->name)};
    const auto hash = base::hashFile(s.check.file);
    if (!hash) throw Refusal{base::exitStatusOf(hash.error().kind), hash.error().message};
    if (*hash != s.sceneHash)
        throw Refusal{kBadInput, "scene " + shown(name) + ": the scene file " + shown(s.check.file) +
                                     " changed since the report was made: check it again and accept that report"};
    // The stamp the frames were drawn under, against what this versor would
    // draw now: the scene with what it reads, the options, versor's version.
    // The GL is left out: a report made on a CI runner is accepted anywhere.
    const auto made = sequence::RenderStamp::parse(s.stamp);
    if (!made) throw Refusal{kBadInput, "scene " + shown(name) + ": the report records no render stamp for its frames"};
    const sequence::PixelOptions options{scene->output.width, scene->output.height, scene->output.samples, pattern.extension()};
    const auto now = sequence::makeStamp(*scene, options, std::string("versor ") + VERSOR_VERSION, {});
    if (!now) throw Refusal{base::exitStatusOf(now.error().kind), "scene " + shown(name) + ": " + now.error().message};
    sequence::RenderStamp expected = *now;
    expected.gl = made->gl;
    if (const auto stale = sequence::staleReason(expected, made))
        throw Refusal{kBadInput, "scene " + shown(name) + ": the render stamp changed since the report was made (" + *stale +
                                     "): check it again and accept that report"};

    plan.frameCount = scene->output.frameCount;
    if (scene->check.frames) plan.sceneFrames = *scene->check.frames;
    else
        for (std::int64_t f = 0; f < scene->output.frameCount; ++f) plan.sceneFrames.push_back(f);
    std::optional<std::set<std::int64_t>> only;
    if (framesOption) {
        const auto list = sequence::selectFrameList(*framesOption, scene->output.frameCount);
        if (!list) throw Refusal{kBadInput, "--frames: scene " + shown(name) + ": " + list.error().message};
        only.emplace(list->begin(), list->end());
    }
    const std::set<std::int64_t> compared(plan.sceneFrames.begin(), plan.sceneFrames.end());
    const fs::path kept = record.goldenRoot.empty() ? directory / "actual" : directory / "scenes" / name / "actual";
    const auto& frames = s.check.outcome.frames;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const regression::FrameCheck& f = frames[i];
        if (only && !only->count(f.frame)) continue;
        if (!compared.count(f.frame) || f.fileName != pattern.fileName(f.frame))
            throw Refusal{kBadInput, "scene " + shown(name) + ": the report's frame " + std::to_string(f.frame) + " (" +
                                         shown(f.fileName) + ") is not a frame the scene compares under the pattern " + shown(record.pattern)};
        const std::string recordedHash = i < s.frames.size() ? s.frames[i].goldenHash : "";
        if (f.passed()) {
            if (!recordedHash.empty()) plan.vouched[f.frame] = recordedHash;
            continue;
        }
        if (f.updated) continue;
        const std::string actualHash = i < s.frames.size() ? s.frames[i].actualHash : "";
        if (actualHash.empty())
            throw Refusal{kBadInput, "scene " + shown(name) + ": the report kept no actual frame for frame " + std::to_string(f.frame)};
        const fs::path actual = kept / f.fileName;
        const auto keptHash = base::hashFile(actual);
        if (!keptHash) throw Refusal{base::exitStatusOf(keptHash.error().kind), "scene " + shown(name) + ": " + keptHash.error().message};
        if (*keptHash != actualHash)
            throw Refusal{kBadInput, "scene " + shown(name) + ": " + shown(actual.string()) +
                                         " is not the frame the check kept (its bytes changed since): check again"};
        plan.copies.push_back({f.frame, actual, plan.goldens / f.fileName, actualHash});
    }
    // Obsolete goldens go with the whole scene, as --update changed,obsolete
    // removes them; a narrowed accept leaves them.
    if (!only)
        for (const std::string& obsolete : s.obsoleteNames) {
            const fs::path path = plan.goldens / obsolete;
            bool usedName = false;
            for (const std::int64_t f : plan.sceneFrames) usedName = usedName || pattern.fileName(f) == obsolete;
            std::error_code ec;
            if (regression::isPlainName(obsolete) && !usedName && lower(fs::path(obsolete).extension().string()) == pattern.extension() &&
                fs::is_regular_file(fs::symlink_status(path, ec)))
                plan.obsolete.push_back(path);
        }
    return plan;
}

// The manifest after the copies, as check --update changed would write it:
// the goldens copied, those the report found passing (if still the bytes it
// compared), and the records of other frames whose files are still there.
regression::GoldenManifest acceptedManifest(const Plan& plan, const std::string& sceneName, const sequence::FramePattern& pattern,
                                            const std::optional<regression::GoldenManifest>& before) {
    regression::GoldenManifest m;
    m.scene = sceneName;
    m.frameCount = plan.frameCount;
    m.pattern = plan.patternText;
    std::map<std::int64_t, std::string> copied;
    for (const Copy& c : plan.copies) copied[c.frame] = c.hash;
    for (const std::int64_t frame : plan.sceneFrames) {
        const std::string fileName = pattern.fileName(frame);
        const fs::path path = plan.goldens / fileName;
        if (const auto it = copied.find(frame); it != copied.end()) {
            m.goldens[frame] = {fileName, it->second};
            continue;
        }
        std::error_code ec;
        const bool present = fs::is_regular_file(fs::symlink_status(path, ec));
        if (const auto it = plan.vouched.find(frame); it != plan.vouched.end() && present) {
            const auto hash = base::hashFile(path);
            if (hash && *hash == it->second) {
                m.goldens[frame] = {fileName, *hash};
                continue;
            }
        }
        if (before) {
            const auto old = before->goldens.find(frame);
            if (old != before->goldens.end() && old->second.fileName == fileName && present) m.goldens[frame] = old->second;
        }
    }
    return m;
}

void apply(const Plan& plan, const sequence::FramePattern& pattern, bool quiet) {
    const std::string& name = plan.scene->check.name;
    if (const base::Status prepared = base::prepareOutputFolder(plan.goldens, "golden folder"); !prepared)
        throw Refusal{base::exitStatusOf(prepared.error().kind), prepared.error().message};
    const auto before = regression::readGoldenManifest(plan.goldens);
    if (!before) throw Refusal{base::exitStatusOf(before.error().kind), before.error().message};
    for (const Copy& c : plan.copies) {
        const auto bytes = base::readWholeFile(c.actual, image::kMaxImageFileBytes);
        if (!bytes) throw Refusal{base::exitStatusOf(bytes.error().kind), "scene " + shown(name) + ": " + bytes.error().message};
        if (base::hashBytes(*bytes) != c.hash)
            throw Refusal{kBadInput, "scene " + shown(name) + ": " + shown(c.actual.string()) +
                                         " is not the frame the check kept (its bytes changed since): check again"};
        if (const base::Status written = base::replaceFile(c.golden, *bytes); !written)
            throw Refusal{kSystemFailure, "cannot write the golden: " + written.error().message};
        if (!quiet) std::cout << "accepted " << shown(c.golden.string()) << "\n";
    }
    for (const fs::path& p : plan.obsolete) {
        std::error_code ec;
        if (!fs::remove(p, ec) && ec)
            throw Refusal{kSystemFailure, "cannot remove the obsolete golden " + shown(p.string()) + ": " + ec.message()};
        if (!quiet) std::cout << "removed obsolete golden " << shown(p.string()) << "\n";
    }
    const regression::GoldenManifest next = acceptedManifest(plan, name, pattern, *before);
    if (const base::Status written = regression::writeGoldenManifest(plan.goldens, next); !written)
        throw Refusal{kSystemFailure, written.error().message};
    if (!quiet)
        std::cout << "recorded the goldens in " << shown((plan.goldens / regression::kGoldenManifestName).string()) << "\n";
}
}  // namespace

Command addAcceptCommand(CLI::App& app) {
    struct Options {
        std::string report, frames;
        std::vector<std::string> scenes;
        bool quiet = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("accept", "Copy the frames a `check --report DIR` kept over their goldens, as --update changed would");
    cmd->footer(
        "Each failing frame's kept actual is copied over its golden (by rename), the scene's obsolete goldens are removed, and the\n"
        "golden folder's manifest is written, as `check --update changed,obsolete` would; nothing is drawn again. Refused (exit 2,\n"
        "nothing written) when the report was made by another versor, a scene file or a file it reads changed since, a kept frame's\n"
        "bytes changed, or report.json is not a record versor wrote (it never names a file outside the golden folders).");
    cmd->add_option("report", o->report, "The report folder of the check (holding report.json)")->required();
    cmd->add_option("--scene", o->scenes, "Accept only this scene (repeatable; default: every failing scene of the report)");
    cmd->add_option("--frames", o->frames,
                    "Accept only these frames of each scene: N, A-B, A-B:STEP or a list of them (obsolete goldens are then kept)");
    cmd->add_flag("-q,--quiet", o->quiet, "Print only the final line");
    return {cmd, [o]() {
        const fs::path directory(o->report);
        const auto record = regression::readReportRecord(directory);
        if (!record) {
            std::cerr << "versor accept: " << record.error().message << "\n";
            return base::exitStatusOf(record.error().kind);
        }
        const std::string versor = std::string("versor ") + VERSOR_VERSION;
        if (record->versor != versor) {
            std::cerr << "versor accept: " << shown(o->report) << " was made by " << shown(record->versor) << ", and this is " << versor
                      << ": the frames were drawn by another versor (its render stamp differs); check again with this one\n";
            return int(kBadInput);
        }
        const auto pattern = sequence::FramePattern::parse(record->pattern);
        if (!pattern) {
            std::cerr << "versor accept: " << shown(o->report) << ": the report's pattern: " << pattern.error().message << "\n";
            return int(kBadInput);
        }
        // The scenes to accept: those named, or every failing one that can be.
        std::vector<const regression::SceneRecord*> chosen;
        for (const std::string& name : o->scenes) {
            const auto it = std::find_if(record->scenes.begin(), record->scenes.end(),
                                         [&](const regression::SceneRecord& s) { return s.check.name == name && !s.check.orphanFolder; });
            if (it == record->scenes.end()) {
                std::string names;
                for (const regression::SceneRecord& s : record->scenes) names += (names.empty() ? "" : ", ") + shown(s.check.name);
                std::cerr << "versor accept: --scene " << shown(name) << ": no such scene in " << shown(o->report) << " (it has "
                          << (names.empty() ? "none" : names) << ")\n";
                return int(kBadInput);
            }
            if (const auto why = whyNotAcceptable(*it)) {
                std::cerr << "versor accept: scene " << shown(name) << " cannot be accepted: " << *why << "\n";
                return int(kBadInput);
            }
            if (std::find(chosen.begin(), chosen.end(), &*it) == chosen.end()) chosen.push_back(&*it);
        }
        if (o->scenes.empty())
            for (const regression::SceneRecord& s : record->scenes)
                if (!s.check.passed() && !whyNotAcceptable(s) && !s.check.acceptCommand.empty()) chosen.push_back(&s);
        const std::optional<std::string> frames = o->frames.empty() ? std::nullopt : std::optional<std::string>(o->frames);
        std::vector<Plan> plans;
        try {
            // Every scene is checked before any golden is written.
            for (const regression::SceneRecord* s : chosen) plans.push_back(planScene(*record, *s, directory, frames, *pattern));
            for (const Plan& plan : plans) apply(plan, *pattern, o->quiet);
        } catch (const Refusal& r) {
            std::cerr << "versor accept: " << (r.status == kSystemFailure ? "error: " : "") << r.message << "\n";
            return r.status;
        }
        std::size_t copied = 0;
        for (const Plan& plan : plans) copied += plan.copies.size();
        std::cout << "versor accept: " << copied << (copied == 1 ? " golden" : " goldens") << " accepted, of " << plans.size()
                  << (plans.size() == 1 ? " scene\n" : " scenes\n");
        return int(kSuccess);
    }};
}

}  // namespace versor::cli
