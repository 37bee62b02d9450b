// versor render --preview: the preview decoded back (GIF and WebP by
// OpenImageIO, the videos by ffmpeg) has every frame, at the scene's rate,
// at the frames' size (padded to even for yuv420p), and frame k looks like
// the PNG frame k, closer to it than to its neighbours; bad names and
// missing encoders are refused before any frame is drawn; a preview is
// whole or absent.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdio>

#include <OpenImageIO/imageio.h>
#include <webp/demux.h>

#include <cmath>
#include <cstdlib>

#include "run_command.hpp"
#include "test_files.hpp"
#include "text_checks.hpp"

using namespace versor::test;
namespace fs = std::filesystem;

namespace {
// A cube turning fast about a tilted axis in front of a grey background:
// every frame differs from the next.
std::string sceneText(int width, int height, int frames, double fps) {
    return "[output]\nsize = [" + std::to_string(width) + ", " + std::to_string(height) + "]\nfps = " + std::to_string(fps) +
           "\nframes = " + std::to_string(frames) +
           "\nsamples = 2\nbackground = [0.3, 0.3, 0.35]\n"
           "[[object]]\nname = \"c\"\nmesh = \"cube\"\ncolor = [0.9, 0.5, 0.1]\nspin = { axis = [1, 1, 0], speed = 200 }\n";
}

struct Rgb {
    int width = 0, height = 0;
    std::vector<unsigned char> pixels;
};

Rgb readPng(const fs::path& path) {
    Rgb image;
    auto in = OIIO::ImageInput::open(path.string());
    REQUIRE(in);
    image.width = in->spec().width;
    image.height = in->spec().height;
    image.pixels.resize(std::size_t(image.width) * std::size_t(image.height) * 3);
    REQUIRE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, image.pixels.data()));
    return image;
}

struct Animation {
    std::vector<Rgb> frames;
    double fps = 0;
};

// Every subimage of a GIF or WebP, through OpenImageIO.
Animation readAnimation(const fs::path& path) {
    Animation a;
    auto in = OIIO::ImageInput::open(path.string());
    REQUIRE(in);
    for (int s = 0; in->seek_subimage(s, 0); ++s) {
        const OIIO::ImageSpec& spec = in->spec();
        if (s == 0) {
            const OIIO::ParamValue* rate = spec.find_attribute("FramesPerSecond", OIIO::TypeRational);
            REQUIRE(rate);
            const int* r = static_cast<const int*>(rate->data());
            a.fps = double(r[0]) / double(r[1]);
        }
        Rgb frame;
        frame.width = spec.width;
        frame.height = spec.height;
        frame.pixels.resize(std::size_t(spec.width) * std::size_t(spec.height) * 3);
        REQUIRE(in->read_image(s, 0, 0, 3, OIIO::TypeDesc::UINT8, frame.pixels.data()));
        a.frames.push_back(std::move(frame));
    }
    return a;
}

// Every frame of an animated WebP, through libwebp's own decoder (OpenImageIO
// 2.4 reads an animation's frames but not its timing); fps from the first
// frame's duration.
Animation readWebp(const fs::path& path) {
    const std::string bytes = bytesOf(path);
    WebPData data{reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()};
    WebPAnimDecoderOptions options;
    REQUIRE(WebPAnimDecoderOptionsInit(&options));
    options.color_mode = MODE_RGBA;
    WebPAnimDecoder* decoder = WebPAnimDecoderNew(&data, &options);
    REQUIRE(decoder);
    WebPAnimInfo info;
    REQUIRE(WebPAnimDecoderGetInfo(decoder, &info));
    Animation a;
    int previous = 0;
    while (WebPAnimDecoderHasMoreFrames(decoder)) {
        std::uint8_t* rgba = nullptr;
        int timestamp = 0;  // when the frame ends, in ms
        REQUIRE(WebPAnimDecoderGetNext(decoder, &rgba, &timestamp));
        if (a.frames.empty()) a.fps = 1000.0 / double(timestamp - previous);
        previous = timestamp;
        Rgb frame{int(info.canvas_width), int(info.canvas_height), {}};
        for (std::size_t i = 0; i < std::size_t(frame.width) * std::size_t(frame.height); ++i)
            for (int c = 0; c < 3; ++c) frame.pixels.push_back(rgba[i * 4 + std::size_t(c)]);
        a.frames.push_back(std::move(frame));
    }
    WebPAnimDecoderDelete(decoder);
    return a;
}

