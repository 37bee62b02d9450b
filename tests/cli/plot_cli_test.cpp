// versor plot: the SVG read back element by element (curves with one point a
// sample inside their boxes, keys where their times are, flips and jumps
// where the rotation has them), the PNG drawn from the same layout, and bad
// input refused before anything is written.
#include <doctest/doctest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>
#include <set>

#include "run_command.hpp"
#include "svg_reading.hpp"
#include "test_files.hpp"
#include "text_checks.hpp"

using namespace versor::test;
namespace fs = std::filesystem;

namespace {
// 31 frames at 30 fps: samples at 0, 1/30, ..., 1 s.
// "flip": its second key is written on the other hemisphere (−q for 90°
// about Y), so q(t) reaches +q just before 0.5 s and is −q at 0.5 s.
// "stepper": a step segment jumps 90° at 0.5 s.
const char* kScene = R"(
[output]
size = [64, 48]
fps = 30
frames = 31

[[object]]
name = "flip"
mesh = "cube"

[[object.keys]]
time = 0.0
wxyz = [1, 0, 0, 0]

[[object.keys]]
time = 0.5
wxyz = [-0.7071067811865476, 0, -0.7071067811865476, 0]

[[object.keys]]
time = 1.0
wxyz = [-0.5, 0, -0.8660254037844386, 0]

[[object]]
name = "stepper"
mesh = "cube"
interp = "step"

[[object.keys]]
time = 0.0
axis = [0, 1, 0]
angle = 0

[[object.keys]]
time = 0.5
axis = [0, 1, 0]
angle = 90

[[object]]
name = "a<b&\"c\""
mesh = "cube"
)";

struct Plot {
    CommandResult result;
    std::string svg;
    std::vector<SvgElement> elements;
};

Plot plot(const std::string& name, const std::string& extraArguments = "") {
    const fs::path dir = scratchDirectory("plot-" + name);
    writeFile(dir / "scene.toml", kScene);
    Plot p;
    p.result = runVersor("plot " + (dir / "scene.toml").string() + " -o " + (dir / "plot.svg").string() + " " + extraArguments);
    p.svg = bytesOf(dir / "plot.svg");
    p.elements = readSvg(p.svg);
    return p;
}

std::vector<SvgElement> select(const std::vector<SvgElement>& all, const std::string& object, const std::string& cls) {
    std::vector<SvgElement> out;
    for (const SvgElement& e : all)
        if (e.object == object && e.hasClass(cls)) out.push_back(e);
    return out;
}

double boxValue(const SvgElement& e, const char* name) { return std::stod(e.box.at(name)); }
double panelValue(const SvgElement& e, const char* name) { return std::stod(e.panel.at(std::string("data-") + name)); }
// The x a time has in the element's panel.
double xOfTime(const SvgElement& e, double t) {
    return boxValue(e, "x") + (t - panelValue(e, "t0")) / (panelValue(e, "t1") - panelValue(e, "t0")) * boxValue(e, "width");
}
double yOfValue(const SvgElement& e, double v) {
    const double lo = panelValue(e, "min"), hi = panelValue(e, "max");
    return boxValue(e, "y") + boxValue(e, "height") - (v - lo) / (hi - lo) * boxValue(e, "height");
}
}  // namespace

