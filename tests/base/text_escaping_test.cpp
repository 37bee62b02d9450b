// Escaping for HTML, XML 1.0 and JSON strings: each character markup gives a
// meaning to, every control byte, and bytes that are not UTF-8.
#include <doctest/doctest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "versor/base/file_access.hpp"
#include "versor/base/text_escaping.hpp"

using namespace versor::base;

namespace {
std::string byte(int b) { return std::string(1, static_cast<char>(b)); }
std::string hex2(int b) {
    char buffer[4];
    std::snprintf(buffer, sizeof buffer, "%02x", b);
    return buffer;
}
}  // namespace

TEST_CASE("htmlEscaped and xmlEscaped write the five markup characters as the entities XML 1.0 predefines") {
    // XML 1.0 section 4.6: amp, lt, gt, quot and apos.
    for (const auto& f : {htmlEscaped, xmlEscaped}) {
        CHECK(f("&") == "&amp;");
        CHECK(f("<") == "&lt;");
        CHECK(f(">") == "&gt;");
        CHECK(f("\"") == "&quot;");
        CHECK(f("'") == "&apos;");
        CHECK(f("a<b>&\"c'd") == "a&lt;b&gt;&amp;&quot;c&apos;d");
        CHECK(f("&amp;") == "&amp;amp;");  // already escaped text is escaped again: text, not markup
        CHECK(f("plain é ° \xF0\x9F\x98\x80") == "plain é ° \xF0\x9F\x98\x80");
        CHECK(f("") == "");
    }
}

TEST_CASE("xmlEscaped replaces C0 controls but tab and newline, and DEL, by U+FFFD") {
    for (int b = 0; b < 0x20; ++b) {
        CAPTURE(b);
        CHECK(xmlEscaped(byte(b)) == (b == '\t' || b == '\n' ? byte(b) : std::string("\xEF\xBF\xBD")));
    }
    CHECK(xmlEscaped(byte(0x7f)) == "\xEF\xBF\xBD");
    CHECK(xmlEscaped(std::string("x\0y", 3)) == "x\xEF\xBF\xBDy");
    // Bytes from 0x80 up are kept, UTF-8 or not.
    for (int b = 0x80; b < 0x100; ++b) CHECK(xmlEscaped(byte(b)) == byte(b));
}

TEST_CASE("htmlEscaped shows every control and every byte that is not UTF-8 as \\xNN") {
    for (int b = 0; b < 0x20; ++b) {
        CAPTURE(b);
        CHECK(htmlEscaped(byte(b)) == "\\x" + hex2(b));
    }
    CHECK(htmlEscaped(byte(0x7f)) == "\\x7f");
    CHECK(htmlEscaped("\xC3") == "\\xc3");          // a lead byte with nothing after it
    CHECK(htmlEscaped("\xC0\xAF") == "\\xc0\\xaf");  // an overlong '/'
    CHECK(htmlEscaped("\xFF<") == "\\xff&lt;");
    CHECK(htmlEscaped("\xC2\x85") == "\\xc2\\x85");  // U+0085, a C1 control
    CHECK(htmlEscaped("\xEF\xBF\xBE") == "\\xef\\xbf\\xbe");  // U+FFFE, which XML 1.0 allows nowhere
}

TEST_CASE("htmlEscaped is xmlEscaped of the printable text, so the JUnit report may use either") {
    std::string every;
    for (int b = 0; b < 0x100; ++b) {
        CAPTURE(b);
        CHECK(htmlEscaped(byte(b)) == xmlEscaped(printable(byte(b), std::string::npos)));
        every += byte(b);
    }
    CHECK(htmlEscaped(every) == xmlEscaped(printable(every, std::string::npos)));
}

TEST_CASE("jsonEscaped follows RFC 8259: quote and backslash escaped, controls as \\u00xx, nothing else touched") {
    CHECK(jsonEscaped("\"") == "\\\"");
    CHECK(jsonEscaped("\\") == "\\\\");
    CHECK(jsonEscaped("a\"b\\c/d") == "a\\\"b\\\\c/d");  // '/' may stay as it is
    for (int b = 0; b < 0x20; ++b) {
        CAPTURE(b);
        CHECK(jsonEscaped(byte(b)) == "\\u00" + hex2(b));
    }
    CHECK(jsonEscaped(std::string("\0", 1)) == "\\u0000");
    CHECK(jsonEscaped(byte(0x7f)) == byte(0x7f));  // DEL is not a control to JSON
    CHECK(jsonEscaped("<&'>") == "<&'>");
    // Bytes from 0x80 up are kept, UTF-8 or not: JSON escapes characters, not bytes.
    for (int b = 0x80; b < 0x100; ++b) CHECK(jsonEscaped(byte(b)) == byte(b));
}

TEST_CASE("jsonEscaped text reads back as the same string with a JSON parser") {
    std::string ascii;
    for (int b = 0; b < 0x80; ++b) ascii += byte(b);
    for (const std::string& s : {ascii, std::string("é°\xF0\x9F\x98\x80 \"q\" \\ end")}) {
        const auto parsed = nlohmann::json::parse("\"" + jsonEscaped(s) + "\"");
        CHECK(parsed.get<std::string>() == s);
    }
}
