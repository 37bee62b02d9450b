#pragma once
// Checks on text that say what the text was. `CHECK(err.find("x") != std::string::npos)`
// only prints `CHECK( 18446744073709551615 != 18446744073709551615 )` when it fails;
// CHECK_CONTAINS(err, "x") prints the part and the whole text, however long, since
// that is what one needs to see to tell a changed message from a missing one.
#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>

#include <doctest/doctest.h>

namespace versor::test {

/// Whether `part` occurs in `text`, with both kept so that doctest can print
/// them when the check on it fails (it prints the value through operator<<).
class Containment {
public:
    Containment(std::string_view text, std::string_view part)
        : text_(text), part_(part), holds_(text.find(part) != std::string_view::npos) {}

    explicit operator bool() const { return holds_; }

    friend std::ostream& operator<<(std::ostream& out, const Containment& c) {
        out << '"';
        printEscaped(out, c.part_);
        out << (c.holds_ ? "\" occurs in" : "\" does not occur in") << " this text of " << c.text_.size()
            << " bytes:\n<<<\n";
        printEscaped(out, c.text_);
        return out << "\n>>>\n";
    }

private:
    // Control characters (an ANSI escape, a NUL in a file's bytes) would be
    // acted on by the terminal or cut the report short; they are shown as \xNN,
    // and a backslash as two, so that the printed form is unambiguous. Line
    // breaks and tabs stay, so a multi-line report reads as itself.
    static void printEscaped(std::ostream& out, std::string_view s) {
        static constexpr char kHex[] = "0123456789abcdef";
        for (const char ch : s) {
            const auto byte = static_cast<unsigned char>(ch);
            if ((byte < 0x20 && ch != '\n' && ch != '\t') || byte == 0x7f) {
                out << "\\x" << kHex[byte >> 4] << kHex[byte & 0xf];
            } else if (ch == '\\') {
                out << "\\\\";
            } else {
                out << ch;
            }
        }
    }

    std::string text_;
    std::string part_;
    bool holds_;
};

inline Containment contains(std::string_view text, std::string_view part) { return {text, part}; }
inline Containment contains(std::string_view text, char part) { return {text, std::string_view(&part, 1)}; }

}  // namespace versor::test

/// CHECK_CONTAINS(text, part): `part` occurs in `text`; on failure doctest prints both in full.
#define CHECK_CONTAINS(text, part) CHECK(::versor::test::contains(text, part))
#define REQUIRE_CONTAINS(text, part) REQUIRE(::versor::test::contains(text, part))
/// CHECK_NOT_CONTAINS(text, part): `part` does not occur in `text`; on failure both are printed.
#define CHECK_NOT_CONTAINS(text, part) CHECK_FALSE(::versor::test::contains(text, part))
#define REQUIRE_NOT_CONTAINS(text, part) REQUIRE_FALSE(::versor::test::contains(text, part))
