// What happens when the GL fails: set-up that stops halfway deletes every
// GL object it made, and a GL that fails mid-render (a lost GPU) fails the
// render naming the frame, with every frame before it whole. The failures
// are injected through the context's table of GL entry points, which is all
// the renderer calls.
#include <filesystem>
#include <string>

#include "gl.hpp"  // renderer/src: the table a context hands the renderer
#include "gl_library.hpp"
#include "render_test_support.hpp"
#include "test_files.hpp"
#include "versor/base/errors.hpp"
#include "versor/render/render_job.hpp"
#include "text_checks.hpp"

namespace fs = std::filesystem;
using namespace versor;

namespace {
struct Count {
    int made = 0, live = 0;
};
// The real table and what the instrumented one has seen; function pointers
// cannot carry state, so it lives here, reset by each InstrumentedContext.
render::GlFunctions gReal;
Count gBuffers, gVertexArrays, gFramebuffers, gRenderbuffers, gTextures, gShaders, gPrograms, gFences;
int gCompleteFramebuffers = -1;  ///< framebuffer checks that pass before they fail; -1: never fail
int gWaits = -1;                 ///< fence waits that succeed before they fail; -1: never fail
int gResetChecks = -1;           ///< reset-status queries that answer "no reset" before a reset; -1: never

void made(Count& c, int n) { c.made += n, c.live += n; }
void deleted(Count& c, GLsizei n, const GLuint* ids) {
    for (GLsizei i = 0; i < n; ++i) c.live -= ids[i] != 0;
}

#define VERSOR_COUNTED_NAMES(count, gen, del)                                                                  \
    void APIENTRY counted##gen(GLsizei n, GLuint* ids) { gReal.gen(n, ids), made(count, n); }                   \
    void APIENTRY counted##del(GLsizei n, const GLuint* ids) { gReal.del(n, ids), deleted(count, n, ids); }
VERSOR_COUNTED_NAMES(gBuffers, GenBuffers, DeleteBuffers)
VERSOR_COUNTED_NAMES(gVertexArrays, GenVertexArrays, DeleteVertexArrays)
VERSOR_COUNTED_NAMES(gFramebuffers, GenFramebuffers, DeleteFramebuffers)
VERSOR_COUNTED_NAMES(gRenderbuffers, GenRenderbuffers, DeleteRenderbuffers)
VERSOR_COUNTED_NAMES(gTextures, GenTextures, DeleteTextures)
#undef VERSOR_COUNTED_NAMES

GLuint APIENTRY countedCreateShader(GLenum stage) { return made(gShaders, 1), gReal.CreateShader(stage); }
void APIENTRY countedDeleteShader(GLuint id) { gReal.DeleteShader(id), deleted(gShaders, 1, &id); }
GLuint APIENTRY countedCreateProgram() { return made(gPrograms, 1), gReal.CreateProgram(); }
void APIENTRY countedDeleteProgram(GLuint id) { gReal.DeleteProgram(id), deleted(gPrograms, 1, &id); }
GLsync APIENTRY countedFenceSync(GLenum condition, GLbitfield flags) { return made(gFences, 1), gReal.FenceSync(condition, flags); }
void APIENTRY countedDeleteSync(GLsync sync) { gReal.DeleteSync(sync), --gFences.live; }

GLenum APIENTRY failingCheckFramebufferStatus(GLenum target) {
    const GLenum status = gReal.CheckFramebufferStatus(target);
    if (gCompleteFramebuffers < 0) return status;
    return gCompleteFramebuffers-- > 0 ? status : GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
}
GLenum APIENTRY failingClientWaitSync(GLsync sync, GLbitfield flags, GLuint64 timeout) {
    const GLenum waited = gReal.ClientWaitSync(sync, flags, timeout);
    if (gWaits < 0) return waited;
    return gWaits-- > 0 ? waited : GL_WAIT_FAILED;
}

GLenum APIENTRY resettingGetGraphicsResetStatus() {
    const GLenum status = gReal.GetGraphicsResetStatus();
    if (gResetChecks < 0) return status;
    return gResetChecks-- > 0 ? status : GL_UNKNOWN_CONTEXT_RESET;
}

/// The test process's context, seen through a table that counts GL
/// objects and fails where told.
class InstrumentedContext final : public render::GlContext {
public:
    InstrumentedContext() : real_(test::context()) {
        gReal = real_.gl();
        for (Count* c : {&gBuffers, &gVertexArrays, &gFramebuffers, &gRenderbuffers, &gTextures, &gShaders, &gPrograms, &gFences})
            *c = {};
        gCompleteFramebuffers = gWaits = gResetChecks = -1;
        functions_ = gReal;
        functions_.GenBuffers = countedGenBuffers, functions_.DeleteBuffers = countedDeleteBuffers;
        functions_.GenVertexArrays = countedGenVertexArrays, functions_.DeleteVertexArrays = countedDeleteVertexArrays;
        functions_.GenFramebuffers = countedGenFramebuffers, functions_.DeleteFramebuffers = countedDeleteFramebuffers;
        functions_.GenRenderbuffers = countedGenRenderbuffers, functions_.DeleteRenderbuffers = countedDeleteRenderbuffers;
        functions_.GenTextures = countedGenTextures, functions_.DeleteTextures = countedDeleteTextures;
        functions_.CreateShader = countedCreateShader, functions_.DeleteShader = countedDeleteShader;
        functions_.CreateProgram = countedCreateProgram, functions_.DeleteProgram = countedDeleteProgram;
        functions_.FenceSync = countedFenceSync, functions_.DeleteSync = countedDeleteSync;
        functions_.CheckFramebufferStatus = failingCheckFramebufferStatus;
        functions_.ClientWaitSync = failingClientWaitSync;
        functions_.GetGraphicsResetStatus = resettingGetGraphicsResetStatus;
        info_ = real_.info();
        gl_ = &functions_;
    }
    void makeCurrent() override { real_.makeCurrent(); }

private:
    render::GlContext& real_;
    render::GlFunctions functions_;
};

void checkAllDeleted() {
    CHECK(gBuffers.live == 0);
    CHECK(gVertexArrays.live == 0);
    CHECK(gFramebuffers.live == 0);
    CHECK(gRenderbuffers.live == 0);
    CHECK(gTextures.live == 0);
    CHECK(gShaders.live == 0);
    CHECK(gPrograms.live == 0);
    CHECK(gFences.live == 0);
}

// Multisampled, so set-up makes both framebuffers, the resolve program and
// its texture.
std::string multisampledCube(const std::string& moreOutput = "") {
    std::string text = std::string(test::kOrthographicFront) + "[[object]]\nname = \"c\"\nmesh = \"cube\"\n";
    text.replace(text.find("samples = 1"), 11, "samples = 4\n" + moreOutput);
    return text;
}
}  // namespace

