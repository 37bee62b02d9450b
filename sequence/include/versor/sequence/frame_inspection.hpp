#pragma once
// What is on disk under a frame's name: whether it is a whole image, its
// size, its stamp and the hash of its bytes. `render --resume` decides from
// this whether to keep a frame; `versor verify` whether a sequence is whole.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "versor/sequence/manifest.hpp"
#include "versor/sequence/render_stamp.hpp"

namespace versor::sequence {

struct FrameOnDisk {
    bool exists = false;    ///< something has the frame's name (a file, a symlink, a folder)
    std::string problem;    ///< why it is not a whole image (versor's words, naming the path); empty when it is
    int width = 0, height = 0, channels = 0;
    std::optional<RenderStamp> stamp;  ///< from its "versor:stamp" attribute; empty when absent or malformed
    std::string frameAttribute;        ///< its "versor:frame" attribute, as stored
    std::uint64_t bytes = 0;           ///< the file's size
    std::string hash;                  ///< hashBytes of the file's bytes
    bool whole() const { return exists && problem.empty(); }
};

/// Whether frames of `extension` (".png") carry their stamp and frame number
/// inside: PNG and OpenEXR as their own attributes; TIFF, JPEG and TGA in
/// ImageDescription. Frames of any other format (WebP, GIF) hold no text; verify
/// and --resume take a file whose size and content hash match the manifest's
/// record of the frame as carrying that manifest's stamp.
bool formatHoldsStamp(const std::string& extension);

/// The channels a frame of `extension` written with `channels` decodes to:
/// the same, but 4 for GIF, whose reader gives every frame alpha (its palette
/// may hold a transparent entry).
int decodedChannels(const std::string& extension, int channels);

/// `disk` with the stamp and frame number of `record` (an earlier manifest's,
/// whose stamp is `recordedStamp`) when its format holds none and its bytes
/// are that record's: the content hash stands in for the stamp.
void takeStampFromRecord(FrameOnDisk& disk, const std::string& extension, std::int64_t frame, const std::string& fileName,
                         const std::vector<FrameRecord>& records, const std::string& recordedStamp);

/// Reads the file at `path` (a symlink there is not a frame), hashes its
/// bytes and decodes every pixel. Never throws for a damaged file: that is
/// `problem`.
FrameOnDisk inspectFrame(const std::string& path);

/// Why the frame on disk is not frame `frame` as drawn with `expected` at
/// this size and channel count ("damaged", "scene changed", ...; see
/// staleReason), or nothing when it is.
std::optional<std::string> frameMismatch(const FrameOnDisk& disk, std::int64_t frame, const RenderStamp& expected,
                                         int width, int height, int channels);

}  // namespace versor::sequence
