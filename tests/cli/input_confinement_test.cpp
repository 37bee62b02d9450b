// A scene is untrusted: it reads only under its own folder (or --allow-read),
// only regular files of bounded size, and writes only where it was pointed.
#include <doctest/doctest.h>

#include <sys/stat.h>
#include <unistd.h>

#include "run_command.hpp"
#include "text_checks.hpp"

namespace fs = std::filesystem;
using versor::test::runVersor;
using versor::test::scratchDirectory;
using versor::test::writeFile;

namespace {
const std::string kTetrahedron = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
std::string sceneWithMesh(const std::string& mesh) {
    return "[[object]]\nname = \"m\"\nmesh = \"" + mesh + "\"\n";
}
}  // namespace

TEST_CASE("a mesh outside the scene's folder is refused unless --allow-read names its folder") {
    const auto dir = scratchDirectory("confine-mesh");
    fs::create_directories(dir / "scenes");
    fs::create_directories(dir / "assets");
    writeFile(dir / "assets" / "t.obj", kTetrahedron);
    writeFile(dir / "scenes" / "up.toml", sceneWithMesh("../assets/t.obj"));
    writeFile(dir / "scenes" / "absolute.toml", sceneWithMesh((dir / "assets" / "t.obj").string()));
    for (const char* scene : {"up.toml", "absolute.toml"}) {
        CAPTURE(scene);
        const auto refused = runVersor("validate " + (dir / "scenes" / scene).string());
        CHECK(refused.status == 2);
        CHECK_CONTAINS(refused.err, ":3:8: error: object[0].mesh: ");
        CHECK_CONTAINS(refused.err, "outside the folders this scene may read");
        CHECK_CONTAINS(refused.err, "--allow-read");
        const auto allowed = runVersor("validate " + (dir / "scenes" / scene).string() + " --allow-read " + (dir / "assets").string());
        CHECK(allowed.status == 0);
    }
    // Inside the scene's own folder, relative paths work as before.
    writeFile(dir / "scenes" / "t.obj", kTetrahedron);
    writeFile(dir / "scenes" / "here.toml", sceneWithMesh("t.obj"));
    CHECK(runVersor("validate " + (dir / "scenes" / "here.toml").string()).status == 0);
    // --allow-read of a folder that does not exist is bad input.
    const auto missing = runVersor("validate " + (dir / "scenes" / "here.toml").string() + " --allow-read " + (dir / "nope").string());
    CHECK(missing.status == 2);
    CHECK_CONTAINS(missing.err, "cannot allow reading from");
}

TEST_CASE("a symlink inside the scene's folder that leads outside it is refused, and its bytes are never quoted") {
    const auto dir = scratchDirectory("confine-symlink");
    fs::create_directories(dir / "scene");
    writeFile(dir / "secret.txt", "TOKEN=hunter2\n");
    fs::create_symlink(dir / "secret.txt", dir / "scene" / "mesh.obj");
    writeFile(dir / "scene" / "s.toml", sceneWithMesh("mesh.obj"));
    const auto r = runVersor("validate " + (dir / "scene" / "s.toml").string());
    CHECK(r.status == 2);
    CHECK_CONTAINS(r.err, "outside the folders this scene may read");
    CHECK_NOT_CONTAINS(r.err, "TOKEN");
    CHECK_NOT_CONTAINS(r.err, "hunter2");
}

TEST_CASE("a folder, a device or a pipe given as the scene is bad input, read without waiting") {
    const auto dir = scratchDirectory("scene-not-a-file");
    const auto folder = runVersor("validate " + dir.string());
    CHECK(folder.status == 2);
    CHECK_CONTAINS(folder.err, "is a folder, not a file");
    CHECK(runVersor("render " + dir.string() + " -o " + (dir / "out").string()).status == 2);
    CHECK_FALSE(fs::exists(dir / "out"));
    const auto device = runVersor("validate /dev/zero");
    CHECK(device.status == 2);
    CHECK_CONTAINS(device.err, "/dev/zero is not a regular file");
    REQUIRE(::mkfifo((dir / "pipe.toml").c_str(), 0600) == 0);
    const auto pipe = runVersor("validate " + (dir / "pipe.toml").string());
    CHECK(pipe.status == 2);
    CHECK_CONTAINS(pipe.err, "is not a regular file");
}

TEST_CASE("the default output folder is one plain folder under out/, whatever the scene is called") {
    const auto dir = scratchDirectory("scene-names");
    const std::string scene = "[output]\nsize = [16, 16]\n[[object]]\nname = \"c\"\nmesh = \"cube\"\n";
    for (const auto& [file, folder] : {std::pair{"...toml", "scene"}, {"..toml", "scene"}, {".hidden.toml", "hidden"}}) {
        CAPTURE(file);
        writeFile(dir / file, scene);
        const auto r = runVersor("render " + std::string(file) + " -q", "cd " + dir.string() + " &&");
        CHECK(r.status == 0);
        CHECK(fs::exists(dir / "out" / folder / "frame_0000.png"));
    }
    CHECK_FALSE(fs::exists(dir / "frame_0000.png"));
    CHECK_FALSE(fs::exists(dir / "out" / "frame_0000.png"));
}

TEST_CASE("sizes and frame numbers that overflow are refused, with short messages") {
    const auto dir = scratchDirectory("overflowing-options");
    const auto size = runVersor("render --demo --size 4294967328x32 -o " + dir.string());
    CHECK(size.status == 2);
    CHECK_CONTAINS(size.err, "--size: expected WIDTHxHEIGHT");
    CHECK(runVersor("render --demo --size 32x32x -o " + dir.string()).status == 2);
    const auto negative = runVersor("render --demo --frame -1 -o " + dir.string());
    CHECK(negative.status == 2);
    CHECK_CONTAINS(negative.err, "--frame: expected one frame number from 0, found \"-1\"");
    CHECK(negative.err.size() < 200);
    CHECK(fs::is_empty(dir));
    const auto sample = runVersor("sample " + std::string(VERSOR_SCENES_DIR) + "/demo.toml --frames 0-99999999999");
    CHECK(sample.status == 2);
    CHECK_CONTAINS(sample.err,
                   "--frames: frame numbers go up to 999999 (a scene has at most 1000000 frames); found \"0-99999999999\"");
    CHECK(sample.out.empty());
}
