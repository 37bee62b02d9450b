// A reviewer's workflows on a check's report: `versor accept DIR` copies the
// kept actual frames over the goldens (refusing when the scene or versor
// changed, or when the report points out of its golden folders), and
// `versor report merge` makes one report from the reports of shards.
#include <doctest/doctest.h>

#include <map>
#include <regex>
#include <string>

#include "run_command.hpp"
#include "versor/base/content_hash.hpp"
#include "versor/regression/golden_manifest.hpp"

using versor::test::bytesOf;
using versor::test::contains;
using versor::test::runVersor;
using versor::test::scratchDirectory;
using versor::test::writeFile;
namespace fs = std::filesystem;

namespace {

/// A cube turning about +Y, `frames` frames at 10 fps, 40x30 pixels; the key
/// at 0.1 s is `wobble` degrees, so changing it moves the frames near it.
std::string cube(int frames, double wobble = 9, const std::string& mesh = "cube") {
    return "[output]\nsize = [40, 30]\nfps = 10\nframes = " + std::to_string(frames) +
           "\nsamples = 1\n[camera]\nposition = [3, 2.5, 4]\ntarget = [0, 0, 0]\n"
           "[[object]]\nname = \"c\"\nmesh = \"" + mesh + "\"\ncolor = [0.8, 0.5, 0.3]\n"
           "[[object.keys]]\ntime = 0\naxis = [0, 1, 0]\nangle = 0\n"
           "[[object.keys]]\ntime = 0.1\naxis = [0, 1, 0]\nangle = " + std::to_string(wobble) +
           "\n[[object.keys]]\ntime = 1.0\naxis = [0, 1, 0]\nangle = 90\n";
}

/// A tetrahedron as OBJ text; `lift` moves its apex.
std::string tetrahedron(double lift) {
    return "v -1 -1 -1\nv 1 -1 -1\nv 0 -1 1\nv 0 " + std::to_string(lift) + " 0\nf 1 2 3\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
}

/// Every file under `folder` with its bytes, by path relative to it.
std::map<std::string, std::string> filesUnder(const fs::path& folder) {
    std::map<std::string, std::string> files;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
        if (it->is_regular_file()) files[fs::relative(it->path(), folder).string()] = bytesOf(it->path());
    return files;
}

/// `text` with every `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
    return text;
}

/// JUnit text with each test case's `time` (seconds, which no two runs
/// share) as "T", after checking that every one is a number.
std::string timesMasked(const std::string& junit) {
    const std::regex time(" time=\"([^\"]*)\"");
    for (auto it = std::sregex_iterator(junit.begin(), junit.end(), time); it != std::sregex_iterator(); ++it)
        CHECK_MESSAGE(std::regex_match((*it)[1].str(), std::regex("[0-9]+\\.[0-9]{3}")), (*it)[1].str());
    return std::regex_replace(junit, time, " time=\"T\"");
}

/// The record of `report` with its first `"key": "old"` field set to `"key": "value"` (raw JSON value).
void editRecord(const fs::path& report, const std::string& key, const std::string& value) {
    const std::string text = bytesOf(report / "report.json");
    const std::regex field("\"" + key + "\": (\"[^\"]*\"|[0-9a-z.]+)");
    writeFile(report / "report.json", std::regex_replace(text, field, "\"" + key + "\": " + value, std::regex_constants::format_first_only));
}

/// Checks that every golden the manifest of `folder` records has the bytes it
/// records, and that every golden file in it is recorded.
void requireManifestConsistent(const fs::path& folder) {
    const auto manifest = versor::regression::readGoldenManifest(folder);
    REQUIRE(manifest);
    REQUIRE(manifest->has_value());
    std::size_t pngs = 0;
    for (const auto& e : fs::directory_iterator(folder)) pngs += e.path().extension() == ".png";
    CHECK((*manifest)->goldens.size() == pngs);
    for (const auto& [frame, entry] : (*manifest)->goldens)
        CHECK_MESSAGE(versor::base::hashBytes(bytesOf(folder / entry.fileName)) == entry.hash, entry.fileName);
}
}  // namespace

