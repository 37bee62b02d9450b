// versor check --report: a failing scene's report opens with a contact sheet
// of the frames this run checked; a passing one has none.
#include <doctest/doctest.h>

#include <OpenImageIO/imageio.h>

#include "run_command.hpp"
#include "test_files.hpp"
#include "text_checks.hpp"

using namespace versor::test;
namespace fs = std::filesystem;

namespace {
const std::string kGoldens = std::string(VERSOR_SCENES_DIR) + "/../tests/golden";
const std::string kHierarchy = std::string(VERSOR_SCENES_DIR) + "/hierarchy.toml";

// A copy of hierarchy's goldens whose frame 20 is its frame 40: one frame fails.
fs::path failingGoldens(const fs::path& dir) {
    fs::copy(kGoldens + "/hierarchy", dir / "goldens");
    fs::copy_file(dir / "goldens" / "frame_0040.png", dir / "goldens" / "frame_0020.png", fs::copy_options::overwrite_existing);
    return dir / "goldens";
}
}  // namespace

TEST_CASE("check: a failing scene's report opens with a contact sheet of the checked frames") {
    const fs::path dir = scratchDirectory("report-sheet");
    const auto r = runVersor("check " + kHierarchy + " --golden " + failingGoldens(dir).string() + " --report " +
                             (dir / "report").string());
    CHECK(r.status == 1);
    CHECK_CONTAINS(r.out, "frame 20: FAIL");
    REQUIRE(fs::exists(dir / "report" / "sheet.png"));
    auto in = OIIO::ImageInput::open((dir / "report" / "sheet.png").string());
    REQUIRE(in);
    const std::string layout = in->spec().get_string_attribute("versor:sheet");
    CHECK(layout.find("tiles=4 columns=4 rows=1") == 0);  // frames 0, 20, 40 and 60
    const std::string html = bytesOf(dir / "report" / "index.html");
    const auto sheet = html.find("<figure class=\"sheet\"><img alt=\"contact sheet of the checked frames\" src=\"data:image/png;base64,");
    REQUIRE(sheet != std::string::npos);
    CHECK(sheet < html.find("<section"));  // before the frames' figures

    const fs::path passing = scratchDirectory("report-sheet-passing");
    const auto ok = runVersor("check " + kHierarchy + " --golden " + kGoldens + "/hierarchy --report " + (passing / "report").string());
    CHECK(ok.status == 0);
    CHECK_FALSE(fs::exists(passing / "report" / "sheet.png"));
    CHECK_NOT_CONTAINS(bytesOf(passing / "report" / "index.html"), "class=\"sheet\"");
}

TEST_CASE("check: without the font the report has no sheet, says why, and the check's result stands") {
    const fs::path dir = scratchDirectory("report-sheet-font");
    const auto r = runVersor("check " + kHierarchy + " --golden " + failingGoldens(dir).string() + " --report " +
                                 (dir / "report").string(),
                             "VERSOR_FONT=" + (dir / "missing.ttf").string());
    CHECK(r.status == 1);
    CHECK_CONTAINS(r.err, "no contact sheet in the report");
    CHECK_CONTAINS(r.err, "fonts-dejavu-core");
    CHECK(fs::exists(dir / "report" / "index.html"));
    CHECK_FALSE(fs::exists(dir / "report" / "sheet.png"));
}
