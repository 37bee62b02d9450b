// Frame lists (--frames) and shards (--shard K/N): what a render farm hands
// versor and what versor makes of it.
#include <doctest/doctest.h>

#include <numeric>
#include <set>

#include "versor/scene/frames.hpp"

using namespace versor;

namespace {
std::vector<std::int64_t> listOf(std::string_view text, std::int64_t frameCount = 100) {
    std::string error;
    const auto frames = scene::selectFrameList(text, frameCount, error);
    REQUIRE_MESSAGE(frames, error);
    return *frames;
}
std::string errorOf(std::string_view text, std::int64_t frameCount = 100) {
    std::string error;
    CHECK_FALSE(scene::selectFrameList(text, frameCount, error));
    return error;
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
    CHECK(errorOf("0-10:0").find("a step of 1 or more") != std::string::npos);
    CHECK(errorOf("0-10:x").find("a step of 1 or more") != std::string::npos);
    CHECK(errorOf("5:2").find("a step needs a range") != std::string::npos);
    CHECK(errorOf("3,,4").find("expected a frame number") != std::string::npos);
    CHECK(errorOf("3,").find("expected a frame number") != std::string::npos);
    CHECK(errorOf("9-3").find("ends before it starts") != std::string::npos);
    CHECK(errorOf("0-100").find("the scene has frames 0 to 99") != std::string::npos);
    CHECK(errorOf("1,200").find("asked for 200") != std::string::npos);
}

TEST_CASE("a long list with repeats keeps each frame once") {
    std::string text;
    for (int i = 0; i < 5000; ++i) text += (i ? "," : "") + std::to_string(i % 10);
    CHECK(listOf(text, 10).size() == 10);
}

TEST_CASE("frameListText writes runs as ranges, and selectFrameList reads it back") {
    const std::vector<std::int64_t> frames{3, 7, 8, 9, 12, 14, 15};
    CHECK(scene::frameListText(frames) == "3,7-9,12,14-15");
    CHECK(listOf(scene::frameListText(frames)) == frames);
    CHECK(scene::frameListText({}).empty());
}

TEST_CASE("shards are contiguous, differ by at most one item and together take every item once") {
    for (std::size_t items : {0u, 1u, 7u, 10u, 135u}) {
        for (std::size_t n : {1u, 2u, 3u, 4u, 11u, 200u}) {
            CAPTURE(items);
            CAPTURE(n);
            std::size_t next = 0, smallest = items, largest = 0;
            for (std::size_t k = 0; k < n; ++k) {
                const auto [begin, end] = scene::shardBounds(items, {k, n});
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
    std::string error;
    const auto shard = scene::parseShard("2/5", error);
    REQUIRE(shard);
    CHECK(shard->index == 2);
    CHECK(shard->count == 5);
    CHECK_FALSE(scene::parseShard("4/4", error));
    CHECK(error.find("below N") != std::string::npos);
    CHECK_FALSE(scene::parseShard("1/0", error));
    CHECK(error.find("must be 1 to") != std::string::npos);
    for (const char* bad : {"x", "1", "-1/2", "1/2/3", "/2", "1/", "99999999999999999999/2"}) {
        CAPTURE(bad);
        CHECK_FALSE(scene::parseShard(bad, error));
        CHECK(error.find("expected K/N") != std::string::npos);
    }
}
