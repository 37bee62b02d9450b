// Which shared libraries each command loads, read from the dynamic loader's
// own record (LD_DEBUG=files): commands that write no image and draw nothing
// must never load OpenImageIO or a GL library (they are what made versor take
// a quarter of a second to print its version), and those that do must find
// them or fail with exit 3, naming the file.
#include <doctest/doctest.h>

#include <set>

#include "run_command.hpp"
#include "text_checks.hpp"

namespace fs = std::filesystem;
using versor::test::runVersor;
using versor::test::scratchDirectory;

namespace {
// The file names (no folder) of every object the loader opened while `arguments` ran.
std::set<std::string> loadedLibraries(const std::string& arguments, const fs::path& scratch) {
    const fs::path log = scratch / "ld";
    const auto r = runVersor(arguments, "LD_DEBUG=files LD_DEBUG_OUTPUT=" + log.string());
    INFO(arguments << " exited " << r.status << ": " << r.err);
    CHECK(r.status == 0);
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(scratch)) {
        if (entry.path().filename().string().rfind("ld.", 0) != 0) continue;
        std::istringstream lines(versor::test::bytesOf(entry.path()));
        for (std::string line; std::getline(lines, line);) {
            // "  1234:	file=libstdc++.so.6 [0];  needed by ./versor [0]" and
            // "  1234:	file=/abs/versor-imaging.so [0];  dynamically loaded by ..."
            const auto at = line.find("file=");
            if (at == std::string::npos) continue;
            const std::string file = line.substr(at + 5, line.find(' ', at) - at - 5);
            names.insert(fs::path(file).filename().string());
        }
        fs::remove(entry.path());
    }
    return names;
}

bool loadsAny(const std::set<std::string>& names, std::initializer_list<const char*> prefixes) {
    for (const std::string& name : names)
        for (const char* prefix : prefixes)
            if (name.rfind(prefix, 0) == 0) return true;
    return false;
}

const std::initializer_list<const char*> kHeavy = {"libOpenImageIO", "versor-imaging", "libOSMesa", "libEGL", "libLLVM",
                                                   "libgallium", "swrast_dri"};
}  // namespace

TEST_CASE("--version, --help, validate, sample and export load neither OpenImageIO nor a GL library") {
    const fs::path dir = scratchDirectory("startup-libraries-light");
    const std::string scene = std::string(VERSOR_SCENES_DIR) + "/hierarchy.toml";
    for (const std::string& arguments : {std::string("--version"), std::string("--help"), std::string("render --help"),
                                         "validate " + scene, "sample " + scene + " --frames 0-3",
                                         "export " + scene + " -o " + (dir / "h.glb").string()}) {
        const auto names = loadedLibraries(arguments, dir);
        INFO(arguments);
        // The record is real: it lists what every C++ program loads.
        CHECK(names.count("libstdc++.so.6") == 1);
        CHECK(names.count("libc.so.6") == 1);
        for (const std::string& name : names) {
            INFO("loaded: " << name);
            CHECK_FALSE(loadsAny({name}, kHeavy));
        }
    }
}

TEST_CASE("render writes PNG without loading the image plugin, and loads it for other formats") {
    // PNG is read and written by versor::image itself (image/png_codec.hpp).
    const fs::path dir = scratchDirectory("startup-libraries-render");
    const auto png = loadedLibraries("render --demo --frame 0 --size 32x24 -q -o " + (dir / "frames").string(), dir);
    CHECK_FALSE(loadsAny(png, {"versor-imaging", "libOpenImageIO"}));
    CHECK(loadsAny(png, {"libEGL.so", "libOSMesa.so"}));
    CHECK(fs::is_regular_file(dir / "frames" / "frame_0000.png"));
    const auto tiff = loadedLibraries("render --demo --frame 0 --size 32x24 -q --pattern frame_####.tif -o " +
                                          (dir / "tiff").string(), dir);
    CHECK(tiff.count("versor-imaging.so") == 1);
    CHECK(loadsAny(tiff, {"libOpenImageIO.so"}));
    CHECK(fs::is_regular_file(dir / "tiff" / "frame_0000.tif"));
}

namespace {
// A copy of the versor binary in `root`/bin, with the plugin beside it where
// the command looks (../<libdir>/versor/ from its folder) when `plugin` is given.
fs::path copiedCommand(const fs::path& root, const std::string* plugin) {
    const fs::path binary = root / "bin" / "versor";
    fs::create_directories(binary.parent_path());
    fs::copy_file(VERSOR_BINARY, binary);
    if (plugin) {
        const fs::path where = binary.parent_path() / fs::relative(VERSOR_IMAGE_PLUGIN, fs::path(VERSOR_BINARY).parent_path());
        fs::create_directories(where.parent_path());
        versor::test::writeFile(where, *plugin);
    }
    return binary;
}

versor::test::CommandResult runCopy(const fs::path& binary, const std::string& arguments) {
    const fs::path err = binary.parent_path() / "stderr";
    const int raw = std::system((binary.string() + " " + arguments + " >/dev/null 2>" + err.string()).c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, "", versor::test::bytesOf(err)};
}
}  // namespace

TEST_CASE("without its image plugin versor still renders PNG, and a TIFF render fails with exit 3 naming the missing file") {
    const fs::path root = scratchDirectory("startup-no-plugin");
    const fs::path binary = copiedCommand(root, nullptr);
    CHECK(runCopy(binary, std::string("validate ") + VERSOR_SCENES_DIR + "/demo.toml").status == 0);
    CHECK(runCopy(binary, "render --demo --frame 0 --size 32x24 -q -o " + (root / "png").string()).status == 0);
    CHECK(fs::is_regular_file(root / "png" / "frame_0000.png"));
    const auto r = runCopy(binary, "render --demo --frame 0 --size 32x24 -q --pattern frame_####.tif -o " + (root / "frames").string());
    CHECK(r.status == 3);
    const std::string expected = (binary.parent_path() / fs::relative(VERSOR_IMAGE_PLUGIN, fs::path(VERSOR_BINARY).parent_path()))
                                     .lexically_normal().string();
    CHECK_CONTAINS(r.err, "the image library plugin " + expected + " is missing");
    CHECK_CONTAINS(r.err, "Debian package versor");
    CHECK_FALSE(fs::exists(root / "frames" / "frame_0000.tif"));
}

TEST_CASE("a damaged image plugin is exit 3 with the loader's reason and the file") {
    const fs::path root = scratchDirectory("startup-broken-plugin");
    const std::string garbage = "this is not a shared object";
    const fs::path binary = copiedCommand(root, &garbage);
    const auto r = runCopy(binary, "render --demo --frame 0 --size 32x24 -q --pattern frame_####.tif -o " + (root / "frames").string());
    CHECK(r.status == 3);
    CHECK_CONTAINS(r.err, "cannot load the image library plugin " + root.string());
    CHECK_CONTAINS(r.err, "versor-imaging.so");
    CHECK_CONTAINS(r.err, "libopenimageio");  // the Debian package
}