TEST_CASE("accept: a changed scene fails with a report, accept copies its actuals, and the check passes again") {
    const auto dir = scratchDirectory("accept-end-to-end");
    fs::create_directories(dir / "scenes");
    writeFile(dir / "scenes" / "spin.toml", cube(6));
    writeFile(dir / "scenes" / "still.toml", cube(3, 9));
    const std::string suite = (dir / "scenes").string(), root = (dir / "golden").string(), report = (dir / "report").string();
    REQUIRE(runVersor("check " + suite + " --golden-root " + root + " --update missing").status == 0);
    const auto stillBefore = filesUnder(dir / "golden" / "still");

    writeFile(dir / "scenes" / "spin.toml", cube(6, 40));
    const auto failing = runVersor("check " + suite + " --golden-root " + root + " --report " + report);
    REQUIRE(failing.status == 1);
    // The commands printed are the accept commands of the report, not --update.
    CHECK(contains(failing.out, "spin to accept this scene's frames as they are now: versor accept " + report + " --scene spin\n"));
    CHECK(contains(bytesOf(dir / "report" / "junit.xml"), "to accept: versor accept " + report + " --scene spin"));
    CHECK(contains(bytesOf(dir / "report" / "index.html"), "versor accept " + report));
    // The failing frames' actuals are kept as files beside the record.
    std::vector<std::string> failingFrames;
    for (int f = 0; f < 6; ++f)
        if (contains(failing.out, "spin frame " + std::to_string(f) + ": FAIL"))
            failingFrames.push_back("frame_000" + std::to_string(f) + ".png");
    REQUIRE(!failingFrames.empty());
    for (const std::string& name : failingFrames) CHECK(fs::is_regular_file(dir / "report" / "scenes" / "spin" / "actual" / name));

    const auto accepted = runVersor("accept " + report + " --scene spin");
    CHECK_MESSAGE(accepted.status == 0, (accepted.out + accepted.err));
    CHECK(contains(accepted.out, "versor accept: " + std::to_string(failingFrames.size()) + " goldens accepted, of 1 scene"));
    // The goldens are the actual frames, byte for byte, and the manifest records exactly them.
    for (const std::string& name : failingFrames)
        CHECK(bytesOf(dir / "golden" / "spin" / name) == bytesOf(dir / "report" / "scenes" / "spin" / "actual" / name));
    requireManifestConsistent(dir / "golden" / "spin");
    CHECK(filesUnder(dir / "golden" / "still") == stillBefore);  // the passing scene untouched
    const auto again = runVersor("check " + suite + " --golden-root " + root);
    CHECK_MESSAGE(again.status == 0, again.out);
    CHECK(contains(again.out, "9 of 9 frames pass, 2 of 2 scenes pass"));
}

TEST_CASE("accept: --frames takes only those frames, and the rest still fail") {
    const auto dir = scratchDirectory("accept-frames");
    writeFile(dir / "spin.toml", cube(6));
    const std::string golden = (dir / "golden").string(), report = (dir / "report").string();
    REQUIRE(runVersor("check " + (dir / "spin.toml").string() + " --golden " + golden + " --update missing").status == 0);
    writeFile(dir / "spin.toml", cube(6, 40));
    const auto failing = runVersor("check " + (dir / "spin.toml").string() + " --golden " + golden + " --report " + report);
    REQUIRE(failing.status == 1);
    REQUIRE(contains(failing.out, "frame 1: FAIL"));
    REQUIRE(contains(failing.out, "frame 2: FAIL"));
    const std::string frame2 = bytesOf(dir / "golden" / "frame_0002.png");
    const auto one = runVersor("accept " + report + " --frames 1");
    CHECK_MESSAGE(one.status == 0, one.err);
    CHECK(bytesOf(dir / "golden" / "frame_0001.png") == bytesOf(dir / "report" / "actual" / "frame_0001.png"));
    CHECK(bytesOf(dir / "golden" / "frame_0002.png") == frame2);
    requireManifestConsistent(dir / "golden");
    const auto after = runVersor("check " + (dir / "spin.toml").string() + " --golden " + golden);
    CHECK(after.status == 1);
    CHECK(contains(after.out, "frame 1: exact"));
    CHECK(contains(after.out, "frame 2: FAIL"));
}

