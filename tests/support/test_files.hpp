#pragma once
// What tests share about files: a fresh folder for a test's files, and
// reading back what a test wrote (a file's bytes, a folder's names).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace versor::test {

#ifdef VERSOR_TEST_OUTPUT_DIR
/// A fresh, empty folder under the build tree (VERSOR_TEST_OUTPUT_DIR, set by
/// each test target) for one test's files.
inline std::filesystem::path scratchDirectory(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(VERSOR_TEST_OUTPUT_DIR) / name;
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
