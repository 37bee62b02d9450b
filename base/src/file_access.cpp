#include "versor/base/file_access.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>

namespace versor::base {

namespace fs = std::filesystem;

namespace {
bool isUnder(const fs::path& path, const fs::path& root) {
    auto p = path.begin();
    for (auto r = root.begin(); r != root.end(); ++r, ++p) {
        if (r->empty()) continue;  // the trailing "" of "/a/b/"
        if (p == path.end() || *p != *r) return false;
    }
    return true;
}

std::string listOf(const std::vector<fs::path>& roots) {
    std::string out;
    for (const fs::path& r : roots) out += (out.empty() ? "" : ", ") + r.string();
    return out.empty() ? "none" : out;
}
}  // namespace

Status ReadPolicy::allow(const fs::path& directory) {
    std::error_code ec;
    const fs::path canonical = fs::canonical(directory.empty() ? fs::path(".") : directory, ec);
    if (ec) return Error::badInput("cannot allow reading from " + printable(directory.string()) + ": " + ec.message());
    if (!fs::is_directory(canonical, ec))
        return Error::badInput("cannot allow reading from " + printable(directory.string()) + ": not a folder");
    roots_.push_back(canonical);
    return {};
}

bool ReadPolicy::allows(const fs::path& canonicalPath) const {
    for (const fs::path& root : roots_)
        if (isUnder(canonicalPath, root)) return true;
    return false;
}

Result<fs::path> ReadPolicy::resolve(const fs::path& base, const std::string& written) const {
    if (written.empty()) return Error::badInput("the path is empty");
    if (written.find('\0') != std::string::npos) return Error::badInput("the path contains a NUL character");
    const fs::path joined = fs::path(written).is_absolute() ? fs::path(written) : base / written;
    std::error_code ec;
    const fs::path canonical = fs::canonical(joined, ec);
    if (ec) return Error::badInput("cannot open " + printable(joined.lexically_normal().string()) + ": " + ec.message());
    if (!allows(canonical))
        return Error::badInput(printable(written) + " is " + printable(canonical.string()) +
                               ", outside the folders this scene may read (" + printable(listOf(roots_)) +
                               "); pass --allow-read DIR to allow another folder");
    if (std::find(resolved_.begin(), resolved_.end(), canonical) == resolved_.end()) resolved_.push_back(canonical);
    return canonical;
}

namespace {
// An open regular file and its size.
struct OpenFile {
    int fd = -1;
    std::uint64_t size = 0;
};

// Whether a failed open() is the path's fault (missing, a folder, a symlink,
// not ours to read) rather than the system's (no descriptors, no memory).
Error::Kind kindOfOpenFailure(int error) {
    switch (error) {
    case ENOENT: case ENOTDIR: case ELOOP: case EACCES: case EPERM: case EISDIR: case ENAMETOOLONG: case ENXIO:
        return Error::Kind::BadInput;
    default:
        return Error::Kind::System;
    }
}

// Opens `path` for reading if it is a regular file: O_NONBLOCK so opening a
// FIFO cannot wait for a writer, O_NOFOLLOW so a symlink planted after
// resolve() is refused rather than followed.
Result<OpenFile> openRegularFile(const fs::path& path, std::size_t maxBytes) {
    const std::string shown = printable(path.string());
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK | O_NOFOLLOW);
    if (fd < 0) {
        const int e = errno;
        return Error{kindOfOpenFailure(e), "cannot open " + shown + ": " + std::strerror(e)};
    }
    struct stat info {};
    Error error;
    if (::fstat(fd, &info) != 0) error = Error::system("cannot read " + shown + ": " + std::strerror(errno));
    else if (S_ISDIR(info.st_mode)) error = Error::badInput(shown + " is a folder, not a file");
    else if (!S_ISREG(info.st_mode)) error = Error::badInput(shown + " is not a regular file (a device, pipe or socket)");
    else if (std::uint64_t(info.st_size) > maxBytes)
        error = Error::badInput(shown + " has " + std::to_string(info.st_size) + " bytes; at most " +
                                std::to_string(maxBytes) + " are read");
    else
        return OpenFile{fd, std::uint64_t(info.st_size)};
    ::close(fd);
    return error;
}

Result<std::size_t> readSome(int fd, char* buffer, std::size_t size, const fs::path& path) {
    for (;;) {
        const ssize_t n = ::read(fd, buffer, size);
        if (n >= 0) return std::size_t(n);
        if (errno == EINTR) continue;
        return Error::system("cannot read " + printable(path.string()) + ": " + std::strerror(errno));
    }
}
}  // namespace

