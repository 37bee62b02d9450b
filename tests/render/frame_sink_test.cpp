// The sink layer: frames submitted in any order reach a sink that needs
// order one at a time, in order; frame files are written by several threads;
// a sink sees every frame of a render, resumed ones too when it asks.
#include "test_files.hpp"

#include <algorithm>
#include <mutex>
#include <set>
#include <thread>

#include "frame_pipeline.hpp"
#include "render_test_support.hpp"
#include "versor/base/errors.hpp"
#include "versor/render/render_job.hpp"

using namespace versor;
namespace fs = std::filesystem;

namespace {
// Records what it is given; the first pixel of each frame carries its order
// so the test can see the frame arrived with its own pixels.
class RecordingSink final : public render::FrameSink {
public:
    RecordingSink(bool ordered, bool earlier) : ordered_(ordered), earlier_(earlier) {}
    bool needsOrder() const override { return ordered_; }
    bool wantsEarlierFrames() const override { return earlier_; }
    std::optional<std::string> consume(const render::SinkFrame& f) override {
        const int now = ++busy_;
        for (int seen = maxBusy; now > seen && !maxBusy.compare_exchange_weak(seen, now);) {
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));  // so several threads overlap
        {
            std::lock_guard lock(mutex_);
            orders.push_back(f.order);
            frames.push_back(f.frame);
            firstBytes.push_back(f.image.pixels.empty() ? -1 : f.image.pixels[0]);
            threads.insert(std::this_thread::get_id());
            earlierFlags.push_back(f.fromEarlierRun);
            std::uint64_t sum = 0;
            for (std::size_t i = 0; i < f.image.pixels.size(); ++i) sum = sum * 1099511628211u + f.image.pixels[i];
            pixelHashes.push_back(sum);
        }
        --busy_;
        if (failAt && f.order == *failAt) return std::string("refused");
        return std::nullopt;
    }
    std::optional<std::string> finish(bool complete) override {
        finished.push_back(complete);
        return std::nullopt;
    }
    std::vector<std::int64_t> orders, frames;
    std::vector<int> firstBytes;
    std::vector<std::uint64_t> pixelHashes;
    std::vector<bool> earlierFlags, finished;
    std::set<std::thread::id> threads;
    std::atomic<int> maxBusy{0};
    std::optional<std::int64_t> failAt;

private:
    bool ordered_, earlier_;
    std::mutex mutex_;
    std::atomic<int> busy_{0};
};

render::detail::DrawnFrame frameWithOrder(render::detail::FramePipeline& p, std::int64_t order) {
    image::Image image = p.takeBuffer();
    image.width = image.height = 1;
    image.pixels.assign(4, std::uint8_t(order));
    return {100 + order, order, 0.1 * double(order), false, std::move(image)};
}
}  // namespace

TEST_CASE("frames submitted out of order reach a sink that needs order in order, and all reach the others" * doctest::test_suite("without-gl")) {
    RecordingSink ordered(true, false), unordered(false, false);
    render::detail::FramePipeline pipeline({&ordered, &unordered}, 3, 8);
    // Pairs swapped, as two contexts finishing frames side by side would.
    for (std::int64_t pair = 0; pair < 20; pair += 2) {
        pipeline.submit(frameWithOrder(pipeline, pair + 1));
        pipeline.submit(frameWithOrder(pipeline, pair));
    }
    CHECK_FALSE(pipeline.finish(true));
    std::vector<std::int64_t> expected(20);
    for (std::int64_t i = 0; i < 20; ++i) expected[std::size_t(i)] = i;
    CHECK(ordered.orders == expected);
    CHECK(ordered.maxBusy == 1);
    CHECK(ordered.threads.size() == 1);
    for (std::size_t i = 0; i < 20; ++i) {
        CHECK(ordered.frames[i] == 100 + std::int64_t(i));
        CHECK(ordered.firstBytes[i] == int(i));  // each frame with its own pixels
    }
    auto any = unordered.orders;
    std::sort(any.begin(), any.end());
    CHECK(any == expected);
    CHECK(unordered.threads.size() > 1);  // three encoders took frames
    CHECK(ordered.finished == std::vector<bool>{true});
    CHECK(unordered.finished == std::vector<bool>{true});
}