TEST_CASE("accept: refused when the scene, a file it reads or versor changed since the report, and nothing is written") {
    const auto dir = scratchDirectory("accept-refused");
    writeFile(dir / "tetra.obj", tetrahedron(1));
    writeFile(dir / "spin.toml", cube(4, 9, "tetra.obj"));
    const std::string scene = (dir / "spin.toml").string(), golden = (dir / "golden").string(), report = (dir / "report").string();
    REQUIRE(runVersor("check " + scene + " --golden " + golden + " --update missing").status == 0);
    const auto before = filesUnder(dir / "golden");
    const auto fail = [&] {
        const auto r = runVersor("check " + scene + " --golden " + golden + " --report " + report);
        REQUIRE(r.status == 1);
    };

    writeFile(dir / "spin.toml", cube(4, 40, "tetra.obj"));
    fail();
    writeFile(dir / "spin.toml", cube(4, 41, "tetra.obj"));
    const auto sceneChanged = runVersor("accept " + report);
    CHECK(sceneChanged.status == 2);
    CHECK(contains(sceneChanged.err, "the scene file " + scene + " changed since the report was made"));
    CHECK(filesUnder(dir / "golden") == before);

    writeFile(dir / "spin.toml", cube(4, 40, "tetra.obj"));
    fail();
    writeFile(dir / "tetra.obj", tetrahedron(1.5));
    const auto meshChanged = runVersor("accept " + report);
    CHECK(meshChanged.status == 2);
    CHECK(contains(meshChanged.err, "the render stamp changed since the report was made (a file the scene reads changed)"));
    CHECK(filesUnder(dir / "golden") == before);

    writeFile(dir / "tetra.obj", tetrahedron(1));
    fail();
    editRecord(dir / "report", "versor", "\"versor 0.0.1\"");
    const auto otherVersor = runVersor("accept " + report);
    CHECK(otherVersor.status == 2);
    CHECK(contains(otherVersor.err, "was made by versor 0.0.1"));
    CHECK(filesUnder(dir / "golden") == before);

    // A kept actual that is not the frame the check drew.
    fail();
    for (const auto& e : fs::directory_iterator(dir / "report" / "actual")) {
        if (e.path().filename() != "frame_0001.png") continue;
        std::string bytes = bytesOf(e.path());
        bytes[bytes.size() / 2] = char(bytes[bytes.size() / 2] ^ 1);
        writeFile(e.path(), bytes);
    }
    const auto tampered = runVersor("accept " + report);
    CHECK(tampered.status == 2);
    CHECK(contains(tampered.err, (dir / "report" / "actual" / "frame_0001.png").string() + " is not the frame the check kept"));
    CHECK(filesUnder(dir / "golden") == before);

    // As made, the report is accepted.
    fail();
    CHECK(runVersor("accept " + report).status == 0);
    CHECK(runVersor("check " + scene + " --golden " + golden).status == 0);
}

