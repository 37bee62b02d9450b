// render --resume keeps a frame only when it is whole and carries this
// render's stamp; anything else is drawn again, and the summary says why.
#include <doctest/doctest.h>

#include <OpenImageIO/imageio.h>

#include "run_command.hpp"
#include "test_files.hpp"

using versor::test::bytesOf;
using versor::test::runVersor;
using versor::test::scratchDirectory;
using versor::test::writeFile;
namespace fs = std::filesystem;

namespace {
using versor::test::contains;  // prints the text when a check on it fails

std::string sceneText(const std::string& color) {
    return "[output]\nsize = [64, 48]\nfps = 10\nframes = 4\nsamples = 1\n"
           "[[object]]\nname = \"cube\"\nmesh = \"cube\"\ncolor = " + color + "\nspin = { axis = [0, 1, 0], speed = 45 }\n";
}

std::string stampOf(const fs::path& frame) {
    auto in = OIIO::ImageInput::open(frame.string());
    REQUIRE(in);
    return in->spec().get_string_attribute("versor:stamp");
}
}  // namespace

TEST_CASE("every frame carries the render's stamp, the same for every frame of a render") {
    const auto dir = scratchDirectory("stamp-metadata");
    writeFile(dir / "s.toml", sceneText("[0.8, 0.2, 0.2]"));
    REQUIRE(runVersor("render " + (dir / "s.toml").string() + " -q -o " + (dir / "out").string()).status == 0);
    const std::string stamp = stampOf(dir / "out" / "frame_0000.png");
    CHECK(stamp.rfind("versor-stamp/1 scene=", 0) == 0);
    for (const char* f : {"frame_0001.png", "frame_0002.png", "frame_0003.png"}) CHECK(stampOf(dir / "out" / f) == stamp);
}

TEST_CASE("--resume after the scene was edited under the same name draws every frame again and says why") {
    const auto dir = scratchDirectory("stamp-stale-resume");
    const fs::path scene = dir / "s.toml", out = dir / "out", fresh = dir / "fresh";
    const std::string render = "render " + scene.string() + " -o ";
    writeFile(scene, sceneText("[0.8, 0.2, 0.2]"));
    REQUIRE(runVersor(render + out.string()).status == 0);
    const std::string before = bytesOf(out / "frame_0002.png");

    // Unchanged: every frame kept.
    const auto again = runVersor(render + out.string() + " --resume");
    CHECK(again.status == 0);
    CHECK(contains(again.out, "versor render: 0 frames in "));
    CHECK(contains(again.out, ", 4 already there"));
    CHECK_FALSE(contains(again.out, "re-rendered"));

    // The same name, another colour: the old frames are stale.
    writeFile(scene, sceneText("[0.2, 0.8, 0.2]"));
    const auto stale = runVersor(render + out.string() + " --resume");
    CHECK(stale.status == 0);
    CHECK(contains(stale.out, "versor render: 4 frames in "));
    CHECK(contains(stale.out, ", 4 re-rendered: scene changed"));
    CHECK_FALSE(contains(stale.out, "already there"));
    REQUIRE(runVersor(render + fresh.string() + " -q").status == 0);
    CHECK(bytesOf(out / "frame_0002.png") != before);
    for (const char* f : {"frame_0000.png", "frame_0001.png", "frame_0002.png", "frame_0003.png"}) {
        CAPTURE(f);
        CHECK(bytesOf(out / f) == bytesOf(fresh / f));
    }
}

TEST_CASE("--resume names each reason: options changed, a file the scene reads changed, damaged") {
    const auto dir = scratchDirectory("stamp-reasons");
    const fs::path scene = dir / "s.toml", out = dir / "out";
    writeFile(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    writeFile(scene, "[output]\nsize = [64, 48]\nframes = 3\nsamples = 1\n[[object]]\nname = \"t\"\nmesh = \"tri.obj\"\n");
    const std::string render = "render " + scene.string() + " -o " + out.string();
    REQUIRE(runVersor(render + " -q").status == 0);

    const auto samples = runVersor(render + " --samples 2 --resume");
    CHECK(contains(samples.out, ", 3 re-rendered: options changed"));
    REQUIRE(runVersor(render + " -q").status == 0);

    writeFile(dir / "tri.obj", "v 0 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\n");
    const auto mesh = runVersor(render + " --resume");
    CHECK(contains(mesh.out, ", 3 re-rendered: a file the scene reads changed"));

    // Mixed: one frame cut short, one missing, one whole.
    const std::string whole = bytesOf(out / "frame_0000.png");
    writeFile(out / "frame_0000.png", whole.substr(0, whole.size() / 2));
    fs::remove(out / "frame_0001.png");
    const auto mixed = runVersor(render + " --resume");
    CHECK(contains(mixed.out, "versor render: 2 frames in "));
    CHECK(contains(mixed.out, ", 1 already there, 1 re-rendered: damaged"));
}

TEST_CASE("in every format verify passes an untouched render and --resume keeps it: a stamp inside, or the manifest's hash") {
    const auto dir = scratchDirectory("stamp-every-format");
    writeFile(dir / "s.toml", sceneText("[0.8, 0.2, 0.2]"));
    for (const std::string extension : {"tif", "tga", "jpg", "webp", "gif", "png", "exr"}) {
        CAPTURE(extension);
        const fs::path out = dir / extension;
        const std::string render = "render " + (dir / "s.toml").string() + " -o " + out.string() + " --pattern f_####." + extension;
        REQUIRE(runVersor(render + " -q").status == 0);
        const auto verified = runVersor("verify " + out.string());
        CHECK(verified.status == 0);
        CHECK(contains(verified.out, "4 of 4 frames whole"));
        const auto again = runVersor(render + " --resume");
        CHECK(again.status == 0);
        CHECK(contains(again.out, ", 4 already there"));
        CHECK_FALSE(contains(again.out, "re-rendered"));
        // Where the format holds text, the stamp is in the file itself, as verify reads it.
        if (extension != "webp" && extension != "gif") {
            auto in = OIIO::ImageInput::open((out / ("f_0002." + extension)).string());
            REQUIRE(in);
            const std::string attribute = in->spec().get_string_attribute("versor:stamp");
            std::string described = in->spec().get_string_attribute("ImageDescription");
            std::erase(described, '\n');
            CHECK((attribute.rfind("versor-stamp/1 scene=", 0) == 0 ||
                   (contains(described, "versor:stamp=versor-stamp/1 scene=") && contains(described, "versor:frame=2"))));
        }
    }
    // A WebP frame whose bytes are not the recorded ones is not vouched for: rewritten with the same pixels but other bytes.
    const fs::path webp = dir / "webp" / "f_0001.webp";
    std::string bytes = bytesOf(webp);
    bytes += std::string(2, '\0');  // trailing bytes after the RIFF chunk: decodes the same, hashes otherwise
    writeFile(webp, bytes);
    const auto tampered = runVersor("verify " + (dir / "webp").string());
    CHECK(tampered.status == 1);
}
