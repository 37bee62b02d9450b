// The SVG writer: escaping, fixed number formatting, and groups always closed.
#include <doctest/doctest.h>

#include "versor/pictures/svg.hpp"

using namespace versor::pictures;
using namespace versor::image;

TEST_CASE("xmlEscaped escapes markup and replaces what XML cannot hold") {
    CHECK(xmlEscaped("a<b>&\"c'") == "a&lt;b&gt;&amp;&quot;c&apos;");
    CHECK(xmlEscaped(std::string("x\x01y\tz\n", 6)) == "x\xEF\xBF\xBDy\tz\n");
    CHECK(xmlEscaped("é°") == "é°");
}

TEST_CASE("toSvg writes shapes in order with two decimals, and closes groups left open") {
    Drawing d;
    d.width = 10;
    d.height = 20;
    d.title = "t&t";
    d.add(GroupBegin{"object", {{"name", "<x>"}}});
    d.add(Polyline{{{0, 0}, {1.005, 2.5}, {3, -0.001}}, {1, 2, 3}, 1.5, "series w", {}});
    d.add(Text{{1, 2}, "a<b", 12, {}, Anchor::Middle, "label"});
    const std::string svg = toSvg(d);
    CHECK(svg.find("<title>t&amp;t</title>") != std::string::npos);
    CHECK(svg.find("<g class=\"object\" data-name=\"&lt;x&gt;\">") != std::string::npos);
    CHECK(svg.find("points=\"0.00,0.00 1.00,2.50 3.00,0.00\"") != std::string::npos);  // no "-0.00"
    CHECK(svg.find("text-anchor=\"middle\">a&lt;b</text>") != std::string::npos);
    CHECK(svg.find("</g>\n</svg>\n") != std::string::npos);
    CHECK(svg.find("width=\"10\" height=\"20\" viewBox=\"0 0 10 20\"") != std::string::npos);
}
