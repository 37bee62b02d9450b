#include "versor/base/safe_files.hpp"

#include <fcntl.h>
#include <sys/random.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <system_error>

#include "versor/base/file_access.hpp"

namespace versor::base {

namespace fs = std::filesystem;

namespace {
constexpr std::size_t kShownPathBytes = 4096;

std::string shown(const fs::path& p) { return base::printable(p.string(), kShownPathBytes); }

std::string reason(int error) { return std::generic_category().message(error); }

// 64 random bits as 16 hex digits: unpredictable, and unique across the
// processes and hosts that may share a folder (O_EXCL settles a collision).
std::string randomName() {
    std::uint64_t bits = 0;
    if (::getrandom(&bits, sizeof bits, 0) != ssize_t(sizeof bits)) {
        std::random_device device;  // getrandom(2) is missing before Linux 3.17
        bits = (std::uint64_t(device()) << 32) ^ device();
    }
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(bits));
    return text;
}

// This host's name, reduced to characters safe in a file name. Shards of one
// render on several hosts share an output folder; the host, the process and
// the final name in each temporary name say whose a leftover file is.
const std::string& hostName() {
    static const std::string name = [] {
        char buffer[256] = {};
        std::string out;
        if (::gethostname(buffer, sizeof buffer - 1) == 0)
            for (const char* c = buffer; *c && *c != '.' && out.size() < 64; ++c)  // the short name: the domain adds length
                if (std::isalnum(static_cast<unsigned char>(*c)) || *c == '-' || *c == '_') out += *c;
        return out.empty() ? std::string("host") : out;
    }();
    return name;
}
}  // namespace

std::string temporaryNamePrefix(const std::string& finalName) {
    constexpr std::size_t kNameBytes = 96;  // with the rest, well within a file name's 255 bytes
    return ".versor-" + finalName.substr(0, kNameBytes) + "." + hostName() + "." + std::to_string(::getpid()) + ".";
}

namespace {
struct NewFile {
    int fd = -1;
    fs::path path;
};

// A new, empty file in `folder` that no other process could have made or
// redirected; the error's message is the system's reason alone. Its name
// holds `finalName` (cut to fit), the host, the process id and 64 random bits:
// unique across the hosts sharing a folder, and unpredictable.
Result<NewFile> createNewFile(const fs::path& folder, const std::string& finalName) {
    constexpr int kAttempts = 16;
    const std::string prefix = temporaryNamePrefix(finalName);
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
        const fs::path path = folder / (prefix + randomName() + ".tmp");
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC | O_NOCTTY, 0666);
        if (fd >= 0) return NewFile{fd, path};
        if (errno != EEXIST) return Error::system(reason(errno));
    }
    return Error::system("every temporary name tried was already taken");
}

// Writes all of `bytes`; 0 or the errno of the failure (ENOSPC, EDQUOT, EFBIG, EIO).
int writeAll(int fd, std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd, bytes.data(), bytes.size());
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return errno;
        if (n == 0) return EIO;  // no progress and no reason: do not spin
        bytes.remove_prefix(std::size_t(n));
    }
    return 0;
}

// Writes `bytes` into a new file and closes it; the errno of the first
// failure, or 0. Network file systems report a failed write at close().
int writeAndClose(const NewFile& file, std::string_view bytes) {
    int error = writeAll(file.fd, bytes);
    if (::close(file.fd) != 0 && error == 0) error = errno;
    return error;
}
}  // namespace

Status replaceFile(const fs::path& path, std::string_view bytes) {
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    const Result<NewFile> file = createNewFile(folder, path.filename().string());
    if (!file) return Error::system("cannot write " + shown(path) + ": " + file.error().message);
    if (const int e = writeAndClose(*file, bytes)) {
        ::unlink(file->path.c_str());
        return Error::system("cannot write " + shown(path) + ": " + reason(e));
    }
    if (::rename(file->path.c_str(), path.c_str()) != 0) {
        const int e = errno;
        ::unlink(file->path.c_str());
        return Error::system("cannot put the finished file in place as " + shown(path) + ": " + reason(e));
    }
    return {};
}

Result<TemporaryFile> createTemporaryFile(const fs::path& path) {
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    const Result<NewFile> file = createNewFile(folder, path.filename().string());
    if (!file) return Error::system("cannot write " + shown(path) + ": " + file.error().message);
    return TemporaryFile{file->fd, file->path};
}

Status publishTemporaryFile(const fs::path& temporary, const fs::path& path) {
    if (::rename(temporary.c_str(), path.c_str()) != 0) {
        const int e = errno;
        ::unlink(temporary.c_str());
        return Error::system("cannot put the finished file in place as " + shown(path) + ": " + reason(e));
    }
    return {};
}

Status prepareOutputFolder(const fs::path& folder, std::string_view role) {
    const std::string named = std::string(role) + " " + shown(folder);
    std::error_code ec;
    const fs::file_status link = fs::symlink_status(folder, ec);
    if (!ec && fs::exists(link)) {
        const fs::file_status target = fs::status(folder, ec);
        if (fs::is_symlink(link) && (ec || !fs::exists(target)))
            return Error::badInput("the " + named + " is a symlink to nothing");
        if (!ec && !fs::is_directory(target)) return Error::badInput("the " + named + " is a file, not a folder");
    }
    fs::create_directories(folder, ec);
    if (ec) return Error::system("cannot create the " + named + ": " + ec.message());
    const Result<NewFile> probe = createNewFile(folder, "probe");
    if (!probe) return Error::system("cannot write into the " + named + ": " + probe.error().message);
    const int e = writeAndClose(*probe, "x");
    ::unlink(probe->path.c_str());
    if (e) return Error::system("cannot write into the " + named + ": " + reason(e));
    return {};
}

Result<fs::path> makeScratchFolder(const std::string& prefix) {
    std::error_code ec;
    const fs::path temporary = fs::temp_directory_path(ec);
    if (ec) {
        const char* variable = std::getenv("TMPDIR");
        return Error::system("the temporary folder " +
                             (variable ? "TMPDIR=" + base::printable(variable, kShownPathBytes) : std::string("/tmp")) +
                             " is unusable: " + ec.message());
    }
    // mkdtemp(3): a new folder, mode 0700, with a random name it makes exclusively.
    std::string name = (temporary / (prefix + "-XXXXXX")).string();
    if (!::mkdtemp(name.data()))
        return Error::system("cannot make a folder in the temporary folder " + shown(temporary) + ": " + reason(errno));
    return fs::path(name);
}

}  // namespace versor::base