TEST_CASE("accept: a hostile report.json cannot redirect writes out of the golden folders") {
    const auto dir = scratchDirectory("accept-hostile");
    fs::create_directories(dir / "scenes");
    writeFile(dir / "scenes" / "spin.toml", cube(4));
    const std::string suite = (dir / "scenes").string(), root = (dir / "golden").string(), report = (dir / "report").string();
    REQUIRE(runVersor("check " + suite + " --golden-root " + root + " --update missing").status == 0);
    writeFile(dir / "scenes" / "spin.toml", cube(4, 40));
    REQUIRE(runVersor("check " + suite + " --golden-root " + root + " --report " + report).status == 1);
    const std::string made = bytesOf(dir / "report" / "report.json");
    const auto before = filesUnder(dir);

    struct Case {
        const char* key;
        std::string value, expected;
    };
    const Case cases[] = {
        {"name", "\"../evil\"", "expected name, a scene's name"},
        {"file_name", "\"../../evil.png\"", "expected file_name, a file name"},
        {"actual", "\"../../etc/passwd\"", "a path inside the report folder"},
        {"golden_folder", "\"" + (dir / "elsewhere").string() + "\"", "is not " + root + "/spin"},
        {"frame", "\"1\"", "expected frame, a whole number"},
        {"suite_size", "-1", "expected suite_size, a whole number"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.key);
        writeFile(dir / "report" / "report.json", made);
        editRecord(dir / "report", c.key, c.value);
        const auto r = runVersor("accept " + report);
        CHECK(r.status == 2);
        CHECK(contains(r.err, c.expected));
        auto now = filesUnder(dir);
        now.erase("report/report.json");
        auto was = before;
        was.erase("report/report.json");
        CHECK(now == was);
    }
    // A syntax error is named by line and column.
    writeFile(dir / "report" / "report.json", "{\n  \"format\": \"versor-report/1\",\n  \"versor\" 1\n}\n");
    const auto syntax = runVersor("accept " + report);
    CHECK(syntax.status == 2);
    CHECK(contains(syntax.err, report + "/report.json:3:"));
    CHECK(runVersor("accept " + (dir / "no-such-report").string()).status == 2);
}

TEST_CASE("report merge: the shards' reports merge into the unsharded check's report, and accept works on it") {
    const auto dir = scratchDirectory("report-merge");
    fs::create_directories(dir / "scenes");
    for (const char* name : {"a", "b", "c", "d", "e"}) writeFile(dir / "scenes" / (std::string(name) + ".toml"), cube(4));
    const std::string suite = (dir / "scenes").string(), root = (dir / "golden").string();
    REQUIRE(runVersor("check " + suite + " --golden-root " + root + " --update missing").status == 0);
    writeFile(dir / "scenes" / "b.toml", cube(4, 40));
    writeFile(dir / "scenes" / "e.toml", cube(4, 30));
    const auto check = [&](const std::string& report, const std::string& more) {
        return runVersor("check " + suite + " --golden-root " + root + " --report " + (dir / report).string() + " --summary " +
                         (dir / report).string() + ".md " + more);
    };
    const auto unsharded = check("whole", "");
    REQUIRE(unsharded.status == 1);
    REQUIRE(check("s0", "--shard 0/2").status == 1);  // a, b, c
    REQUIRE(check("s1", "--shard 1/2").status == 1);  // d, e
    const std::string merged = (dir / "merged").string();
    // In either order: the merged report is in the suite's order.
    const auto m = runVersor("report merge " + (dir / "s1").string() + " " + (dir / "s0").string() + " -o " + merged);
    CHECK_MESSAGE(m.status == 1, (m.out + m.err));
    std::smatch counts;
    REQUIRE(std::regex_search(unsharded.out, counts, std::regex("versor check: ([0-9]+ of 20 frames pass, 3 of 5 scenes pass)\n")));
    CHECK(contains(m.out, "versor report merge: " + counts[1].str() + "\n"));
    const std::string whole = (dir / "whole").string();
    CHECK(timesMasked(replaced(bytesOf(dir / "merged" / "junit.xml"), merged, whole)) == timesMasked(bytesOf(dir / "whole" / "junit.xml")));
    CHECK(replaced(bytesOf(dir / "merged" / "summary.md"), merged, whole) == bytesOf(dir / "whole.md"));
    // The images it shows are its own.
    for (const auto& [path, bytes] : filesUnder(dir / "whole" / "scenes")) {
        CAPTURE(path);
        CHECK(bytesOf(dir / "merged" / "scenes" / path) == bytes);
    }
    const std::string html = bytesOf(dir / "merged" / "index.html");
    CHECK(contains(html, "versor accept " + merged + " --scene b"));
    CHECK(html.find("id=\"scene-1\"") < html.find("id=\"scene-4\""));

    // Accepting from the merged report makes the suite pass.
    const auto accepted = runVersor("accept " + merged);
    CHECK_MESSAGE(accepted.status == 0, accepted.err);
    CHECK(runVersor("check " + suite + " --golden-root " + root).status == 0);
}

