// What versor leaves on disk when the disk, the folder or the format is not
// what it hoped for: whole files or none, and only where it was pointed.
#include <doctest/doctest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <ctime>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "tiny_disk.hpp"
#include "text_checks.hpp"

using versor::test::bytesOf;
using versor::test::runVersor;
using versor::test::scratchDirectory;
namespace fs = std::filesystem;

namespace {

/// True when `path` decodes whole as a `width`x`height` image.
bool isWholeImage(const fs::path& path, int width, int height) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) {
        OIIO::geterror();
        return false;
    }
    const OIIO::ImageSpec spec = in->spec();
    std::vector<unsigned char> pixels(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(spec.nchannels));
    const bool read = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data());
    if (!read) in->geterror();
    return read && spec.width == width && spec.height == height;
}

/// Every name in `dir` with its bytes.
std::map<std::string, std::string> contents(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::directory_iterator(dir)) files[e.path().filename().string()] = bytesOf(e.path());
    return files;
}

bool hasTemporaryFiles(const fs::path& dir) {
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().rfind(".versor-", 0) == 0) return true;
    return false;
}

// 160x120 demo frames, unfiltered and uncompressed: about 58 KB each, so a
// 200 KiB disk takes three of them.
const std::string kScenesDir = VERSOR_SCENES_DIR;

const std::string kLargeFrames = "render --demo --png-compression 0 -q ";
}  // namespace

TEST_CASE("a render onto a full disk fails naming the frame, and every file under a frame's name is whole") {
    const fs::path dir = scratchDirectory("full-disk-render");
    const versor::test::TinyDisk disk(dir / "disk", 200);
    REQUIRE_MESSAGE(disk.mounted(), disk.error());
    const fs::path out = dir / "disk" / "frames";
    const auto r = runVersor(kLargeFrames + "--size 160x120 --frames 0-19 -o " + out.string());
    CHECK(r.status == 3);
    CHECK(r.err.find("versor render: error: frame ") == 0);
    CHECK_CONTAINS(r.err, "No space left on device");
    const auto written = contents(out);
    CHECK(written.size() >= 1);
    CHECK(written.size() < 20);
    for (const auto& [name, bytes] : written) {
        CAPTURE(name);
        CHECK(isWholeImage(out / name, 160, 120));
    }
    CHECK_FALSE(hasTemporaryFiles(out));

    // Again, onto the disk made full: the frames already there stay whole and unchanged. (The
    // first render may stop with room for another frame, as its encoder threads race for the
    // space, so what is left is filled first.)
    {
        std::ofstream filler(dir / "disk" / "filler", std::ios::binary);
        const std::string block(4096, 'x');
        while (filler.write(block.data(), std::streamsize(block.size())) && filler.flush()) {
        }
    }
    const auto again = runVersor(kLargeFrames + "--frames 0-19 --size 170x120 -o " + out.string());
    CHECK(again.status == 3);
    CHECK_CONTAINS(again.err, "No space left on device");
    CHECK(contents(out) == written);
}

TEST_CASE("a file size limit fails the write with the reason instead of killing versor") {
    const fs::path dir = scratchDirectory("file-size-limit");
    // ulimit -f counts 512-byte blocks in /bin/sh: at most 20 KB a file.
    const auto r = runVersor(kLargeFrames + "--size 160x120 --frames 0-3 -o " + (dir / "frames").string(), "ulimit -f 40;");
    CHECK(r.status == 3);
    // Every frame is too large; which encoder thread fails first varies.
    CHECK(r.err.find("versor render: error: frame ") == 0);
    CHECK_CONTAINS(r.err, ": cannot write " + (dir / "frames").string() + "/frame_000");
    CHECK_CONTAINS(r.err, "File too large");
    CHECK(fs::is_empty(dir / "frames"));
}

TEST_CASE("a symlink at a frame's name is replaced by the frame, and what it points to is left alone") {
    const fs::path dir = scratchDirectory("render-symlink-frame");
    fs::create_directories(dir / "frames");
    std::ofstream(dir / "victim") << "not versor's to write";
    fs::create_symlink(dir / "victim", dir / "frames" / "frame_0000.png");
    const auto r = runVersor("render --demo --frame 0 --size 64x48 -q -o " + (dir / "frames").string());
    CHECK(r.status == 0);
    CHECK(bytesOf(dir / "victim") == "not versor's to write");
    CHECK(fs::is_regular_file(fs::symlink_status(dir / "frames" / "frame_0000.png")));
    CHECK(isWholeImage(dir / "frames" / "frame_0000.png", 64, 48));
}

