// versor report merge DIR... -o OUT: one report (HTML, JUnit, job summary
// and report.json) from the reports of the shards of a check, as if one
// process had checked everything: the scenes in the suite's order, a scene
// whose frames were split between shards whole again.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <numeric>
#include <set>

#include "commands.hpp"
#include "versor/regression/suite.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/image/image_file.hpp"
#include "versor/regression/report.hpp"
#include "versor/regression/report_record.hpp"

namespace versor::cli {

namespace {
namespace fs = std::filesystem;

std::string shown(const std::string& s) { return base::printable(s, 4096); }

struct Refusal {
    int status;
    std::string message;
};

// Copies `path` (a file in the report folder `from`) to the same place under
// `to`; returns the new path, or "" when there is nothing to copy.
std::string copyInto(const std::string& path, const fs::path& from, const fs::path& to) {
    if (path.empty()) return "";
    const fs::path relative = fs::path(path).lexically_relative(from);
    std::error_code ec;
    if (relative.empty() || *relative.begin() == ".." || !fs::is_regular_file(fs::symlink_status(path, ec))) return "";
    const auto bytes = base::readWholeFile(path, image::kMaxImageFileBytes);
    if (!bytes) throw Refusal{base::exitStatusOf(bytes.error().kind), bytes.error().message};
    const fs::path target = to / relative;
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw Refusal{kSystemFailure, "cannot create " + shown(target.parent_path().string()) + ": " + ec.message()};
    if (const base::Status written = base::replaceFile(target, *bytes); !written)
        throw Refusal{kSystemFailure, written.error().message};
    return target.string();
}

void addAll(std::vector<std::string>& into, const std::vector<std::string>& more) {
    for (const std::string& s : more)
        if (std::find(into.begin(), into.end(), s) == into.end()) into.push_back(s);
}

// One scene from the reports that hold part of it.
struct Merged {
    regression::SceneRecord record;
    std::string from;  ///< the report folder it came from first
    std::size_t reportIndex = 0;
};

int merge(const std::vector<std::string>& inputs, const std::string& output, const std::string& summary, bool quiet) {
    std::vector<regression::ReportRecord> records;
    for (const std::string& dir : inputs) {
        auto record = regression::readReportRecord(dir);
        if (!record) throw Refusal{base::exitStatusOf(record.error().kind), record.error().message};
        records.push_back(std::move(*record));
    }
    if (records.empty()) throw Refusal{kBadInput, "give the report folders to merge"};
    std::error_code ec;
    for (const std::string& dir : inputs)
        if (fs::equivalent(dir, output, ec))
            throw Refusal{kBadInput, "-o " + shown(output) + " is one of the reports merged (" + shown(dir) + "): give a new folder"};
    // One check: the same versor, goldens and pattern.
    const regression::ReportRecord& first = records.front();
    for (std::size_t i = 1; i < records.size(); ++i) {
        const regression::ReportRecord& r = records[i];
        const auto differ = [&](const std::string& what, const std::string& a, const std::string& b) {
            throw Refusal{kBadInput, shown(inputs[0]) + " and " + shown(inputs[i]) + " are reports of different " + what + " (" + shown(a) +
                                         " and " + shown(b) + "): they are not shards of one check"};
        };
        if (r.versor != first.versor) differ("versor versions", first.versor, r.versor);
        if (r.goldenRoot != first.goldenRoot) differ("golden roots", first.goldenRoot, r.goldenRoot);
        if (r.golden != first.golden) differ("golden folders", first.golden, r.golden);
        if (r.pattern != first.pattern) differ("patterns", first.pattern, r.pattern);
    }

    // Scenes by name (golden folders without a scene by folder): a scene in
    // two reports is one whose frames were sharded, and no frame may be in both.
    std::map<std::string, Merged> byKey;
    for (std::size_t i = 0; i < records.size(); ++i)
        for (regression::SceneRecord& s : records[i].scenes) {
            // By its place in the suite too: two scenes of one name (the second
            // not checked) are two entries of one report.
            std::string key = (s.check.orphanFolder ? "folder:" + s.check.file : "scene:" + std::to_string(s.order) + ":" + s.check.name);
            if (const auto same = byKey.find(key); same != byKey.end() && same->second.reportIndex == i)
                key += ":" + std::to_string(byKey.size());
            const auto [it, fresh] = byKey.try_emplace(key, Merged{s, inputs[i], i});
            if (fresh) continue;
            regression::SceneRecord& m = it->second.record;
            const auto overlap = [&](const std::string& what) {
                throw Refusal{kBadInput, shown(it->second.from) + " and " + shown(inputs[i]) + " overlap: " + what +
                                             " is in both (not shards of one check, or the same shard twice)"};
            };
            if (s.check.orphanFolder) overlap("the golden folder " + s.check.file);
            if (!m.check.problem.empty() || !s.check.problem.empty()) overlap("scene " + s.check.name);
            std::set<std::int64_t> frames;
            for (const regression::FrameCheck& f : m.check.outcome.frames) frames.insert(f.frame);
            for (const regression::FrameCheck& f : s.check.outcome.frames)
                if (frames.count(f.frame)) overlap("frame " + std::to_string(f.frame) + " of scene " + s.check.name);
            regression::CheckOutcome& o = m.check.outcome;
            o.frames.insert(o.frames.end(), s.check.outcome.frames.begin(), s.check.outcome.frames.end());
            m.frames.insert(m.frames.end(), s.frames.begin(), s.frames.end());
            addAll(o.written, s.check.outcome.written);
            addAll(o.obsolete, s.check.outcome.obsolete);
            addAll(o.removed, s.check.outcome.removed);
            addAll(o.recordProblems, s.check.outcome.recordProblems);
            addAll(m.obsoleteNames, s.obsoleteNames);
            o.manifestWritten = o.manifestWritten || s.check.outcome.manifestWritten;
            if (o.environment.software.empty()) o.environment = s.check.outcome.environment;
            if (m.stamp.empty()) m.stamp = s.stamp;
            if (m.check.sheetPath.empty()) m.check.sheetPath = s.check.sheetPath;
        }

    const fs::path out(output);
    if (const base::Status prepared = base::prepareOutputFolder(out, "merged report folder"); !prepared)
        throw Refusal{base::exitStatusOf(prepared.error().kind), prepared.error().message};
    for (const char* stale : {"scenes", "actual", "diff"}) {  // the images of an earlier report there
        fs::remove_all(out / stale, ec);
        if (ec) throw Refusal{kSystemFailure, "cannot clear " + shown((out / stale).string()) + ": " + ec.message()};
    }

    std::vector<Merged> scenes;
    for (auto& [key, m] : byKey) scenes.push_back(std::move(m));
    std::stable_sort(scenes.begin(), scenes.end(), [](const Merged& a, const Merged& b) { return a.record.order < b.record.order; });
    std::vector<regression::SceneCheck> checks;
    regression::ReportRecord merged = first;
    merged.shard.clear();
    merged.scenes.clear();
    std::vector<std::string> failingScenes;
    for (Merged& m : scenes) {
        regression::SceneRecord& s = m.record;
        regression::CheckOutcome& o = s.check.outcome;
        // The frames in order, with what the record keeps of each.
        std::vector<std::size_t> index(o.frames.size());
        std::iota(index.begin(), index.end(), std::size_t(0));
        std::stable_sort(index.begin(), index.end(), [&](std::size_t a, std::size_t b) { return o.frames[a].frame < o.frames[b].frame; });
        std::vector<regression::FrameCheck> frames;
        std::vector<regression::FrameRecord> hashes;
        for (const std::size_t i : index) {
            frames.push_back(o.frames[i]);
            hashes.push_back(i < s.frames.size() ? s.frames[i] : regression::FrameRecord{});
        }
        o.frames = std::move(frames);
        s.frames = std::move(hashes);
        // A golden one shard found gone because another shard's frame uses it
        // is that frame's problem, which its own shard reported.
        std::erase_if(o.recordProblems, [&](const std::string& p) {
            return std::any_of(o.frames.begin(), o.frames.end(), [&](const regression::FrameCheck& f) {
                const std::string prefix = shown(f.goldenPath) + ": ";
                return p.compare(0, prefix.size(), prefix) == 0;
            });
        });
        // Every image the report shows, in the merged folder; a golden is read
        // only where the check's options put it (the page embeds what it reads).
        const fs::path goldens = first.goldenRoot.empty() ? fs::path(first.golden) : fs::path(first.goldenRoot) / s.check.name;
        for (std::size_t k = 0; k < o.frames.size(); ++k) {
            regression::FrameCheck& f = o.frames[k];
            if (!s.check.orphanFolder) f.goldenPath = (goldens / f.fileName).string();
            // The shard that checked this frame: the one whose folder holds its actual.
            for (const std::string& dir : inputs) {
                const std::string copied = copyInto(f.actualPath, dir, out);
                if (copied.empty()) continue;
                f.actualPath = copied;
                f.diffPath = copyInto(f.diffPath, dir, out);
                break;
            }
        }
        for (const std::string& dir : inputs)
            if (const std::string copied = copyInto(s.check.sheetPath, dir, out); !copied.empty()) {
                s.check.sheetPath = copied;
                break;
            }
        // Accept commands name the merged report.
        const bool acceptable = !s.check.acceptCommand.empty() && !s.check.orphanFolder;
        if (acceptable) s.check.acceptCommand = regression::acceptFromReportCommand(shown(output), shown(s.check.name));
        if (acceptable && !s.check.passed() && s.check.problem.empty()) failingScenes.push_back(s.check.name);
        checks.push_back(s.check);
        merged.scenes.push_back(s);
    }
    const std::string acceptAll = failingScenes.empty() ? "" : regression::acceptFromReportCommand(shown(output), "");
    if (auto problem = regression::writeReports(output, checks, acceptAll)) throw Refusal{kSystemFailure, *problem};
    if (const base::Status written = base::replaceFile(out / regression::kReportRecordName, regression::reportRecordJson(merged, out));
        !written)
        throw Refusal{kSystemFailure, written.error().message};
    const std::string markdown = regression::markdownSummary(checks, acceptAll);
    for (const fs::path& file : {out / "summary.md", fs::path(summary)}) {
        if (file.empty()) continue;
        if (const base::Status written = base::replaceFile(file, markdown); !written) throw Refusal{kSystemFailure, written.error().message};
    }
    const char* actions = std::getenv("GITHUB_ACTIONS");
    const char* stepSummary = actions && std::string_view(actions) == "true" ? std::getenv("GITHUB_STEP_SUMMARY") : nullptr;
    if (stepSummary && *stepSummary) {
        std::string before;
        if (fs::exists(stepSummary, ec))
            if (const auto bytes = base::readWholeFile(stepSummary, 64 << 20)) before = *bytes;
        if (const base::Status written = base::replaceFile(stepSummary, before + markdown); !written)
            throw Refusal{kSystemFailure, "GITHUB_STEP_SUMMARY: " + written.error().message};
    }

    // The status the unsharded check would have had.
    int status = kSuccess;
    std::size_t frames = 0, failing = 0, failingCount = 0;
    for (const regression::SceneCheck& c : checks) {
        frames += c.outcome.frames.size();
        failing += c.failing();
        failingCount += c.passed() ? 0 : 1;
        const int s = !c.problem.empty() ? (c.problem.rfind("error: ", 0) == 0 ? kSystemFailure : kBadInput) : c.passed() ? kSuccess : kDiffer;
        const auto rank = [](int x) { return x == kSystemFailure ? 3 : x == kBadInput ? 2 : x == kDiffer ? 1 : 0; };
        if (rank(s) > rank(status)) status = s;
    }
    if (!quiet) {
        std::cout << "merged " << inputs.size() << " reports: " << shown(output) << "/index.html, " << shown(output) << "/junit.xml, "
                  << shown(output) << "/summary.md, " << shown(output) << "/" << regression::kReportRecordName << "\n";
        if (!acceptAll.empty()) std::cout << "to accept every failing scene as drawn: " << acceptAll << "\n";
    }
    std::cout << "versor report merge: " << frames - failing << " of " << frames << " frames pass, " << checks.size() - failingCount
              << " of " << checks.size() << " scenes pass\n";
    return status;
}
}  // namespace

Command addReportCommand(CLI::App& app) {
    struct Options {
        std::vector<std::string> inputs;
        std::string output, summary;
        bool quiet = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("report", "Work with the reports `versor check --report` writes");
    cmd->require_subcommand(1);
    CLI::App* mergeCmd = cmd->add_subcommand(
        "merge",
        "Merge the reports of the shards of one check (check --shard K/N --report DIR on each machine) into one: index.html, "
        "junit.xml, summary.md and report.json, as one process checking everything would have written them (so `versor accept OUT` "
        "works on it). Refused (exit 2) for reports of different versor versions, goldens or patterns, or that share a scene's frame. "
        "Exit status as the unsharded check's: 0 every scene passes, 1 a difference, 2 or 3 a scene not checked");
    mergeCmd->add_option("reports", o->inputs, "The shards' report folders")->required();
    mergeCmd->add_option("-o,--output", o->output, "The folder of the merged report (the images it shows are copied into it)")->required();
    mergeCmd->add_option("--summary", o->summary, "Also write the Markdown summary into this file");
    mergeCmd->add_flag("-q,--quiet", o->quiet, "Print only the final line");
    return {cmd, [o]() {
        try {
            return merge(o->inputs, o->output, o->summary, o->quiet);
        } catch (const Refusal& r) {
            std::cerr << "versor report merge: " << (r.status == kSystemFailure ? "error: " : "") << r.message << "\n";
            return r.status;
        }
    }};
}

}  // namespace versor::cli
