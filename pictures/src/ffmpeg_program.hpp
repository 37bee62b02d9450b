#pragma once
// The `ffmpeg` program (Debian package ffmpeg) as versor runs it: found on
// PATH (or named by VERSOR_FFMPEG), asked for its encoders, and started
// with its standard input on a socket versor writes raw frames into.
//
// versor runs the program rather than linking libavcodec/libavformat: the
// libraries would add some hundred shared objects to every start of versor,
// previews or not (docs/pictures.md has the figures), while the program
// costs one process for the renders that ask for a video.
#include <atomic>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

#include "versor/base/result.hpp"
#include "versor/pictures/preview.hpp"

namespace versor::pictures::detail {

/// ffmpeg's name for the encoder of `format` ("libx264", "libvpx-vp9", "apng").
std::string ffmpegEncoderFor(PreviewFormat format);

/// The program to run: VERSOR_FFMPEG if set, else "ffmpeg" found on PATH;
/// empty when there is none.
std::optional<std::string> findFfmpeg();

/// Why `encoder` cannot be used (no ffmpeg, or an ffmpeg built without
/// it), naming the Debian package; nothing when it can.
std::optional<std::string> ffmpegEncoderProblem(const std::string& encoder);

/// A running ffmpeg whose standard input is `input` (a socket, written
/// with send(MSG_NOSIGNAL) so a program that died is an error, never a
/// SIGPIPE), its standard error going to a file, and `outputFd` as its fd 3.
struct FfmpegProcess {
    pid_t pid = -1;
    int input = -1;
    int errorFd = -1;  ///< what ffmpeg printed, to quote when it fails
};

/// Starts `program` with `arguments` in a process group of its own, so a
/// Ctrl-C at the terminal stops versor, which then stops ffmpeg, rather
/// than both at once. Fails (the system's failure: no socket, no scratch
/// file, a program that cannot be run) saying why.
base::Result<FfmpegProcess> startFfmpeg(const std::string& program, const std::vector<std::string>& arguments, int outputFd);

/// What bounds a wait on the encoder: a stop request (SIGINT or SIGTERM to
/// versor), and the longest it may go without taking data or, its input
/// closed, without exiting.
struct EncoderWatch {
    const std::atomic<bool>* stop = nullptr;
    double stallSeconds = 60;
};

/// The stall bound: VERSOR_ENCODER_TIMEOUT (seconds) if set to a positive
/// number, else 60.
double encoderStallSeconds();

enum class SendResult { Sent, Closed, Stalled, Stopped };

/// Writes all of `bytes` to the process: Closed when it has stopped
/// reading, Stalled when it took nothing for watch.stallSeconds, Stopped on
/// a stop request. `fd` is non-blocking (startFfmpeg makes it so).
SendResult sendAll(int fd, const void* bytes, std::size_t size, const EncoderWatch& watch);

/// Closes the input, waits for the process and returns why it failed (its
/// exit status and the last lines it printed; a stop request; no exit within
/// watch.stallSeconds, when it is killed), or nothing when it exited 0.
std::optional<std::string> finishFfmpeg(FfmpegProcess& process, const EncoderWatch& watch);

/// Stops the process (SIGKILL) and waits for it.
void killFfmpeg(FfmpegProcess& process);

}  // namespace versor::pictures::detail
