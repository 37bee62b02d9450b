#include "versor/sequence/render_stamp.hpp"

#include <array>
#include <cstdio>
#include <utility>

#include "versor/base/content_hash.hpp"

namespace versor::sequence {

namespace {
constexpr std::string_view kVersion = "versor-stamp/1";

// The parts in the order text() writes them, with the words staleReason uses.
struct Part {
    std::string_view key;
    std::string RenderStamp::*member;
    std::string_view changed;
};
constexpr std::array<Part, 5> kParts{{
    {"scene", &RenderStamp::scene, "scene changed"},
    {"files", &RenderStamp::files, "a file the scene reads changed"},
    {"options", &RenderStamp::options, "options changed"},
    {"versor", &RenderStamp::versor, "versor version changed"},
    {"gl", &RenderStamp::gl, "GL renderer changed"},
}};
}  // namespace

std::string PixelOptions::text() const {
    return std::to_string(width) + "x" + std::to_string(height) + " samples=" + std::to_string(samples) + " format=" + format;
}

std::string RenderStamp::text() const {
    std::string out(kVersion);
    for (const Part& p : kParts) out += " " + std::string(p.key) + "=" + this->*p.member;
    return out;
}

std::optional<RenderStamp> RenderStamp::parse(std::string_view text) {
    if (text.substr(0, kVersion.size()) != kVersion) return std::nullopt;
    text.remove_prefix(kVersion.size());
    RenderStamp stamp;
    for (const Part& p : kParts) {
        const std::string prefix = " " + std::string(p.key) + "=";
        if (text.substr(0, prefix.size()) != prefix) return std::nullopt;
        text.remove_prefix(prefix.size());
        const std::string_view hash = text.substr(0, 32);
        if (!base::isHashText(hash)) return std::nullopt;
        stamp.*p.member = std::string(hash);
        text.remove_prefix(32);
    }
    if (!text.empty()) return std::nullopt;
    return stamp;
}

base::Result<RenderStamp> makeStamp(const scene::Scene& scene, const PixelOptions& options, const std::string& software,
                                    const GlIdentity& gl) {
    RenderStamp stamp;
    // The frame rate with the text: --fps draws other times from the same text.
    char rate[48];
    std::snprintf(rate, sizeof rate, "\n\x1f" "fps=%.17g", scene.output.fps);
    stamp.scene = base::hashBytes(scene.source + rate);
    // Each file's hash, in the order the scene read them: a file moved to
    // another path with the same bytes is the same input, and the scene's
    // text, hashed above, already says which paths it names.
    base::StreamingHash files;
    for (const std::filesystem::path& file : scene.inputFiles) {
        const auto hash = base::hashFile(file);
        if (!hash) return base::Error{hash.error().kind, "cannot hash a file the scene reads, for the render stamp: " + hash.error().message};
        files.update(*hash);
    }
    stamp.files = files.hex();
    stamp.options = base::hashBytes(options.text());
    stamp.versor = base::hashBytes(software);
    // Separated by a byte no GL string holds, so no two triples hash alike.
    stamp.gl = base::hashBytes(gl.backend + '\n' + gl.renderer + '\n' + gl.version);
    return stamp;
}

std::optional<std::string> staleReason(const RenderStamp& expected, const std::optional<RenderStamp>& found) {
    if (!found) return "no stamp";
    for (const Part& p : kParts)
        if (expected.*p.member != (*found).*p.member) return std::string(p.changed);
    return std::nullopt;
}

}  // namespace versor::sequence