TEST_CASE("an output folder that is a file, and a format that cannot hold alpha, are bad input, exit 2") {
    const fs::path dir = scratchDirectory("render-bad-output");
    versor::test::writeFile(dir / "a-file", "x");
    const auto file = runVersor("render --demo --frame 0 -o " + (dir / "a-file").string());
    CHECK(file.status == 2);
    CHECK(file.err == "versor render: the output folder " + (dir / "a-file").string() + " is a file, not a folder\n");
    versor::test::writeFile(dir / "clear.toml",
                            "[output]\nsize = [32, 32]\nbackground = [0, 0, 0, 0]\n[[object]]\nname = \"c\"\nmesh = \"cube\"\n");
    const auto jpeg = runVersor("render " + (dir / "clear.toml").string() + " --pattern f_#.jpg -o " + (dir / "out").string());
    CHECK(jpeg.status == 2);
    CHECK(jpeg.err.find("versor render: --pattern: \".jpg\" files cannot hold alpha") == 0);
    const auto gif = runVersor("render " + (dir / "clear.toml").string() + " --pattern f_#.gif -o " + (dir / "out").string());
    CHECK(gif.status == 2);
    CHECK(gif.err.find("versor render: --pattern: \".gif\" files cannot hold alpha") == 0);
    CHECK_FALSE(fs::exists(dir / "out"));
}

TEST_CASE("the same scene gives the same bytes in every format, however its path is spelled, and no clock in them") {
    const fs::path dir = scratchDirectory("same-bytes");
    versor::test::writeFile(dir / "tr.toml", "[output]\nsize = [32, 24]\nframes = 1\n[[object]]\nname = \"c\"\nmesh = \"cube\"\n");
    // Today's date as TIFF and OpenEXR writers stamp it ("2026:12:21"): no frame may hold it.
    char today[16];
    const std::time_t now = std::time(nullptr);
    std::strftime(today, sizeof today, "%Y:%m:%d", std::localtime(&now));
    const std::string inDir = "cd " + dir.string() + " && ";
    for (const char* extension : {"png", "tif", "exr", "tga"}) {
        CAPTURE(extension);
        std::vector<std::string> bytes;
        int run = 0;
        for (const std::string& spelling : {std::string("tr.toml"), std::string("./tr.toml"), (dir / "tr.toml").string()}) {
            const std::string out = "out-" + std::string(extension) + std::to_string(run++);
            const auto r = runVersor("render " + spelling + " -q --pattern f_#." + extension + " -o " + out, inDir);
            REQUIRE(r.status == 0);
            bytes.push_back(bytesOf(dir / out / (std::string("f_0.") + extension)));
        }
        REQUIRE_FALSE(bytes[0].empty());
        CHECK(bytes[0] == bytes[1]);
        CHECK(bytes[0] == bytes[2]);
        CHECK_NOT_CONTAINS(bytes[0], today);
        CHECK_NOT_CONTAINS(bytes[0], dir.string());  // no path, only the file's name
    }
}

TEST_CASE("--resume over damaged frames redraws them and prints nothing of libpng's") {
    const fs::path dir = scratchDirectory("resume-damaged");
    const std::string render = "render --demo --frames 0-3 --size 64x48 -o " + (dir / "frames").string();
    REQUIRE(runVersor(render + " -q").status == 0);
    const std::string whole = bytesOf(dir / "frames" / "frame_0001.png");
    // Cut short inside a text chunk, and inside the pixels: libpng itself
    // printed "libpng error: ..." for each when versor asked whether they were whole.
    std::ofstream(dir / "frames" / "frame_0001.png", std::ios::binary | std::ios::trunc) << whole.substr(0, 300);
    std::ofstream(dir / "frames" / "frame_0002.png", std::ios::binary | std::ios::trunc) << whole.substr(0, whole.size() - 40);
    std::ofstream(dir / "victim") << "not versor's to write";
    fs::remove(dir / "frames" / "frame_0003.png");
    fs::create_symlink(dir / "victim", dir / "frames" / "frame_0003.png");
    const auto r = runVersor(render + " --resume");
    CHECK(r.status == 0);
    CHECK(versor::test::withoutProgress(r.err) == "");
    CHECK(r.out.find("versor render: 3 frames in ") == 0);
    CHECK_CONTAINS(r.out, ", 1 already there");
    for (const char* name : {"frame_0000.png", "frame_0001.png", "frame_0002.png", "frame_0003.png"}) {
        CAPTURE(name);
        CHECK(fs::is_regular_file(fs::symlink_status(dir / "frames" / name)));
        CHECK(isWholeImage(dir / "frames" / name, 64, 48));
    }
    CHECK(bytesOf(dir / "victim") == "not versor's to write");
}

TEST_CASE("check --update onto a full disk fails naming the golden, and leaves no partial golden") {
    const fs::path dir = scratchDirectory("full-disk-goldens");
    const versor::test::TinyDisk disk(dir / "disk", 120);
    REQUIRE_MESSAGE(disk.mounted(), disk.error());
    // Four uncompressed 160x120 goldens (BMP, 58 KB each) do not fit in 120 KiB.
    versor::test::writeFile(dir / "big.toml",
                            "[output]\nsize = [160, 120]\nframes = 8\nsamples = 1\n[check]\n[[object]]\nname = \"c\"\n"
                            "mesh = \"cube\"\nspin = { axis = [0, 1, 0], speed = 90 }\n");
    const fs::path golden = dir / "disk" / "golden";
    const auto r = runVersor("check " + (dir / "big.toml").string() + " --golden " + golden.string() +
                             " --update missing --pattern frame_#.bmp");
    CHECK(r.status == 3);
    CHECK(r.err.find("versor check: error: cannot write the golden: cannot write " + golden.string() + "/frame_") == 0);
    CHECK_CONTAINS(r.err, "No space left on device");
    const auto written = contents(golden);
    CHECK(written.size() < 4);
    for (const auto& [name, bytes] : written) {
        CAPTURE(name);
        CHECK(isWholeImage(golden / name, 160, 120));
    }
    CHECK_FALSE(hasTemporaryFiles(golden));
}

