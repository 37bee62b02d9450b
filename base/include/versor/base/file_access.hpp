#pragma once
// Which files a scene may read, and reading them within bounds.
//
// A scene is untrusted input (CI renders scenes from pull requests), and so
// is every file it names: a mesh, a glTF's buffers and images, a data file.
// By default a scene may read only files under its own folder, after every
// symlink is resolved; `--allow-read DIR` adds folders. Reads are bounded in
// size and refuse anything that is not a regular file (folders, devices,
// FIFOs), so /dev/zero or a named pipe can neither exhaust memory nor hang.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "versor/base/result.hpp"

namespace versor::base {

/// The folders a scene may read from. An empty policy allows nothing.
class ReadPolicy {
public:
    ReadPolicy() = default;
    /// Allows every file under `directory` (resolved to its canonical path).
    /// Fails (bad input) when the folder does not exist or is no folder.
    Status allow(const std::filesystem::path& directory);

    /// Resolves `written`, a path as a file wrote it, relative to `base` (the
    /// folder of the file that names it), following every symlink. Fails
    /// (bad input) when the file does not exist or lies outside the allowed
    /// folders. Every file resolved is recorded (resolvedFiles).
    Result<std::filesystem::path> resolve(const std::filesystem::path& base, const std::string& written) const;
    /// The canonical paths resolve() has returned, each once, in the order
    /// first resolved. Every file a scene reads passes through resolve(), so
    /// this is the list of what a render depends on beside the scene's text.
    const std::vector<std::filesystem::path>& resolvedFiles() const { return resolved_; }
    /// True when the canonical path `path` lies under an allowed folder.
    bool allows(const std::filesystem::path& canonicalPath) const;
    const std::vector<std::filesystem::path>& roots() const { return roots_; }

private:
    std::vector<std::filesystem::path> roots_;  ///< canonical
    // A record kept by a lookup, hence mutable; a policy serves one load, on one thread.
    mutable std::vector<std::filesystem::path> resolved_;
};

/// The most a single input file may hold; larger files are refused before
/// they are read.
inline constexpr std::size_t kMaxSceneFileBytes = 64u << 20;   ///< a TOML scene
inline constexpr std::size_t kMaxAssetFileBytes = 1024u << 20; ///< a mesh, buffer or image

/// Reads all of the regular file `path`, refusing folders, devices, FIFOs and
/// files over `maxBytes` without reading them. The final path component must
/// not be a symlink (resolve() has already followed them). The error says
/// why, never quoting the file's bytes: bad input for a file that is missing,
/// not a regular file or too large; a failure of the system when reading
/// it fails.
Result<std::string> readWholeFile(const std::filesystem::path& path, std::size_t maxBytes);

/// A regular file opened for reading in pieces, for inputs too large to
/// hold whole (a data file of millions of rows). Opened with the same
/// checks as readWholeFile, without the size limit.
class InputFile {
public:
    /// Fails, saying why, when `path` is not a regular file that can be
    /// opened (the kinds of readWholeFile).
    static Result<InputFile> open(const std::filesystem::path& path);
    InputFile(InputFile&& other) noexcept : fd_(other.fd_), size_(other.size_), path_(std::move(other.path_)) { other.fd_ = -1; }
    InputFile& operator=(InputFile&&) = delete;
    ~InputFile();

    /// Reads up to `size` bytes into `buffer`: the count read, 0 at the end
    /// of the file, or a failure of the system.
    Result<std::size_t> read(char* buffer, std::size_t size);
    /// The file's size when it was opened.
    std::uint64_t size() const { return size_; }

private:
    InputFile(int fd, std::filesystem::path path, std::uint64_t size) : fd_(fd), size_(size), path_(std::move(path)) {}
    int fd_ = -1;
    std::uint64_t size_ = 0;
    std::filesystem::path path_;
};

/// Text from a file made safe to print on a terminal, and in HTML or XML
/// once markup is escaped: anything but printable characters of valid UTF-8
/// (controls, C1 escapes, U+FFFE/U+FFFF, stray bytes) becomes \xNN, and at
/// most `maxLength` bytes are kept ("..." marks a cut).
std::string printable(std::string_view text, std::size_t maxLength = 200);

}  // namespace versor::base
