#pragma once
// Hashes of bytes and files, for render stamps and manifests.
//
// XXH3 with 128 bits (xxHash, Debian's libxxhash): a stamp or a manifest
// guards against accidents (a scene edited under the same name, a frame cut
// short, a copy gone wrong), not against someone who can write the output
// folder, who could rewrite the manifest as easily as a frame. So the hash
// need not be cryptographic, and XXH3 hashes at memory speed (tens of GB/s,
// against about 1-2 GB/s for SHA-256 on these machines), which keeps
// `versor verify` over ten thousand frames bound by the disk. 128 bits make
// an accidental collision beyond reach however many frames are hashed.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "versor/base/result.hpp"

namespace versor::base {

/// XXH3-128 of `bytes`, as 32 lower-case hex digits.
std::string hashBytes(std::string_view bytes);

/// A hash fed in pieces: the same digest as hashBytes of the pieces joined.
class StreamingHash {
public:
    StreamingHash();
    ~StreamingHash();
    StreamingHash(const StreamingHash&) = delete;
    StreamingHash& operator=(const StreamingHash&) = delete;
    void update(std::string_view bytes);
    /// 32 lower-case hex digits of everything fed so far.
    std::string hex() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

/// The hash of the regular file `path`, read in pieces (bounded memory
/// however large the file). Fails, naming the file and the reason, when it
/// cannot be read (the kinds of InputFile).
Result<std::string> hashFile(const std::filesystem::path& path);

/// True for 32 lower-case hex digits, the form of every hash above.
bool isHashText(std::string_view text);

}  // namespace versor::base
