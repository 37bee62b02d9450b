// versor check passes only when every frame it should compare was compared:
// deleted goldens, a scene that ignores its own frames, "exact" over
// ignored differences, a shortened animation, scenes a suite missed and
// goldens that are no images each fail, in every output, with the command
// that accepts the change.
#include <doctest/doctest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <fstream>
#include <iterator>
#include <regex>
#include <string>

#include "run_command.hpp"

using versor::test::bytesOf;
using versor::test::contains;
using versor::test::runVersor;
using versor::test::scratchDirectory;
using versor::test::writeFile;
namespace fs = std::filesystem;

namespace {


/// A cube turning about +Y, `frames` frames at 10 fps, 40x30 pixels, seen
/// from a fixed camera; `extra` is appended (a [check] table, say). The key
/// at 0.1 s is `wobble` degrees: 9° (on the line from 0 to 90°) unless changed.
std::string cube(int frames, const std::string& extra = "", double wobble = 9) {
    return "[output]\nsize = [40, 30]\nfps = 10\nframes = " + std::to_string(frames) +
           "\nsamples = 1\n[camera]\nposition = [3, 2.5, 4]\ntarget = [0, 0, 0]\n"
           "[[object]]\nname = \"c\"\nmesh = \"cube\"\ncolor = [0.8, 0.5, 0.3]\n"
           "[[object.keys]]\ntime = 0\naxis = [0, 1, 0]\nangle = 0\n"
           "[[object.keys]]\ntime = 0.1\naxis = [0, 1, 0]\nangle = " + std::to_string(wobble) +
           "\n[[object.keys]]\ntime = 1.0\naxis = [0, 1, 0]\nangle = 90\n" + extra;
}

std::string check(const fs::path& scene, const fs::path& golden, const std::string& more = "") {
    return "check " + scene.string() + " --golden " + golden.string() + " " + more;
}

/// Makes the goldens of `scene` in `golden`, and requires that it worked.
void makeGoldens(const fs::path& scene, const fs::path& golden) {
    const auto made = runVersor(check(scene, golden, "--update missing"));
    REQUIRE_MESSAGE(made.status == 0, (made.out + made.err));
}

/// The command a failing check prints to accept its scene, run as printed.
versor::test::CommandResult runPrintedAccept(const std::string& out) {
    const std::regex line("to accept this scene's frames as they are now: versor (.*)\n");
    std::smatch m;
    REQUIRE_MESSAGE(std::regex_search(out, m, line), out);
    return runVersor(m[1].str());
}
}  // namespace

TEST_CASE("check: every frame of the scene is compared by default, so a wobble between sampled frames fails") {
    const auto dir = scratchDirectory("green-every-frame");
    writeFile(dir / "spin.toml", cube(12));
    makeGoldens(dir / "spin.toml", dir / "golden");
    // One golden per frame, and the manifest recording them.
    std::size_t goldens = 0;
    for (const auto& e : fs::directory_iterator(dir / "golden")) goldens += e.path().extension() == ".png";
    CHECK(goldens == 12);
    CHECK(fs::exists(dir / "golden" / "versor-goldens.txt"));

    // 40° off at 0.1 s moves frames 1-9 but not the first, the last or the
    // frames a sample of four would have taken (0, 4, 8, 11) equally: every
    // frame is compared, and frame 1 fails.
    writeFile(dir / "spin.toml", cube(12, "", 49));
    const auto r = runVersor(check(dir / "spin.toml", dir / "golden"));
    CHECK(r.status == 1);
    CHECK(contains(r.out, "frame 1: FAIL"));
    CHECK(contains(r.out, "of 12 frames pass"));
}

TEST_CASE("check: deleting the goldens of failing frames fails them as 'no golden', and the manifest names them") {
    const auto dir = scratchDirectory("green-deleted");
    writeFile(dir / "spin.toml", cube(6));
    makeGoldens(dir / "spin.toml", dir / "golden");
    writeFile(dir / "spin.toml", cube(6, "", 40));
    const auto broken = runVersor(check(dir / "spin.toml", dir / "golden"));
    REQUIRE(broken.status == 1);
    // Delete every failing frame's golden: the check must still fail.
    for (int f = 0; f < 6; ++f) {
        const std::string name = "frame_000" + std::to_string(f) + ".png";
        if (broken.out.find("frame " + std::to_string(f) + ": FAIL") != std::string::npos) fs::remove(dir / "golden" / name);
    }
    const auto r = runVersor(check(dir / "spin.toml", dir / "golden"));
    CHECK(r.status == 1);
    CHECK(contains(r.out, "no golden"));
    CHECK(contains(r.out, "versor-goldens.txt lists this golden, and it is gone"));
    CHECK_FALSE(contains(r.out, "6 of 6 frames pass"));

    // Narrowing the scene's own frames to skip them does not help: the
    // manifest still lists the goldens that are gone.
    writeFile(dir / "spin.toml", cube(6, "[check]\nframes = \"0\"\n", 40));
    const auto narrowed = runVersor(check(dir / "spin.toml", dir / "golden"));
    CHECK(narrowed.status == 1);
    CHECK(contains(narrowed.out, "lists this golden, and it is gone"));
}