std::string shellOutput(const std::string& command) {
    std::string out;
    FILE* pipe = popen(command.c_str(), "r");
    REQUIRE(pipe);
    char buffer[4096];
    for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
    pclose(pipe);
    return out;
}

// A video through ffprobe (size, rate, frame count) and ffmpeg (its frames as raw RGB).
Animation readVideo(const fs::path& path, int& width, int& height) {
    const std::string probe = shellOutput("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                                          "stream=width,height,r_frame_rate,nb_read_frames -of csv=p=0 '" + path.string() + "'");
    int num = 0, den = 1, count = 0;
    REQUIRE(std::sscanf(probe.c_str(), "%d,%d,%d/%d,%d", &width, &height, &num, &den, &count) == 5);
    Animation a;
    a.fps = double(num) / double(den);
    const std::string raw = shellOutput("ffmpeg -v error -i '" + path.string() + "' -f rawvideo -pix_fmt rgb24 -");
    const std::size_t frameBytes = std::size_t(width) * std::size_t(height) * 3;
    REQUIRE(raw.size() == frameBytes * std::size_t(count));
    for (int k = 0; k < count; ++k) {
        Rgb frame{width, height, {}};
        frame.pixels.assign(raw.begin() + std::ptrdiff_t(frameBytes * std::size_t(k)), raw.begin() + std::ptrdiff_t(frameBytes * std::size_t(k + 1)));
        a.frames.push_back(std::move(frame));
    }
    return a;
}

// Mean absolute difference over the PNG's pixels (a padded frame's extra
// column and row are left out), 0-255.
double meanDifference(const Rgb& preview, const Rgb& png) {
    double sum = 0;
    for (int y = 0; y < png.height; ++y)
        for (int x = 0; x < png.width * 3; ++x)
            sum += std::abs(int(preview.pixels[std::size_t(y) * std::size_t(preview.width) * 3 + std::size_t(x)]) -
                            int(png.pixels[std::size_t(y) * std::size_t(png.width) * 3 + std::size_t(x)]));
    return sum / (double(png.width) * png.height * 3);
}

// Frame k of the preview is the PNG frame k, within `tolerance`, and closer
// to it than to the frames before and after it (the order is right).
void checkFramesMatch(const Animation& preview, const fs::path& frames, int count, double tolerance) {
    std::vector<Rgb> pngs;
    for (int k = 0; k < count; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", k);
        pngs.push_back(readPng(frames / name));
    }
    REQUIRE(int(preview.frames.size()) == count);
    for (int k = 0; k < count; ++k) {
        CAPTURE(k);
        const double own = meanDifference(preview.frames[std::size_t(k)], pngs[std::size_t(k)]);
        CHECK(own < tolerance);
        if (k > 0) CHECK(own < meanDifference(preview.frames[std::size_t(k)], pngs[std::size_t(k - 1)]));
        if (k + 1 < count) CHECK(own < meanDifference(preview.frames[std::size_t(k)], pngs[std::size_t(k + 1)]));
    }
}

fs::path renderWithPreview(const std::string& name, const std::string& scene, const std::string& preview) {
    const fs::path dir = scratchDirectory("preview-" + name);
    writeFile(dir / "s.toml", scene);
    const auto r = runVersor("render " + (dir / "s.toml").string() + " -o " + (dir / "frames").string() +
                             " --preview " + (dir / preview).string() + " -q");
    INFO(r.err);
    REQUIRE(r.status == 0);
    return dir;
}
}  // namespace

TEST_CASE("a GIF preview has every frame at the delay versor chose, each like its PNG frame") {
    const fs::path dir = renderWithPreview("gif", sceneText(48, 36, 8, 30), "p.gif");
    const Animation gif = readAnimation(dir / "p.gif");
    // 30 fps is 3.33 hundredths a frame: written as 3/100 s, read back as 100/3 fps.
    CHECK(gif.fps == doctest::Approx(100.0 / 3));
    for (const Rgb& f : gif.frames) CHECK((f.width == 48 && f.height == 36));
    // A GIF has a 256-colour palette per frame, dithered: a few levels a pixel on average.
    checkFramesMatch(gif, dir / "frames", 8, 6.0);
    CHECK(listing(dir) == std::vector<std::string>{"frames", "p.gif", "s.toml"});  // no temporary file left
}

