// Frame lists (--frames) and shards (--shard K/N): what a render farm hands
// versor and what versor makes of it.
#include <doctest/doctest.h>

#include <numeric>
#include <set>

#include "versor/sequence/frames.hpp"
#include "text_checks.hpp"

using namespace versor;

namespace {
std::vector<std::int64_t> listOf(std::string_view text, std::int64_t frameCount = 100) {
    const auto frames = sequence::selectFrameList(text, frameCount);
    REQUIRE_MESSAGE(frames, (frames ? std::string() : frames.error().message));
    return *frames;
}
std::string errorOf(std::string_view text, std::int64_t frameCount = 100) {
    const auto frames = sequence::selectFrameList(text, frameCount);
    REQUIRE_FALSE(frames);
    CHECK(frames.error().isBadInput());
    return frames.error().message;
}
}  // namespace

TEST_CASE("a frame list takes N, A-B, A-B:STEP and comma-separated lists of them, sorted, each frame once") {
    CHECK(listOf("7") == std::vector<std::int64_t>{7});
    CHECK(listOf("3-6") == std::vector<std::int64_t>{3, 4, 5, 6});
    CHECK(listOf("0-10:5") == std::vector<std::int64_t>{0, 5, 10});
    CHECK(listOf("1-10:4") == std::vector<std::int64_t>{1, 5, 9});
    CHECK(listOf("9,3,7-8") == std::vector<std::int64_t>{3, 7, 8, 9});
    CHECK(listOf("2-5,4-6") == std::vector<std::int64_t>{2, 3, 4, 5, 6});
    CHECK(listOf("", 4) == std::vector<std::int64_t>{0, 1, 2, 3});
    CHECK(listOf("99") == std::vector<std::int64_t>{99});
}

TEST_CASE("a bad frame list says what was expected") {
    CHECK_CONTAINS(errorOf("0-10:0"), "a step of 1 or more");
    CHECK_CONTAINS(errorOf("0-10:x"), "a step of 1 or more");
    CHECK_CONTAINS(errorOf("5:2"), "a step needs a range");
    CHECK_CONTAINS(errorOf("3,,4"), "expected a frame number");
    CHECK_CONTAINS(errorOf("3,"), "expected a frame number");
    CHECK_CONTAINS(errorOf("9-3"), "ends before it starts");
    CHECK_CONTAINS(errorOf("0-100"), "the scene has frames 0 to 99");
    CHECK_CONTAINS(errorOf("1,200"), "asked for 200");
}

TEST_CASE("a long list with repeats keeps each frame once") {
    std::string text;
    for (int i = 0; i < 5000; ++i) text += (i ? "," : "") + std::to_string(i % 10);
    CHECK(listOf(text, 10).size() == 10);
}

TEST_CASE("frameListText writes runs as ranges, and selectFrameList reads it back") {
    const std::vector<std::int64_t> frames{3, 7, 8, 9, 12, 14, 15};
    CHECK(sequence::frameListText(frames) == "3,7-9,12,14-15");
    CHECK(listOf(sequence::frameListText(frames)) == frames);
    CHECK(sequence::frameListText({}).empty());
}

TEST_CASE("shards are contiguous, differ by at most one item and together take every item once") {
    for (std::size_t items : {0u, 1u, 7u, 10u, 135u}) {
        for (std::size_t n : {1u, 2u, 3u, 4u, 11u, 200u}) {
            CAPTURE(items);
            CAPTURE(n);
            std::size_t next = 0, smallest = items, largest = 0;
            for (std::size_t k = 0; k < n; ++k) {
                const auto [begin, end] = sequence::shardBounds(items, {k, n});
                CHECK(begin == next);
                CHECK(end >= begin);
                smallest = std::min(smallest, end - begin);
                largest = std::max(largest, end - begin);
                next = end;
            }
            CHECK(next == items);
            CHECK(largest - smallest <= 1);
        }
    }
}

TEST_CASE("a shard is K/N with K from 0 below N") {
    const auto shard = sequence::parseShard("2/5");
    REQUIRE(shard);
    CHECK(shard->index == 2);
    CHECK(shard->count == 5);
    const auto errorOfShard = [](const char* text) {
        const auto bad = sequence::parseShard(text);
        REQUIRE_FALSE(bad);
        CHECK(bad.error().isBadInput());
        return bad.error().message;
    };
    CHECK_CONTAINS(errorOfShard("4/4"), "below N");
    CHECK_CONTAINS(errorOfShard("1/0"), "must be 1 to");
    for (const char* bad : {"x", "1", "-1/2", "1/2/3", "/2", "1/", "99999999999999999999/2"}) {
        CAPTURE(bad);
        CHECK_CONTAINS(errorOfShard(bad), "expected K/N");
    }
}