TEST_CASE("check: a missing golden fails (exit 1) and --update missing writes it, a missing golden folder too") {
    const auto dir = scratchDirectory("green-missing");
    writeFile(dir / "spin.toml", cube(3));
    const auto none = runVersor(check(dir / "spin.toml", dir / "no-such-folder"));
    CHECK(none.status == 1);
    CHECK(contains(none.out, "frame 0: no golden"));
    CHECK(contains(none.out, "0 of 3 frames pass"));
    CHECK(contains(none.out, "--update changed,obsolete"));
    makeGoldens(dir / "spin.toml", dir / "golden");
    CHECK(runVersor(check(dir / "spin.toml", dir / "golden")).status == 0);
}

TEST_CASE("check: the golden manifest catches a golden added or replaced by hand") {
    const auto dir = scratchDirectory("green-manifest");
    writeFile(dir / "spin.toml", cube(4));
    makeGoldens(dir / "spin.toml", dir / "golden");
    const std::string manifest = bytesOf(dir / "golden" / "versor-goldens.txt");
    CHECK(contains(manifest, "versor-goldens 1\nscene spin\nframe-count 4\npattern frame_####.png\ngolden 0 frame_0000.png "));

    // The same pixels in other bytes (re-encoded by another tool): the
    // pixels pass, the record does not.
    OIIO::ImageBuf copy((dir / "golden" / "frame_0002.png").string());
    REQUIRE(copy.read(0, 0, true));
    const fs::path reencoded = dir / "reencoded.png";
    REQUIRE(copy.write(reencoded.string()));
    REQUIRE(bytesOf(reencoded) != bytesOf(dir / "golden" / "frame_0002.png"));
    fs::copy_file(reencoded, dir / "golden" / "frame_0002.png", fs::copy_options::overwrite_existing);
    const auto replaced = runVersor(check(dir / "spin.toml", dir / "golden"));
    CHECK(replaced.status == 1);
    CHECK(contains(replaced.out, "frame 2: FAIL: the golden's bytes are not those versor-goldens.txt records"));

    // A manifest removed: the goldens are unrecorded, and the check fails until --update records them.
    fs::remove(dir / "golden" / "versor-goldens.txt");
    const auto unrecorded = runVersor(check(dir / "spin.toml", dir / "golden"));
    CHECK(unrecorded.status == 1);
    CHECK(contains(unrecorded.out, "has goldens but no versor-goldens.txt"));
    CHECK(runVersor(check(dir / "spin.toml", dir / "golden", "--update missing")).status == 0);
    CHECK(runVersor(check(dir / "spin.toml", dir / "golden")).status == 0);

    // A damaged manifest is bad input, named by file:line:column.
    writeFile(dir / "golden" / "versor-goldens.txt", "versor-goldens 1\nscene spin\nframe-count 4\npattern frame_####.png\ngolden 9 x y\n");
    const auto bad = runVersor(check(dir / "spin.toml", dir / "golden"));
    CHECK(bad.status == 2);
    CHECK(contains(bad.err, "versor-goldens.txt:5:8: not a versor golden manifest: expected a frame of the scene"));
}