TEST_CASE("GIF delays are whole hundredths of a second, at least 2") {
    // Drawn from the same table the docs give: 30 fps -> 3, 24 -> 4, 25 -> 4, 60 -> 2, 10 -> 10.
    const fs::path dir = renderWithPreview("gif-24", sceneText(16, 16, 3, 24), "p.gif");
    CHECK(readAnimation(dir / "p.gif").fps == doctest::Approx(25.0));
    const fs::path fast = renderWithPreview("gif-60", sceneText(16, 16, 3, 60), "p.gif");
    CHECK(readAnimation(fast / "p.gif").fps == doctest::Approx(50.0));
}

TEST_CASE("a WebP preview is animated, at the scene's rate, each frame like its PNG frame") {
    const fs::path dir = renderWithPreview("webp", sceneText(48, 36, 8, 25), "p.webp");
    const Animation webp = readWebp(dir / "p.webp");
    // Each frame lasts 40 ms.
    CHECK(webp.fps == doctest::Approx(25.0));
    for (const Rgb& f : webp.frames) CHECK((f.width == 48 && f.height == 36));
    checkFramesMatch(webp, dir / "frames", 8, 6.0);
}

TEST_CASE("an MP4 preview of odd-sized frames is padded to even sizes, never cropped, at the scene's rate") {
    const fs::path dir = renderWithPreview("mp4", sceneText(47, 35, 10, 30), "p.mp4");
    int width = 0, height = 0;
    const Animation mp4 = readVideo(dir / "p.mp4", width, height);
    CHECK(width == 48);
    CHECK(height == 36);
    CHECK(mp4.fps == doctest::Approx(30.0));
    // H.264 at CRF 18 in yuv420p: colour is averaged over 2x2 pixels.
    checkFramesMatch(mp4, dir / "frames", 10, 8.0);
}

TEST_CASE("WebM and APNG previews have every frame at the scene's rate") {
    const fs::path dir = renderWithPreview("webm", sceneText(48, 36, 6, 30), "p.webm");
    int width = 0, height = 0;
    const Animation webm = readVideo(dir / "p.webm", width, height);
    CHECK((width == 48 && height == 36));
    CHECK(webm.fps == doctest::Approx(30.0));
    checkFramesMatch(webm, dir / "frames", 6, 10.0);

    const fs::path apngDir = renderWithPreview("apng", sceneText(47, 35, 6, 30), "p.apng");
    const Animation apng = readVideo(apngDir / "p.apng", width, height);
    CHECK((width == 47 && height == 35));  // no padding: APNG is RGB
    CHECK(apng.fps == doctest::Approx(30.0).epsilon(0.001));
    checkFramesMatch(apng, apngDir / "frames", 6, 0.5);  // lossless
}

TEST_CASE("a strided preview plays at the stride's rate and says so, and uneven frames play at the scene's rate") {
    const double fps = 24;
    const fs::path dir = scratchDirectory("preview-stride");
    writeFile(dir / "s.toml", sceneText(32, 24, 49, fps));
    const std::string base = "render " + (dir / "s.toml").string() + " -o " + (dir / "frames").string();
    // Frames 0, 2, ..., 48: 25 frames spanning 2 s of the scene, so a preview lasting 2 s plays each for 2/24 s.
    const auto strided = runVersor(base + " --frames 0-48:2 --preview " + (dir / "p.mp4").string());
    INFO(strided.err);
    REQUIRE(strided.status == 0);
    int width = 0, height = 0;
    const Animation mp4 = readVideo(dir / "p.mp4", width, height);
    CHECK(mp4.frames.size() == 25);
    CHECK(mp4.fps == doctest::Approx(fps / 2));
    CHECK(double(mp4.frames.size()) / mp4.fps == doctest::Approx(50.0 / fps));  // 25 frames of 2/24 s: the clip's 2 s and 1/24
    CHECK_CONTAINS(strided.out,
                   "preview " + (dir / "p.mp4").string() + ": 12 fps (the scene's 24 fps over frames 2 apart)");

    // A stride of 3 in WebP: frame k starts at round(1000 k / 8) ms, so each lasts 125 ms.
    const auto third = runVersor(base + " --frames 0-12:3 --preview " + (dir / "p.webp").string() + " -q");
    REQUIRE(third.status == 0);
    CHECK(readWebp(dir / "p.webp").fps == doctest::Approx(fps / 3));

    // Not evenly spaced: the scene's rate, one preview frame each, and the line says why.
    const auto uneven = runVersor(base + " --frames 0,1,5 --preview " + (dir / "u.webp").string());
    REQUIRE(uneven.status == 0);
    const Animation u = readWebp(dir / "u.webp");
    CHECK(u.frames.size() == 3);
    CHECK(u.fps == doctest::Approx(fps).epsilon(0.03));  // 42 ms, whole milliseconds
    CHECK_CONTAINS(uneven.out, "not evenly spaced");
}