TEST_CASE("a frame list refuses numbers and steps beyond the largest frame a scene may have, so nothing overflows") {
    // The forms that once wrapped around f += step and named frame -9223372036854775808.
    CHECK_CONTAINS(errorOf("1-1:9223372036854775807", sequence::kLargestFrameNumber + 1), "a step goes up to 999999");
    CHECK_CONTAINS(errorOf("0-5:1000000"), "a step goes up to 999999");
    CHECK_CONTAINS(errorOf("0-9223372036854775807", sequence::kLargestFrameNumber + 1), "frame numbers go up to 999999");
    CHECK_CONTAINS(errorOf("9223372036854775807"), "frame numbers go up to 999999");
    for (const char* tooLarge : {"0-9223372036854775807", "1000000"}) {
        const auto unbounded = sequence::parseFrameList(tooLarge);
        REQUIRE_FALSE(unbounded);
        CHECK(unbounded.error().isBadInput());
        CHECK_CONTAINS(unbounded.error().message, "frame numbers go up to 999999");
    }
    // The largest step there is, on the largest range there is: the first frame only, none below it.
    CHECK(listOf("0-999999:999999", sequence::kLargestFrameNumber + 1) == std::vector<std::int64_t>{0, 999999});
    CHECK(listOf("5-999999:999999", sequence::kLargestFrameNumber + 1) == std::vector<std::int64_t>{5});
}

TEST_CASE("a frame list is the frames a plain expansion of its items gives, sorted, each once") {
    // Seeded items against a std::set filled one frame at a time.
    std::uint64_t state = 7;
    const auto next = [&](std::uint64_t n) {
        state = state * 6364136223846793005u + 1442695040888963407u;  // Knuth's MMIX LCG
        return (state >> 33) % n;
    };
    for (int round = 0; round < 200; ++round) {
        std::string text;
        std::set<std::int64_t> expected;
        const int items = 1 + int(next(6));
        for (int i = 0; i < items; ++i) {
            const std::int64_t a = std::int64_t(next(200)), b = a + std::int64_t(next(60)), step = 1 + std::int64_t(next(7));
            const int form = int(next(3));
            text += (i ? "," : "") + std::to_string(a) + (form ? "-" + std::to_string(b) : "") + (form == 2 ? ":" + std::to_string(step) : "");
            for (std::int64_t f = a; f <= (form ? b : a); f += form == 2 ? step : 1) expected.insert(f);
        }
        CAPTURE(text);
        CHECK(listOf(text, 300) == std::vector<std::int64_t>(expected.begin(), expected.end()));
        const auto ranges = sequence::selectFrameRanges(text, 300);
        REQUIRE(ranges);
        CHECK(sequence::framesOfRanges(*ranges) == std::vector<std::int64_t>(expected.begin(), expected.end()));
        CHECK(sequence::framesInRanges(*ranges) == std::int64_t(expected.size()));
        for (std::int64_t f = 0; f < 300; ++f) CHECK(sequence::rangesContain(*ranges, f) == (expected.count(f) == 1));
    }
}

TEST_CASE("a frame list's cost follows its text: a million-frame range repeated thousands of times is one range") {
    std::string text;
    for (int i = 0; i < 4000; ++i) text += (i ? "," : "") + std::string("0-999999");
    const auto ranges = sequence::selectFrameRanges(text, sequence::kLargestFrameNumber + 1);
    REQUIRE(ranges);
    CHECK(ranges->size() == 1);
    CHECK(ranges->front() == sequence::FrameRange{0, 999999});
    // Stepped items are expanded, so their total is bounded: 0-999999:2 names 500,000 frames, nine of them 4.5 million.
    std::string stepped;
    for (int i = 0; i < 9; ++i) stepped += (i ? "," : "") + std::string("0-999999:2");
    CHECK_CONTAINS(errorOf(stepped, sequence::kLargestFrameNumber + 1), "name more than 4000000 frames in all");
    std::string items;
    for (std::size_t i = 0; i <= sequence::kMaxFrameListItems; ++i) items += i ? ",1" : "1";
    CHECK_CONTAINS(errorOf(items), "at most 1000000 items");
}

TEST_CASE("frame ranges unite, and write as the list of frames they hold") {
    const std::vector<sequence::FrameRange> a{{0, 3}, {10, 12}}, b{{4, 5}, {11, 20}, {30, 30}};
    const auto both = sequence::uniteRanges(a, b);
    CHECK(both == std::vector<sequence::FrameRange>{{0, 5}, {10, 20}, {30, 30}});
    CHECK(sequence::rangeListText(both) == "0-5,10-20,30");
    CHECK(sequence::rangesOfFrames({1, 2, 3, 7}) == std::vector<sequence::FrameRange>{{1, 3}, {7, 7}});
}
