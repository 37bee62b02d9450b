#include "ffmpeg_program.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "versor/base/file_access.hpp"

extern char** environ;

namespace versor::pictures::detail {

namespace {
constexpr const char* kPackage = "the Debian package ffmpeg";

std::string reason(int e) { return std::strerror(e); }

// The last lines of what ffmpeg printed, for a message.
std::string tailOf(int fd) {
    if (fd < 0) return "";
    std::string text;
    char buffer[4096];
    ::lseek(fd, 0, SEEK_SET);
    for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) {
        text.append(buffer, std::size_t(n));
        if (text.size() > 8192) text.erase(0, text.size() - 8192);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    const auto cut = text.size() > 600 ? text.rfind('\n', text.size() - 600) : std::string::npos;
    if (cut != std::string::npos) text = text.substr(cut + 1);
    return base::printable(text, 800);
}

int scratchFile() {
    char name[] = "/tmp/versor-ffmpeg-XXXXXX";
    const int fd = ::mkstemp(name);
    if (fd >= 0) ::unlink(name);
    return fd;
}
}  // namespace

std::string ffmpegEncoderFor(PreviewFormat format) {
    switch (format) {
        case PreviewFormat::Mp4: return "libx264";
        case PreviewFormat::WebM: return "libvpx-vp9";
        case PreviewFormat::Apng: return "apng";
        default: return "";
    }
}

std::optional<std::string> findFfmpeg() {
    if (const char* named = std::getenv("VERSOR_FFMPEG"); named && *named) {
        if (::access(named, X_OK) == 0) return std::string(named);
        return std::nullopt;
    }
    const char* path = std::getenv("PATH");
    std::stringstream folders(path ? path : "/usr/bin:/bin");
    for (std::string folder; std::getline(folders, folder, ':');) {
        if (folder.empty()) continue;
        const std::string candidate = folder + "/ffmpeg";
        std::error_code ec;
        if (std::filesystem::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    return std::nullopt;
}

std::optional<std::string> ffmpegEncoderProblem(const std::string& encoder) {
    const auto program = findFfmpeg();
    if (!program) {
        const char* named = std::getenv("VERSOR_FFMPEG");
        if (named && *named) return "VERSOR_FFMPEG names " + base::printable(named, 400) + ", which is not a program that can run";
        return "this preview is encoded by the ffmpeg program, which is not on PATH: install " + std::string(kPackage);
    }
    // `ffmpeg -encoders` lists one encoder a line: " V....D libx264   libx264 H.264 ...".
    auto process = startFfmpeg(*program, {"-hide_banner", "-loglevel", "error", "-encoders"}, -1);
    if (!process) return process.error().message;
    // Its list went to the error file too (startFfmpeg sends both there).
    ::close(process->input);
    process->input = -1;
    // A program that never exits cannot hold versor: bounded as a stalled encoder is.
    int status = 0;
    const double bound = encoderStallSeconds();
    for (const auto start = std::chrono::steady_clock::now();;) {
        const pid_t done = ::waitpid(process->pid, &status, WNOHANG);
        if (done == process->pid || (done < 0 && errno != EINTR)) break;
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > bound) {
            killFfmpeg(*process);
            return *program + " -encoders did not finish within " + std::to_string(int(std::ceil(bound))) +
                   " s and was stopped; is it ffmpeg? (VERSOR_ENCODER_TIMEOUT sets the bound)";
        }
        ::usleep(10'000);
    }
    std::string listing;
    ::lseek(process->errorFd, 0, SEEK_SET);
    char buffer[8192];
    for (ssize_t n; (n = ::read(process->errorFd, buffer, sizeof buffer)) > 0 && listing.size() < (1 << 20);)
        listing.append(buffer, std::size_t(n));
    ::close(process->errorFd);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return *program + " -encoders failed; is it ffmpeg? (install " + kPackage + ")";
    if (listing.find(" " + encoder + " ") == std::string::npos)
        return *program + " has no " + encoder + " encoder; install " + kPackage + " (Debian's is built with it)";
    return std::nullopt;
}

base::Result<FfmpegProcess> startFfmpeg(const std::string& program, const std::vector<std::string>& arguments, int outputFd) {
    int sockets[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0)
        return base::Error::system("cannot make a socket for ffmpeg: " + reason(errno));
    FfmpegProcess process;
    process.input = sockets[0];
    // Written without blocking, so a program that stops reading cannot hold
    // versor: sendAll waits in bounded steps.
    (void)::fcntl(sockets[0], F_SETFL, ::fcntl(sockets[0], F_GETFL) | O_NONBLOCK);
    process.errorFd = scratchFile();
    if (process.errorFd < 0) {
        const int e = errno;
        ::close(sockets[0]);
        ::close(sockets[1]);
        return base::Error::system("cannot make a scratch file for ffmpeg's messages: " + reason(e));
    }
    posix_spawn_file_actions_t actions;
    posix_spawnattr_t attributes;
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attributes);
    posix_spawn_file_actions_adddup2(&actions, sockets[1], 0);
    posix_spawn_file_actions_adddup2(&actions, process.errorFd, 1);
    posix_spawn_file_actions_adddup2(&actions, process.errorFd, 2);
    if (outputFd >= 0) posix_spawn_file_actions_adddup2(&actions, outputFd, 3);
    posix_spawnattr_setpgroup(&attributes, 0);
    // SIGPIPE and the others versor ignores stay ignored in the child only if
    // asked: give ffmpeg the default handlers.
    sigset_t defaults;
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGPIPE);
    sigaddset(&defaults, SIGINT);
    sigaddset(&defaults, SIGTERM);
    sigaddset(&defaults, SIGXFSZ);
    posix_spawnattr_setsigdefault(&attributes, &defaults);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
    std::vector<std::string> argv{program};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    std::vector<char*> pointers;
    for (std::string& a : argv) pointers.push_back(a.data());
    pointers.push_back(nullptr);
    const int e = ::posix_spawn(&process.pid, program.c_str(), &actions, &attributes, pointers.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    ::close(sockets[1]);
    if (e != 0) {
        ::close(process.input);
        ::close(process.errorFd);
        return base::Error::system("cannot run " + base::printable(program, 400) + ": " + reason(e) + " (install " + kPackage + ")");
    }
    return process;
}

double encoderStallSeconds() {
    if (const char* text = std::getenv("VERSOR_ENCODER_TIMEOUT"); text && *text) {
        char* end = nullptr;
        const double seconds = std::strtod(text, &end);
        if (end && *end == '\0' && seconds > 0 && seconds <= 86400) return seconds;
    }
    return 60;
}

namespace {
double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
bool stopRequested(const EncoderWatch& watch) { return watch.stop && watch.stop->load(); }
std::string secondsText(double seconds) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", seconds);
    return text;
}
}  // namespace

SendResult sendAll(int fd, const void* bytes, std::size_t size, const EncoderWatch& watch) {
    const auto* p = static_cast<const char*>(bytes);
    auto progress = std::chrono::steady_clock::now();
    while (size > 0) {
        if (stopRequested(watch)) return SendResult::Stopped;
        const ssize_t n = ::send(fd, p, size, MSG_NOSIGNAL | MSG_DONTWAIT);
        if (n > 0) {
            p += n;
            size -= std::size_t(n);
            progress = std::chrono::steady_clock::now();
            continue;
        }
        if (n < 0 && errno == EINTR) continue;
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
            // Waits in short steps, so a stop request is seen within 100 ms.
            if (secondsSince(progress) > watch.stallSeconds) return SendResult::Stalled;
            pollfd ready{fd, POLLOUT, 0};
            (void)::poll(&ready, 1, 100);
            continue;
        }
        return SendResult::Closed;
    }
    return SendResult::Sent;
}

