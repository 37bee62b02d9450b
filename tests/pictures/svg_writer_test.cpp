// The SVG writer: escaping, fixed number formatting, and groups always closed.
#include <doctest/doctest.h>

#include "versor/pictures/svg.hpp"
#include "text_checks.hpp"

using namespace versor::pictures;
using namespace versor::image;

TEST_CASE("toSvg escapes markup and replaces what XML cannot hold, in elements and attributes") {
    Drawing d;
    d.width = d.height = 1;
    d.title = std::string("a<b>&\"c'\x01\t\x7f\xC3\xA9", 13);
    d.add(GroupBegin{"k'\x1f", {{"name", "\"é\""}}});
    const std::string svg = toSvg(d);
    // C0 controls but tab and newline, and DEL, become U+FFFD (EF BF BD).
    CHECK_CONTAINS(svg, "<title>a&lt;b&gt;&amp;&quot;c&apos;\xEF\xBF\xBD\t\xEF\xBF\xBD\xC3\xA9</title>");
    CHECK_CONTAINS(svg, "<g class=\"k&apos;\xEF\xBF\xBD\" data-name=\"&quot;é&quot;\">");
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