TEST_CASE("plot: every curve has one point a sample, inside its panel's box") {
    const Plot p = plot("curves");
    REQUIRE(p.result.status == 0);
    CHECK(p.result.err.empty());
    CHECK(p.svg.rfind("<?xml", 0) == 0);
    CHECK(p.svg.size() > 1000);
    CHECK(p.svg.substr(p.svg.size() - 7) == "</svg>\n");
    int curves = 0;
    for (const std::string object : {"flip", "stepper"})
        for (const std::string series : {"w", "x", "y", "z", "angle", "speed"}) {
            CAPTURE(object);
            CAPTURE(series);
            const auto found = select(p.elements, object, series);
            REQUIRE(found.size() == 1);
            const SvgElement& line = found[0];
            CHECK(line.tag == "polyline");
            const auto points = pointsOf(line);
            CHECK(points.size() == 31);
            const double x0 = boxValue(line, "x"), y0 = boxValue(line, "y");
            const double x1 = x0 + boxValue(line, "width"), y1 = y0 + boxValue(line, "height");
            for (std::size_t i = 0; i < points.size(); ++i) {
                CHECK(points[i].first >= x0 - 0.01);
                CHECK(points[i].first <= x1 + 0.01);
                CHECK(points[i].second >= y0 - 0.01);
                CHECK(points[i].second <= y1 + 0.01);
                CHECK(points[i].first == doctest::Approx(xOfTime(line, double(i) / 30)).epsilon(1e-4));
            }
            ++curves;
        }
    CHECK(curves == 12);
    // The values: w starts at 1 (the box's top) and is −cos 45° at the flipped key.
    const SvgElement w = select(p.elements, "flip", "w").at(0);
    CHECK(pointsOf(w)[0].second == doctest::Approx(boxValue(w, "y")).epsilon(1e-6));
    CHECK(pointsOf(w)[15].second == doctest::Approx(yOfValue(w, -0.7071067811865476)).epsilon(1e-4));
    CHECK(pointsOf(w)[14].second == doctest::Approx(yOfValue(w, std::cos(14.0 / 15 * std::acos(-1.0) / 4))).epsilon(1e-4));
    // The stepper holds 0 until 0.5 s, then is 90° from its first key.
    const SvgElement angle = select(p.elements, "stepper", "angle").at(0);
    CHECK(pointsOf(angle)[14].second == doctest::Approx(yOfValue(angle, 0)).epsilon(1e-6));
    CHECK(pointsOf(angle)[15].second == doctest::Approx(yOfValue(angle, 90)).epsilon(1e-4));
}

TEST_CASE("plot: key markers stand at the key times in every panel, with each segment's interpolation named") {
    const Plot p = plot("keys");
    REQUIRE(p.result.status == 0);
    const auto keys = select(p.elements, "flip", "key");
    CHECK(keys.size() == 9);  // three keys in three panels
    std::set<std::string> times, panels;
    for (const SvgElement& k : keys) {
        times.insert(k["data-time"]);
        panels.insert(k.panel.at("data-panel"));
        CHECK(k.number("x1") == doctest::Approx(xOfTime(k, std::stod(k["data-time"]))).epsilon(1e-4));
        CHECK(k.number("x1") == k.number("x2"));
        CHECK(k.number("y1") == doctest::Approx(boxValue(k, "y")));
        CHECK(k.number("y2") == doctest::Approx(boxValue(k, "y") + boxValue(k, "height")));
    }
    CHECK(times == std::set<std::string>{"0", "0.5", "1"});
    CHECK(panels == std::set<std::string>{"quaternion", "angle", "speed"});
    const auto segments = select(p.elements, "flip", "segment");
    REQUIRE(segments.size() == 2);
    for (const auto& s : segments) CHECK(s.text == "linear");
    CHECK(segments[0].number("x") == doctest::Approx(xOfTime(segments[0], 0.25)).epsilon(1e-4));
    const auto steps = select(p.elements, "stepper", "segment");
    REQUIRE(steps.size() == 1);
    CHECK(steps[0].text == "step");
    CHECK(select(p.elements, "a&lt;b&amp;&quot;c&quot;", "key").empty());  // a static object has no keys
}

