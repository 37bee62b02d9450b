#pragma once
// What tests share about files: a fresh folder for a test's files, and
// reading back what a test wrote (a file's bytes, a folder's names).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

#include "text_checks.hpp"  // contains(), for CHECK(contains(out, "..."))

namespace versor::test {

#ifdef VERSOR_TEST_OUTPUT_DIR
/// Where the test process keeps its files: VERSOR_TEST_OUTPUT_DIR (set by
/// each test target), in a folder of the GL backend's own when
/// VERSOR_BACKEND names one. CTest runs every render test once per backend,
/// side by side, and the same case on two backends must not share files.
inline std::filesystem::path scratchRoot() {
    std::filesystem::path root(VERSOR_TEST_OUTPUT_DIR);
    const char* backend = std::getenv("VERSOR_BACKEND");
    if (!backend || !*backend) return root;
    std::string folder = "on-";
    for (const char* c = backend; *c; ++c) folder += (*c >= 'a' && *c <= 'z') || *c == '-' ? *c : '_';
    return root / folder;
}

/// A fresh, empty folder in scratchRoot() for one test's files; distinct
/// test cases give distinct names.
inline std::filesystem::path scratchDirectory(const std::string& name) {
    const std::filesystem::path dir = scratchRoot() / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}
#endif

inline std::string bytesOf(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The names in `dir`, sorted.
inline std::vector<std::string> listing(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace versor::test