TEST_CASE("check: a scene cannot switch off its own check by ignoring the whole frame or most of it") {
    const auto dir = scratchDirectory("green-ignore");
    writeFile(dir / "spin.toml", cube(2));
    makeGoldens(dir / "spin.toml", dir / "golden");

    // No rect: the whole frame. A rect larger than the frame: the same.
    for (const std::string& region : {std::string("[[check.region]]\nignore = true\n"),
                                      std::string("[[check.region]]\nrect = [0, 0, 5000, 5000]\nignore = true\n")}) {
        writeFile(dir / "spin.toml", cube(2, region, 60));
        const auto r = runVersor(check(dir / "spin.toml", dir / "golden", "--fail 0 --hard-fail 0 --mean-fail 0"));
        CHECK(r.status == 1);
        CHECK(contains(r.out, "compares no pixel at all: every pixel is ignored by check.region[0] (" + (dir / "spin.toml").string() + ":"));
        CHECK_FALSE(contains(r.out, "exact"));
    }
    // 60% of the frame (the left 24 of 40 columns) ignored: past the default 0.5.
    writeFile(dir / "spin.toml", cube(2, "[check]\nignore = [[0, 0, 24, 30]]\n"));
    const auto most = runVersor(check(dir / "spin.toml", dir / "golden"));
    CHECK(most.status == 1);
    CHECK(contains(most.out, "ignores 60% of its pixels, more than --max-ignored 0.5 allows, by check.ignore[0] (" +
                                 (dir / "spin.toml").string() + ":"));
    const auto allowed = runVersor(check(dir / "spin.toml", dir / "golden", "--max-ignored 0.7"));
    CHECK(allowed.status == 0);
    CHECK(contains(allowed.out, "480 px compared, 720 px (60%) ignored"));
}

TEST_CASE("check: a CI policy bounds the tolerances and the ignored share any scene may ask for (exit 2, file:line:col)") {
    const auto dir = scratchDirectory("green-policy");
    writeFile(dir / "policy.toml", "fail = 0.02\nhard_fail = 0.3\nmax_ignored = 0.25\n");
    writeFile(dir / "spin.toml", cube(2));
    makeGoldens(dir / "spin.toml", dir / "golden");
    CHECK(runVersor(check(dir / "spin.toml", dir / "golden", "--policy " + (dir / "policy.toml").string())).status == 0);

    writeFile(dir / "spin.toml", cube(2, "[check]\nfail = 0.5\n"));
    const auto loose = runVersor(check(dir / "spin.toml", dir / "golden", "--policy " + (dir / "policy.toml").string()));
    CHECK(loose.status == 2);
    // cube() is 24 lines: [check] is line 25, fail = 0.5 line 26, its value at column 8.
    CHECK(contains(loose.err, (dir / "spin.toml").string() + ":26:8: error: check.fail: asks for fail = 0.5, looser than the CI policy"));

    writeFile(dir / "spin.toml", cube(2, "[[check.region]]\nrect = [0, 0, 20, 30]\nhard_fail = 1\n"));
    const auto region = runVersor(check(dir / "spin.toml", dir / "golden", "--policy " + (dir / "policy.toml").string()));
    CHECK(region.status == 2);
    CHECK(contains(region.err, ":27:13: error: check.region[0].hard_fail: asks for hard_fail = 1"));

    // 40% ignored: within --max-ignored's default, beyond the policy's 0.25.
    writeFile(dir / "spin.toml", cube(2, "[check]\nignore = [[0, 0, 16, 30]]\n"));
    const auto ignoring = runVersor(check(dir / "spin.toml", dir / "golden", "--policy " + (dir / "policy.toml").string()));
    CHECK(ignoring.status == 2);
    CHECK(contains(ignoring.out + ignoring.err, "leaves out 40% of its pixels (check.ignore[0]"));
    CHECK(contains(ignoring.out + ignoring.err, "more than the CI policy allows (max_ignored = 0.25)"));

    writeFile(dir / "bad-policy.toml", "fail = 2\nmax_ignore = 0.1\n");
    const auto bad = runVersor(check(dir / "spin.toml", dir / "golden", "--policy " + (dir / "bad-policy.toml").string()));
    CHECK(bad.status == 2);
    CHECK(contains(bad.err, "bad-policy.toml:1:8: error: fail:"));
    CHECK(contains(bad.err, "bad-policy.toml:2:1: error:"));
}