TEST_CASE("plot: a hemisphere flip and a jump are marked where they happen, and nothing else is") {
    const Plot p = plot("events");
    REQUIRE(p.result.status == 0);
    const auto flips = select(p.elements, "flip", "flip");
    REQUIRE(flips.size() == 3);  // one line in each panel
    for (const auto& f : flips) {
        CHECK(f["data-time"] == "0.5");
        // Between the samples at 14/30 s and 15/30 s.
        CHECK(f.number("x1") == doctest::Approx((xOfTime(f, 14.0 / 30) + xOfTime(f, 0.5)) / 2).epsilon(1e-4));
        // The rotation itself moved one frame's step, 90° in 15 frames: the jump is the sign's alone.
        CHECK(std::stod(f["data-degrees"]) == doctest::Approx(6).epsilon(1e-9));
    }
    CHECK(select(p.elements, "flip", "jump").empty());
    const auto jumps = select(p.elements, "stepper", "jump");
    REQUIRE(jumps.size() == 3);
    for (const auto& j : jumps) {
        CHECK(j["data-time"] == "0.5");
        CHECK(std::stod(j["data-degrees"]) == doctest::Approx(90).epsilon(1e-9));
    }
    CHECK(select(p.elements, "stepper", "flip").empty());
    // The speed leaves the jump out: the stepper never moves otherwise.
    for (const auto& pt : pointsOf(select(p.elements, "stepper", "speed").at(0)))
        CHECK(pt.second == doctest::Approx(boxValue(select(p.elements, "stepper", "speed").at(0), "y") +
                                           boxValue(select(p.elements, "stepper", "speed").at(0), "height")));
    // The flipping object's speed is steady on both sides of its flip: 90° in 0.5 s, then 30° in 0.5 s.
    const SvgElement speed = select(p.elements, "flip", "speed").at(0);
    CHECK(pointsOf(speed)[5].second == doctest::Approx(yOfValue(speed, 180)).epsilon(1e-4));
    CHECK(pointsOf(speed)[25].second == doctest::Approx(yOfValue(speed, 60)).epsilon(1e-4));
}

TEST_CASE("plot: names are escaped for XML, --objects picks objects, and the same scene gives the same bytes") {
    const Plot p = plot("names");
    REQUIRE(p.result.status == 0);
    CHECK_CONTAINS(p.svg, "data-name=\"a&lt;b&amp;&quot;c&quot;\"");
    CHECK_NOT_CONTAINS(p.svg, "a<b");
    CHECK(p.svg == plot("names-again").svg);
    const Plot one = plot("one", "--objects stepper");
    REQUIRE(one.result.status == 0);
    std::set<std::string> objects;
    for (const auto& e : one.elements)
        if (e.tag == "g" && e["class"] == "object") objects.insert(e["data-name"]);
    CHECK(objects == std::set<std::string>{"stepper"});
}

TEST_CASE("plot: bad input is refused with exit 2 before any file is written") {
    const fs::path dir = scratchDirectory("plot-bad");
    writeFile(dir / "scene.toml", kScene);
    const std::string scene = (dir / "scene.toml").string();
    const auto unknown = runVersor("plot " + scene + " -o " + (dir / "p.svg").string() + " --objects flip,nobody");
    CHECK(unknown.status == 2);
    CHECK_CONTAINS(unknown.err, "no object named \"nobody\"");
    CHECK_CONTAINS(unknown.err, "\"stepper\"");
    const auto gif = runVersor("plot " + scene + " -o " + (dir / "p.gif").string());
    CHECK(gif.status == 2);
    CHECK_CONTAINS(gif.err, "expected a file name ending in .svg or .png, found \".gif\"");
    const auto folder = runVersor("plot " + scene + " -o " + (dir / "missing" / "p.svg").string());
    CHECK(folder.status == 2);
    CHECK_CONTAINS(folder.err, "does not exist");
    writeFile(dir / "broken.toml", "[output]\nfps = \"fast\"\n");
    const auto broken = runVersor("plot " + (dir / "broken.toml").string() + " -o " + (dir / "p.svg").string());
    CHECK(broken.status == 2);
    CHECK_CONTAINS(broken.err, "broken.toml:2:7: error: output.fps");
    std::string many;
    for (int i = 0; i < 17; ++i) many += "[[object]]\nname = \"o" + std::to_string(i) + "\"\nmesh = \"cube\"\n";
    writeFile(dir / "many.toml", many);
    const auto tooMany = runVersor("plot " + (dir / "many.toml").string() + " -o " + (dir / "p.png").string());
    CHECK(tooMany.status == 2);
    CHECK_CONTAINS(tooMany.err, "17 objects to plot; one PNG holds at most 16: choose some with --objects");
    CHECK(listing(dir) == std::vector<std::string>{"broken.toml", "many.toml", "scene.toml"});
    CHECK(runVersor("plot " + (dir / "many.toml").string() + " -o " + (dir / "p.svg").string()).status == 0);  // an SVG holds 64
}

