// --backend and VERSOR_BACKEND from the command line: every backend this
// build has draws and says so, unknown names and an EGL that cannot start
// are refused with the documented exit codes.
#include <doctest/doctest.h>

#include <OpenImageIO/imageio.h>

#include <string>
#include <vector>

#include "run_command.hpp"
#include "text_checks.hpp"

using versor::test::runVersor;
using versor::test::scratchDirectory;
namespace fs = std::filesystem;

namespace {
const std::string kScenes = VERSOR_SCENES_DIR;

std::vector<std::string> builtBackends() {
    std::vector<std::string> names;
    if (VERSOR_TEST_HAVE_EGL) names.emplace_back("egl");
    if (VERSOR_TEST_HAVE_OSMESA) names.emplace_back("osmesa");
    return names;
}

std::string metadata(const fs::path& png, const char* key) {
    auto in = OIIO::ImageInput::open(png.string());
    REQUIRE(in);
    return in->spec().get_string_attribute(key);
}
}  // namespace

TEST_CASE("each backend the build has renders, and the PNG and --timings name it") {
    for (const std::string& backend : builtBackends()) {
        INFO("backend " << backend);
        const auto dir = scratchDirectory("backend-" + backend);
        const auto r = runVersor("render --demo --frame 7 --size 64x48 --timings -o " + dir.string() + " --backend " + backend);
        REQUIRE(r.status == 0);
        const std::string ran = metadata(dir / "frame_0007.png", "versor:gl_backend");
        // egl runs as egl-device on a GPU and egl-surfaceless on Mesa's llvmpipe.
        CHECK(ran.rfind(backend, 0) == 0);
        CHECK_CONTAINS(r.out, "GL backend " + ran + ": ");
    }
}

TEST_CASE("the backend option wins over VERSOR_BACKEND, which is the default") {
    const auto dir = scratchDirectory("backend-env");
    const std::string args = "render --demo --frame 0 --size 32x24 -q -o " + dir.string();
    CHECK(runVersor(args + " --backend auto", "VERSOR_BACKEND=nonsense").status == 0);
    const auto chosen = builtBackends().back();
    REQUIRE(runVersor(args, "VERSOR_BACKEND=" + chosen).status == 0);
    CHECK(metadata(dir / "frame_0000.png", "versor:gl_backend").rfind(chosen, 0) == 0);
}

TEST_CASE("an unknown backend is bad input, exit 2, naming the accepted values") {
    const auto dir = scratchDirectory("backend-unknown");
    for (const std::string& command : {"render --demo --frame 0 -o " + dir.string(),
                                      "check " + kScenes + "/demo.toml --golden " + dir.string()}) {
        INFO(command);
        const auto option = runVersor(command + " --backend vulkan");
        CHECK(option.status == 2);
        CHECK_CONTAINS(option.err, "--backend: unknown backend \"vulkan\"; expected auto, egl, egl-device or osmesa");
        const auto environment = runVersor(command, "VERSOR_BACKEND=gles");
        CHECK(environment.status == 2);
        CHECK_CONTAINS(environment.err, "VERSOR_BACKEND: unknown backend \"gles\"; expected auto, egl, egl-device or osmesa");
    }
    CHECK(fs::is_empty(dir));
}

#if VERSOR_TEST_HAVE_EGL
// glvnd's libEGL reads its drivers from the vendor files this variable
// names; pointing it at no file leaves libEGL with no driver at all, as on
// a machine without libegl-mesa0.
TEST_CASE("--backend egl where EGL cannot start is a system failure, exit 3, with EGL's error and what to install") {
    const auto dir = scratchDirectory("backend-no-egl");
    const std::string noDriver = "__EGL_VENDOR_LIBRARY_FILENAMES=" + (dir / "no-such-vendor.json").string();
    const auto render = runVersor("render --demo --frame 0 -q --backend egl -o " + dir.string(), noDriver);
    CHECK(render.status == 3);
    CHECK_CONTAINS(render.err, "failed with EGL_BAD_");
    CHECK_CONTAINS(render.err, "install Mesa's EGL driver (Debian: libegl1 libegl-mesa0");
    CHECK_FALSE(fs::exists(dir / "frame_0000.png"));
    const auto check = runVersor("check " + kScenes + "/demo.toml --backend egl --golden " VERSOR_GOLDEN_DIR "/demo", noDriver);
    CHECK(check.status == 3);
    CHECK_CONTAINS(check.err, "failed with EGL_BAD_");
#if VERSOR_TEST_HAVE_OSMESA
    // auto goes on to OSMesa.
    const auto fallback = runVersor("render --demo --frame 0 -q -o " + dir.string(), noDriver);
    CHECK(fallback.status == 0);
    CHECK(metadata(dir / "frame_0000.png", "versor:gl_backend") == "osmesa");
#endif
}
#endif

