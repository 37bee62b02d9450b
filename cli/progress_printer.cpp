#include "progress_printer.hpp"

#include <unistd.h>

#include <cstdio>

namespace versor::cli {

namespace {
constexpr double kLogInterval = 5;  // seconds between lines when stderr is not a terminal

double rate(const render::RenderProgress& p) { return p.seconds > 0 ? double(p.written) / p.seconds : 0; }
}  // namespace

ProgressPrinter::ProgressPrinter(bool quiet) : quiet_(quiet), terminal_(::isatty(STDERR_FILENO) == 1) {}

void ProgressPrinter::update(const render::RenderProgress& p) {
    if (quiet_) return;
    const std::int64_t done = p.written + p.skipped;
    const double fps = rate(p);
    const double left = fps > 0 ? double(p.total - done) / fps : 0;
    if (terminal_) {
        constexpr int kWidth = 30;
        const int filled = p.total ? int(kWidth * done / p.total) : kWidth;
        std::fprintf(stderr, "\r[%.*s%*s] %lld/%lld frames  %.1f fps  %.0f s left ", filled,
                     "##############################", kWidth - filled, "", static_cast<long long>(done),
                     static_cast<long long>(p.total), fps, left);
        std::fflush(stderr);
        barShown_ = true;
    } else if (p.seconds - lastLine_ >= kLogInterval) {
        lastLine_ = p.seconds;
        std::fprintf(stderr, "versor render: %lld/%lld frames, %.1f fps, %.0f s left\n", static_cast<long long>(done),
                     static_cast<long long>(p.total), fps, left);
    }
}

void ProgressPrinter::abandon() {
    if (barShown_) std::fputc('\n', stderr);
    barShown_ = false;
}

void ProgressPrinter::finish(const render::RenderReport& report, const std::string& directory) {
    abandon();
    if (quiet_) return;
    const render::RenderProgress& p = report.progress;
    std::printf("versor render: %lld frames in %.2f s (%.1f frames/s)", static_cast<long long>(p.written), p.seconds,
                rate(p));
    if (p.skipped) std::printf(", %lld already there", static_cast<long long>(p.skipped));
    // Frames --resume found but could not keep, and why: "3 re-rendered: scene changed".
    std::int64_t redrawn = 0;
    for (const auto& [why, count] : report.redrawn) redrawn += count;
    if (redrawn) {
        std::printf(", %lld re-rendered:", static_cast<long long>(redrawn));
        const char* separator = " ";
        for (const auto& [why, count] : report.redrawn) {
            if (report.redrawn.size() == 1) std::printf(" %s", why.c_str());
            else std::printf("%s%lld %s", separator, static_cast<long long>(count), why.c_str());
            separator = ", ";
        }
    }
    std::printf(", to %s/\n", directory.c_str());
}

}  // namespace versor::cli
