#pragma once
// Writing files so that they are whole or absent, and only where they were
// asked for.
//
// Every file versor writes (frames, goldens, difference images, reports) is
// written whole into a new file in its destination folder and then renamed
// over the final name. The new file is created exclusively (O_CREAT|O_EXCL|
// O_NOFOLLOW) under a name of the final name, the host name, the process id
// and 64 random bits, so nothing planted in the folder can redirect it, the
// shards of one render on several hosts never share a temporary name, and a
// name taken anyway is simply skipped. Every write and the close are checked,
// a full disk included, before the rename; rename() replaces whatever has the
// final name, a symlink included, and never writes through it. An existing
// file is never opened for writing, so a failure leaves it as it was.
//
// New files get the permissions the umask leaves of 0666, as with any tool.
// Nothing is synced to the disk: a crash can lose the newest files, never
// expose part of one under its final name, and `render --resume` redraws any
// frame that is not whole.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace versor::base {

/// Writes `bytes` as the file `path`, as above. Returns an error message
/// naming `path` with the system's reason, or nothing on success.
[[nodiscard]] std::optional<std::string> replaceFile(const std::filesystem::path& path, std::string_view bytes);

/// The start of the temporary names replaceFile uses for `finalName`:
/// ".versor-<final name>.<host>.<pid>."; 64 random bits and ".tmp" follow.
std::string temporaryNamePrefix(const std::string& finalName);

/// A new empty file made as replaceFile makes its temporary file, open for
/// writing (O_CLOEXEC), for writers that cannot hand over their bytes at
/// once (a preview an encoder writes as it goes).
struct TemporaryFile {
    int fd = -1;
    std::filesystem::path path;
};

/// A temporary file beside `path` (in its folder, named for it). Empty, with
/// `error` naming `path` and the system's reason, when there is none.
std::optional<TemporaryFile> createTemporaryFile(const std::filesystem::path& path, std::string& error);

/// Renames a finished temporary file over `path`; removes it and returns
/// the reason when that fails.
[[nodiscard]] std::optional<std::string> publishTemporaryFile(const std::filesystem::path& temporary,
                                                              const std::filesystem::path& path);

/// Why a folder cannot take files.
struct FolderProblem {
    std::string message;
    /// The path names something that is not a folder: the user's to fix (bad
    /// input) rather than a failure of the system.
    bool badPath = false;
};

/// Creates `folder` and its parents as needed and proves it takes new files
/// the way replaceFile makes them (a probe file created, written, closed and
/// removed), so a bad destination fails before any work is done. `role`
/// names the folder in messages: "output folder", "golden folder".
[[nodiscard]] std::optional<FolderProblem> prepareOutputFolder(const std::filesystem::path& folder, std::string_view role);

/// A new folder under the system's temporary folder ($TMPDIR, else /tmp),
/// named `prefix` and random characters, that only this user may enter.
/// Empty, with `error` saying why, when there is none to be had.
std::optional<std::filesystem::path> makeScratchFolder(const std::string& prefix, std::string& error);

}  // namespace versor::base
