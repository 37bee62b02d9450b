// versor check --golden-root with placeholders: each platform's goldens in a
// folder of their own, named by the GL that draws, and bad templates refused.
#include <doctest/doctest.h>

#include <OpenImageIO/imageio.h>

#include <cctype>
#include <regex>
#include <string>

#include "run_command.hpp"
#include "text_checks.hpp"

using versor::test::runVersor;
using versor::test::scratchDirectory;
namespace fs = std::filesystem;

namespace {
const std::string kCube =
    "[output]\nsize = [40, 30]\nfps = 10\nframes = 3\nsamples = 1\n[camera]\nposition = [3, 2.5, 4]\ntarget = [0, 0, 0]\n"
    "[[object]]\nname = \"c\"\nmesh = \"cube\"\ncolor = [0.8, 0.5, 0.3]\n"
    "[[object.keys]]\ntime = 0\naxis = [0, 1, 0]\nangle = 0\n"
    "[[object.keys]]\ntime = 0.2\naxis = [0, 1, 0]\nangle = 40\n";

std::string metadataOf(const fs::path& png, const char* key) {
    auto in = OIIO::ImageInput::open(png.string());
    REQUIRE(in);
    return in->spec().get_string_attribute(key);
}

// The documented rule, derived again: lower case, runs of anything but
// letters, digits, '.', '_' and '-' one '-', none at the ends.
std::string safe(std::string text) {
    for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
    return std::regex_replace(std::regex_replace(text, std::regex("[^a-z0-9._-]+"), "-"), std::regex("^-+|-+$"), "");
}
}  // namespace

TEST_CASE("check: --golden-root goldens/{backend}/{renderer}/{mesa} keeps the goldens of the GL that drew them") {
    const auto dir = scratchDirectory("golden-root-placeholders");
    versor::test::writeFile(dir / "cube.toml", kCube);
    const std::string root = (dir / "goldens").string() + "/{backend}/{renderer}/{mesa}";
    const auto made = runVersor("check " + (dir / "cube.toml").string() + " --golden-root '" + root + "' --update missing");
    REQUIRE_MESSAGE(made.status == 0, made.out << made.err);
    // Where the goldens went, worked out from what the goldens themselves record.
    fs::path golden;
    for (const auto& backend : fs::directory_iterator(dir / "goldens"))
        for (const auto& renderer : fs::directory_iterator(backend.path()))
            for (const auto& mesa : fs::directory_iterator(renderer.path())) golden = mesa.path() / "cube" / "frame_0000.png";
    REQUIRE(fs::exists(golden));
    const std::string version = metadataOf(golden, "versor:gl_version");
    std::smatch release;
    REQUIRE(std::regex_search(version, release, std::regex("Mesa ([^ ]+)")));
    const fs::path expected = dir / "goldens" / metadataOf(golden, "versor:gl_backend") /
                              safe(metadataOf(golden, "versor:gl_renderer")) / safe(release[1].str()) / "cube";
    CHECK(golden.parent_path() == expected);
    CHECK_CONTAINS(made.out, "golden root " + root + ": " + expected.parent_path().string() + "\n");

    // The same command checks against them, and a failure's accept command keeps the placeholders.
    const auto again = runVersor("check " + (dir / "cube.toml").string() + " --golden-root '" + root + "'");
    CHECK_MESSAGE(again.status == 0, again.out << again.err);
    CHECK_CONTAINS(again.out, "cube frame 2: exact");
    fs::remove(expected / "frame_0001.png");
    const auto missing = runVersor("check " + (dir / "cube.toml").string() + " --golden-root '" + root + "'");
    CHECK(missing.status == 1);
    CHECK_CONTAINS(missing.out, "--golden-root '" + root + "' --update changed,obsolete");
}

TEST_CASE("check: an unknown placeholder or an unbalanced brace in --golden-root is bad input, before anything is drawn") {
    const auto dir = scratchDirectory("golden-root-bad");
    versor::test::writeFile(dir / "cube.toml", kCube);
    for (const std::string tail : {"g/{gpu}", "g/{renderer", "g/renderer}"}) {
        const std::string root = (dir / tail).string();
        CAPTURE(root);
        // The column of the offending brace in the option's value, counted from 1.
        const std::string column = std::to_string(root.find_first_of("{}") + 1);
        const std::string message =
            tail == "g/{gpu}" ? "versor check: --golden-root: unknown placeholder {gpu} at column " + column +
                                    "; expected {backend}, {renderer} or {mesa}\n"
            : tail == "g/{renderer" ? "versor check: --golden-root: the '{' at column " + column + " is not closed by a '}'"
                                    : "versor check: --golden-root: a '}' at column " + column + " with no '{' before it";
        const auto r = runVersor("check " + (dir / "cube.toml").string() + " --golden-root '" + root + "' --update missing");
        CHECK(r.status == 2);
        CHECK_CONTAINS(r.err, message);
        CHECK_FALSE(fs::exists(dir / "g"));
    }
}
