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

#include "versor/base/result.hpp"

namespace versor::base {

/// Writes `bytes` as the file `path`, as above. Fails (the system) with a
/// message naming `path` and the system's reason.
Status replaceFile(const std::filesystem::path& path, std::string_view bytes);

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

/// A temporary file beside `path` (in its folder, named for it). Fails (the
/// system) with a message naming `path` and the system's reason.
Result<TemporaryFile> createTemporaryFile(const std::filesystem::path& path);

/// Renames a finished temporary file over `path`; removes it and fails (the
/// system) with the reason when that fails.
Status publishTemporaryFile(const std::filesystem::path& temporary, const std::filesystem::path& path);

/// Creates `folder` and its parents as needed and proves it takes new files
/// the way replaceFile makes them (a probe file created, written, closed and
/// removed), so a bad destination fails before any work is done. `role`
/// names the folder in messages: "output folder", "golden folder". A path
/// that names something other than a folder is bad input (the user's to
/// fix); a folder that cannot be made or written is a failure of the system.
Status prepareOutputFolder(const std::filesystem::path& folder, std::string_view role);

/// A new folder under the system's temporary folder ($TMPDIR, else /tmp),
/// named `prefix` and random characters, that only this user may enter.
/// Fails (the system), saying why, when there is none to be had.
Result<std::filesystem::path> makeScratchFolder(const std::string& prefix);

}  // namespace versor::base
