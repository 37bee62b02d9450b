#pragma once
#include <string>

#include <doctest/doctest.h>

#include "quat_test_support.hpp"
#include "versor/scene/animation.hpp"
#include "versor/io/scene_loader.hpp"

namespace versor::test {

inline io::LoadResult loadText(const std::string& text) { return io::loadSceneText(text, "test.toml", "."); }

/// Every message of a load, one a line, for CHECKs on their text.
inline std::string messages(const io::LoadResult& r) {
    std::string out;
    for (const auto& d : r.diagnostics.all()) out += base::format(d) + "\n";
    return out;
}

/// Loads text that must be valid; fails the test with its messages if not.
inline scene::Scene loadValid(const std::string& text) {
    auto r = loadText(text);
    INFO(messages(r));
    REQUIRE(r.scene);
    return std::move(*r.scene);
}

}  // namespace versor::test
