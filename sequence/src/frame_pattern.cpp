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

base::Result<std::vector<std::string>> clearFramesBeyond(const std::filesystem::path& folder, const FramePattern& pattern,
                                                         std::int64_t frameCount, bool clean, std::string_view patternText,
                                                         std::string_view patternOption, std::string_view cleanOption) {
    std::error_code ec;
    const auto tail = framesBeyond(folder, pattern, frameCount, ec);
    if (ec) return base::Error::system("cannot list " + base::printable(folder.string(), 4096) + ": " + ec.message());
    if (!tail.empty() && !clean) {
        std::string names;
        for (std::size_t i = 0; i < std::min<std::size_t>(tail.size(), 3); ++i) names += (i ? ", " : "") + tail[i].second;
        if (tail.size() > 3) names += ", ... " + tail.back().second;
        return base::Error::badInput("the output folder " + base::printable(folder.string(), 4096) + " holds " + std::to_string(tail.size()) +
                                     (tail.size() == 1 ? " frame" : " frames") + " of " + std::string(patternOption) + " " +
                                     base::printable(patternText, 200) + " beyond this scene's " + std::to_string(frameCount) +
                                     " (frames 0 to " + std::to_string(frameCount - 1) + "), left by a longer render: " +
                                     base::printable(names, 4096) + ". They would play after this render's frames; remove them, or run again with " +
                                     std::string(cleanOption) + " to remove them");
    }
    std::vector<std::string> removed;
    for (const auto& [frame, name] : tail) {
        std::error_code removeError;
        std::filesystem::remove(folder / name, removeError);
        if (removeError)
            return base::Error::system(std::string(cleanOption) + ": cannot remove " + base::printable(name, 300) + ": " + removeError.message());
        removed.push_back(name);
    }
    return removed;
}

}  // namespace versor::sequence
