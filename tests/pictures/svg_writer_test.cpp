// The SVG writer: escaping, fixed number formatting, and groups always closed.
#include <doctest/doctest.h>

#include "versor/pictures/svg.hpp"
#include "text_checks.hpp"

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
    CHECK_CONTAINS(svg, "<title>t&amp;t</title>");
    CHECK_CONTAINS(svg, "<g class=\"object\" data-name=\"&lt;x&gt;\">");
    CHECK_CONTAINS(svg, "points=\"0.00,0.00 1.00,2.50 3.00,0.00\"");  // no "-0.00"
    CHECK_CONTAINS(svg, "text-anchor=\"middle\">a&lt;b</text>");
    CHECK_CONTAINS(svg, "</g>\n</svg>\n");
    CHECK_CONTAINS(svg, "width=\"10\" height=\"20\" viewBox=\"0 0 10 20\"");
}
