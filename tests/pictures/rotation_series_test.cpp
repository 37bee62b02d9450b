// What a plot samples and marks, before any drawing: the times, the keys of
// every cycle of a loop, the angle and the speed.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "scene_test_support.hpp"
#include "versor/pictures/rotation_series.hpp"

using versor::pictures::plotTimes;
using versor::pictures::sampleRotation;
using versor::test::loadValid;

namespace {
std::string track(const std::string& loop, int frames) {
    return "[output]\nfps = 10\nframes = " + std::to_string(frames) +
           "\n[[object]]\nname = \"o\"\nmesh = \"cube\"\nloop = \"" + loop +
           "\"\n[[object.keys]]\ntime = 0\naxis = [0, 1, 0]\nangle = 0\n"
           "[[object.keys]]\ntime = 0.4\naxis = [0, 1, 0]\nangle = 40\ninterp = \"step\"\n"
           "[[object.keys]]\ntime = 1\naxis = [0, 1, 0]\nangle = 100\n";
}
}  // namespace

TEST_CASE("plot times: every frame's time, or evenly spread frames of a long scene") {
    const auto s = loadValid(track("hold", 11));
    const auto times = plotTimes(s);
    REQUIRE(times.size() == 11);
    for (std::size_t i = 0; i < times.size(); ++i) CHECK(times[i] == s.output.timeOfFrame(std::int64_t(i)));
    const auto spread = plotTimes(s, 3);
    REQUIRE(spread.size() == 3);
    CHECK(spread[0] == 0.0);
    CHECK(spread[1] == s.output.timeOfFrame(5));
    CHECK(spread[2] == s.output.timeOfFrame(10));
    const auto one = plotTimes(loadValid("[output]\nframes = 1\nfps = 25\n[[object]]\nname = \"o\"\nmesh = \"cube\"\n"));
    REQUIRE(one.size() == 2);
    CHECK(one[1] == doctest::Approx(0.04));
}

TEST_CASE("keys are marked in every cycle a loop plays, backwards in pingpong's odd cycles") {
    const auto hold = loadValid(track("hold", 31));
    auto series = sampleRotation(hold, 0, plotTimes(hold));
    CHECK(series.keyTimes == std::vector<double>{0, 0.4, 1});
    REQUIRE(series.segments.size() == 2);
    CHECK(series.segments[0].interpolation == "linear");
    CHECK(series.segments[1].interpolation == "step");

    const auto repeat = loadValid(track("repeat", 31));
    series = sampleRotation(repeat, 0, plotTimes(repeat));
    REQUIRE(series.keyTimes.size() == 7);  // 0 0.4 1, 1.4 2, 2.4 3
    CHECK(series.keyTimes[3] == doctest::Approx(1.4));
    CHECK(series.keyTimes[6] == doctest::Approx(3.0));
    CHECK(series.segments.size() == 6);

    const auto pingpong = loadValid(track("pingpong", 31));
    series = sampleRotation(pingpong, 0, plotTimes(pingpong));
    REQUIRE(series.keyTimes.size() == 7);
    CHECK(series.keyTimes[3] == doctest::Approx(1.6));  // backwards: the 0.6 s segment first
    CHECK(series.keyTimes[4] == doctest::Approx(2.0));
    CHECK(series.keyTimes[5] == doctest::Approx(2.4));  // forwards again
    REQUIRE(series.segments.size() == 6);
    CHECK(series.segments[2].from == doctest::Approx(1.0));
    CHECK(series.segments[2].to == doctest::Approx(1.6));
    CHECK(series.segments[2].interpolation == "step");  // the segment from key 1 to key 2, played back
    CHECK(series.segments[3].interpolation == "linear");
}

TEST_CASE("angle and speed: a steady turn, a step's jump, and nothing for a static object") {
    const auto s = loadValid(track("hold", 11));
    const auto series = sampleRotation(s, 0, plotTimes(s));
    // 40° over the first 0.4 s, at 100°/s.
    CHECK(series.angleDegrees[2] == doctest::Approx(20).epsilon(1e-9));
    CHECK(series.speedDegrees[2] == doctest::Approx(100).epsilon(1e-9));
    // The step segment holds 40° until 1 s and jumps to 100°.
    CHECK(series.angleDegrees[9] == doctest::Approx(40).epsilon(1e-9));
    CHECK(series.angleDegrees[10] == doctest::Approx(100).epsilon(1e-9));
    REQUIRE(series.events.size() == 1);
    CHECK(series.events[0].kind == versor::pictures::SeriesEvent::Kind::Jump);
    CHECK(series.events[0].sample == 10);
    CHECK(series.events[0].degrees == doctest::Approx(60).epsilon(1e-9));
    CHECK(series.speedDegrees[10] == 0.0);  // the jump left out, the hold before it still
    const auto still = loadValid("[output]\nframes = 5\n[[object]]\nname = \"o\"\nmesh = \"cube\"\nrotation = { axis = [1, 0, 0], angle = 30 }\n");
    const auto flat = sampleRotation(still, 0, plotTimes(still));
    CHECK(flat.motion == "static");
    CHECK(flat.keyTimes.empty());
    CHECK(flat.events.empty());
    for (double a : flat.angleDegrees) CHECK(a == 0.0);
    for (double v : flat.speedDegrees) CHECK(v == 0.0);
}

TEST_CASE("keeping extremes: at most the points asked for, each run's least and greatest kept, events between the right times") {
    // 5001 frames at 10 fps (500 s): the step segment leaving the key at 0.4 s holds 40° and jumps
    // to 100° at the key at 1 s, between the frames at 0.9 s and 1.0 s.
    const auto s = loadValid(track("hold", 5001));
    const auto dense = sampleRotation(s, 0, plotTimes(s, 100000));
    REQUIRE(dense.times.size() == 5001);
    const auto kept = versor::pictures::keepExtremes(dense, 2000);
    CHECK(kept.times.size() == 2000);
    CHECK(kept.times.front() == dense.times.front());
    CHECK(kept.times.back() == dense.times.back());
    const auto most = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); };
    const auto least = [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); };
    CHECK(most(kept.angleDegrees) == most(dense.angleDegrees));
    CHECK(least(kept.angleDegrees) == least(dense.angleDegrees));
    CHECK(most(kept.speedDegrees) == most(dense.speedDegrees));
    CHECK(most(kept.angleDegrees) == doctest::Approx(100));
    REQUIRE(dense.events.size() == kept.events.size());
    bool jumped = false;
    for (const auto& e : kept.events) {
        if (e.kind != versor::pictures::SeriesEvent::Kind::Jump) continue;
        jumped = true;
        CHECK(kept.times[e.sample - 1] <= 0.9 + 1e-12);
        CHECK(kept.times[e.sample] >= 1.0 - 1e-12);
        CHECK(e.degrees == doctest::Approx(60));
    }
    CHECK(jumped);
    // Fewer samples than asked for: the series as it was.
    CHECK(versor::pictures::keepExtremes(dense, 10000).times == dense.times);
}