TEST_CASE("check: 'exact' means every pixel equal, and a difference inside an ignored rectangle is a pass that says so") {
    const auto dir = scratchDirectory("green-exact");
    writeFile(dir / "spin.toml", cube(1, "[check]\nignore = [[0, 0, 20, 30]]\n"));
    makeGoldens(dir / "spin.toml", dir / "golden");
    // Paint a block of the golden's ignored left half magenta, then let
    // --update record the golden (its compared pixels still match).
    const fs::path goldenPath = dir / "golden" / "frame_0000.png";
    OIIO::ImageBuf golden(goldenPath.string());
    REQUIRE(golden.read(0, 0, true));
    const float magenta[] = {1, 0, 1, 1};
    REQUIRE(OIIO::ImageBufAlgo::fill(golden, magenta, OIIO::ROI(4, 16, 8, 20, 0, 1, 0, golden.nchannels())));
    REQUIRE(golden.write((dir / "painted.png").string()));
    fs::copy_file(dir / "painted.png", goldenPath, fs::copy_options::overwrite_existing);
    REQUIRE(runVersor(check(dir / "spin.toml", dir / "golden", "--update missing")).status == 0);

    const auto r = runVersor(check(dir / "spin.toml", dir / "golden", "--report " + (dir / "report").string()));
    CHECK(r.status == 0);
    CHECK_FALSE(contains(r.out, "frame 0: exact"));
    // The differing pixels, counted here from the two files.
    OIIO::ImageBuf painted(goldenPath.string()), actual((dir / "report" / "actual" / "frame_0000.png").string());
    REQUIRE(painted.read(0, 0, true));
    REQUIRE(actual.read(0, 0, true));
    int differing = 0;
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 40; ++x) {
            bool differs = false;
            for (int c = 0; c < painted.nchannels(); ++c) differs = differs || painted.getchannel(x, y, 0, c) != actual.getchannel(x, y, 0, c);
            differing += differs;
        }
    REQUIRE(differing > 0);
    CHECK(contains(r.out, "frame 0: pass: max error 0"));
    CHECK(contains(r.out, "600 px compared, 600 px (50%) ignored, of which " + std::to_string(differing) + " differ"));
    // The report shows the difference image of a frame that passed with differing pixels.
    CHECK(fs::exists(dir / "report" / "diff" / "frame_0000.png"));

    // Without the ignore rectangle, the same pair fails.
    writeFile(dir / "spin.toml", cube(1));
    CHECK(runVersor(check(dir / "spin.toml", dir / "golden")).status == 1);
}

TEST_CASE("check: a shortened animation fails on its obsolete goldens, in every output, unless removed or allowed") {
    const auto dir = scratchDirectory("green-shortened");
    writeFile(dir / "spin.toml", cube(6));
    makeGoldens(dir / "spin.toml", dir / "golden");
    writeFile(dir / "spin.toml", cube(4));
    const auto r = runVersor(check(dir / "spin.toml", dir / "golden",
                                   "-q --report " + (dir / "report").string() + " --summary " + (dir / "summary.md").string()));
    CHECK(r.status == 1);
    CHECK(contains(r.out, "FAIL: obsolete golden"));
    CHECK(contains(r.out, "frame_0005.png"));
    CHECK(contains(bytesOf(dir / "report" / "junit.xml"), "obsolete golden (no frame the scene compares uses it): "));
    CHECK(contains(bytesOf(dir / "report" / "junit.xml"), "frame_0004.png"));
    CHECK(contains(bytesOf(dir / "summary.md"), "2 obsolete goldens"));
    CHECK(contains(bytesOf(dir / "report" / "index.html"), "Obsolete goldens"));
    CHECK(contains(bytesOf(dir / "report" / "index.html"), "class=\"copy\""));

    CHECK(runVersor(check(dir / "spin.toml", dir / "golden", "--allow-obsolete")).status == 0);
    const auto removed = runVersor(check(dir / "spin.toml", dir / "golden", "--update obsolete"));
    CHECK(removed.status == 0);
    CHECK_FALSE(fs::exists(dir / "golden" / "frame_0005.png"));
    CHECK(runVersor(check(dir / "spin.toml", dir / "golden")).status == 0);
}

TEST_CASE("check: the printed accept command, run as printed, makes the check pass") {
    const auto dir = scratchDirectory("green-accept");
    writeFile(dir / "spin.toml", cube(5));
    makeGoldens(dir / "spin.toml", dir / "golden");
    writeFile(dir / "spin.toml", cube(3, "", 30));
    const auto failing = runVersor(check(dir / "spin.toml", dir / "golden"));
    REQUIRE(failing.status == 1);
    const auto accepted = runPrintedAccept(failing.out);
    CHECK(accepted.status == 0);
    CHECK(runVersor(check(dir / "spin.toml", dir / "golden")).status == 0);

    // The options that shape the frames are in the command: at another rate, it accepts that rate's frames.
    const auto other = runVersor(check(dir / "spin.toml", dir / "golden", "--fps 7.5"));
    REQUIRE(other.status == 1);
    CHECK(contains(other.out, " --fps 7.5 --update changed,obsolete"));
    CHECK(runPrintedAccept(other.out).status == 0);
    CHECK(runVersor(check(dir / "spin.toml", dir / "golden", "--fps 7.5")).status == 0);
}

