#pragma once
// The layout of `versor plot`: for each object three panels over one time
// axis (the quaternion's w, x, y, z; the angle from the first key; the
// angular speed), key times as dashed lines, each segment's interpolation
// named, and hemisphere flips and jumps marked where they happen.
#include <vector>

#include "versor/image/drawing.hpp"
#include "versor/pictures/rotation_series.hpp"

namespace versor::pictures {

/// Where things go; the defaults make a page 960 pixels wide.
struct PlotLayout {
    int width = 960;
    double left = 70, right = 28;  ///< margins beside the panels
    double titleHeight = 34;       ///< an object's name and motion, above its panels
    double panelHeight = 120;
    double panelGap = 40;          ///< between panels: tick labels and the next panel's title
    double bottom = 36;            ///< below an object's last panel: the time axis' name
    std::size_t maxEventMarks = 50;  ///< flips and jumps marked per object; the rest are counted
};

image::Drawing plotRotations(const std::vector<RotationSeries>& series, const std::string& title, const PlotLayout& layout = {});

}  // namespace versor::pictures