#if VERSOR_TEST_HAVE_EGL
// Whichever the machine has: a GPU draws, or the render fails saying why;
// llvmpipe never stands in for the GPU that was asked for.
TEST_CASE("--backend egl-device draws on a hardware device or fails, exit 3, naming why, never on software in its place") {
    const auto dir = scratchDirectory("backend-device");
    const std::string hardwareOnly = "VERSOR_EGL_SOFTWARE_DEVICE=";  // whatever the caller's environment says
    const auto r = runVersor("render --demo --frame 2 --size 64x48 --timings --backend egl-device -o " + dir.string(), hardwareOnly);
    INFO(r.err);
    if (r.status == 0) {
        CHECK(metadata(dir / "frame_0002.png", "versor:gl_backend") == "egl-device");
        const std::string renderer = metadata(dir / "frame_0002.png", "versor:gl_renderer");
        for (const char* software : {"llvmpipe", "softpipe", "swrast"}) CHECK_NOT_CONTAINS(renderer, software);
    } else {
        CHECK(r.status == 3);
        CHECK_CONTAINS(r.err, "EGL device: ");
        CHECK_CONTAINS(r.err, "--backend egl-device needs a GPU with its EGL driver");
        CHECK_FALSE(fs::exists(dir / "frame_0002.png"));
        const auto check = runVersor("check " + kScenes + "/demo.toml --backend egl-device --golden " VERSOR_GOLDEN_DIR "/demo", hardwareOnly);
        CHECK(check.status == 3);
        CHECK_CONTAINS(check.err, "EGL device: ");
    }
}

TEST_CASE("VERSOR_EGL_SOFTWARE_DEVICE=1 makes the device platform take Mesa's software device, and no other") {
    const auto dir = scratchDirectory("backend-software-device");
    for (const char* backend : {"egl-device", "egl", "auto"}) {
        INFO("backend " << backend);
        const auto r = runVersor(std::string("render --demo --frame 2 --size 64x48 --timings --backend ") + backend + " -o " + dir.string(),
                                 "VERSOR_EGL_SOFTWARE_DEVICE=1");
        REQUIRE(r.status == 0);
        CHECK(metadata(dir / "frame_0002.png", "versor:gl_backend") == "egl-device");
        const std::string renderer = metadata(dir / "frame_0002.png", "versor:gl_renderer");
        CHECK((renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos));
        CHECK_CONTAINS(r.out, "GL backend egl-device");
    }
    // Any other value is as if it were unset: software is left to the surfaceless platform.
    const auto r = runVersor("render --demo --frame 2 --size 64x48 -q --backend egl -o " + dir.string(), "VERSOR_EGL_SOFTWARE_DEVICE=yes");
    REQUIRE(r.status == 0);
    const std::string renderer = metadata(dir / "frame_0002.png", "versor:gl_renderer");
    if (renderer.find("llvmpipe") != std::string::npos)
        CHECK(metadata(dir / "frame_0002.png", "versor:gl_backend") == "egl-surfaceless");
}
#endif

#if !VERSOR_TEST_HAVE_OSMESA
TEST_CASE("--backend osmesa in a build without OSMesa is a system failure, exit 3, naming what it has") {
    const auto dir = scratchDirectory("backend-no-osmesa");
    const auto r = runVersor("render --demo --frame 0 -q --backend osmesa -o " + dir.string());
    CHECK(r.status == 3);
    CHECK_CONTAINS(r.err, "built without the OSMesa backend");
}
#endif

#if !VERSOR_TEST_HAVE_EGL
TEST_CASE("--backend egl in a build without EGL is a system failure, exit 3, naming what it has") {
    const auto dir = scratchDirectory("backend-no-egl-built");
    const auto r = runVersor("render --demo --frame 0 -q --backend egl -o " + dir.string());
    CHECK(r.status == 3);
    CHECK_CONTAINS(r.err, "built without the EGL backend");
    CHECK_CONTAINS(r.err, "it has: osmesa");
}
#endif
