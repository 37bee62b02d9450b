#pragma once
// Runs the built `versor` binary and captures its exit status and output.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "test_files.hpp"  // scratchDirectory

namespace versor::test {

struct CommandResult {
    int status = -1;
    std::string out, err;
};

/// `arguments` are passed through the shell as written.
inline CommandResult runVersor(const std::string& arguments, const std::string& environment = "") {
    static int counter = 0;
    const std::filesystem::path errFile =
        std::filesystem::temp_directory_path() / ("versor-test-stderr-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    const std::string command = environment + " " + VERSOR_BINARY + " " + arguments + " 2>" + errFile.string();
    CommandResult result;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return result;
    std::array<char, 4096> buffer;
    std::size_t n;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.out.append(buffer.data(), n);
    const int raw = pclose(pipe);
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    std::ifstream err(errFile);
    std::ostringstream text;
    text << err.rdbuf();
    result.err = text.str();
    std::filesystem::remove(errFile);
    return result;
}


/// `err` without the progress lines a render prints to a stderr that is no
/// terminal every 5 s ("versor render: 1/4 frames, 0.0 fps, 0 s left"),
/// which a loaded machine may or may not reach: what is left is what a test
/// may expect to be empty.
inline std::string withoutProgress(const std::string& err) {
    std::istringstream lines(err);
    std::string line, kept;
    while (std::getline(lines, line)) {
        const bool progress = line.rfind("versor render: ", 0) == 0 && line.find(" frames, ") != std::string::npos &&
                              line.size() >= 7 && line.compare(line.size() - 7, 7, " s left") == 0;
        if (!progress) kept += line + "\n";
    }
    return kept;
}

inline void writeFile(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path) << text;
}

}  // namespace versor::test
