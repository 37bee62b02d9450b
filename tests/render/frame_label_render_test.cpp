// [output] label drawn onto frames: at its corner, upright, the same
// pixels on every run, and on each frame its own text.
#include "test_files.hpp"

#include <filesystem>

#include "render_test_support.hpp"
#include "versor/base/errors.hpp"
#include "versor/image/font.hpp"
#include "versor/image/image_file.hpp"
#include "versor/image/image_library.hpp"
#include "versor/render/frame_labels.hpp"
#include "versor/render/render_job.hpp"
#include "text_checks.hpp"

using namespace versor;
namespace fs = std::filesystem;

namespace {
const std::atomic<bool> kNeverStop{false};

std::string spinning(const std::string& outputExtra) {
    return "[output]\nsize = [160, 120]\nfps = 10\nframes = 3\nsamples = 1\nbackground = [0.1, 0.1, 0.12]\n" + outputExtra +
           "\n[[object]]\nname = \"c\"\nmesh = \"cube\"\nscale = 0.3\ncolor = [0.8, 0.4, 0.2]\nspin = { axis = [0, 1, 0], speed = 90 }\n";
}

// The frames of a scene text, rendered to files and read back (top row first, RGB floats).
std::vector<image::ImageFile> rendered(const std::string& text, const std::string& folder) {
    const auto s = test::parseScene(text);
    const fs::path dir = test::scratchDirectory(folder);
    render::RenderRequest r;
    r.outputDirectory = dir.string();
    r.pattern = sequence::FramePattern::parse("frame_####.png").value();
    r.frames = render::framesOf({0, s.output.frameCount - 1});
    r.size = {s.output.width, s.output.height, s.output.samples};
    r.software = "versor test";
    r.backend = test::backend();
    render::renderSequence(s, r, {}, kNeverStop);
    std::vector<image::ImageFile> frames;
    for (std::int64_t f = 0; f < s.output.frameCount; ++f) {
        auto file = image::readImageFile((dir / r.pattern.fileName(f)).string(), image::FinalSymlink::Refuse, image::ImageContent::Pixels);
        REQUIRE(file);
        frames.push_back(std::move(*file));
    }
    return frames;
}

// The box (from the top left) of the pixels where two frames differ; width 0 when none do.
struct Box {
    int left = 1 << 30, top = 1 << 30, right = -1, bottom = -1, count = 0;
};
Box differing(const image::ImageFile& a, const image::ImageFile& b) {
    Box box;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            bool same = true;
            for (int c = 0; c < 3; ++c)
                same = same && a.pixels[(std::size_t(y) * std::size_t(a.width) + std::size_t(x)) * std::size_t(a.channels) + std::size_t(c)] ==
                                   b.pixels[(std::size_t(y) * std::size_t(b.width) + std::size_t(x)) * std::size_t(b.channels) + std::size_t(c)];
            if (same) continue;
            ++box.count;
            box.left = std::min(box.left, x), box.right = std::max(box.right, x);
            box.top = std::min(box.top, y), box.bottom = std::max(box.bottom, y);
        }
    return box;
}
}  // namespace

TEST_CASE("a label is drawn at its corner, within the text's box, and nowhere else") {
    const auto plain = rendered(spinning(""), "label-plain");
    // 120 lines: 10 px text (a thirtieth of 120 is 4, at least 10), 5 px from the edges.
    const int size = render::labelFontSize(120), margin = size / 2;
    REQUIRE(size == 10);
    const std::string font = image::findFont().value();
    for (const auto& [corner, name] : {std::pair{scene::LabelCorner::TopLeft, "top-left"}, {scene::LabelCorner::TopRight, "top-right"},
                                       {scene::LabelCorner::BottomLeft, "bottom-left"}, {scene::LabelCorner::BottomRight, "bottom-right"}}) {
        CAPTURE(name);
        const auto labelled = rendered(spinning("label = \"T{frame}\"\nlabel_corner = \"" + std::string(name) + "\""), std::string("label-") + name);
        const int width = image::imageLibrary().textWidth("T0", size, font);
        REQUIRE(width > 0);
        const Box box = differing(plain[0], labelled[0]);
        CHECK(box.count > 10);
        const bool left = corner == scene::LabelCorner::TopLeft || corner == scene::LabelCorner::BottomLeft;
        const bool top = corner == scene::LabelCorner::TopLeft || corner == scene::LabelCorner::TopRight;
        // Within the margin's box of the text's width and its size (a pixel of anti-aliasing either side).
        const int x0 = left ? margin - 1 : 160 - margin - width - 1, x1 = left ? margin + width + 1 : 160 - margin;
        const int y0 = top ? margin - 1 : 120 - margin - size - 1, y1 = top ? margin + size + 1 : 120 - margin;
        CHECK(box.left >= x0);
        CHECK(box.right <= x1);
        CHECK(box.top >= y0);
        CHECK(box.bottom <= y1);
        // Upright, not mirrored: the T's bar is its top rows, wider than its stem below.
        const auto rowCount = [&](int y) {
            int n = 0;
            for (int x = box.left; x <= box.left + width / 2; ++x)
                n += plain[0].pixels[(std::size_t(y) * 160 + std::size_t(x)) * std::size_t(plain[0].channels)] !=
                     labelled[0].pixels[(std::size_t(y) * 160 + std::size_t(x)) * std::size_t(labelled[0].channels)];
            return n;
        };
        CHECK(rowCount(box.top) > rowCount(box.bottom));
        // White on the dark background.
        float brightest = 0;
        for (int y = box.top; y <= box.bottom; ++y)
            for (int x = box.left; x <= box.right; ++x)
                brightest = std::max(brightest, labelled[0].pixels[(std::size_t(y) * 160 + std::size_t(x)) * std::size_t(labelled[0].channels)]);
        CHECK(brightest > 0.9f);
    }
}

TEST_CASE("each frame has its own label, and the same pixels on every run") {
    const auto a = rendered(spinning("label = \"frame {frame}\""), "label-run-a");
    const auto b = rendered(spinning("label = \"frame {frame}\""), "label-run-b");
    for (std::size_t f = 0; f < a.size(); ++f) CHECK(a[f].pixels == b[f].pixels);
    // A still cube: frames 0 and 1 differ only in the label's last digit, at the top.
    std::string stillText = spinning("label = \"frame {frame}\"");
    const std::string spin = "spin = { axis = [0, 1, 0], speed = 90 }";
    stillText.replace(stillText.find(spin), spin.size(), "rotation = { axis = [0, 1, 0], angle = 30 }");
    const auto still = rendered(stillText, "label-still");
    const Box digits = differing(still[0], still[1]);
    CHECK(digits.count > 0);
    CHECK(digits.bottom < 20);
}

TEST_CASE("a label on a transparent background is opaque where drawn") {
    std::string text = spinning("label = \"TTTT\"");
    text.replace(text.find("background = [0.1, 0.1, 0.12]"), 29, "background = [0.1, 0.1, 0.12, 0.0]");
    const auto frames = rendered(text, "label-alpha");
    const image::ImageFile& f = frames[0];
    REQUIRE(f.channels == 4);
    int opaque = 0;
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 40; ++x) opaque += f.pixels[(std::size_t(y) * 160 + std::size_t(x)) * 4 + 3] == 1.0f;
    CHECK(opaque > 10);
    CHECK(f.pixels[(std::size_t(119) * 160 + 159) * 4 + 3] == 0.0f);
}
