// Numbers read from text: the correctly rounded double, each expected value
// from the compiler's own reading of the literal or from arithmetic.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "versor/base/number_parsing.hpp"

using namespace versor;

TEST_CASE("parseDouble gives the correctly rounded double, halfway cases to even") {
    const struct {
        const char* text;
        double expected;
    } cases[] = {
        {"0.1", 0.1},
        {"0.30000000000000004", 0.1 + 0.2},                  // the sum's double, printed in 17 digits
        {"9007199254740993", std::ldexp(1.0, 53)},           // 2^53 + 1: halfway, to the even 2^53
        {"9007199254740995", std::ldexp(1.0, 53) + 4},       // 2^53 + 3: halfway, to the even 2^53 + 4
        {"2.2250738585072011e-308", 2.2250738585072011e-308},  // just below the smallest normal: a known hard case
        {"1.7976931348623157e308", std::numeric_limits<double>::max()},
        {"4.9e-324", std::numeric_limits<double>::denorm_min()},
        {"3e-324", std::numeric_limits<double>::denorm_min()},  // above half the smallest subnormal
        {"-1.5E+3", -1500.0},
        {".5", 0.5},
        {"7.", 7.0},
    };
    for (const auto& c : cases) {
        CAPTURE(c.text);
        const std::optional<double> v = base::parseDouble(c.text);
        REQUIRE(v.has_value());
        CHECK(*v == c.expected);
    }
}

TEST_CASE("parseDouble reads numbers past a double's range as infinity or zero, and inf and nan") {
    CHECK(base::parseDouble("1e400") == std::numeric_limits<double>::infinity());
    CHECK(base::parseDouble("-1e400") == -std::numeric_limits<double>::infinity());
    const std::optional<double> tiny = base::parseDouble("-2e-324");  // below half the smallest subnormal
    REQUIRE(tiny.has_value());
    CHECK(*tiny == 0.0);
    CHECK(std::signbit(*tiny));
    CHECK(base::parseDouble("inf") == std::numeric_limits<double>::infinity());
    CHECK(base::parseDouble("-Infinity") == -std::numeric_limits<double>::infinity());
    const std::optional<double> nan = base::parseDouble("nan");
    REQUIRE(nan.has_value());
    CHECK(std::isnan(*nan));
}

TEST_CASE("parseDouble refuses anything but a whole number's text") {
    for (const char* text : {"", "+1", " 1", "1 ", "1e", "0x10", "1,5", "--1", "-", ".", "e5", "1.2.3"}) {
        CAPTURE(std::string(text));
        CHECK_FALSE(base::parseDouble(text).has_value());
    }
}

TEST_CASE("parseSignedDouble takes one '+' before a number and nothing else, the grammar of mesh and key files") {
    CHECK(base::parseSignedDouble("+1.5") == 1.5);
    CHECK(base::parseSignedDouble("+.5") == 0.5);
    CHECK(base::parseSignedDouble("+inf") == std::numeric_limits<double>::infinity());
    CHECK(base::parseSignedDouble("-2") == -2.0);
    for (const char* text : {"+", "+-1", "++1", "-+1", "+ 1", ""}) {
        CAPTURE(std::string(text));
        CHECK_FALSE(base::parseSignedDouble(text).has_value());
    }
    CHECK(base::withoutLeadingPlus("+7") == "7");
    CHECK(base::withoutLeadingPlus("+-7") == "+-7");
}