TEST_CASE("plot: a PNG shows the SVG's layout, and a missing font is an error naming the package") {
    const Plot p = plot("png-layout");
    REQUIRE(p.result.status == 0);
    const fs::path dir = scratchDirectory("plot-png");
    writeFile(dir / "scene.toml", kScene);
    const auto r = runVersor("plot " + (dir / "scene.toml").string() + " -o " + (dir / "plot.png").string());
    REQUIRE(r.status == 0);
    auto in = OIIO::ImageInput::open((dir / "plot.png").string());
    REQUIRE(in);
    const OIIO::ImageSpec spec = in->spec();
    const auto root = attributesOf(p.svg.substr(p.svg.find("<svg"), 300));
    CHECK(spec.width == std::stoi(root.at("width")));
    CHECK(spec.height == std::stoi(root.at("height")));
    std::vector<unsigned char> pixels(std::size_t(spec.width) * std::size_t(spec.height) * 3);
    REQUIRE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, pixels.data()));
    const auto at = [&](double x, double y) {
        const std::size_t i = (std::size_t(y) * std::size_t(spec.width) + std::size_t(x)) * 3;
        return std::array<int, 3>{pixels[i], pixels[i + 1], pixels[i + 2]};
    };
    // The flip's line in the quaternion panel, crimson, away from the curves that cross it.
    const SvgElement flip = select(p.elements, "flip", "flip").at(0);
    bool crimson = false;
    for (double y = flip.number("y1") + 5; y < flip.number("y2") - 5; y += 1) {
        const auto c = at(flip.number("x1"), y);
        crimson = crimson || (c[0] > 150 && c[1] < 80 && c[2] < 120);
    }
    CHECK(crimson);
    // A box's outline is dark where the SVG puts it, and its inside light.
    const SvgElement w = select(p.elements, "flip", "w").at(0);
    const double bx = boxValue(w, "x"), by = boxValue(w, "y"), bh = boxValue(w, "height");
    CHECK(at(bx, by + bh / 3)[0] < 120);
    CHECK(at(bx + 3, by + 3)[0] > 230);
    // Text drew something in the title row (the object's name).
    int ink = 0;
    for (double x = bx; x < bx + 40; ++x)
        for (double y = 12; y < 30; ++y) ink += at(x, y)[0] < 128;
    CHECK(ink > 10);

    const auto noFont = runVersor("plot " + (dir / "scene.toml").string() + " -o " + (dir / "other.png").string(),
                                  "VERSOR_FONT=" + (dir / "no-such-font.ttf").string());
    CHECK(noFont.status == 3);
    CHECK_CONTAINS(noFont.err, "no-such-font.ttf");
    CHECK_CONTAINS(noFont.err, "fonts-dejavu-core");
    CHECK_FALSE(fs::exists(dir / "other.png"));
}

TEST_CASE("plot: a glTF asset's rotation channel is plotted with its keys and interpolation") {
    const fs::path dir = scratchDirectory("plot-gltf");
    const std::string asset = std::string(VERSOR_SCENES_DIR) + "/../tests/fuzz/corpus/gltf_scene/two-animations.gltf";
    const auto r = runVersor("plot " + asset + " -o " + (dir / "plot.svg").string() + " --objects base");
    REQUIRE(r.status == 0);
    const std::string svg = bytesOf(dir / "plot.svg");
    const auto elements = readSvg(svg);
    CHECK_CONTAINS(svg, "2 keys from glTF animations[0].channels[0], linear");
    const auto keys = select(elements, "base", "key");
    REQUIRE(keys.size() == 6);  // two keys in three panels
    CHECK(keys[0]["data-time"] == "0");
    CHECK(keys[1]["data-time"] == "1");
    const auto segments = select(elements, "base", "segment");
    REQUIRE(segments.size() == 1);
    CHECK(segments[0].text == "linear");
    // 90° about Z over its second: the angle climbs to 90 at the end.
    const SvgElement angle = select(elements, "base", "angle").at(0);
    CHECK(pointsOf(angle).back().second == doctest::Approx(yOfValue(angle, 90)).epsilon(1e-4));
}

