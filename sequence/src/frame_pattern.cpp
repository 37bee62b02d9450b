#include "versor/image/image_writing.hpp"
#include "versor/sequence/frame_pattern.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string_view>

#include "versor/image/image_library.hpp"
#include "versor/base/content_hash.hpp"
#include "versor/image/image_file.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/limits.hpp"

namespace versor::sequence {

namespace {
constexpr std::size_t kMaxFileNameBytes = 255;
}  // namespace

base::Result<FramePattern> FramePattern::parse(const std::string& pattern) {
    if (pattern.find('#') == std::string::npos)
        return base::Error::badInput("the pattern \"" + base::printable(pattern) + "\" has no # for the frame number (e.g. frame_####.png)");
    if (pattern.find('/') != std::string::npos)
        return base::Error::badInput("the pattern \"" + base::printable(pattern) + "\" names a folder; give the folder with -o and a file name here");
    if (base::printable(pattern, pattern.size()) != pattern)
        return base::Error::badInput("the pattern \"" + base::printable(pattern) + "\" holds a control character or bytes that are not UTF-8; "
                                     "frame names are written into the manifest, which is UTF-8 text");
    const auto dot = pattern.rfind('.');
    if (dot == std::string::npos || dot + 1 == pattern.size() || pattern.find('#', dot) != std::string::npos)
        return base::Error::badInput("the pattern \"" + base::printable(pattern) + "\" has no file extension to choose the image format (e.g. .png)");
    FramePattern p;
    p.pattern_ = pattern;
    // Every name must fit in a directory entry (NAME_MAX, 255 bytes on
    // Linux file systems); the last frame a scene may have makes the longest.
    const std::size_t longest = p.fileName(base::Limits::maxFrames - 1).size();
    if (longest > kMaxFileNameBytes)
        return base::Error::badInput("the pattern \"" + base::printable(pattern) + "\" makes file names of up to " + std::to_string(longest) +
                                     " bytes; a file name may have at most " + std::to_string(kMaxFileNameBytes));
    p.extension_ = pattern.substr(dot);
    std::transform(p.extension_.begin(), p.extension_.end(), p.extension_.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return p;
}

std::string FramePattern::fileName(std::int64_t frame) const {
    std::string out;
    for (std::size_t i = 0; i < pattern_.size();) {
        if (pattern_[i] != '#') {
            out += pattern_[i++];
            continue;
        }
        std::size_t run = 0;
        while (i + run < pattern_.size() && pattern_[i + run] == '#') ++run;
        std::string number = std::to_string(frame);
        if (number.size() < run) number.insert(0, run - number.size(), '0');
        out += number;
        i += run;
    }
    return out;
}

std::optional<std::int64_t> FramePattern::frameOf(std::string_view name) const {
    // The text before the first run of '#' is the name's; the number starts
    // there, and is one of the digit strings from that point (a literal digit
    // may follow the run), each tried by making its name again.
    const std::size_t at = pattern_.find('#');
    std::size_t run = 0;
    while (at + run < pattern_.size() && pattern_[at + run] == '#') ++run;
    if (name.size() < at + run || name.compare(0, at, pattern_, 0, at) != 0) return std::nullopt;
    std::int64_t frame = 0;
    for (std::size_t i = at; i < name.size() && i - at < 18 && std::isdigit(static_cast<unsigned char>(name[i])); ++i) {
        frame = frame * 10 + (name[i] - '0');
        if (i + 1 - at >= run && fileName(frame) == name) return frame;
    }
    return std::nullopt;
}

std::vector<std::pair<std::int64_t, std::string>> framesBeyond(const std::filesystem::path& folder, const FramePattern& pattern,
                                                               std::int64_t frameCount, std::error_code& ec) {
    std::vector<std::pair<std::int64_t, std::string>> tail;
    for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        const auto frame = pattern.frameOf(name);
        std::error_code typeError;
        if (frame && *frame >= frameCount && !it->is_directory(typeError)) tail.emplace_back(*frame, name);
    }
    std::sort(tail.begin(), tail.end());
    return tail;
}

}  // namespace versor::sequence
