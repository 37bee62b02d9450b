// Escaping for HTML, XML 1.0 and JSON strings.
#include "versor/base/text_escaping.hpp"

#include "versor/base/file_access.hpp"

namespace versor::base {

namespace {
// The five characters markup gives a meaning to, as entities; every other
// byte goes to `other`.
template <typename Other>
std::string markupEscaped(std::string_view text, Other other) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default: other(out, c);
        }
    }
    return out;
}
}  // namespace

std::string htmlEscaped(std::string_view text) {
    // printable() leaves no byte that HTML or XML cannot hold.
    return markupEscaped(printable(text, std::string_view::npos), [](std::string& out, char c) { out += c; });
}

std::string xmlEscaped(std::string_view text) {
    return markupEscaped(text, [](std::string& out, char c) {
        if ((static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') || c == 0x7f) out += "\xEF\xBF\xBD";
        else out += c;
    });
}

std::string jsonEscaped(std::string_view text) {
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto b = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') (out += '\\') += c;
        else if (b < 0x20) (((out += "\\u00") += kDigits[b >> 4]) += kDigits[b & 15]);
        else out += c;
    }
    return out;
}

}  // namespace versor::base