TEST_CASE("plot: --object takes a name with commas whole, and mixes with --objects") {
    const fs::path dir = scratchDirectory("plot-commas");
    writeFile(dir / "scene.toml", "[output]\nframes = 10\n"
                                  "[[object]]\nname = \"arm, left\"\nmesh = \"cube\"\nspin = { axis = [0, 0, 1], speed = 90 }\n"
                                  "[[object]]\nname = \"arm\"\nmesh = \"cube\"\n"
                                  "[[object]]\nname = \"base\"\nmesh = \"cube\"\n");
    const auto namesIn = [&](const std::string& options) {
        const auto r = runVersor("plot " + (dir / "scene.toml").string() + " -o " + (dir / "p.svg").string() + " " + options);
        INFO(r.err);
        REQUIRE(r.status == 0);
        std::set<std::string> names;
        for (const auto& e : readSvg(bytesOf(dir / "p.svg")))
            if (e.tag == "g" && e["class"] == "object") names.insert(e["data-name"]);
        return names;
    };
    CHECK(namesIn("--object 'arm, left'") == std::set<std::string>{"arm, left"});
    CHECK(namesIn("--object 'arm, left' --objects base") == std::set<std::string>{"arm, left", "base"});
    CHECK(namesIn("--objects arm --objects base") == std::set<std::string>{"arm", "base"});
    // In a comma list the same name is two names, " left" among them, which the scene has not.
    const auto split = runVersor("plot " + (dir / "scene.toml").string() + " -o " + (dir / "p.svg").string() + " --objects 'arm, left'");
    CHECK(split.status == 2);
    CHECK_CONTAINS(split.err, "no object named \" left\"");
}

namespace {
// An attitude log at 30 Hz, 6,000 rows (200 s, more frames than a plot draws
// points): a turn about z at 10°/s with a burst 0.04 s wide at 100 s. The
// steps between rows are written down here, so the peak speed is known.
struct BurstLog {
    std::vector<double> steps;  // steps[i]: degrees from row i-1 to row i (steps[0] = 0)
    std::string csv = "ax,ay,az,angle\n";
};
BurstLog burstLog() {
    BurstLog log;
    double angle = 0;
    for (int i = 0; i < 6000; ++i) {
        const double t = i / 30.0, burst = 63.4 * std::exp(-std::pow((t - 100.0) / 0.04, 2));
        const double step = i == 0 ? 0 : (10.0 + burst) / 30.0;
        angle += step;
        log.steps.push_back(step);
        char row[96];
        std::snprintf(row, sizeof row, "0,0,1,%.17g\n", angle);
        log.csv += row;
    }
    return log;
}
// The speed the plot defines at a row: the mean rate of the steps on either side.
double peakSpeed(const std::vector<double>& steps, std::size_t from, std::size_t to) {
    double peak = 0;
    for (std::size_t i = from; i <= to; ++i) {
        double angle = 0, time = 0;
        for (std::size_t j : {i, i + 1})
            if (j > from && j <= to) angle += steps[j], time += 1.0 / 30;
        peak = std::max(peak, angle / time);
    }
    return peak;
}
// The largest value a polyline reaches, read from its highest point.
double highest(const SvgElement& line) {
    double top = 1e300;
    for (const auto& pt : pointsOf(line)) top = std::min(top, pt.second);
    const double lo = panelValue(line, "min"), hi = panelValue(line, "max");
    return lo + (boxValue(line, "y") + boxValue(line, "height") - top) / boxValue(line, "height") * (hi - lo);
}
Plot plotLog(const std::string& name, const std::string& extraArguments) {
    const fs::path dir = scratchDirectory("plot-" + name);
    writeFile(dir / "burst.csv", burstLog().csv);
    writeFile(dir / "scene.toml", "[output]\nsize = [64, 48]\nfps = 30\n[[object]]\nname = \"imu\"\nmesh = \"cube\"\n"
                                  "keys = { file = \"burst.csv\", rate = 30, axis = [\"ax\", \"ay\", \"az\"], angle = \"angle\" }\n");
    Plot p;
    p.result = runVersor("plot " + (dir / "scene.toml").string() + " -o " + (dir / "plot.svg").string() + " " + extraArguments);
    p.svg = bytesOf(dir / "plot.svg");
    p.elements = readSvg(p.svg);
    return p;
}
}  // namespace

