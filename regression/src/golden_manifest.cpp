#include "versor/regression/golden_manifest.hpp"

#include <charconv>
#include <sstream>
#include <vector>

#include "versor/base/content_hash.hpp"
#include "versor/image/image_writing.hpp"
#include "versor/sequence/frame_pattern.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/limits.hpp"

namespace versor::regression {

namespace fs = std::filesystem;

namespace {
constexpr int kFormat = 1;
constexpr std::size_t kMaxLine = 4096;

// A problem at a line and column of the manifest, thrown to the parser's top.
struct Bad {
    std::size_t line, column;
    std::string what;
};

// The words of a line split at single spaces, with the column each starts at.
struct Word {
    std::string_view text;
    std::size_t column;
};
std::vector<Word> wordsOf(std::string_view line, std::size_t lineNumber) {
    std::vector<Word> words;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= line.size(); ++i) {
        if (i < line.size() && line[i] != ' ') continue;
        if (i == start) throw Bad{lineNumber, i + 1, "expected one space between words"};
        words.push_back({line.substr(start, i - start), start + 1});
        start = i + 1;
    }
    return words;
}

std::int64_t wholeNumber(const Word& w, std::size_t line, std::int64_t low, std::int64_t high, std::string_view what) {
    std::int64_t value = 0;
    const auto [end, ec] = std::from_chars(w.text.data(), w.text.data() + w.text.size(), value);
    if (ec != std::errc() || end != w.text.data() + w.text.size() || value < low || value > high)
        throw Bad{line, w.column, "expected " + std::string(what) + ", a whole number from " + std::to_string(low) + " to " +
                                      std::to_string(high)};
    return value;
}
}  // namespace

std::string goldenManifestText(const GoldenManifest& m) {
    std::ostringstream out;
    out << "versor-goldens " << kFormat << "\nscene " << m.scene << "\nframe-count " << m.frameCount << "\npattern " << m.pattern
        << "\n";
    for (const auto& [frame, entry] : m.goldens) out << "golden " << frame << ' ' << entry.fileName << ' ' << entry.hash << "\n";
    return out.str();
}

base::Result<GoldenManifest> parseGoldenManifest(std::string_view text, const std::string& path) {
    GoldenManifest m;
    std::optional<sequence::FramePattern> pattern;
    try {
        if (text.size() > kMaxGoldenManifestBytes)
            throw Bad{1, 1, "a manifest of at most " + std::to_string(kMaxGoldenManifestBytes >> 20) + " MiB"};
        // The four header lines in order, then one line a golden.
        const char* header[] = {"versor-goldens", "scene", "frame-count", "pattern"};
        std::size_t lineNumber = 0, start = 0;
        while (start < text.size()) {
            const std::size_t end = text.find('\n', start);
            if (end == std::string_view::npos) throw Bad{lineNumber + 1, text.size() - start + 1, "expected the line to end with a line break"};
            const std::string_view line = text.substr(start, end - start);
            start = end + 1;
            ++lineNumber;
            if (line.size() > kMaxLine) throw Bad{lineNumber, kMaxLine + 1, "a line of at most " + std::to_string(kMaxLine) + " bytes"};
            for (std::size_t i = 0; i < line.size(); ++i)
                if (static_cast<unsigned char>(line[i]) < 0x20 || line[i] == 0x7f)
                    throw Bad{lineNumber, i + 1, "expected printable text (a control character is there)"};
            if (lineNumber == 2) {  // "scene NAME": a name may hold any printable text, spaces too
                if (line.substr(0, 6) != "scene " || line.size() == 6) throw Bad{lineNumber, 1, "expected \"scene\" and the scene's name"};
                m.scene = std::string(line.substr(6));
                continue;
            }
            const std::vector<Word> w = wordsOf(line, lineNumber);
            const std::string_view expected = lineNumber <= 4 ? header[lineNumber - 1] : "golden";
            if (w[0].text != expected) throw Bad{lineNumber, 1, "expected \"" + std::string(expected) + "\""};
            const std::size_t arity = lineNumber <= 4 ? 2 : 4;
            if (w.size() != arity)
                throw Bad{lineNumber, w.back().column, "expected " + std::to_string(arity - 1) + (arity == 2 ? " value" : " values") +
                                                           " after \"" + std::string(expected) + "\""};
            switch (lineNumber) {
                case 1:
                    if (wholeNumber(w[1], lineNumber, 0, 1 << 30, "the format") != kFormat)
                        throw Bad{lineNumber, w[1].column, "this versor reads golden manifests of format " + std::to_string(kFormat)};
                    break;
                case 3: m.frameCount = wholeNumber(w[1], lineNumber, 1, base::Limits::maxFrames, "the scene's frame count"); break;
                case 4:
                    m.pattern = std::string(w[1].text);
                    if (auto parsed = sequence::FramePattern::parse(m.pattern)) pattern = std::move(*parsed);
                    else throw Bad{lineNumber, w[1].column, "expected a frame pattern: " + parsed.error().message};
                    break;
                default: {
                    const std::int64_t frame = wholeNumber(w[1], lineNumber, 0, m.frameCount - 1, "a frame of the scene");
                    if (!m.goldens.empty() && frame <= m.goldens.rbegin()->first)
                        throw Bad{lineNumber, w[1].column, "expected frames in increasing order"};
                    if (w[2].text != pattern->fileName(frame))
                        throw Bad{lineNumber, w[2].column, "expected " + pattern->fileName(frame) + ", the pattern's name for frame " +
                                                               std::to_string(frame)};
                    if (!base::isHashText(w[3].text)) throw Bad{lineNumber, w[3].column, "expected 32 lower-case hex digits"};
                    m.goldens.emplace(frame, GoldenManifest::Entry{std::string(w[2].text), std::string(w[3].text)});
                }
            }
        }
        if (lineNumber < 4) throw Bad{lineNumber + 1, 1, "expected \"" + std::string(header[lineNumber]) + "\""};
    } catch (const Bad& b) {
        return base::Error::badInput(base::printable(path, 4096) + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                                     ": not a versor golden manifest: " + b.what);
    }
    return m;
}

base::Result<std::optional<GoldenManifest>> readGoldenManifest(const fs::path& folder) {
    const fs::path path = folder / kGoldenManifestName;
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(path, ec);
    if (status.type() == fs::file_type::not_found) return std::optional<GoldenManifest>();
    if (ec) return base::Error::system(base::printable(path.string(), 4096) + ": " + ec.message());
    if (status.type() != fs::file_type::regular)
        return base::Error::badInput(base::printable(path.string(), 4096) + " is not a regular file; versor reads only the file itself there");
    auto text = base::readWholeFile(path, kMaxGoldenManifestBytes);
    if (!text) return std::move(text).error();
    auto manifest = parseGoldenManifest(*text, path.string());
    if (!manifest) return std::move(manifest).error();
    return std::optional<GoldenManifest>(std::move(*manifest));
}

base::Status writeGoldenManifest(const fs::path& folder, const GoldenManifest& manifest) {
    if (base::Status written = base::replaceFile(folder / kGoldenManifestName, goldenManifestText(manifest)); !written)
        return base::Error{written.error().kind, "cannot write the golden manifest: " + written.error().message};
    return {};
}

}  // namespace versor::regression
