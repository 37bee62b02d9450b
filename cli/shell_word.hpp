#pragma once
// Words of the commands versor prints for people to paste (the command that
// accepts a failing check, the one that repairs a sequence).
#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>

namespace versor::cli {

/// `s` as one word of a POSIX shell command: as it is when every character
/// is plain, else in single quotes (a quote inside as '\''). A word that
/// begins with '-' is a path here, never an option: it gets "./" in front.
inline std::string shellPathWord(std::string s) {
    if (!s.empty() && s[0] == '-') s = "./" + s;
    const bool plain = !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) {
        return std::isalnum(c) || std::string_view("_-./:=+,@%").find(char(c)) != std::string_view::npos;
    });
    if (plain) return s;
    std::string out = "'";
    for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

}  // namespace versor::cli