Result<std::string> readWholeFile(const fs::path& path, std::size_t maxBytes) {
    Result<OpenFile> file = openRegularFile(path, maxBytes);
    if (!file) return std::move(file).error();
    std::string bytes(std::size_t(file->size), '\0');
    std::size_t done = 0;
    while (done < bytes.size()) {
        const Result<std::size_t> n = readSome(file->fd, bytes.data() + done, bytes.size() - done, path);
        if (!n) {
            ::close(file->fd);
            return n.error();
        }
        if (*n == 0) break;  // the file shrank while it was read
        done += *n;
    }
    ::close(file->fd);
    bytes.resize(done);
    return bytes;
}

Result<InputFile> InputFile::open(const fs::path& path) {
    Result<OpenFile> file = openRegularFile(path, std::numeric_limits<std::size_t>::max());
    if (!file) return std::move(file).error();
    return InputFile(file->fd, path, file->size);
}

InputFile::~InputFile() {
    if (fd_ >= 0) ::close(fd_);
}

Result<std::size_t> InputFile::read(char* buffer, std::size_t size) { return readSome(fd_, buffer, size, path_); }

std::string printable(std::string_view text, std::size_t maxLength) {
    // Every byte that is not part of a printable character of valid UTF-8
    // (RFC 3629: no overlong forms, nothing above U+10FFFF) becomes \xNN:
    // C0 controls (newlines too), DEL, C1 controls (U+0080 to U+009F, which
    // terminals may obey as escapes), surrogates, U+FFFE and U+FFFF (which
    // XML 1.0 allows nowhere, not even as a character reference), and bytes
    // that are not UTF-8. The result is safe on a terminal, and in HTML and
    // XML once markup characters are escaped.
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string out;
    const auto hex = [&](unsigned char b) {
        out += "\\x";
        out += kDigits[b >> 4];
        out += kDigits[b & 15];
    };
    const std::size_t n = std::min(text.size(), maxLength);
    for (std::size_t i = 0; i < n;) {
        const auto lead = static_cast<unsigned char>(text[i]);
        if (lead < 0x80) {
            if (lead < 0x20 || lead == 0x7f) hex(lead);
            else out += char(lead);
            ++i;
            continue;
        }
        const std::size_t length = lead >= 0xc2 && lead <= 0xdf   ? 2
                                   : lead >= 0xe0 && lead <= 0xef ? 3
                                   : lead >= 0xf0 && lead <= 0xf4 ? 4
                                                                  : 0;
        char32_t code = length == 2 ? lead & 0x1f : length == 3 ? lead & 0x0f : lead & 0x07;
        bool valid = length != 0 && i + length <= n;
        for (std::size_t k = 1; valid && k < length; ++k) {
            const auto next = static_cast<unsigned char>(text[i + k]);
            valid = (next & 0xc0) == 0x80;
            code = (code << 6) | (next & 0x3f);
        }
        valid = valid && !(length == 3 && code < 0x800) && !(length == 4 && (code < 0x10000 || code > 0x10ffff)) &&
                !(code >= 0xd800 && code <= 0xdfff) && code != 0xfffe && code != 0xffff && !(code >= 0x80 && code <= 0x9f);
        if (!valid) {
            hex(lead);  // this byte alone; the next is looked at afresh
            ++i;
            continue;
        }
        out.append(text.substr(i, length));
        i += length;
    }
    if (text.size() > maxLength) out += "...";
    return out;
}

}  // namespace versor::base