TEST_CASE("a renderer deletes every GL object it made, when it goes and when its set-up fails halfway") {
    const scene::Scene s = test::parseScene(multisampledCube());
    const render::FrameSize size{s.output.width, s.output.height, 4};
    {
        InstrumentedContext context;
        {
            render::FrameRenderer renderer(s, size, context);
            CHECK(gFramebuffers.live == 2);  // the multisampled target and the resolve target
            CHECK(gPrograms.live == 2);
            CHECK(gShaders.live == 0);       // compiled, linked and let go
            std::vector<scene::ObjectState> states;
            scene::evaluateScene(s, 0, states);
            renderer.draw(states);
            CHECK(gFences.live == 1);
        }
        checkAllDeleted();
    }
    // The first framebuffer failing stops set-up after the read-back ring,
    // the program and the mesh; the second one after the first target too.
    for (int complete : {0, 1}) {
        CAPTURE(complete);
        InstrumentedContext context;
        gCompleteFramebuffers = complete;
        CHECK_THROWS_WITH_AS(render::FrameRenderer(s, size, context), doctest::Contains("framebuffer"), base::SystemFailure);
        CHECK(gBuffers.made == 4);  // two pixel buffers, a mesh's vertices and indices
        CHECK(gFramebuffers.made == complete + 1);
        CHECK(gPrograms.made == 1);
        checkAllDeleted();
    }
}