TEST_CASE("plot: a long log's short burst keeps its peak speed: each drawn point pair holds its run's extremes") {
    const BurstLog log = burstLog();
    const double expected = peakSpeed(log.steps, 0, log.steps.size() - 1);
    CHECK(expected > 50);  // the burst, not the 10°/s turn
    const Plot p = plotLog("burst", "");
    INFO(p.result.err);
    REQUIRE(p.result.status == 0);
    const SvgElement speed = select(p.elements, "imu", "speed").at(0);
    CHECK(pointsOf(speed).size() <= 2000);
    // Points are written to 0.01 px: a panel's height of them is about 0.005 % of its range each.
    CHECK(highest(speed) == doctest::Approx(expected).epsilon(2e-4));
    // The slowest the turn goes is kept as well: 10°/s, the panel's lowest point.
    double low = -1e300;
    for (const auto& pt : pointsOf(speed)) low = std::max(low, pt.second);
    CHECK(low == doctest::Approx(yOfValue(speed, 10.0)).epsilon(1e-4));
}

TEST_CASE("plot: --time A-B and --frames plot a window: its frames only, its own peak") {
    const BurstLog log = burstLog();
    for (const std::string window : {"--time 99-101", "--frames 2970-3030"}) {
        CAPTURE(window);
        const Plot p = plotLog("window", window);
        INFO(p.result.err);
        REQUIRE(p.result.status == 0);
        const SvgElement speed = select(p.elements, "imu", "speed").at(0);
        CHECK(pointsOf(speed).size() == 61);  // frames 2970 to 3030, 99 s to 101 s
        CHECK(panelValue(speed, "t0") == doctest::Approx(99.0));
        CHECK(panelValue(speed, "t1") == doctest::Approx(101.0));
        // At the window's edges the speed has only the window's own step.
        CHECK(highest(speed) == doctest::Approx(peakSpeed(log.steps, 2970, 3030)).epsilon(2e-4));
        CHECK(pointsOf(speed).front().first == doctest::Approx(xOfTime(speed, 99.0)).epsilon(1e-4));
    }
    for (const std::string bad : {"--time 5-2", "--time x-3", "--time 500-600", "--time 1-2 --frames 0-3", "--frames 9000"}) {
        CAPTURE(bad);
        const Plot p = plotLog("window-bad", bad);
        CHECK(p.result.status == 2);
        CHECK(p.svg.empty());  // no plot written
        CHECK_CONTAINS(p.result.err, bad.substr(0, bad.find(' ')));
    }
}

TEST_CASE("plot --time: a window one bit wide is refused with both its ends as two different numbers") {
    // 0.01 and the double after it: no frame of 30 fps lies between them.
    const double start = 0.01, end = std::nextafter(0.01, 1.0);
    char text[64];
    std::snprintf(text, sizeof text, "%.17g-%.17g", start, end);  // 17 digits name every double exactly
    const Plot p = plot("time-last-bit", std::string("--time ") + text);
    CHECK(p.result.status == 2);
    static const std::regex span("no frame's time lies in (\\S+)-(\\S+) s \\(the frames span 0-(\\S+) s\\)");
    std::smatch found;
    REQUIRE_MESSAGE(std::regex_search(p.result.err, found, span), p.result.err);
    CHECK(found[1] != found[2]);
    CHECK(std::strtod(found[1].str().c_str(), nullptr) == start);
    CHECK(std::strtod(found[2].str().c_str(), nullptr) == end);
    CHECK(std::strtod(found[3].str().c_str(), nullptr) == 1.0);  // frame 30 at 30 fps
}