TEST_CASE("check: a folder suite takes every scene format in any case, a glob skips folders with a note, and a golden folder without its scene fails") {
    const auto dir = scratchDirectory("green-suite");
    fs::create_directories(dir / "suite" / "sub");
    writeFile(dir / "suite" / "spin.toml", cube(2));
    fs::copy_file(std::string(VERSOR_SCENES_DIR) + "/assets/textured-cube.gltf", dir / "suite" / "Rotor.GLTF");
    fs::copy_file(std::string(VERSOR_SCENES_DIR) + "/assets/checker.png", dir / "suite" / "checker.png");
    const auto made = runVersor("check " + (dir / "suite").string() + " --golden-root " + (dir / "root").string() + " --fps 4 --update missing");
    REQUIRE_MESSAGE(made.status == 0, (made.out + made.err));
    CHECK(fs::exists(dir / "root" / "Rotor" / "versor-goldens.txt"));
    CHECK(contains(made.out, "2 of 2 scenes pass"));

    const auto glob = runVersor("check '" + (dir / "suite").string() + "/*' --golden-root " + (dir / "root").string() + " --fps 4");
    CHECK(contains(glob.out, "note: " + (dir / "suite" / "sub").string() + " matches"));
    CHECK(contains(glob.out, "is a folder: skipped"));

    // (--fps 4: the glTF asset's animation in a few frames, for a quick test.)
    // The scene deleted, its goldens left: the suite fails, and says which folder.
    fs::remove(dir / "suite" / "spin.toml");
    const auto orphan = runVersor("check " + (dir / "suite").string() + " --golden-root " + (dir / "root").string() +
                                  " --fps 4 --report " + (dir / "report").string());
    CHECK(orphan.status == 1);
    CHECK(contains(orphan.out, "FAIL: golden folder with no scene in the suite (its scene was deleted or renamed?): " +
                                   (dir / "root" / "spin").string()));
    CHECK(contains(bytesOf(dir / "report" / "junit.xml"), "golden folder with no scene in the suite"));
    CHECK(runVersor("check " + (dir / "suite").string() + " --golden-root " + (dir / "root").string() + " --fps 4 --allow-obsolete").status == 0);
}

TEST_CASE("check: a golden that is no image is bad input (exit 2) saying what it is, not a difference") {
    const auto dir = scratchDirectory("green-unreadable");
    writeFile(dir / "spin.toml", cube(1));
    makeGoldens(dir / "spin.toml", dir / "golden");
    const fs::path golden = dir / "golden" / "frame_0000.png";
    const std::string bytes = bytesOf(golden);
    struct Case {
        std::string content, says;
    };
    for (const Case& c : {Case{"", "an empty file (0 bytes)"},
                          Case{"version https://git-lfs.github.com/spec/v1\noid sha256:4d7a\nsize 1234\n", "a Git LFS pointer, not the image: run git lfs pull"},
                          Case{"just some words\n", "a text file, not an image"},
                          Case{bytes.substr(0, bytes.size() / 2), "not an image versor can read"}}) {
        CAPTURE(c.says);
        writeFile(golden, c.content);
        const auto r = runVersor(check(dir / "spin.toml", dir / "golden"));
        CHECK(r.status == 2);
        CHECK(contains(r.out, c.says));
    }
}

TEST_CASE("check: a golden without versor's metadata is said to carry no environment record, not to come from another") {
    const auto dir = scratchDirectory("green-no-metadata");
    writeFile(dir / "spin.toml", cube(2));
    makeGoldens(dir / "spin.toml", dir / "golden");
    writeFile(dir / "spin.toml", cube(2, "", 50));
    // The golden's pixels re-saved without any metadata, and recorded again.
    OIIO::ImageBuf plain((dir / "golden" / "frame_0001.png").string());
    REQUIRE(plain.read(0, 0, true));
    plain.specmod().extra_attribs.clear();
    REQUIRE(plain.write((dir / "plain.png").string()));
    fs::copy_file(dir / "plain.png", dir / "golden" / "frame_0001.png", fs::copy_options::overwrite_existing);
    const auto r = runVersor(check(dir / "spin.toml", dir / "golden"));
    CHECK(r.status == 1);
    CHECK(contains(r.out, "the golden carries no environment record"));
    CHECK_FALSE(contains(r.out, "made in another environment (unknown"));
}