namespace {
// A request for frames 0-7 of `s` into `dir`, drawn on `context`.
render::RenderRequest eightFrames(const scene::Scene& s, const fs::path& dir, render::GlContext& context) {
    render::RenderRequest request;
    request.outputDirectory = dir.string();
    std::string error;
    request.pattern = sequence::FramePattern::parse("frame_####.png").value();
    request.frames = render::framesOf({0, 7});
    request.size = {s.output.width, s.output.height, s.output.samples};
    request.jobs = 2;
    request.context = &context;
    return request;
}
}  // namespace

TEST_CASE("a GL that fails while finishing a frame fails the render naming that frame, the frames before it whole") {
    const scene::Scene s = test::parseScene(multisampledCube("fps = 8\nframes = 8\n"));
    const fs::path dir = test::scratchDirectory("lost-gl");
    InstrumentedContext context;
    gWaits = 3;  // frames 0, 1 and 2 come back; the GL is gone while finishing frame 3
    const render::RenderRequest request = eightFrames(s, dir, context);
    const std::atomic<bool> never{false};
    CHECK_THROWS_WITH_AS(render::renderSequence(s, request, {}, never),
                         "frame 3: the GL failed while finishing a frame", base::SystemFailure);
    for (const char* name : {"frame_0000.png", "frame_0001.png", "frame_0002.png"})
        CHECK(image::isCompleteFrame((dir / name).string(), 64, 64, 3));
    CHECK_FALSE(fs::exists(dir / "frame_0003.png"));
    checkAllDeleted();
}

TEST_CASE("a GL context reset mid-render fails the render naming the frame and the reset, the frames before it whole") {
    const scene::Scene s = test::parseScene(multisampledCube("fps = 8\nframes = 8\n"));
    const fs::path dir = test::scratchDirectory("reset-gl");
    InstrumentedContext context;
    gResetChecks = 12;  // set-up and the first frames see no reset; then the GPU is reset
    const render::RenderRequest request = eightFrames(s, dir, context);
    const std::atomic<bool> never{false};
    std::string message;
    try {
        (void)render::renderSequence(s, request, {}, never);
    } catch (const base::SystemFailure& e) {
        message = e.what();
    }
    INFO(message);
    REQUIRE(message.rfind("frame ", 0) == 0);
    CHECK_CONTAINS(message, "the GL context was lost");
    CHECK_CONTAINS(message, "GL_UNKNOWN_CONTEXT_RESET");
    const int failed = std::stoi(message.substr(6));
    CHECK(failed > 0);
    CHECK(failed < 8);
    // The frame drawn before the failing one may still have been in the
    // GL's hands (kFramesInFlight); every file that is there is whole.
    for (int f = 0; f + 1 < failed; ++f) CHECK(image::isCompleteFrame((dir / request.pattern.fileName(f)).string(), 64, 64, 3));
    for (int f = failed; f < 8; ++f) CHECK_FALSE(fs::exists(dir / request.pattern.fileName(f)));
    for (const auto& entry : fs::directory_iterator(dir)) {
        INFO(entry.path());
        CHECK(entry.path().filename().string().rfind("frame_", 0) == 0);  // no temporary file left behind
        CHECK(image::isCompleteFrame(entry.path().string(), 64, 64, 3));
    }
    checkAllDeleted();
}

TEST_CASE("a GL library that cannot be opened, or lacks a call, fails naming the file and the Debian package" * doctest::test_suite("without-gl")) {
    std::string message;
    try {
        render::detail::openGlLibrary("libversor-test-no-such-gl.so.1", "libversor-test-gl1");
    } catch (const base::SystemFailure& e) {
        message = e.what();
    }
    CHECK(message.find("cannot load libversor-test-no-such-gl.so.1: ") == 0);
    CHECK_CONTAINS(message, "install the Debian package libversor-test-gl1");
    void* c = render::detail::openGlLibrary("libc.so.6", "libc6");
    CHECK(render::detail::glLibrarySymbol(c, "libc.so.6", "malloc") != nullptr);
    CHECK_THROWS_WITH_AS(render::detail::glLibrarySymbol(c, "libc.so.6", "eglVersorTestMissing"),
                         doctest::Contains("libc.so.6 has no eglVersorTestMissing"), base::SystemFailure);
}