TEST_CASE("report merge: a scene whose frames were sharded is one scene again") {
    const auto dir = scratchDirectory("report-merge-frames");
    writeFile(dir / "spin.toml", cube(6));
    const std::string scene = (dir / "spin.toml").string(), golden = (dir / "golden").string();
    REQUIRE(runVersor("check " + scene + " --golden " + golden + " --update missing").status == 0);
    writeFile(dir / "spin.toml", cube(6, 40));
    const auto check = [&](const std::string& report, const std::string& more) {
        return runVersor("check " + scene + " --golden " + golden + " --report " + (dir / report).string() + " " + more);
    };
    REQUIRE(check("whole", "").status == 1);
    REQUIRE(check("s0", "--shard 0/2").status == 1);  // frames 0-2
    REQUIRE(check("s1", "--shard 1/2").status <= 1);  // frames 3-5
    CHECK(fs::exists(dir / "s1" / "report.json"));
    const std::string merged = (dir / "merged").string();
    const auto m = runVersor("report merge " + (dir / "s0").string() + " " + (dir / "s1").string() + " -o " + merged);
    CHECK(m.status == 1);
    CHECK(timesMasked(replaced(bytesOf(dir / "merged" / "junit.xml"), merged, (dir / "whole").string())) ==
          timesMasked(bytesOf(dir / "whole" / "junit.xml")));
}

TEST_CASE("report merge: refused for reports of other versor versions or overlapping scenes, naming both") {
    const auto dir = scratchDirectory("report-merge-refused");
    fs::create_directories(dir / "scenes");
    for (const char* name : {"a", "b"}) writeFile(dir / "scenes" / (std::string(name) + ".toml"), cube(3));
    const std::string suite = (dir / "scenes").string(), root = (dir / "golden").string();
    REQUIRE(runVersor("check " + suite + " --golden-root " + root + " --update missing").status == 0);
    const std::string s0 = (dir / "s0").string(), s1 = (dir / "s1").string(), again = (dir / "again").string();
    REQUIRE(runVersor("check " + suite + " --golden-root " + root + " --shard 0/2 --report " + s0).status == 0);
    REQUIRE(runVersor("check " + suite + " --golden-root " + root + " --shard 1/2 --report " + s1).status == 0);
    REQUIRE(runVersor("check " + suite + " --golden-root " + root + " --shard 0/2 --report " + again).status == 0);

    const auto overlap = runVersor("report merge " + s0 + " " + again + " -o " + (dir / "m1").string());
    CHECK(overlap.status == 2);
    CHECK(contains(overlap.err, s0 + " and " + again + " overlap: frame 0 of scene a is in both"));
    CHECK_FALSE(fs::exists(dir / "m1" / "index.html"));

    editRecord(dir / "s1", "versor", "\"versor 0.0.1\"");
    const auto versions = runVersor("report merge " + s0 + " " + s1 + " -o " + (dir / "m2").string());
    CHECK(versions.status == 2);
    CHECK(contains(versions.err, s0 + " and " + s1 + " are reports of different versor versions"));
    CHECK_FALSE(fs::exists(dir / "m2" / "index.html"));
    CHECK(runVersor("report merge " + s0 + " -o " + s0).status == 2);
}
