#pragma once
// A picture as a list of shapes in pixel coordinates (x right, y down), so
// one layout (a plot) can be written as SVG text or drawn into pixels and
// both show the same thing. Classes and data attributes travel into the SVG
// only: they name what each shape stands for, for readers and tests.
#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace versor::image {

struct Colour {
    std::uint8_t r = 0, g = 0, b = 0;
};

struct Point {
    double x = 0, y = 0;
};

using Attributes = std::vector<std::pair<std::string, std::string>>;  ///< data-NAME="VALUE"

/// Opens a group of the shapes that follow, until its GroupEnd.
struct GroupBegin {
    std::string cls;
    Attributes data;
};
struct GroupEnd {};

struct Rect {
    double x = 0, y = 0, width = 0, height = 0;
    Colour stroke;
    bool outlined = true;
    bool filled = false;
    Colour fill;
    std::string cls;
    Attributes data;
};

struct Line {
    Point from, to;
    Colour stroke;
    double width = 1;
    bool dashed = false;
    std::string cls;
    Attributes data;
};

struct Polyline {
    std::vector<Point> points;
    Colour stroke;
    double width = 1.5;
    std::string cls;
    Attributes data;
};

/// A filled disc: a marker on a curve.
struct Dot {
    Point centre;
    double radius = 3;
    Colour fill;
    std::string cls;
    Attributes data;
};

enum class Anchor { Start, Middle, End };

/// One line of text whose baseline starts, centres or ends at `at`.
struct Text {
    Point at;
    std::string text;  ///< UTF-8
    double size = 12;  ///< pixels
    Colour colour;
    Anchor anchor = Anchor::Start;
    std::string cls;
};

using Shape = std::variant<GroupBegin, GroupEnd, Rect, Line, Polyline, Dot, Text>;

struct Drawing {
    int width = 0, height = 0;
    Colour background{255, 255, 255};
    std::string title;  ///< the SVG's <title>
    std::vector<Shape> shapes;  ///< drawn in order, later over earlier

    template <class S>
    void add(S shape) { shapes.emplace_back(std::move(shape)); }
};

}  // namespace versor::image
