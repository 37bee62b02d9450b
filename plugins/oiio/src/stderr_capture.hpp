#pragma once
// What image libraries print while they decode a file, kept off the terminal.
//
// libpng prints "libpng error: ..." to stderr itself whenever OpenImageIO's
// error callback returns instead of jumping (png_default_error), which is on
// every damaged file; other decoders print their own lines. While a capture
// lives, file descriptor 2 points at an anonymous in-memory file and the text
// can be taken as a reason for the error. Captures are taken one at a time
// (a process has one stderr); versor's own messages are never printed while
// one is open, since it only wraps the decoding calls.
#include <mutex>
#include <string>

namespace versor::oiio::detail {

class StderrCapture {
public:
    StderrCapture();
    ~StderrCapture();
    StderrCapture(const StderrCapture&) = delete;
    StderrCapture& operator=(const StderrCapture&) = delete;

    /// Ends the capture (stderr is the terminal again) and returns what was
    /// printed, at most 4 KiB of it; later calls return "".
    std::string finish();

private:
    std::unique_lock<std::mutex> lock_;
    int saved_ = -1;    ///< the real stderr, while captured
    int capture_ = -1;  ///< the in-memory file stderr points at
};

}  // namespace versor::oiio::detail