TEST_CASE("a resumed render's preview has every frame, the kept ones read back from their files") {
    const fs::path dir = scratchDirectory("preview-resume");
    writeFile(dir / "s.toml", sceneText(32, 24, 8, 10));
    const std::string base = "render " + (dir / "s.toml").string() + " -o " + (dir / "frames").string() + " -q";
    REQUIRE(runVersor(base + " --frames 0-3").status == 0);
    const auto r = runVersor(base + " --resume --preview " + (dir / "p.webp").string());
    INFO(r.err);
    REQUIRE(r.status == 0);
    checkFramesMatch(readWebp(dir / "p.webp"), dir / "frames", 8, 6.0);
}

TEST_CASE("a preview name nothing can write is refused before any frame, naming the option and the formats") {
    const fs::path dir = scratchDirectory("preview-bad");
    writeFile(dir / "s.toml", sceneText(16, 16, 2, 10));
    for (const char* name : {"p.avi", "p", "p.png"}) {
        const auto r = runVersor("render " + (dir / "s.toml").string() + " -o " + (dir / "frames").string() +
                                 " --preview " + (dir / name).string());
        CAPTURE(name);
        CHECK(r.status == 2);
        CHECK_CONTAINS(r.err, "--preview: expected a file name ending in .gif, .webp, .apng, .mp4 or .webm");
    }
    const auto r = runVersor("render " + (dir / "s.toml").string() + " -o " + (dir / "frames").string() +
                             " --preview " + (dir / "no-such-folder" / "p.gif").string());
    CHECK(r.status == 2);
    CHECK_CONTAINS(r.err, "does not exist");
    CHECK_FALSE(fs::exists(dir / "frames" / "frame_0000.png"));
}

TEST_CASE("a missing ffmpeg is a clear error naming the Debian package, before any frame is drawn") {
    const fs::path dir = scratchDirectory("preview-no-ffmpeg");
    writeFile(dir / "s.toml", sceneText(16, 16, 2, 10));
    fs::create_directories(dir / "empty-path");
    const std::string command = "render " + (dir / "s.toml").string() + " -o " + (dir / "frames").string() +
                                " --preview " + (dir / "p.mp4").string();
    const auto r = runVersor(command, "PATH=" + (dir / "empty-path").string());
    CHECK(r.status == 3);
    CHECK_CONTAINS(r.err, "install the Debian package ffmpeg");
    CHECK_FALSE(fs::exists(dir / "frames" / "frame_0000.png"));
    CHECK_FALSE(fs::exists(dir / "p.mp4"));
    // An ffmpeg without the encoder: a program that lists none.
    writeFile(dir / "fake-ffmpeg", "#!/bin/sh\necho ' V....D mpeg4   MPEG-4 part 2'\n");
    fs::permissions(dir / "fake-ffmpeg", fs::perms::owner_all);
    const auto without = runVersor(command, "VERSOR_FFMPEG=" + (dir / "fake-ffmpeg").string());
    CHECK(without.status == 3);
    CHECK_CONTAINS(without.err, "has no libx264 encoder");
}

