// Rendering sequences to files: atomic frames, resume, determinism, metadata.
#include "test_files.hpp"
#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "render_test_support.hpp"
#include "versor/image/image_file.hpp"
#include "versor/base/errors.hpp"
#include "versor/render/render_job.hpp"
#include "text_checks.hpp"

using namespace versor;
namespace fs = std::filesystem;

using versor::test::bytesOf;
using versor::test::listing;

namespace {
const char* kSpinningCube =
    "[output]\nsize = [48, 32]\nfps = 10\nframes = 12\nsamples = 4\n"
    "[[object]]\nname = \"c\"\nmesh = \"cube\"\ncolor = [0.8, 0.4, 0.2]\nspin = { axis = [1, 1, 0], speed = 90 }\n";

using versor::test::scratchDirectory;

render::RenderRequest requestFor(const scene::Scene& s, const fs::path& dir, int jobs) {
    render::RenderRequest r;
    r.outputDirectory = dir.string();
    std::string error;
    r.pattern = sequence::FramePattern::parse("frame_####.png").value();
    r.frames = render::framesOf({0, s.output.frameCount - 1});
    r.size = {s.output.width, s.output.height, s.output.samples};
    r.jobs = jobs;
    r.software = "versor test";
    r.backend = test::backend();
    return r;
}

const std::atomic<bool> kNeverStop{false};
}  // namespace

TEST_CASE("a sequence renders every frame, whole, with no temporary files left") {
    const auto s = test::parseScene(kSpinningCube);
    const fs::path dir = scratchDirectory("sequence");
    const auto report = render::renderSequence(s, requestFor(s, dir, 2), {}, kNeverStop);
    CHECK(report.progress.written == 12);
    CHECK_FALSE(report.interrupted);
    const auto names = listing(dir);
    REQUIRE(names.size() == 12);
    CHECK(names.front() == "frame_0000.png");
    CHECK(names.back() == "frame_0011.png");
    for (const auto& n : names) CHECK(image::isCompleteFrame((dir / n).string(), 48, 32, 3));
}

TEST_CASE("each PNG carries the scene, frame, time, versor version, GL backend and renderer") {
    const auto s = test::parseScene(kSpinningCube);
    const fs::path dir = scratchDirectory("metadata");
    auto request = requestFor(s, dir, 1);
    request.frames = {5};
    render::renderSequence(s, request, {}, kNeverStop);
    auto in = OIIO::ImageInput::open((dir / "frame_0005.png").string());
    REQUIRE(in);
    const OIIO::ImageSpec& spec = in->spec();
    CHECK(spec.get_string_attribute("versor:scene") == "test.toml");
    CHECK(spec.get_string_attribute("versor:frame") == "5");
    CHECK(spec.get_string_attribute("versor:time") == "0.5");
    CHECK(spec.get_string_attribute("Software") == "versor test");
    CHECK(spec.get_string_attribute("versor:gl_renderer") == test::context().info().renderer);
    CHECK(spec.get_string_attribute("versor:gl_backend") == test::context().info().backend);
    CHECK_CONTAINS(spec.get_string_attribute("versor:gl_version"), "Mesa");
}

TEST_CASE("the same frames with one or several encoder threads are identical byte for byte") {
    const auto s = test::parseScene(kSpinningCube);
    const fs::path one = scratchDirectory("jobs1"), three = scratchDirectory("jobs3");
    render::renderSequence(s, requestFor(s, one, 1), {}, kNeverStop);
    render::renderSequence(s, requestFor(s, three, 3), {}, kNeverStop);
    for (const auto& n : listing(one)) CHECK(bytesOf(one / n) == bytesOf(three / n));
}

TEST_CASE("--resume after an interrupted run gives the same files as an uninterrupted run") {
    const auto s = test::parseScene(kSpinningCube);
    const fs::path whole = scratchDirectory("resume-whole"), resumed = scratchDirectory("resume-interrupted");
    render::renderSequence(s, requestFor(s, whole, 2), {}, kNeverStop);

    // Interrupt after five frames have been handed to the encoders.
    std::atomic<bool> stop{false};
    const auto first = render::renderSequence(
        s, requestFor(s, resumed, 2), [&](const render::RenderProgress& p) { stop = p.written + 1 >= 5 || stop; }, stop);
    CHECK(first.interrupted);
    CHECK(first.progress.written < 12);
    CHECK(listing(resumed).size() == std::size_t(first.progress.written));  // only whole frames, no temporaries
    // A frame cut short by something else (a full disk, a killed copy) is not whole: resume redraws it.
    {
        const std::string good = bytesOf(whole / "frame_0011.png");
        std::ofstream(resumed / "frame_0011.png", std::ios::binary) << good.substr(0, good.size() / 2);
    }
    auto request = requestFor(s, resumed, 2);
    request.resume = true;
    const auto second = render::renderSequence(s, request, {}, kNeverStop);
    CHECK(second.progress.skipped == first.progress.written);
    CHECK(second.progress.written == 12 - first.progress.written);
    CHECK(listing(resumed) == listing(whole));
    for (const auto& n : listing(whole)) CHECK(bytesOf(resumed / n) == bytesOf(whole / n));
}

