// The ground every library stands on: messages that point at a place,
// bounded lists of them, text made safe to print, and counts for people.
#include <doctest/doctest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "versor/base/diagnostics.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/number_text.hpp"

using namespace versor;

TEST_CASE("a diagnostic reads file:line:column: severity: path: message, as compilers write it") {
    base::Diagnostics found;
    found.error({"scene.toml", 3, 14}, "object[0].mesh", "expected a string");
    found.warning({"scene.toml", 3, 0}, "", "expected a string");
    REQUIRE(found.all().size() == 2);
    CHECK(base::format(found.all()[0]) == "scene.toml:3:14: error: object[0].mesh: expected a string");
    CHECK(base::format(found.all()[1]) == "scene.toml:3: warning: expected a string");
}

TEST_CASE("diagnostics keep a bounded number of messages and count the rest") {
    base::Diagnostics all;
    const std::size_t extra = 25;
    for (std::size_t i = 0; i < base::Diagnostics::kMaxKept + extra; ++i) all.error({"f", 1, 1}, "", "bad");
    CHECK(all.all().size() == base::Diagnostics::kMaxKept);
    CHECK(all.errorCount() == base::Diagnostics::kMaxKept + extra);
    std::ostringstream out;
    all.print(out);
    CHECK(out.str().find(std::to_string(extra)) != std::string::npos);
}

TEST_CASE("a failed load's first error skips the warnings before it, and its summary counts every error") {
    base::Diagnostics found;
    found.warning({"s.toml", 2, 1}, "output", "a warning first");
    found.error({"s.toml", 7, 9}, "object[0]", "the first error");
    found.error({"s.toml", 9, 3}, "object[1]", "the second");
    const base::Diagnostic first = found.firstError("s.toml");
    CHECK(first.where.line == 7);
    CHECK(first.where.column == 9);
    CHECK(first.message == "the first error");
    CHECK(found.errorSummary("s.toml") == "s.toml: 2 errors");
    base::Diagnostics one;
    one.error({"t.toml", 1, 1}, "", "bad");
    CHECK(one.errorSummary("t.toml") == "t.toml: 1 error");
}

TEST_CASE("printable escapes controls and stray bytes and cuts long text") {
    CHECK(base::printable("plain") == "plain");
    CHECK(base::printable(std::string("a\x1b[2Jb")) == "a\\x1b[2Jb");
    CHECK(base::printable(std::string("\xff")) == "\\xff");
    CHECK(base::printable("é") == "é");  // valid UTF-8 stays
    const std::string cut = base::printable(std::string(300, 'x'), 10);
    CHECK(cut == std::string(10, 'x') + "...");
}

TEST_CASE("counts are grouped by thousands and numbers keep the digits asked for") {
    CHECK(base::grouped(0) == "0");
    CHECK(base::grouped(999) == "999");
    CHECK(base::grouped(7200) == "7,200");
    CHECK(base::grouped(-1234567) == "-1,234,567");
    CHECK(base::significant(3.14159, 3) == "3.14");
    CHECK(base::significant(1e-7, 2) == "1e-07");
}

TEST_CASE("a measured figure beside its limit never prints as the limit unless it is the limit, and stays short when clear of it") {
    const auto parsed = [](const std::string& text) { return std::stod(text); };
    // Clear of the limit: the digits asked for.
    CHECK(base::figuresBeside(0.0123456, 0.001, 3).measured == "0.0123");
    CHECK(base::figuresBeside(0.0123456, 0.001, 3).limit == "0.001");
    // A hair either side of limits short and long, down to one ulp: the texts differ and keep the order.
    for (const double limit : {0.001, 0.25, 4.0 / 255, 0.05, 1.0, 100.0}) {
        for (const double measured : {std::nextafter(limit, 2 * limit + 1), std::nextafter(limit, -1.0), limit * (1 + 1e-9),
                                      limit * (1 - 1e-9), limit * 1.0004}) {
            for (const int digits : {3, 4}) {
                const base::FiguresBeside f = base::figuresBeside(measured, limit, digits);
                CAPTURE(f.measured);
                CAPTURE(f.limit);
                CHECK(f.measured != f.limit);
                CHECK((parsed(f.measured) > parsed(f.limit)) == (measured > limit));
            }
        }
        // Equal numbers print equal.
        const base::FiguresBeside same = base::figuresBeside(limit, limit, 3);
        CHECK(same.measured == same.limit);
    }
    // At one ulp the figures need all their digits, and then read back as themselves.
    const double above = std::nextafter(0.001, 1.0);
    const base::FiguresBeside ulp = base::figuresBeside(above, 0.001, 3);
    CHECK(parsed(ulp.measured) == above);
    CHECK(parsed(ulp.limit) == 0.001);
}