TEST_CASE("plot --frames takes the lists and steps of render --frames: those frames' times, no others") {
    struct Case {
        const char* list;
        std::vector<int> frames;  // written out by hand from the grammar's definition
    } cases[] = {
        {"0,3,7-9", {0, 3, 7, 8, 9}},
        {"2-30:7", {2, 9, 16, 23, 30}},  // 2, 2+7, 2+14, 2+21, 2+28
        {"20,0-6:3", {0, 3, 6, 20}},
    };
    for (const Case& c : cases) {
        CAPTURE(c.list);
        const Plot p = plot("frame-list", std::string("--frames ") + c.list);
        INFO(p.result.err);
        REQUIRE(p.result.status == 0);
        const SvgElement angle = select(p.elements, "stepper", "angle").at(0);
        // 30 fps: frame f is at f/30 s; the axis spans the first to the last.
        CHECK(panelValue(angle, "t0") == doctest::Approx(c.frames.front() / 30.0));
        CHECK(panelValue(angle, "t1") == doctest::Approx(c.frames.back() / 30.0));
        const auto points = pointsOf(angle);
        REQUIRE(points.size() == c.frames.size());
        for (std::size_t i = 0; i < points.size(); ++i) CHECK(points[i].first == doctest::Approx(xOfTime(angle, c.frames[i] / 30.0)));
    }
    for (const std::string bad : {"0,,3", "0-9:0", "3:2", "0,31"}) {
        CAPTURE(bad);
        const Plot p = plot("frame-list-bad", "--frames " + bad);
        CHECK(p.result.status == 2);
        CHECK(p.svg.empty());
        CHECK_CONTAINS(p.result.err, "versor plot: --frames: ");
    }
}

namespace {
std::vector<unsigned char> pngPixels(const fs::path& path) {
    auto in = OIIO::ImageInput::open(path.string());
    REQUIRE(in);
    std::vector<unsigned char> pixels(std::size_t(in->spec().width) * std::size_t(in->spec().height) * 3);
    REQUIRE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, pixels.data()));
    return pixels;
}
fs::path namedPng(const std::string& folder, const std::string& name) {
    const fs::path dir = scratchDirectory("plot-glyph-" + folder);
    writeFile(dir / "scene.toml", "[output]\nsize = [64, 48]\nfps = 30\nframes = 3\n[[object]]\nname = \"" + name +
                                      "\"\nmesh = \"cube\"\n");
    const auto r = runVersor("plot " + (dir / "scene.toml").string() + " -o " + (dir / "plot.png").string());
    INFO(r.err);
    REQUIRE(r.status == 0);
    return dir / "plot.png";
}
}  // namespace

TEST_CASE("plot: a PNG draws U+2212 (minus) and the other marks the font path cannot as ASCII, never as boxes") {
    // The same picture as the ASCII spelling, pixel for pixel (the names are as long, so the layout is
    // the same): the minus (as in the flip legend's "q to −q") is drawn as a hyphen-minus, the
    // multiplication sign as "x", the middle dot as ".".
    CHECK(pngPixels(namedPng("minus", "q to \xE2\x88\x92q")) == pngPixels(namedPng("hyphen", "q to -q")));
    CHECK(pngPixels(namedPng("marks", "2\xC3\x97" "3\xC2\xB7")) == pngPixels(namedPng("ascii", "2x3.")));
    // A character with no ASCII stand-in is a question mark.
    CHECK(pngPixels(namedPng("other", "W\xC3\xBCrfel")) == pngPixels(namedPng("question", "W?rfel")));
}