TEST_CASE("a gap in the order finishes the sinks incomplete, and frames after it never reach the ordered sink" * doctest::test_suite("without-gl")) {
    RecordingSink ordered(true, false);
    render::detail::FramePipeline pipeline({&ordered}, 2, 6);
    pipeline.submit(frameWithOrder(pipeline, 0));
    pipeline.submit(frameWithOrder(pipeline, 2));  // 1 never comes: the drawing side stopped
    CHECK_FALSE(pipeline.finish(false));
    CHECK(ordered.orders == std::vector<std::int64_t>{0});
    CHECK(ordered.finished == std::vector<bool>{false});
}

TEST_CASE("a sink's error names the frame, stops delivery and finishes every sink incomplete" * doctest::test_suite("without-gl")) {
    RecordingSink ordered(true, false), unordered(false, false);
    ordered.failAt = 3;
    render::detail::FramePipeline pipeline({&ordered, &unordered}, 2, 6);
    for (std::int64_t i = 0; i < 10 && !pipeline.failed(); ++i) pipeline.submit(frameWithOrder(pipeline, i));
    const auto error = pipeline.finish(true);
    REQUIRE(error);
    CHECK(*error == "frame 103: refused");
    CHECK(ordered.orders.back() == 3);
    CHECK(ordered.finished == std::vector<bool>{false});
    CHECK(unordered.finished == std::vector<bool>{false});
}

TEST_CASE("renderSequence gives a sink every frame in order with the pixels of the frame files") {
    const auto s = test::parseScene(
        "[output]\nsize = [40, 30]\nfps = 10\nframes = 9\nsamples = 2\n"
        "[[object]]\nname = \"c\"\nmesh = \"cube\"\ncolor = [0.8, 0.4, 0.2]\nspin = { axis = [0, 1, 0], speed = 120 }\n");
    const fs::path dir = test::scratchDirectory("sink-sequence");
    render::RenderRequest r;
    r.outputDirectory = dir.string();
    std::string error;
    r.pattern = sequence::FramePattern::parse("f_##.png").value();
    r.frames = render::framesOf({0, 8});
    r.size = {40, 30, 2};
    r.jobs = 2;
    r.software = "versor test";
    r.backend = test::backend();
    RecordingSink sink(true, true);
    r.sinks = {&sink};
    const std::atomic<bool> never{false};
    const auto report = render::renderSequence(s, r, {}, never);
    CHECK(report.progress.written == 9);
    CHECK(sink.frames == std::vector<std::int64_t>{0, 1, 2, 3, 4, 5, 6, 7, 8});
    CHECK(sink.finished == std::vector<bool>{true});

    // Resumed: the four frames left on disk are read back for the sink, in
    // their place in the order, and only the missing ones are drawn.
    for (int f : {4, 5, 6, 7, 8}) fs::remove(dir / ("f_0" + std::to_string(f) + ".png"));
    RecordingSink again(true, true);
    r.sinks = {&again};
    r.resume = true;
    const auto resumed = render::renderSequence(s, r, {}, never);
    CHECK(resumed.progress.skipped == 4);
    CHECK(resumed.progress.written == 5);
    CHECK(again.frames == std::vector<std::int64_t>{0, 1, 2, 3, 4, 5, 6, 7, 8});
    CHECK(again.earlierFlags == std::vector<bool>{true, true, true, true, false, false, false, false, false});
    // Every frame's pixels, read back or drawn again, are those of the first render.
    CHECK(again.pixelHashes == sink.pixelHashes);
    std::set<std::uint64_t> distinct(sink.pixelHashes.begin(), sink.pixelHashes.end());
    CHECK(distinct.size() == 9);  // the cube turns: no two frames alike
}
