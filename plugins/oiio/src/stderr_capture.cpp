#include "stderr_capture.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <iostream>

namespace versor::oiio::detail {

namespace {
std::mutex gStderrMutex;
constexpr std::size_t kMaxCapturedBytes = 4096;
}  // namespace

StderrCapture::StderrCapture() : lock_(gStderrMutex) {
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
    // The fuzzing build captures nothing: a sanitizer's report, or
    // libFuzzer's, made while a decoder runs must reach the real stderr.
    return;
#endif
    std::fflush(stderr);
    std::cerr.flush();
    capture_ = ::memfd_create("versor-stderr", MFD_CLOEXEC);
    if (capture_ < 0) capture_ = ::open("/dev/null", O_WRONLY | O_CLOEXEC);  // silence, at least
    if (capture_ < 0) return;
    saved_ = ::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 3);
    if (saved_ < 0 || ::dup2(capture_, STDERR_FILENO) < 0) {
        if (saved_ >= 0) ::close(saved_);
        ::close(capture_);
        saved_ = capture_ = -1;
    }
}

StderrCapture::~StderrCapture() { finish(); }

std::string StderrCapture::finish() {
    if (capture_ < 0) return "";
    std::fflush(stderr);
    std::cerr.flush();
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
    std::string text(kMaxCapturedBytes, '\0');
    const ssize_t n = ::pread(capture_, text.data(), text.size(), 0);  // fails on /dev/null: nothing to take
    text.resize(n > 0 ? std::size_t(n) : 0);
    ::close(capture_);
    saved_ = capture_ = -1;
    if (lock_.owns_lock()) lock_.unlock();
    return text;
}

}  // namespace versor::oiio::detail
