// The report as a reviewer meets it: opened in a real headless browser
// (Debian's chromium) after its script ran, the counts, the accept command and
// the side-by-side view are on the page; passing frames are thumbnails linking
// to their files unless --report-images all embeds them.
#include <doctest/doctest.h>

#include <array>
#include <cstdio>
#include <string>

#include "run_command.hpp"
#include "text_checks.hpp"

using versor::test::runVersor;
using versor::test::scratchDirectory;
namespace fs = std::filesystem;

namespace {
std::string cube(int degrees) {
    return "[output]\nsize = [40, 30]\nfps = 10\nframes = 3\nsamples = 1\n[camera]\nposition = [3, 2.5, 4]\ntarget = [0, 0, 0]\n"
           "[[object]]\nname = \"c\"\nmesh = \"cube\"\ncolor = [0.8, 0.5, 0.3]\n"
           "[[object.keys]]\ntime = 0\naxis = [0, 1, 0]\nangle = 0\n"
           "[[object.keys]]\ntime = 0.2\naxis = [0, 1, 0]\nangle = " + std::to_string(degrees) + "\n";
}

/// The DOM of `url` once the page's script has run, as headless Chromium
/// serializes it; with no network and a profile of its own.
std::string domOf(const std::string& url, const fs::path& profile) {
    const std::string command = "chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
                                "--disable-background-networking --disable-component-update --disable-sync --user-data-dir='" +
                                profile.string() + "' --window-size=1280,900 --dump-dom '" + url + "' 2>/dev/null";
    std::string out;
    FILE* pipe = popen(command.c_str(), "r");
    REQUIRE(pipe);
    std::array<char, 4096> buffer;
    std::size_t n;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
    CHECK(pclose(pipe) == 0);
    return out;
}
}  // namespace

TEST_CASE("the report of a failing suite in headless Chromium shows the counts, the accept command and the side-by-side view") {
    const auto dir = scratchDirectory("report-browser");
    fs::create_directories(dir / "scenes");
    versor::test::writeFile(dir / "scenes" / "moved.toml", cube(40));
    versor::test::writeFile(dir / "scenes" / "still.toml", cube(20));
    const std::string goldens = (dir / "goldens").string();
    REQUIRE(runVersor("check " + (dir / "scenes").string() + " --golden-root " + goldens + " --update missing").status == 0);
    versor::test::writeFile(dir / "scenes" / "moved.toml", cube(45));  // frames 1 and 2 move
    const auto r = runVersor("check " + (dir / "scenes").string() + " --golden-root " + goldens + " --report " + (dir / "report").string() +
                             " --summary " + (dir / "summary.md").string());
    REQUIRE(r.status == 1);
    // The command the terminal prints to accept the failing scene (the report must show the same).
    const std::string said = "moved to accept this scene's frames as they are now: ";
    REQUIRE_MESSAGE(r.out.find(said) != std::string::npos, r.out);
    const std::size_t from = r.out.find(said) + said.size();
    const std::string accept = r.out.substr(from, r.out.find('\n', from) - from);
    // With a report, the command takes the frames the report kept.
    CHECK(accept == "versor accept " + (dir / "report").string() + " --scene moved");
    // The job summary names it too, as a code span to paste.
    CHECK_CONTAINS(versor::test::bytesOf(dir / "summary.md"), "- moved: `" + accept + "`");

    // Opened at a frame's side-by-side view, as the "side by side" button or a link to #compare= opens it.
    const std::string dom = domOf("file://" + fs::absolute(dir / "report" / "index.html").string() + "#compare=scene-0-frame-1",
                                  dir / "profile");
    REQUIRE_MESSAGE(!dom.empty(), "chromium printed no DOM (apt-get install chromium; scripts/deps/tests.txt lists it)");
    CHECK_CONTAINS(dom, "2 scenes, 1 failing; 6 frames checked, 2 failing.");
    CHECK_CONTAINS(dom, "<code>" + accept + "</code>");
    // The viewer is open, side by side: golden | actual | difference, each at the same zoom and place.
    CHECK_CONTAINS(dom, "<div id=\"viewer\">");
    CHECK_CONTAINS(dom, "<div class=\"pane side\">");
    const std::size_t golden = dom.find("<span class=\"label\">golden</span>"), actual = dom.find("<span class=\"label\">actual</span>"),
                      difference = dom.find("<span class=\"label\">difference</span>");
    REQUIRE(golden != std::string::npos);
    REQUIRE(actual != std::string::npos);
    REQUIRE(difference != std::string::npos);
    CHECK(golden < actual);
    CHECK(actual < difference);
    CHECK_CONTAINS(dom, "<button type=\"button\" class=\"side on\"");
    // Three cells, one transform: the same zoom and position in each.
    const std::string pane = dom.substr(dom.find("<div class=\"pane side\">"));
    std::size_t cells = 0;
    std::string transform;
    bool same = true;
    for (std::size_t at = pane.find("style=\"transform:"); at != std::string::npos && at < pane.find("</div></div></div>");
         at = pane.find("style=\"transform:", at + 1)) {
        const std::string t = pane.substr(at, pane.find('"', at + 7) - at);
        if (transform.empty()) transform = t;
        same = same && t == transform;
        ++cells;
    }
    CHECK(cells == 3);
    CHECK(same);
    // The flip took its images from the frame's own (each image is embedded once).
    CHECK_CONTAINS(dom, "data-same=\"golden\" src=\"data:image/png;base64,");
}

TEST_CASE("check --report-images: passing frames as thumbnails linking to their files by default, whole with all") {
    const auto dir = scratchDirectory("report-images");
    versor::test::writeFile(dir / "cube.toml", cube(40));
    const std::string base = "check " + (dir / "cube.toml").string() + " --golden-root " + (dir / "goldens").string();
    REQUIRE(runVersor(base + " --update missing").status == 0);
    REQUIRE(runVersor(base + " --report " + (dir / "thumbs").string()).status == 0);
    const std::string thumbs = versor::test::bytesOf(dir / "thumbs" / "index.html");
    CHECK_CONTAINS(thumbs, "<figure class=\"thumb\"><a href=\"scenes/cube/actual/frame_0000.png\">");
    CHECK(fs::is_regular_file(dir / "thumbs" / "scenes" / "cube" / "actual" / "frame_0000.png"));
    CHECK_NOT_CONTAINS(thumbs, "<details class=\"passing-images\">");

    REQUIRE(runVersor(base + " --report " + (dir / "all").string() + " --report-images all").status == 0);
    const std::string all = versor::test::bytesOf(dir / "all" / "index.html");
    CHECK_CONTAINS(all, "<details class=\"passing-images\">");
    CHECK_NOT_CONTAINS(all, "class=\"thumb\"");

    const auto bad = runVersor(base + " --report " + (dir / "bad").string() + " --report-images passing");
    CHECK(bad.status == 2);
    CHECK_CONTAINS(bad.err, "versor check: --report-images: expected failed or all, found \"passing\"");
    CHECK_FALSE(fs::exists(dir / "bad"));
}
