// --golden-root's placeholders: their grammar, their path-safe values, and
// the environment note that says which of them keeps two platforms apart.
#include <doctest/doctest.h>

#include <cctype>
#include <regex>
#include <string>

#include "text_checks.hpp"
#include "versor/regression/golden_check.hpp"
#include "versor/regression/golden_root.hpp"

using namespace versor::regression;

namespace {
// The rule of pathComponent, derived again another way (a regular
// expression over the lower-cased text) to check it against.
std::string safeByRegex(std::string text) {
    for (char& c : text) c = (static_cast<unsigned char>(c) < 0x80) ? char(std::tolower(static_cast<unsigned char>(c))) : '\x01';
    text = std::regex_replace(text, std::regex("[^a-z0-9._-]+"), "-");
    text = std::regex_replace(text, std::regex("^-+|-+$"), "");
    return text;
}

std::string expanded(const std::string& root, const GoldenRootEnvironment& e) {
    const auto t = GoldenRootTemplate::parse(root);
    REQUIRE_MESSAGE(t, (t ? std::string() : t.error().message));
    return t->expand(e);
}

const GoldenRootEnvironment kLlvmpipe{"egl-surfaceless", "llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 22.3.6"};
}  // namespace

TEST_CASE("golden root placeholders expand to the backend, the renderer made safe for a path and the Mesa release") {
    CHECK(expanded("goldens/{backend}", kLlvmpipe) == "goldens/egl-surfaceless");
    CHECK(expanded("goldens/{renderer}", kLlvmpipe) == "goldens/" + safeByRegex(kLlvmpipe.renderer));
    CHECK(expanded("goldens/{renderer}", kLlvmpipe) == "goldens/llvmpipe-llvm-15.0.6-256-bits");
    CHECK(expanded("g/{mesa}/x{backend}y", kLlvmpipe) == "g/22.3.6/xegl-surfaceless" "y");
    CHECK(expanded("plain/root", kLlvmpipe) == "plain/root");
    CHECK_FALSE(GoldenRootTemplate::parse("plain/root")->hasPlaceholders());
    CHECK(GoldenRootTemplate::parse("{mesa}")->hasPlaceholders());
}

TEST_CASE("a renderer's name becomes one path component, whatever it holds") {
    for (const std::string name : {"NVIDIA GeForce RTX 3060/PCIe/SSE2", "AMD Radeon Graphics (radeonsi, renoir, LLVM 15.0.7, DRM 3.49)",
                                   "Mesa Intel(R) UHD Graphics 620 (KBL GT2)", "  spaced  out  ", "a/../b", "Ünïcode GPU"}) {
        CAPTURE(name);
        const std::string safe = pathComponent(name);
        CHECK(safe == safeByRegex(name).substr(0, 64));
        CHECK(safe.find('/') == std::string::npos);
        CHECK(safe.find(' ') == std::string::npos);
    }
    // Nothing left that names anything: never "." or "..", which would name another folder.
    CHECK(pathComponent("..") == "unknown");
    CHECK(pathComponent("") == "unknown");
    CHECK(pathComponent("///") == "unknown");
    CHECK(pathComponent(std::string(200, 'x')).size() == 64);
}

TEST_CASE("the Mesa release is read from GL_VERSION") {
    CHECK(mesaVersion("4.5 (Core Profile) Mesa 22.3.6") == "22.3.6");
    CHECK(mesaVersion("4.6 (Compatibility Profile) Mesa 24.1.0-devel (git-1a2b3c4)") == "24.1.0-devel");
    CHECK(mesaVersion("4.6.0 NVIDIA 535.54.03") == "not-mesa");
    CHECK(mesaVersion("") == "not-mesa");
}

TEST_CASE("an unknown placeholder or an unbalanced brace in the golden root is bad input naming the column") {
    const struct {
        const char* root;
        const char* message;
    } cases[] = {
        {"goldens/{gpu}", "--golden-root: unknown placeholder {gpu} at column 9; expected {backend}, {renderer} or {mesa}"},
        {"goldens/{renderer", "--golden-root: the '{' at column 9 is not closed by a '}'"},
        {"goldens/{{renderer}}", "--golden-root: the '{' at column 9 is not closed by a '}'"},
        {"goldens/renderer}", "--golden-root: a '}' at column 17 with no '{' before it"},
        {"{}", "--golden-root: unknown placeholder {} at column 1"},
        {"{Backend}", "unknown placeholder {Backend}"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.root);
        const auto t = GoldenRootTemplate::parse(c.root);
        REQUIRE_FALSE(t);
        CHECK(t.error().isBadInput());
        CHECK_CONTAINS(t.error().message, c.message);
    }
}

namespace {
// A failing frame whose golden was made in `golden`, in a run in `run`.
CheckOutcome failingIn(const Environment& golden, const Environment& run) {
    CheckOutcome outcome;
    outcome.environment = run;
    FrameCheck f;
    f.comparison.verdict = Verdict::Fail;
    f.goldenEnvironment = golden;
    outcome.frames.push_back(f);
    return outcome;
}
}  // namespace

TEST_CASE("the environment note of a failing check names the placeholder that keeps the two environments apart") {
    const Environment llvmpipe{"versor 1.0", "llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 22.3.6", "egl-surfaceless"};
    Environment gpu = llvmpipe;
    gpu.glRenderer = "NVIDIA GeForce RTX 3060/PCIe/SSE2";
    gpu.glVersion = "4.6.0 NVIDIA 535.54.03";
    gpu.glBackend = "egl-device";
    const auto other = failingIn(gpu, llvmpipe).environmentNote();
    REQUIRE(other);
    CHECK_CONTAINS(*other, "another environment");
    CHECK_CONTAINS(*other, "the goldens were made with renderer NVIDIA GeForce RTX 3060/PCIe/SSE2 and this run uses llvmpipe");
    CHECK_CONTAINS(*other, "--golden-root goldens/{renderer}");
    CHECK_CONTAINS(*other, "so does {backend}: egl-device and egl-surfaceless");

    Environment newerMesa = llvmpipe;
    newerMesa.glVersion = "4.5 (Core Profile) Mesa 25.0.0";
    const auto mesa = failingIn(newerMesa, llvmpipe).environmentNote();
    REQUIRE(mesa);
    CHECK_CONTAINS(*mesa, "Mesa 25.0.0 and this run uses Mesa 22.3.6: --golden-root goldens/{mesa}");
    CHECK_NOT_CONTAINS(*mesa, "{renderer}");

    // The same GL on another backend is the same environment: the same pixels.
    Environment osmesa = llvmpipe;
    osmesa.glBackend = "osmesa";
    const auto same = failingIn(osmesa, llvmpipe).environmentNote();
    REQUIRE(same);
    CHECK_CONTAINS(*same, "this same environment");
    CHECK_NOT_CONTAINS(*same, "--golden-root");

    // Only versor's version differs: no placeholder separates that.
    Environment olderVersor = llvmpipe;
    olderVersor.software = "versor 0.9";
    const auto version = failingIn(olderVersor, llvmpipe).environmentNote();
    REQUIRE(version);
    CHECK_NOT_CONTAINS(*version, "--golden-root");
}