TEST_CASE("check: a report or golden folder that is a file is bad input, an unusable TMPDIR a failure of the system") {
    const fs::path dir = scratchDirectory("check-bad-folders");
    versor::test::writeFile(dir / "a-file", "x");
    const std::string check = "check " + kScenesDir + "/essay-rotation.toml --frames 0-0 ";
    const auto report = runVersor(check + "--golden " + (dir / "golden").string() + " --update missing --report " + (dir / "a-file").string());
    CHECK(report.status == 2);
    CHECK(report.err == "versor check: the report folder " + (dir / "a-file").string() + " is a file, not a folder\n");
    const auto golden = runVersor(check + "--golden " + (dir / "a-file").string() + " --update missing");
    CHECK(golden.status == 2);
    CHECK(golden.err == "versor check: the golden folder " + (dir / "a-file").string() + " is a file, not a folder\n");
    const auto compare = runVersor("check " + kScenesDir + "/essay-rotation.toml --golden " + (dir / "a-file").string());
    CHECK(compare.status == 2);
    CHECK(compare.err == "versor check: --golden " + (dir / "a-file").string() + ": a file, not a folder\n");
    CHECK(bytesOf(dir / "a-file") == "x");
    REQUIRE(runVersor(check + "--golden " + (dir / "golden").string() + " --update missing").status == 0);
    const auto tmp = runVersor(check + "--golden " + (dir / "golden").string(), "TMPDIR=" + (dir / "no-such").string());
    CHECK(tmp.status == 3);
    CHECK(tmp.err == "versor check: error: cannot make a scratch folder for the frames: the temporary folder TMPDIR=" +
                         (dir / "no-such").string() + " is unusable: No such file or directory\n");
    const auto tmpFile = runVersor(check + "--golden " + (dir / "golden").string(), "TMPDIR=" + (dir / "a-file").string());
    CHECK(tmpFile.status == 3);
    CHECK_CONTAINS(tmpFile.err, "is unusable: Not a directory");
}

TEST_CASE("a pattern whose names are too long for a file name is bad input for render and check, exit 2") {
    const fs::path dir = scratchDirectory("long-pattern");
    const std::string pattern = std::string(300, 'f') + "_#.png";
    const auto render = runVersor("render --demo --frame 0 --size 32x24 --pattern " + pattern + " -o " + dir.string());
    CHECK(render.status == 2);
    CHECK(render.err.find("versor render: --pattern: the pattern \"fff") == 0);
    CHECK_CONTAINS(render.err, "a file name may have at most 255");
    const auto check = runVersor("check " + kScenesDir + "/essay-rotation.toml --golden " + (dir / "golden").string() +
                                 " --update missing --pattern " + pattern);
    CHECK(check.status == 2);
    CHECK_CONTAINS(check.err, "a file name may have at most 255");
    CHECK(fs::is_empty(dir));
}

TEST_CASE("check prints a golden's metadata without its control characters") {
    const fs::path dir = scratchDirectory("check-hostile-metadata");
    const std::string scene = kScenesDir + "/essay-rotation.toml";
    REQUIRE(runVersor("check " + scene + " --frames 60-60 --golden " + (dir / "other").string() + " --update missing").status == 0);
    // The golden of a scene turned by a degree, claiming an environment with a terminal escape in it.
    std::ifstream in(scene);
    std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    text.replace(text.find("euler = [45, 90, -45]"), 21, "euler = [46, 90, -45]");
    versor::test::writeFile(dir / "moved.toml", text);
    REQUIRE(runVersor("check " + (dir / "moved.toml").string() + " --frames 60-60 --golden " + (dir / "golden").string() +
                      " --update missing").status == 0);
    OIIO::ImageBuf image((dir / "golden" / "frame_0060.png").string());
    REQUIRE(image.read());
    image.specmod().attribute("versor:gl_renderer", "llvmpipe \x1b[2J\x1b]0;title\x07\xc2\x9b" "1m");
    REQUIRE(image.write((dir / "golden" / "frame_0061.png").string()));
    fs::rename(dir / "golden" / "frame_0061.png", dir / "golden" / "frame_0060.png");
    const auto r = runVersor("check " + scene + " --golden " + (dir / "golden").string());
    CHECK(r.status == 1);
    CHECK_CONTAINS(r.out, "note: the goldens were made in another environment (");
    CHECK_CONTAINS(r.out, "llvmpipe \\x1b[2J\\x1b]0;title\\x07\\xc2\\x9b1m");
    CHECK_NOT_CONTAINS(r.out, '\x1b');
    CHECK_NOT_CONTAINS(r.out, "\xc2\x9b");
}