TEST_CASE("a failing writer names the frame and leaves the frames before it whole") {
    const auto s = test::parseScene(kSpinningCube);
    const fs::path dir = scratchDirectory("failing");
    // A folder where frame 3's file should go makes its rename fail.
    fs::create_directories(dir / "frame_0003.png" / "blocker");
    auto request = requestFor(s, dir, 1);
    CHECK_THROWS_WITH_AS(render::renderSequence(s, request, {}, kNeverStop), doctest::Contains("frame 3: "),
                         base::SystemFailure);
    for (const char* n : {"frame_0000.png", "frame_0001.png", "frame_0002.png"})
        CHECK(image::isCompleteFrame((dir / n).string(), 48, 32, 3));
    for (const auto& n : listing(dir)) CHECK_NOT_CONTAINS(n, ".tmp");
}

namespace {
// A real context that counts how often it is made current.
class CountingContext : public render::GlContext {
public:
    CountingContext() : real_(render::createOffscreenContext(test::backend())) {
        info_ = real_->info();
        gl_ = &real_->gl();
    }
    void makeCurrent() override {
        ++calls;
        real_->makeCurrent();
    }
    int calls = 0;

private:
    std::unique_ptr<render::GlContext> real_;
};
}  // namespace

TEST_CASE("sequences drawn with one given context, scene after scene, match those drawn with their own") {
    const auto cube = test::parseScene(kSpinningCube);
    std::string wide = kSpinningCube;
    wide.replace(wide.find("[48, 32]"), 8, "[64, 20]");
    const auto other = test::parseScene(wide);
    const fs::path ownCube = scratchDirectory("own-cube"), ownOther = scratchDirectory("own-other");
    render::renderSequence(cube, requestFor(cube, ownCube, 2), {}, kNeverStop);
    render::renderSequence(other, requestFor(other, ownOther, 2), {}, kNeverStop);

    CountingContext shared;
    const fs::path sharedCube = scratchDirectory("shared-cube"), sharedOther = scratchDirectory("shared-other"),
                   again = scratchDirectory("shared-cube-again");
    int expected = 0;
    for (const auto& [s, dir] : {std::pair{&cube, sharedCube}, std::pair{&other, sharedOther}, std::pair{&cube, again}}) {
        auto request = requestFor(*s, dir, 2);
        request.context = &shared;
        const auto report = render::renderSequence(*s, request, {}, kNeverStop);
        CHECK(report.glRenderer == shared.info().renderer);
        CHECK(shared.calls > expected);  // made current for this sequence
        expected = shared.calls;
    }
    for (const auto& n : listing(ownCube)) {
        CHECK(bytesOf(ownCube / n) == bytesOf(sharedCube / n));
        CHECK(bytesOf(ownCube / n) == bytesOf(again / n));
    }
    for (const auto& n : listing(ownOther)) CHECK(bytesOf(ownOther / n) == bytesOf(sharedOther / n));
}

TEST_CASE("two GL contexts drawing at once give every frame the pixels one context gives") {
    // Large and multisampled enough that the second context, which starts
    // while the first draws, gets frames of its own to draw.
    const scene::Scene s = test::parseScene(
        "[output]\nsize = [640, 360]\nfps = 30\nframes = 40\nsamples = 4\n"
        "[[object]]\nname = \"c\"\nmesh = \"icosphere\"\ncolor = [0.8, 0.4, 0.2]\nspin = { axis = [1, 1, 0], speed = 90 }\n"
        "[[object]]\nname = \"d\"\nmesh = \"cube\"\nposition = [1.2, 0, 0]\ncolor = [0.2, 0.5, 0.9]\nspin = { axis = [0, 1, 0], speed = 45 }\n");
    const fs::path one = scratchDirectory("contexts-one"), two = scratchDirectory("contexts-two");
    render::RenderRequest r1 = requestFor(s, one, 2);
    r1.contexts = 1;
    const render::RenderReport single = render::renderSequence(s, r1, {}, kNeverStop);
    CHECK(single.framesPerContext == std::vector<std::int64_t>{40});
    render::RenderRequest r2 = requestFor(s, two, 2);
    r2.contexts = 2;
    const render::RenderReport both = render::renderSequence(s, r2, {}, kNeverStop);
    REQUIRE(both.framesPerContext.size() == 2);
    CHECK(both.framesPerContext[0] + both.framesPerContext[1] == 40);
    CHECK(both.framesPerContext[1] > 0);  // the second context really drew
    CHECK(both.files.size() == 40);
    CHECK(listing(two) == listing(one));
    for (int f = 0; f < 40; ++f) {
        const std::string name = r1.pattern.fileName(f);
        std::string error;
        const auto a = image::readImageFile((one / name).string(), image::FinalSymlink::Refuse, image::ImageContent::Pixels);
        const auto b = image::readImageFile((two / name).string(), image::FinalSymlink::Refuse, image::ImageContent::Pixels);
        REQUIRE(a);
        REQUIRE(b);
        INFO("frame " << f);
        CHECK(a->width == 640);
        CHECK(a->pixels == b->pixels);
    }
    // Not a blank sequence: the objects turn, so frames differ from one another.
    std::string error;
    const auto first = image::readImageFile((one / r1.pattern.fileName(0)).string(), image::FinalSymlink::Refuse, image::ImageContent::Pixels);
    const auto later = image::readImageFile((one / r1.pattern.fileName(20)).string(), image::FinalSymlink::Refuse, image::ImageContent::Pixels);
    REQUIRE(first);
    REQUIRE(later);
    CHECK(first->pixels != later->pixels);
}
