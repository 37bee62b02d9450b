#include <cstdio>
#include <string>

#include "versor/pictures/svg.hpp"

#include "versor/base/text_escaping.hpp"

namespace versor::pictures {

// Shapes of the drawing model (image/drawing.hpp), one by one.
using namespace versor::image;
using base::xmlEscaped;

namespace {
// Two decimals: a hundredth of a pixel is finer than any display, and fixed
// formatting keeps the text identical from run to run.
std::string number(double v) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.2f", v);
    std::string s = buffer;
    if (s == "-0.00") s = "0.00";
    return s;
}

std::string colour(Colour c) {
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c.r, c.g, c.b);
    return buffer;
}

std::string common(const std::string& cls, const Attributes& data) {
    std::string out;
    if (!cls.empty()) out += " class=\"" + xmlEscaped(cls) + "\"";
    for (const auto& [name, value] : data) out += " data-" + xmlEscaped(name) + "=\"" + xmlEscaped(value) + "\"";
    return out;
}

struct Writer {
    std::string& out;
    int depth = 1;

    void indent() { out.append(std::size_t(depth) * 2, ' '); }
    void operator()(const GroupBegin& g) {
        indent();
        out += "<g" + common(g.cls, g.data) + ">\n";
        ++depth;
    }
    void operator()(const GroupEnd&) {
        if (depth > 1) --depth;
        indent();
        out += "</g>\n";
    }
    void operator()(const Rect& r) {
        indent();
        out += "<rect" + common(r.cls, r.data) + " x=\"" + number(r.x) + "\" y=\"" + number(r.y) + "\" width=\"" +
               number(r.width) + "\" height=\"" + number(r.height) + "\" fill=\"" + (r.filled ? colour(r.fill) : "none") +
               "\" stroke=\"" + (r.outlined ? colour(r.stroke) : "none") + "\"/>\n";
    }
    void operator()(const Line& l) {
        indent();
        out += "<line" + common(l.cls, l.data) + " x1=\"" + number(l.from.x) + "\" y1=\"" + number(l.from.y) + "\" x2=\"" +
               number(l.to.x) + "\" y2=\"" + number(l.to.y) + "\" stroke=\"" + colour(l.stroke) + "\" stroke-width=\"" +
               number(l.width) + "\"" + (l.dashed ? " stroke-dasharray=\"4 3\"" : "") + "/>\n";
    }
    void operator()(const Polyline& p) {
        indent();
        out += "<polyline" + common(p.cls, p.data) + " fill=\"none\" stroke=\"" + colour(p.stroke) + "\" stroke-width=\"" +
               number(p.width) + "\" stroke-linejoin=\"round\" points=\"";
        for (std::size_t i = 0; i < p.points.size(); ++i) {
            if (i) out += ' ';
            out += number(p.points[i].x) + "," + number(p.points[i].y);
        }
        out += "\"/>\n";
    }
    void operator()(const Dot& d) {
        indent();
        out += "<circle" + common(d.cls, d.data) + " cx=\"" + number(d.centre.x) + "\" cy=\"" + number(d.centre.y) +
               "\" r=\"" + number(d.radius) + "\" fill=\"" + colour(d.fill) + "\"/>\n";
    }
    void operator()(const Text& t) {
        static const char* const anchors[] = {"start", "middle", "end"};
        indent();
        out += "<text" + common(t.cls, {}) + " x=\"" + number(t.at.x) + "\" y=\"" + number(t.at.y) + "\" font-size=\"" +
               number(t.size) + "\" fill=\"" + colour(t.colour) + "\" text-anchor=\"" + anchors[int(t.anchor)] + "\">" +
               xmlEscaped(t.text) + "</text>\n";
    }
};
}  // namespace

std::string toSvg(const image::Drawing& drawing) {
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + std::to_string(drawing.width) +
           "\" height=\"" + std::to_string(drawing.height) + "\" viewBox=\"0 0 " + std::to_string(drawing.width) + " " +
           std::to_string(drawing.height) + "\" font-family=\"DejaVu Sans, Verdana, sans-serif\">\n";
    if (!drawing.title.empty()) out += "  <title>" + xmlEscaped(drawing.title) + "</title>\n";
    out += "  <rect class=\"background\" x=\"0\" y=\"0\" width=\"" + std::to_string(drawing.width) + "\" height=\"" +
           std::to_string(drawing.height) + "\" fill=\"" + colour(drawing.background) + "\"/>\n";
    Writer writer{out};
    for (const Shape& s : drawing.shapes) std::visit(writer, s);
    while (writer.depth > 1) writer(GroupEnd{});  // a drawing left open still makes well-formed XML
    out += "</svg>\n";
    return out;
}

}  // namespace versor::pictures