TEST_CASE("a failing encoder leaves no preview and the frames already written whole") {
    const fs::path dir = scratchDirectory("preview-failing");
    writeFile(dir / "s.toml", sceneText(16, 16, 6, 10));
    // Lists the encoder, then takes no frame: it exits at once.
    writeFile(dir / "dying-ffmpeg", "#!/bin/sh\ncase \"$*\" in *-encoders*) echo ' V....D libx264  H.264';; *) exit 7;; esac\n");
    fs::permissions(dir / "dying-ffmpeg", fs::perms::owner_all);
    const auto r = runVersor("render " + (dir / "s.toml").string() + " -o " + (dir / "frames").string() + " --preview " +
                             (dir / "p.mp4").string(), "VERSOR_FFMPEG=" + (dir / "dying-ffmpeg").string());
    CHECK(r.status == 3);
    CHECK_CONTAINS(r.err, "ffmpeg");
    CHECK_FALSE(fs::exists(dir / "p.mp4"));
    CHECK(listing(dir) == std::vector<std::string>{"dying-ffmpeg", "frames", "s.toml"});  // no temporary file
    for (const auto& name : listing(dir / "frames")) {
        if (name.rfind("frame_", 0) != 0) continue;
        CHECK(readPng(dir / "frames" / name).width == 16);  // every frame written is whole
    }
}

TEST_CASE("a preview named as one of the render's frames is refused before any frame is drawn") {
    const fs::path dir = scratchDirectory("preview-clash");
    writeFile(dir / "s.toml", sceneText(16, 16, 3, 10));
    // The pattern's name for frame 2, reached through a "./" the folder check must see through.
    const auto r = runVersor("render " + (dir / "s.toml").string() + " -o " + (dir / "out").string() + " --pattern f_####.gif --preview " +
                             (dir / "out" / "." / "f_0002.gif").string());
    CHECK(r.status == 2);
    CHECK_CONTAINS(r.err, "is the name of frame 2 in the output folder (--pattern f_####.gif)");
    CHECK(listing(dir / "out").empty());
    // Another frame's name in another folder is no clash.
    const auto elsewhere = runVersor("render " + (dir / "s.toml").string() + " -q -o " + (dir / "out").string() +
                                     " --pattern f_####.gif --preview " + (dir / "f_0002.gif").string());
    CHECK(elsewhere.status == 0);
    CHECK(fs::file_size(dir / "f_0002.gif") > 0);
}

TEST_CASE("a shard without frames writes no preview, and says so") {
    const fs::path dir = scratchDirectory("preview-empty-shard");
    writeFile(dir / "s.toml", sceneText(16, 16, 2, 10));
    const auto r = runVersor("render " + (dir / "s.toml").string() + " -q -o " + (dir / "out").string() + " --shard 5/8 --preview " +
                             (dir / "p.gif").string());
    CHECK(r.status == 0);
    CHECK_CONTAINS(r.err, "this render has no frames (an empty shard), so no preview is written");
    CHECK_FALSE(fs::exists(dir / "p.gif"));
}

TEST_CASE("an encoder that exits 0 having written nothing leaves no preview") {
    const fs::path dir = scratchDirectory("preview-silent-encoder");
    writeFile(dir / "s.toml", sceneText(16, 16, 3, 10));
    // Lists the encoder, then reads every frame and writes nothing: success by its exit status alone.
    writeFile(dir / "lazy-ffmpeg", "#!/bin/sh\ncase \"$*\" in *-encoders*) echo ' V....D libx264  H.264';; *) cat > /dev/null;; esac\n");
    fs::permissions(dir / "lazy-ffmpeg", fs::perms::owner_all);
    // And one that writes text where an MP4 belongs.
    writeFile(dir / "text-ffmpeg",
              "#!/bin/sh\ncase \"$*\" in *-encoders*) echo ' V....D libx264  H.264';; *) cat > /dev/null; echo hello >&3;; esac\n");
    fs::permissions(dir / "text-ffmpeg", fs::perms::owner_all);
    for (const char* program : {"lazy-ffmpeg", "text-ffmpeg"}) {
        CAPTURE(program);
        const auto r = runVersor("render " + (dir / "s.toml").string() + " -q -o " + (dir / "frames").string() + " --preview " +
                                     (dir / "p.mp4").string(),
                                 "VERSOR_FFMPEG=" + (dir / program).string());
        CHECK(r.status == 3);
        CHECK_CONTAINS(r.err, "ffmpeg exited 0 but");
        CHECK_FALSE(fs::exists(dir / "p.mp4"));
    }
    CHECK(listing(dir) == std::vector<std::string>{"frames", "lazy-ffmpeg", "s.toml", "text-ffmpeg"});  // no temporary file
}