std::optional<std::string> finishFfmpeg(FfmpegProcess& process, const EncoderWatch& watch) {
    if (process.input >= 0) ::close(process.input);
    process.input = -1;
    int status = 0;
    const auto start = std::chrono::steady_clock::now();
    for (;;) {
        const pid_t done = ::waitpid(process.pid, &status, WNOHANG);
        if (done == process.pid) break;
        if (done < 0 && errno != EINTR) break;
        if (stopRequested(watch) || secondsSince(start) > watch.stallSeconds) {
            const bool stopped = stopRequested(watch);
            killFfmpeg(process);
            if (stopped) return std::string("interrupted");
            return "ffmpeg did not finish within " + secondsText(watch.stallSeconds) +
                   " s of its last frame and was stopped (VERSOR_ENCODER_TIMEOUT sets the bound)";
        }
        ::usleep(10'000);
    }
    process.pid = -1;
    std::optional<std::string> problem;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        const std::string how = WIFEXITED(status) ? "exited with status " + std::to_string(WEXITSTATUS(status))
                                                  : "was stopped by signal " + std::to_string(WTERMSIG(status));
        const std::string said = tailOf(process.errorFd);
        problem = "ffmpeg " + how + (said.empty() ? std::string() : ": " + said);
    }
    ::close(process.errorFd);
    process.errorFd = -1;
    return problem;
}

void killFfmpeg(FfmpegProcess& process) {
    if (process.pid > 0) {
        ::kill(process.pid, SIGKILL);
        int status = 0;
        while (::waitpid(process.pid, &status, 0) < 0 && errno == EINTR) {
        }
    }
    if (process.input >= 0) ::close(process.input);
    if (process.errorFd >= 0) ::close(process.errorFd);
    process = {};
}

}  // namespace versor::pictures::detail
