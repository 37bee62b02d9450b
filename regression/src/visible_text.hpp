#pragma once
// Text from a file, made visible. Every byte that is not part of a printable
// character of valid UTF-8 (RFC 3629: no overlong forms, nothing above
// U+10FFFF) becomes the text \xNN: C0 controls (newlines too), DEL, C1
// controls (U+0080 to U+009F, which terminals may obey as escapes),
// surrogates, U+FFFE and U+FFFF (which XML 1.0 allows nowhere, not even as
// a character reference), and bytes that are not UTF-8. The result is safe
// on a terminal, and in HTML and XML once markup characters are escaped.
#include <string>
#include <string_view>

namespace versor::regression::detail {

inline std::string visible(std::string_view s) {
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string out;
    const auto hex = [&](unsigned char b) {
        out += "\\x";
        out += kDigits[b >> 4];
        out += kDigits[b & 15];
    };
    for (std::size_t i = 0; i < s.size();) {
        const auto lead = static_cast<unsigned char>(s[i]);
        if (lead < 0x80) {
            if (lead < 0x20 || lead == 0x7f) hex(lead);
            else out += char(lead);
            ++i;
            continue;
        }
        const std::size_t length = lead >= 0xc2 && lead <= 0xdf   ? 2
                                   : lead >= 0xe0 && lead <= 0xef ? 3
                                   : lead >= 0xf0 && lead <= 0xf4 ? 4
                                                                  : 0;
        char32_t code = length == 2 ? lead & 0x1f : length == 3 ? lead & 0x0f : lead & 0x07;
        bool valid = length != 0 && i + length <= s.size();
        for (std::size_t k = 1; valid && k < length; ++k) {
            const auto next = static_cast<unsigned char>(s[i + k]);
            valid = (next & 0xc0) == 0x80;
            code = (code << 6) | (next & 0x3f);
        }
        valid = valid && !(length == 3 && code < 0x800) && !(length == 4 && (code < 0x10000 || code > 0x10ffff)) &&
                !(code >= 0xd800 && code <= 0xdfff) && code != 0xfffe && code != 0xffff && !(code >= 0x80 && code <= 0x9f);
        if (!valid) {
            hex(lead);  // this byte alone; the next is looked at afresh
            ++i;
            continue;
        }
        out.append(s.substr(i, length));
        i += length;
    }
    return out;
}

}  // namespace versor::regression::detail
