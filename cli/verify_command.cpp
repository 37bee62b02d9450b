// versor verify DIR [--scene SCENE] [--frames ...]: is a sequence on disk
// whole? Reads every manifest in the folder, then checks each expected frame:
// it exists, decodes, has the manifest's size, its bytes match the manifest's
// hash and its stamp the manifest's, and (with --scene) the stamp is the one
// the scene would be drawn with now.
#include <algorithm>
#include <atomic>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <map>
#include <string_view>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>


#include "commands.hpp"
#include "versor/base/shell_word.hpp"
#include "scene_input.hpp"
#include "usable_cores.hpp"
#include "versor/sequence/frame_inspection.hpp"
#include "versor/sequence/frame_pattern.hpp"
#include "versor/sequence/manifest.hpp"
#include "versor/base/errors.hpp"
#include "versor/base/file_access.hpp"
#include "versor/io/scene_loader.hpp"
#include "versor/render/gl_context.hpp"

namespace versor::cli {

namespace {
namespace fs = std::filesystem;
using base::shellPathWord;
using base::shellWord;

struct Options {
    std::string folder, scene, frames;
    int jobs = 0;
    bool quiet = false;
    SceneInputOptions input;
};

std::string shown(const std::string& s) { return base::printable(s, 4096); }

// "32x32, 3 channels": the channel count too, since a size alone may match while the channels do not.
std::string shape(int width, int height, int channels) {
    return std::to_string(width) + "x" + std::to_string(height) + ", " + std::to_string(channels) + (channels == 1 ? " channel" : " channels");
}

int badInput(const std::string& message) {
    std::cerr << "versor verify: " << message << "\n";
    return kBadInput;
}

enum class Finding { Whole, Missing, Corrupt, Stale };

struct FrameFinding {
    FrameFinding() = default;
    FrameFinding(Finding f, std::string d, std::size_t m = 0, std::vector<std::size_t> all = {})
        : finding(f), detail(std::move(d)), manifest(m), matching(std::move(all)) {}
    Finding finding = Finding::Whole;
    std::string detail;
    std::size_t manifest = 0;            ///< for a whole frame: the manifest whose record it is
    std::vector<std::size_t> matching;   ///< for a whole frame: every manifest recording these bytes
};

// One manifest's entry for a frame.
struct Entry {
    std::size_t manifest = 0;
    const sequence::FrameRecord* record = nullptr;
};

// The render the folder is of, by its stamp. Each frame is renamed into
// place, so the file on disk is the last one written: a render all of whose
// frames are on disk as its manifests record them (complete) is newer than
// any render whose frames it overwrote, and wins; else the render with the
// most frames on disk as recorded; manifests' records break a tie.
std::string referenceStamp(const std::vector<sequence::Manifest>& manifests, const std::vector<std::int64_t>& checked,
                           const std::vector<FrameFinding>& findings, bool everyFrameChecked) {
    struct Standing {
        bool complete = false;
        std::int64_t onDisk = 0, records = 0;
        std::vector<sequence::FrameRange> sequence;
        std::int64_t onDiskInSequence = 0;
    };
    std::map<std::string, Standing> stamps;
    for (const sequence::Manifest& m : manifests) {
        Standing& s = stamps[m.stamp];
        s.records += std::int64_t(m.files.size()) + 1;
        s.sequence = sequence::uniteRanges(s.sequence, m.sequence);
    }
    for (std::size_t i = 0; i < checked.size(); ++i) {
        if (findings[i].finding != Finding::Whole) continue;
        std::vector<std::string> seen;  // a frame counts once for each stamp recording it
        for (const std::size_t k : findings[i].matching) {
            const std::string& stamp = manifests[k].stamp;
            if (std::find(seen.begin(), seen.end(), stamp) != seen.end()) continue;
            seen.push_back(stamp);
            Standing& s = stamps[stamp];
            ++s.onDisk;
            if (sequence::rangesContain(s.sequence, checked[i])) ++s.onDiskInSequence;
        }
    }
    for (auto& [stamp, s] : stamps) s.complete = everyFrameChecked && s.onDiskInSequence == sequence::framesInRanges(s.sequence);
    return std::max_element(stamps.begin(), stamps.end(), [](const auto& a, const auto& b) {
               return std::tie(a.second.complete, a.second.onDisk, a.second.records) <
                      std::tie(b.second.complete, b.second.onDisk, b.second.records);
           })->first;
}

int run(const Options& o) {
    std::error_code ec;
    if (!fs::is_directory(o.folder, ec)) return badInput(shown(o.folder) + ": " + (fs::exists(o.folder, ec) ? "not a folder" : "no such folder"));

    // Every manifest, in name order.
    std::vector<std::string> names;
    for (fs::directory_iterator it(o.folder, ec), end; !ec && it != end; it.increment(ec))
        if (sequence::isManifestFileName(it->path().filename().string())) names.push_back(it->path().filename().string());
    if (ec) {
        std::cerr << "versor verify: error: cannot list " << shown(o.folder) << ": " << ec.message() << "\n";
        return kSystemFailure;
    }
    std::sort(names.begin(), names.end());
    if (names.empty())
        return badInput(shown(o.folder) + " holds no manifest (versor-manifest-K-of-N.json): nothing says what it should hold; "
                        "versor render writes one per shard");
    std::uint64_t total = 0;
    for (const std::string& name : names) {
        std::error_code sizeError;
        const auto size = fs::file_size(fs::path(o.folder) / name, sizeError);
        total += sizeError ? 0 : size;
    }
    if (total > sequence::kMaxManifestFolderBytes)
        return badInput(shown(o.folder) + ": its " + std::to_string(names.size()) + " manifests hold " + std::to_string(total) +
                        " bytes together; at most " + std::to_string(sequence::kMaxManifestFolderBytes) + " are read");
    std::vector<sequence::Manifest> manifests;
    for (const std::string& name : names) {
        auto m = sequence::readManifest(fs::path(o.folder) / name);
        if (!m) return badInput(m.error().message);
        if (!manifests.empty() && m->pattern != manifests.front().pattern)
            return badInput(shown(name) + " names frames " + shown(m->pattern) + ", " + shown(names.front()) + " " +
                            shown(manifests.front().pattern) + ": one folder, one sequence");
        manifests.push_back(std::move(*m));
    }
    std::string error;
    const auto pattern = sequence::FramePattern::parse(manifests.front().pattern);
    if (!pattern) return badInput(shown(names.front()) + ": pattern: " + pattern.error().message);

    // With --scene, the stamp each manifest's options would get from the scene now.
    std::optional<scene::Scene> scene;
    std::vector<sequence::RenderStamp> current;
    if (!o.scene.empty()) {
        scene = loadSceneReporting(o.scene, o.input);
        if (!scene) return kBadInput;
        try {
            const auto context = render::createOffscreenContext();
            for (const sequence::Manifest& m : manifests) {
                const auto stamp = sequence::makeStamp(*scene, m.options, std::string("versor ") + VERSOR_VERSION, context->info().identity());
                if (!stamp) return badInput(stamp.error().message);
                current.push_back(*stamp);
            }
        } catch (const base::SystemFailure& e) {
            std::cerr << "versor verify: error: " << e.what() << "\n";
            return kSystemFailure;
        }
    }

    // The frames checked: --frames, or every frame of the renders the manifests
    // record; those of superseded manifests are dropped once the check shows which they are.
    std::vector<std::int64_t> checked;
    if (!o.frames.empty()) {
        const auto frames = sequence::selectFrameList(o.frames, scene ? scene->output.frameCount : base::Limits::maxFrames);
        if (!frames) return badInput("--frames: " + frames.error().message);
        checked = *frames;
    } else {
        // Ranges are united, then expanded once: linear in the frames, however often the manifests repeat them.
        std::vector<sequence::FrameRange> all;
        for (const sequence::Manifest& m : manifests) all.insert(all.end(), m.sequence.begin(), m.sequence.end());
        all = sequence::uniteRanges(all, {});
        checked = sequence::framesOfRanges(all);
    }
    std::map<std::int64_t, std::vector<Entry>> entries;
    for (std::size_t i = 0; i < manifests.size(); ++i)
        for (const sequence::FrameRecord& r : manifests[i].files) entries[r.frame].push_back({i, &r});

    const auto check = [&](std::int64_t f) -> FrameFinding {
        const std::string name = pattern->fileName(f);
        const fs::path path = fs::path(o.folder) / name;
        std::error_code statError;
        if (!fs::exists(fs::symlink_status(path, statError))) return {Finding::Missing, name + " is missing"};
        const auto it = entries.find(f);
        if (it == entries.end())
            return {Finding::Missing, name + " is in no manifest (its run failed or its shard's manifest is gone)"};
        // A file of a size no manifest records is not read: memory stays bounded
        // by what the manifests say, whatever else the folder holds.
        const std::uintmax_t size = fs::is_regular_file(fs::symlink_status(path, statError)) ? fs::file_size(path, statError) : 0;
        if (std::none_of(it->second.begin(), it->second.end(), [&](const Entry& e) { return e.record->bytes == size; }))
            return {Finding::Corrupt, name + " is not the file its manifest records: " + std::to_string(size) + " bytes, recorded " +
                                          std::to_string(it->second.back().record->bytes)};
        const sequence::FrameOnDisk disk = sequence::inspectFrame(path.string());
        if (!disk.whole()) return {Finding::Corrupt, disk.problem};
        const Entry* match = nullptr;
        std::vector<std::size_t> matching;
        for (const Entry& e : it->second)
            if (e.record->hash == disk.hash && e.record->bytes == disk.bytes) match = &e, matching.push_back(e.manifest);
        if (!match) {
            const sequence::FrameRecord& recorded = *it->second.back().record;
            return {Finding::Corrupt, name + " is not the file its manifest records: " +
                                          (disk.bytes != recorded.bytes ? std::to_string(disk.bytes) + " bytes, recorded " + std::to_string(recorded.bytes)
                                                                        : std::string("the same size, another hash"))};
        }
        const sequence::Manifest& m = manifests[match->manifest];
        sequence::FrameOnDisk vouched = disk;  // a format without text (WebP): the matching hash vouches for the manifest's stamp
        sequence::takeStampFromRecord(vouched, pattern->extension(), f, name, m.files, m.stamp);
        const int channels = sequence::decodedChannels(pattern->extension(), m.channels);
        if (disk.width != m.options.width || disk.height != m.options.height || disk.channels != channels)
            return {Finding::Corrupt, name + " is " + shape(disk.width, disk.height, disk.channels) + ", the manifest says " +
                                          shape(m.options.width, m.options.height, channels)};
        if (!vouched.stamp || vouched.stamp->text() != m.stamp) return {Finding::Corrupt, name + " carries another stamp than its manifest"};
        if (vouched.frameAttribute != std::to_string(f)) return {Finding::Corrupt, name + " holds another frame"};
        // Whole; whether it is stale is asked once every frame is checked (referenceStamp).
        return {Finding::Whole, "", match->manifest, std::move(matching)};
    };

    // Frames are checked on every usable core: reading and hashing is bound by the disk, decoding by the CPU.
    std::vector<FrameFinding> findings(checked.size());
    const unsigned jobs = o.jobs > 0 ? unsigned(o.jobs) : usableCores();
    std::atomic<std::size_t> next{0};
    std::vector<std::thread> workers;
    for (unsigned j = 0; j < std::min<std::size_t>(jobs, std::max<std::size_t>(checked.size(), 1)); ++j)
        workers.emplace_back([&] {
            for (std::size_t i; (i = next++) < checked.size();) findings[i] = check(checked[i]);
        });
    for (std::thread& t : workers) t.join();

    // The newest render wins; a manifest of another render none of whose
    // frames is on disk as it records is superseded: what it says the folder
    // holds is no longer asked for.
    const std::string reference = referenceStamp(manifests, checked, findings, o.frames.empty());
    std::vector<bool> onDisk(manifests.size(), false);
    for (std::size_t i = 0; i < checked.size(); ++i)
        if (findings[i].finding == Finding::Whole)
            for (const std::size_t k : findings[i].matching) onDisk[k] = true;
    std::vector<std::size_t> superseded;
    for (std::size_t k = 0; k < manifests.size(); ++k)
        if (manifests[k].stamp != reference && !onDisk[k]) superseded.push_back(k);
    const auto isSuperseded = [&](std::size_t k) { return std::binary_search(superseded.begin(), superseded.end(), k); };
    std::size_t lead = 0;  // the first manifest of the reference render: the repair command's scene and options
    while (manifests[lead].stamp != reference) ++lead;
    // The scene's frame count: with --scene the scene's, else what the reference render recorded.
    std::int64_t frameCount = scene ? scene->output.frameCount : 0;
    if (!scene)
        for (const sequence::Manifest& m : manifests)
            if (m.stamp == reference) frameCount = std::max(frameCount, m.frameCount);

    // The frames expected: --frames, or every frame of the manifests not superseded, within the scene's frames.
    std::vector<sequence::FrameRange> live;
    for (std::size_t k = 0; k < manifests.size(); ++k)
        if (!isSuperseded(k)) live = sequence::uniteRanges(live, manifests[k].sequence);
    std::vector<std::int64_t> expected;
    std::vector<FrameFinding> expectedFindings;
    for (std::size_t i = 0; i < checked.size(); ++i) {
        const std::int64_t f = checked[i];
        if (frameCount > 0 && f >= frameCount) continue;
        if (o.frames.empty() && !sequence::rangesContain(live, f)) continue;
        FrameFinding finding = std::move(findings[i]);
        if (finding.finding == Finding::Whole) {
            if (scene) {
                if (const auto why = sequence::staleReason(current[finding.manifest], sequence::RenderStamp::parse(manifests[finding.manifest].stamp)))
                    finding = {Finding::Stale, *why};
            } else if (manifests[finding.manifest].stamp != reference) {
                finding = {Finding::Stale, "from another render than the rest of the folder"};
            }
        }
        expected.push_back(f);
        expectedFindings.push_back(std::move(finding));
    }
    // Frames of the pattern beyond the scene's last: a longer render's, which a player would show after this one's.
    std::vector<std::pair<std::int64_t, std::string>> beyond;
    if (frameCount > 0) {
        beyond = sequence::framesBeyond(o.folder, *pattern, frameCount, ec);
        if (ec) {
            std::cerr << "versor verify: error: cannot list " << shown(o.folder) << ": " << ec.message() << "\n";
            return kSystemFailure;
        }
    }

    std::vector<std::int64_t> rerun;
    std::map<std::string, std::size_t> counts;  // "missing", "corrupt", "stale: scene changed"
    constexpr std::size_t kShown = 20;
    std::size_t shownLines = 0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        const FrameFinding& f = expectedFindings[i];
        if (f.finding == Finding::Whole) continue;
        rerun.push_back(expected[i]);
        const char* kind = f.finding == Finding::Missing ? "missing" : f.finding == Finding::Corrupt ? "corrupt" : "stale";
        ++counts[f.finding == Finding::Stale ? std::string("stale: ") + f.detail : std::string(kind)];
        if (shownLines++ < kShown) std::cout << "frame " << expected[i] << ": " << kind << ": " << shown(f.detail) << "\n";
    }
    const std::string scenesFrames = "the scene's " + std::to_string(frameCount) + (frameCount == 1 ? " frame" : " frames") +
                                     " (0 to " + std::to_string(frameCount - 1) + ")";
    for (const auto& [frame, name] : beyond)
        if (shownLines++ < kShown)
            std::cout << "frame " << frame << ": beyond: " << shown(name) << " is beyond " << scenesFrames
                      << ", left by a longer render; a player would show it after the last frame\n";
    if (shownLines > kShown) std::cout << "... and " << shownLines - kShown << " more\n";
    if (o.frames.empty())
        for (const std::size_t k : superseded)
            std::cout << shown(names[k]) << ": superseded: of another render, none of whose frames is on disk as it records "
                      << "(drawn over by a newer render, or removed); it may be removed\n";
    const std::string manifestCount = std::to_string(manifests.size()) + (manifests.size() == 1 ? " manifest" : " manifests") +
                                      (superseded.empty() || !o.frames.empty() ? "" : ", " + std::to_string(superseded.size()) + " superseded");
    if (rerun.empty() && beyond.empty()) {
        std::cout << "versor verify: " << expected.size() << " of " << expected.size() << " frames whole in " << shown(o.folder)
                  << " (" << manifestCount << ")\n";
        return kSuccess;
    }
    std::cout << "versor verify: " << expected.size() - rerun.size() << " of " << expected.size() << " frames whole;";
    for (const auto& [what, n] : counts) std::cout << " " << n << " " << what << ";";
    if (!beyond.empty()) std::cout << " " << beyond.size() << " beyond " << scenesFrames << ";";
    const sequence::Manifest& m = manifests[lead];
    const std::string sceneArgument =
        !o.scene.empty() ? shellPathWord(shown(o.scene)) : m.scene == "<demo>" ? "--demo" : shellPathWord(shown(m.scene));
    // The pattern as --pattern=VALUE: a value that starts with '-' stays the option's value.
    // --clean removes the frames beyond the scene's; --resume keeps every whole frame.
    std::cout << "\nto draw them again: versor render " << sceneArgument << " -o " << shellPathWord(shown(o.folder))
              << " --size " << m.options.width << "x" << m.options.height << " --samples " << m.options.samples
              << " " << shellWord("--pattern=" + shown(m.pattern)) << " --resume" << (beyond.empty() ? "" : " --clean")
              << (rerun.empty() ? "" : " --frames " + sequence::frameListText(rerun)) << "\n";
    return kDiffer;
}
}  // namespace

Command addVerifyCommand(CLI::App& app) {
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("verify", "Check that a rendered sequence is whole: every frame there, matching its manifest");
    cmd->add_option("folder", o->folder, "The output folder of a render (with its versor-manifest-*.json)")->required();
    cmd->add_option("--scene", o->scene, "Also check every frame is what this scene would draw now (its stamp)");
    cmd->add_option("--frames", o->frames, "The frames expected: N, A-B, A-B:STEP or a list (default: those the manifests record)");
    cmd->add_option("--jobs", o->jobs, "Threads reading frames (default: the cores this process may use, affinity and CPU quota counted)")->check(CLI::Range(1, 256));
    addSceneInputOptions(*cmd, o->input);
    cmd->footer("Exit status: 0 every expected frame is whole; 1 frames are missing, corrupt or stale (listed, with a\n"
                "--frames list to draw them again); 2 bad input (no manifest, a damaged manifest, a bad scene or option);\n"
                "3 a failure of the system.");
    return {cmd, [o]() { return run(*o); }};
}

}  // namespace versor::cli
