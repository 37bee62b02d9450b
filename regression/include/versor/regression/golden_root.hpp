#pragma once
// `--golden-root` with placeholders: one CI configuration keeps the goldens
// of each platform apart (`goldens/{backend}/`, `goldens/{renderer}/`)
// without scripting, since a GPU and llvmpipe cannot share goldens.
#include <string>
#include <string_view>
#include <vector>

#include "versor/base/result.hpp"

namespace versor::regression {

/// What the placeholders stand for, known once the GL context exists.
struct GoldenRootEnvironment {
    std::string backend;   ///< GlContextInfo::backend: "egl-device", "egl-surfaceless", "osmesa"
    std::string renderer;  ///< GL_RENDERER as the GL gives it
    std::string version;   ///< GL_VERSION, which names the Mesa release
};

/// A golden root as given, split at its placeholders.
class GoldenRootTemplate {
public:
    /// Splits `text` at `{backend}`, `{renderer}` and `{mesa}`. Fails (bad
    /// input, naming the column and what was expected) on any other name in
    /// braces and on a brace without its partner.
    static base::Result<GoldenRootTemplate> parse(std::string_view text);
    bool hasPlaceholders() const { return pieces_.size() > 1 || (!pieces_.empty() && pieces_.front().placeholder); }
    /// The root with every placeholder replaced by its path-safe value.
    std::string expand(const GoldenRootEnvironment& environment) const;

private:
    struct Piece {
        std::string text;  ///< literal text, or the placeholder's name
        bool placeholder = false;
    };
    std::vector<Piece> pieces_;
};

/// `text` made one safe path component: ASCII letters (lower case), digits,
/// '.', '_' and '-' kept, every run of other bytes one '-', no '-' at either
/// end, at most 64 bytes; "unknown" when no letter or digit is left.
/// "llvmpipe (LLVM 15.0.6, 256 bits)" gives "llvmpipe-llvm-15.0.6-256-bits".
std::string pathComponent(std::string_view text);

/// The Mesa release GL_VERSION names ("4.5 (Core Profile) Mesa 22.3.6"
/// gives "22.3.6", a "-devel" suffix and the like kept); "not-mesa" when it names none.
std::string mesaVersion(std::string_view glVersion);

/// The names of the placeholders, as they are written: "{backend}, {renderer} or {mesa}".
inline constexpr std::string_view kGoldenRootPlaceholders = "{backend}, {renderer} or {mesa}";

}  // namespace versor::regression
