// Placeholders of `--golden-root`, expanded once the GL context says where
// the frames are drawn.
#include "versor/regression/golden_root.hpp"

#include <algorithm>
#include <cctype>

#include "versor/base/file_access.hpp"

namespace versor::regression {

base::Result<GoldenRootTemplate> GoldenRootTemplate::parse(std::string_view text) {
    GoldenRootTemplate t;
    std::string literal;
    const auto column = [&](std::size_t i) { return "column " + std::to_string(i + 1); };
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '}')
            return base::Error::badInput("--golden-root: a '}' at " + column(i) + " with no '{' before it; expected a placeholder, " +
                                         std::string(kGoldenRootPlaceholders));
        if (text[i] != '{') {
            literal += text[i];
            continue;
        }
        const std::size_t close = text.find_first_of("{}", i + 1);
        if (close == std::string_view::npos || text[close] == '{')
            return base::Error::badInput("--golden-root: the '{' at " + column(i) + " is not closed by a '}'; expected a placeholder, " +
                                         std::string(kGoldenRootPlaceholders));
        const std::string_view name = text.substr(i + 1, close - i - 1);
        if (name != "backend" && name != "renderer" && name != "mesa")
            return base::Error::badInput("--golden-root: unknown placeholder {" + base::printable(name, 64) + "} at " + column(i) +
                                         "; expected " + std::string(kGoldenRootPlaceholders));
        if (!literal.empty()) t.pieces_.push_back({std::move(literal), false});
        literal.clear();
        t.pieces_.push_back({std::string(name), true});
        i = close;
    }
    if (!literal.empty()) t.pieces_.push_back({std::move(literal), false});
    return t;
}

std::string GoldenRootTemplate::expand(const GoldenRootEnvironment& environment) const {
    std::string out;
    for (const Piece& p : pieces_) {
        if (!p.placeholder) out += p.text;
        else if (p.text == "backend") out += pathComponent(environment.backend);
        else if (p.text == "renderer") out += pathComponent(environment.renderer);
        else out += mesaVersion(environment.version);
    }
    return out;
}

std::string pathComponent(std::string_view text) {
    // Lower case, so that two file systems, one folding case and one not,
    // agree on the folder; no '/', no spaces, nothing a shell would act on.
    std::string out;
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (std::isalnum(u) && u < 0x80) out += char(std::tolower(u));
        else if (c == '.' || c == '_' || c == '-') out += c;
        else if (!out.empty() && out.back() != '-') out += '-';
        if (out.size() >= 64) break;
    }
    while (!out.empty() && out.back() == '-') out.pop_back();
    while (!out.empty() && out.front() == '-') out.erase(out.begin());
    // Only dots left ("." or ".." would name another folder): none of it is the renderer's name.
    const bool named = std::any_of(out.begin(), out.end(), [](unsigned char c) { return std::isalnum(c); });
    return named ? out : "unknown";
}

std::string mesaVersion(std::string_view glVersion) {
    const std::size_t at = glVersion.find("Mesa ");
    if (at == std::string_view::npos) return "not-mesa";
    std::string_view rest = glVersion.substr(at + 5);
    const std::size_t end = rest.find_first_of(" \t");
    return pathComponent(rest.substr(0, end));
}

}  // namespace versor::regression
