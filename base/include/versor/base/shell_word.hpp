#pragma once
// Words of the commands versor prints for people to paste (the command that
// accepts a failing check, the one that repairs a sequence).
#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>

namespace versor::base {

/// `s` as one word of a POSIX shell command: as it is when every character
/// is plain, else in single quotes (a quote inside as '\''), so a command can
/// be pasted as printed whatever the paths hold.
inline std::string shellWord(const std::string& s) {
    const bool plain = !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) {
        return std::isalnum(c) || std::string_view("_-./:=+,@%").find(char(c)) != std::string_view::npos;
    });
    if (plain) return s;
    std::string out = "'";
    for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

/// A path as one word that can never be read as an option: one that starts
/// with '-' (a manifest's "scene": "--allow-read=/") gets "./" before it,
/// naming the same file. Values that are not paths go as "--option=VALUE".
inline std::string shellPathWord(const std::string& path) {
    return shellWord(!path.empty() && path.front() == '-' ? "./" + path : path);
}

}  // namespace versor::base