TEST_CASE("a stalled encoder is stopped: after the bound it is exit 3, on SIGTERM exit 130, and no preview is left") {
    const fs::path dir = scratchDirectory("preview-stalled-encoder");
    writeFile(dir / "s.toml", sceneText(64, 64, 40, 10));
    // Lists the encoder, then never reads its input and never exits.
    writeFile(dir / "stuck-ffmpeg", "#!/bin/sh\ncase \"$*\" in *-encoders*) echo ' V....D libx264  H.264';; *) exec sleep 600;; esac\n");
    fs::permissions(dir / "stuck-ffmpeg", fs::perms::owner_all);
    const std::string render = "render " + (dir / "s.toml").string() + " -q -o " + (dir / "frames").string() + " --preview " +
                               (dir / "p.mp4").string();
    const auto timed = runVersor(render, "VERSOR_FFMPEG=" + (dir / "stuck-ffmpeg").string() + " VERSOR_ENCODER_TIMEOUT=1");
    CHECK(timed.status == 3);
    CHECK_CONTAINS(timed.err, "ffmpeg took no frame data for 1 s and was stopped");
    CHECK_FALSE(fs::exists(dir / "p.mp4"));
    // SIGTERM while versor waits on the encoder (the default bound is a minute): versor ends within seconds, exit 130.
    const std::string script = "VERSOR_FFMPEG=" + (dir / "stuck-ffmpeg").string() + " " + VERSOR_BINARY + " " + render +
                               " & pid=$!; sleep 3; kill -TERM $pid; wait $pid; echo status=$?";
    const auto started = std::chrono::steady_clock::now();
    std::string out;
    if (FILE* pipe = popen(script.c_str(), "r")) {
        char buffer[256];
        for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
        pclose(pipe);
    }
    CHECK(std::chrono::steady_clock::now() - started < std::chrono::seconds(30));
    CHECK_CONTAINS(out, "status=130");
    CHECK_FALSE(fs::exists(dir / "p.mp4"));
    for (const auto& name : listing(dir)) CHECK_NOT_CONTAINS(name, ".tmp");
}

TEST_CASE("MP4 and WebM previews are converted with BT.709's matrix to limited range and tagged so") {
    // A saturated background, where BT.709's and BT.601's matrices give
    // luma values far apart (a grey would be the same under both).
    const std::string scene =
        "[output]\nsize = [32, 24]\nfps = 30\nframes = 2\nsamples = 2\nbackground = [0.9, 0.15, 0.1]\n"
        "[[object]]\nname = \"c\"\nmesh = \"cube\"\ncolor = [0.2, 0.8, 0.3]\nspin = { axis = [0, 1, 0], speed = 90 }\n";
    for (const std::string name : {"p.mp4", "p.webm"}) {
        CAPTURE(name);
        const fs::path dir = renderWithPreview("bt709-" + name.substr(2), scene, name);
        const std::string tags = shellOutput("ffprobe -v error -select_streams v:0 -show_entries "
                                             "stream=color_space,color_transfer,color_primaries,color_range "
                                             "-of default=noprint_wrappers=1 '" + (dir / name).string() + "'");
        CHECK_CONTAINS(tags, "color_range=tv");
        CHECK_CONTAINS(tags, "color_space=bt709");
        CHECK_CONTAINS(tags, "color_transfer=bt709");
        CHECK_CONTAINS(tags, "color_primaries=bt709");

        // The stored luma of the top-left pixel (background) against the
        // PNG's colour there through each matrix, limited range:
        // Y = 16 + 219 (Kr R + (1 - Kr - Kb) G + Kb B) / 255.
        const Rgb png = readPng(dir / "frames" / "frame_0000.png");
        const double r = png.pixels[0], g = png.pixels[1], b = png.pixels[2];
        const auto luma = [&](double kr, double kb) { return 16 + 219 * (kr * r + (1 - kr - kb) * g + kb * b) / 255; };
        const double bt709 = luma(0.2126, 0.0722), bt601 = luma(0.299, 0.114);
        REQUIRE(std::abs(bt709 - bt601) > 10);
        const std::string planes = shellOutput("ffmpeg -v error -i '" + (dir / name).string() +
                                               "' -frames:v 1 -f rawvideo -pix_fmt yuv420p -");
        REQUIRE(planes.size() == 32 * 24 * 3 / 2);
        const double stored = static_cast<unsigned char>(planes[0]);
        INFO("stored " << stored << ", BT.709 " << bt709 << ", BT.601 " << bt601);
        CHECK(std::abs(stored - bt709) <= 2);
    }
}
