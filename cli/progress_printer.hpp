#pragma once
// Progress of a render: a bar on a terminal, a line every few seconds in a
// log (CI), and a summary at the end.
#include <string>

#include "versor/render/render_job.hpp"

namespace versor::cli {

class ProgressPrinter {
public:
    explicit ProgressPrinter(bool quiet);
    void update(const render::RenderProgress& progress);
    void finish(const render::RenderReport& report, const std::string& directory);
    /// Ends a bar line before an error is printed.
    void abandon();

private:
    bool quiet_, terminal_;
    double lastLine_ = 0;
    bool barShown_ = false;
};

}  // namespace versor::cli
