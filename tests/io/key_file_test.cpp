// Keys from data files: attitude logs as CSV, TSV and JSON Lines. Expected
// values are computed here from the rows written, independently of versor's
// parser.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <string>
#include <vector>

#include "scene_test_support.hpp"
#include "versor/quat/euler.hpp"
#include "versor/quat/rotation.hpp"
#include "versor/io/key_file.hpp"
#include "text_checks.hpp"

using namespace versor;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(VERSOR_TEST_OUTPUT_DIR) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

io::LoadResult loadWithData(const fs::path& dir, const std::string& keys, const std::string& objectExtra = "",
                               const std::string& top = "") {
    const std::string text = top + "[[object]]\nname = \"imu\"\nmesh = \"arrow\"\n" + objectExtra + "keys = " + keys + "\n";
    write(dir / "scene.toml", text);
    return io::loadSceneFile((dir / "scene.toml").string());
}

scene::Scene loadValidWithData(const fs::path& dir, const std::string& keys, const std::string& objectExtra = "",
                               const std::string& top = "") {
    auto r = loadWithData(dir, keys, objectExtra, top);
    INFO(test::messages(r));
    REQUIRE(r.scene);
    return std::move(*r.scene);
}

std::string onlyErrorWithData(const fs::path& dir, const std::string& keys) {
    const auto r = loadWithData(dir, keys);
    CHECK_FALSE(r.scene);
    CHECK(r.diagnostics.errorCount() >= 1);
    return test::messages(r);
}

// A rotation about a tilted axis by 40° a second, sampled at `rate` Hz, with
// every third sample negated and every fifth scaled off the unit sphere, as
// logs have them.
struct Log {
    std::vector<double> t;
    std::vector<Quatd> written;  // as in the file
    std::vector<Quatd> expected; // normalized, then on the hemisphere of the one before
};
Log makeLog(int rows, double rate) {
    Log log;
    const Vector3<double> axis = glm::normalize(Vector3<double>(1, 2, -0.5));
    for (int i = 0; i < rows; ++i) {
        const double t = i / rate;
        const Quatd q = fromAxisAngle(axis, Radians<double>(40 * std::numbers::pi / 180 * t));
        const double scale = (i % 5 == 4 ? 1.01 : 1.0) * (i % 3 == 2 ? -1.0 : 1.0);
        log.t.push_back(t);
        log.written.push_back(Quatd::fromWxyz(q.w() * scale, q.x() * scale, q.y() * scale, q.z() * scale));
        log.expected.push_back(q);  // the unit, sign-consistent original
    }
    return log;
}

std::string number(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}
}  // namespace

TEST_CASE("a CSV log's rotations come back at its own times, normalized and on one hemisphere, to 1e-12") {
    const auto dir = scratch("keys-csv");
    const Log log = makeLog(201, 100);
    std::string csv = "t,qw,qx,qy,qz,temperature\n";
    for (std::size_t i = 0; i < log.t.size(); ++i) {
        const Quatd& q = log.written[i];
        csv += number(log.t[i]) + "," + number(q.w()) + "," + number(q.x()) + "," + number(q.y()) + "," + number(q.z()) + ",21.5\n";
    }
    write(dir / "imu.csv", csv);
    const scene::Scene s = loadValidWithData(dir, "{ file = \"imu.csv\", time = \"t\", wxyz = [\"qw\", \"qx\", \"qy\", \"qz\"] }",
                                             "", "[output]\nfps = 100\n");
    const auto& track = s.objects[0].track;
    REQUIRE(track.samples);
    CHECK(track.samples->times.size() == 201);
    CHECK(track.samples->signFlips == 67);  // every third sample
    CHECK(s.output.frameCount == 201);      // to the last sample's time
    for (std::size_t i = 0; i < log.t.size(); ++i) {
        CAPTURE(i);
        const Quatd q = scene::evaluateRotation(track, log.t[i]);
        CHECK(test::close(q, log.expected[i], 1e-12));
    }
    // Between samples: the slerp of its neighbours (here the same motion).
    const double between = 0.555;
    const Quatd mid = scene::evaluateRotation(track, between);
    CHECK(test::close(mid, slerp(log.expected[55], log.expected[56], 0.5), 1e-12));
    // Before the first and after the last sample they hold.
    CHECK(test::close(scene::evaluateRotation(track, -1), log.expected.front(), 1e-12));
    CHECK(test::close(scene::evaluateRotation(track, 99), log.expected.back(), 1e-12));
}

TEST_CASE("a log ending between frames draws its last sample: ceil(D·fps) + 1 frames, the last clamped") {
    const auto dir = scratch("keys-last-sample");
    // 0 to 4.0272 s at 30 fps: 4.0272·30 = 120.816, so frames 0..121 and frame 121 shows the last sample.
    const double end = 4.0272;
    const Quatd last = fromAxisAngle<double>({0, 0, 1}, Radians<double>(std::numbers::pi / 2));
    write(dir / "end.csv", "t,w,x,y,z\n0,1,0,0,0\n" + number(end) + "," + number(last.w()) + ",0,0," + number(last.z()) + "\n");
    const scene::Scene s = loadValidWithData(dir, "{ file = \"end.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"] }");
    const std::int64_t frames = std::int64_t(std::ceil(end * 30)) + 1;
    CHECK(s.output.frameCount == frames);
    CHECK(s.output.timeOfFrame(frames - 1) == end);
    CHECK(test::close(scene::evaluateRotation(s.objects[0].track, s.output.timeOfFrame(frames - 1)), last, 1e-15));
}

TEST_CASE("a repeating log wraps alike at every wrap: the first sample at t0 + cL for c = 1, 2, 3") {
    const auto dir = scratch("keys-repeat");
    // Samples at 0, 0.5, 1 s about z (0°, 45°, 90°): L = 1, so t = 1, 2, 3 give 0°.
    std::string csv = "t,w,x,y,z\n";
    for (int i = 0; i <= 2; ++i) {
        const double half = i * 45.0 / 2 * std::numbers::pi / 180;
        csv += number(i * 0.5) + "," + number(std::cos(half)) + ",0,0," + number(std::sin(half)) + "\n";
    }
    write(dir / "loop.csv", csv);
    const scene::Scene s = loadValidWithData(dir, "{ file = \"loop.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"] }",
                                             "loop = \"repeat\"\n");
    const auto& track = s.objects[0].track;
    for (const double t : {1.0, 2.0, 3.0}) CHECK(scene::evaluateRotation(track, t) == track.samples->rotations.front());
    CHECK(test::close(scene::evaluateRotation(track, 2.25), fromAxisAngle<double>({0, 0, 1}, Radians<double>(std::numbers::pi / 8)), 1e-15));
}

namespace {
// A ROS-style log: %time in nanoseconds near 1.7e18 (a double holds such a
// time in seconds only to 2.4e-7 s), 10 ms apart with a few ns of jitter,
// turning about z at 50°/s. The expected scene times are integer differences
// taken here, then divided.
constexpr std::int64_t kEpoch = 1700000000123456789;
std::int64_t rosTime(int i) { return kEpoch + std::int64_t(i) * 10'000'000 + (i * 37) % 11; }
Quatd rosRotation(double seconds) { return fromAxisAngle<double>({0, 0, 1}, Radians<double>(50 * std::numbers::pi / 180 * seconds)); }
std::string rosLog(bool json) {
    std::string text = json ? "" : "%time,field.w,field.x,field.y,field.z\n";
    for (int i = 0; i < 50; ++i) {
        const Quatd q = rosRotation(double(rosTime(i) - kEpoch) / 1e9);
        if (json)
            text += "{\"t\": " + std::to_string(rosTime(i)) + ", \"w\": " + number(q.w()) + ", \"x\": 0, \"y\": 0, \"z\": " + number(q.z()) + "}\n";
        else
            text += std::to_string(rosTime(i)) + "," + number(q.w()) + ",0,0," + number(q.z()) + "\n";
    }
    return text;
}
void checkRosTimes(const scene::Scene& s, std::int64_t origin) {
    const auto& track = s.objects[0].track;
    REQUIRE(track.samples);
    REQUIRE(track.samples->times.size() == 50);
    for (int i = 0; i < 50; ++i) {
        CAPTURE(i);
        CHECK(std::abs(track.samples->times[std::size_t(i)] - double(rosTime(i) - origin) / 1e9) <= 1e-15);
    }
    // Between two samples: the slerp at the exact fraction of the interval.
    const double a = double(rosTime(20) - origin) / 1e9, b = double(rosTime(21) - origin) / 1e9;
    const double t = a + 0.3 * (b - a);
    const Quatd qa = rosRotation(double(rosTime(20) - kEpoch) / 1e9), qb = rosRotation(double(rosTime(21) - kEpoch) / 1e9);
    CHECK(test::close(scene::evaluateRotation(track, t), slerp(qa, qb, 0.3), 1e-13));
}
}  // namespace

TEST_CASE("epoch times in nanoseconds keep their nanoseconds: integer columns exact, the offset as written") {
    const auto dir = scratch("keys-epoch");
    write(dir / "ros.csv", rosLog(false));
    const std::string keys = "{ file = \"ros.csv\", time = \"%time\", time_unit = \"ns\", wxyz = [\"field.w\", \"field.x\", "
                             "\"field.y\", \"field.z\"]";
    SUBCASE("time_offset = -1700000000.123456789 places the first row at 0 exactly") {
        checkRosTimes(loadValidWithData(dir, keys + ", time_offset = -1700000000.123456789 }"), kEpoch);
    }
    SUBCASE("time_origin = \"first\" counts from the first row") {
        checkRosTimes(loadValidWithData(dir, keys + ", time_origin = \"first\" }"), rosTime(0));
    }
    SUBCASE("JSON Lines integers too") {
        write(dir / "ros.jsonl", rosLog(true));
        checkRosTimes(loadValidWithData(dir, "{ file = \"ros.jsonl\", time = \"t\", time_unit = \"ns\", time_origin = \"first\", "
                                             "wxyz = [\"w\", \"x\", \"y\", \"z\"] }"),
                      rosTime(0));
    }
    SUBCASE("without either, every frame falls before the first sample: an error that suggests time_origin") {
        const auto r = loadWithData(dir, keys + " }", "", "[output]\nframes = 301\n");
        CHECK_FALSE(r.scene);
        const std::string m = test::messages(r);
        CHECK_CONTAINS(m, "falls before the data file's first sample");
        CHECK_CONTAINS(m, "time_origin = \"first\"");
        // No frame count given: the length is the error, with the same hint.
        const auto whole = loadWithData(dir, keys + " }");
        CHECK_FALSE(whole.scene);
        CHECK_CONTAINS(test::messages(whole), "like epoch timestamps: time_origin = \"first\"");
    }
}

TEST_CASE("exact numbers: a decimal's whole part exactly, its fraction to a double") {
    using io::parseExactNumber;
    CHECK(parseExactNumber("1700000000123456789")->whole == 1700000000123456789);
    CHECK(parseExactNumber("1700000000123456789")->fraction == 0);
    const auto n = parseExactNumber(" -1700000000.123456789 ");
    REQUIRE(n);
    CHECK(n->whole == -1700000000);
    CHECK(n->fraction == -0.123456789);
    CHECK(parseExactNumber("2.5e3")->whole == 2500);
    CHECK(parseExactNumber("+.5")->fraction == 0.5);
    CHECK_FALSE(parseExactNumber("12a"));
    CHECK_FALSE(parseExactNumber("."));
    CHECK_FALSE(parseExactNumber(""));
}

TEST_CASE("signs = as-given keeps each sample's sign, so a flipped sample turns the long way") {
    const auto dir = scratch("keys-as-given");
    write(dir / "q.csv", "t,w,x,y,z\n0,1,0,0,0\n1,-0.9999,0,0.0141418,0\n");
    const std::string keys = "{ file = \"q.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"]";
    const scene::Scene shortest = loadValidWithData(dir, keys + " }");
    const scene::Scene asGiven = loadValidWithData(dir, keys + ", signs = \"as-given\" }");
    CHECK(asGiven.objects[0].track.samples->rotations[1].w() < 0);
    CHECK(shortest.objects[0].track.samples->rotations[1].w() > 0);
    // Half-way, the shorter path has turned under a degree, the given one about 180°.
    const Quatd a = scene::evaluateRotation(shortest.objects[0].track, 0.5);
    const Quatd b = scene::evaluateRotation(asGiven.objects[0].track, 0.5);
    CHECK(angularDistance(Quatd(), a).value < std::numbers::pi / 180);
    CHECK(angularDistance(Quatd(), b).value > 3.1);
}

TEST_CASE("every rotation form and time form of a data file") {
    const auto dir = scratch("keys-forms");
    const double yaw = 30, pitch = -20, roll = 10;
    const Quatd euler = fromEuler<double>({Radians<double>(yaw * std::numbers::pi / 180), Radians<double>(pitch * std::numbers::pi / 180),
                                           Radians<double>(roll * std::numbers::pi / 180)},
                                          EulerOrder::ZYX, EulerConvention::Intrinsic);
    SUBCASE("euler in degrees, intrinsic ZYX, times in milliseconds") {
        write(dir / "e.csv", "ms,yaw,pitch,roll\n0,0,0,0\n500," + number(yaw) + "," + number(pitch) + "," + number(roll) + "\n");
        const scene::Scene s = loadValidWithData(dir, "{ file = \"e.csv\", time = \"ms\", time_unit = \"ms\", euler = [\"yaw\", "
                                                      "\"pitch\", \"roll\"], order = \"ZYX\", convention = \"intrinsic\", unit = \"deg\" }");
        CHECK(s.objects[0].track.samples->times[1] == 0.5);
        CHECK(test::close(scene::evaluateRotation(s.objects[0].track, 0.5), euler, 1e-12));
    }
    SUBCASE("euler in radians, extrinsic") {
        const Quatd extrinsic = fromEuler<double>({Radians<double>(0.1), Radians<double>(0.2), Radians<double>(0.3)},
                                                  EulerOrder::XYZ, EulerConvention::Extrinsic);
        write(dir / "e.tsv", "t\ta\tb\tc\n0\t0.1\t0.2\t0.3\n");
        const scene::Scene s = loadValidWithData(dir, "{ file = \"e.tsv\", time = \"t\", euler = [\"a\", \"b\", \"c\"], "
                                                      "order = \"XYZ\", convention = \"extrinsic\", unit = \"rad\" }");
        CHECK(test::close(s.objects[0].track.samples->rotations[0], extrinsic, 1e-15));
    }
    SUBCASE("xyzw at a sample rate, with no time column") {
        write(dir / "r.csv", "x,y,z,w\n0,0,0,1\n0,0,1,0\n0,0,0,1\n");
        const scene::Scene s = loadValidWithData(dir, "{ file = \"r.csv\", rate = 4, xyzw = [\"x\", \"y\", \"z\", \"w\"], "
                                                      "signs = \"as-given\" }");
        const auto& samples = *s.objects[0].track.samples;
        CHECK(samples.times == std::vector<double>{0, 0.25, 0.5});
        CHECK(test::close(samples.rotations[1], Quatd::fromWxyz(0, 0, 0, 1), 0.0));
    }
    SUBCASE("axis and angle columns") {
        write(dir / "a.csv", "t,ax,ay,az,deg\n0,0,0,5,0\n1,0,0,5,90\n");
        const scene::Scene s = loadValidWithData(dir, "{ file = \"a.csv\", time = \"t\", axis = [\"ax\", \"ay\", \"az\"], angle = \"deg\" }");
        CHECK(test::close(scene::evaluateRotation(s.objects[0].track, 1),
                          fromAxisAngle<double>({0, 0, 1}, Radians<double>(std::numbers::pi / 2)), 1e-15));
    }
    SUBCASE("JSON Lines, with a time offset, a time scale and a sub-range") {
        write(dir / "log.jsonl", "{\"t\": 10, \"q\": [1], \"w\": 1, \"x\": 0, \"y\": 0, \"z\": 0}\n"
                                 "{\"z\": 0, \"y\": 0.7071067811865476, \"x\": 0, \"w\": 0.7071067811865476, \"t\": 11}\n"
                                 "{\"t\": 12, \"w\": 0, \"x\": 0, \"y\": 1, \"z\": 0}\n"
                                 "{\"t\": 13, \"w\": 1, \"x\": 0, \"y\": 0, \"z\": 0}\n");
        const scene::Scene s = loadValidWithData(dir, "{ file = \"log.jsonl\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"], "
                                                      "range = [11, 12], time_offset = -22, time_scale = 2 }");
        const auto& samples = *s.objects[0].track.samples;
        CHECK(samples.times == std::vector<double>{0, 2});  // 11 and 12 s of the log, · 2 − 22
        CHECK(test::close(samples.rotations[1], Quatd::fromWxyz(0, 0, 1, 0), 1e-15));
    }
    SUBCASE("cubic interpolation passes through every sample and is smooth between") {
        const Log log = makeLog(11, 2);
        std::string csv = "t,w,x,y,z\n";
        for (std::size_t i = 0; i < log.t.size(); ++i)
            csv += number(log.t[i]) + "," + number(log.expected[i].w()) + "," + number(log.expected[i].x()) + "," +
                   number(log.expected[i].y()) + "," + number(log.expected[i].z()) + "\n";
        write(dir / "c.csv", csv);
        const scene::Scene s = loadValidWithData(dir, "{ file = \"c.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"], interp = \"cubic\" }");
        for (std::size_t i = 0; i < log.t.size(); ++i) CHECK(test::close(scene::evaluateRotation(s.objects[0].track, log.t[i]), log.expected[i], 1e-12));
        // A constant-rate rotation is reproduced between samples too (Catmull-Rom velocities are exact for it).
        CHECK(test::close(scene::evaluateRotation(s.objects[0].track, 2.3), fromAxisAngle(glm::normalize(Vector3<double>(1, 2, -0.5)),
                          Radians<double>(40 * std::numbers::pi / 180 * 2.3)), 1e-9));
    }
}

TEST_CASE("JSON Lines fields nested in objects are named by their path, and a field named with the dots wins") {
    const fs::path dir = scratch("keys-jsonl-nested");
    // As ROS's bag-to-JSON tools write a PoseStamped: the time in a header
    // object, the quaternion two objects down, top-level fields on either
    // side of the nested ones, and fields in any order.
    write(dir / "pose.jsonl",
          "{\"seq\": 0, \"header\": {\"stamp\": {\"sec\": 0.5}}, \"pose\": {\"position\": {\"x\": 1}, "
          "\"orientation\": {\"x\": 0, \"y\": 0, \"z\": 0, \"w\": 1}}, \"frame\": \"map\"}\n"
          "{\"pose\": {\"orientation\": {\"w\": 0.7071067811865476, \"z\": 0.7071067811865476, \"y\": 0, \"x\": 0}}, "
          "\"header\": {\"stamp\": {\"sec\": 1.5}}}\n");
    const scene::Scene s = loadValidWithData(
        dir, "{ file = \"pose.jsonl\", time = \"header.stamp.sec\", "
             "wxyz = [\"pose.orientation.w\", \"pose.orientation.x\", \"pose.orientation.y\", \"pose.orientation.z\"] }");
    const auto& samples = *s.objects[0].track.samples;
    CHECK(samples.times == std::vector<double>{0.5, 1.5});
    CHECK(test::close(samples.rotations[1], fromAxisAngle<double>({0, 0, 1}, Radians<double>(std::numbers::pi / 2)), 1e-15));

    // A field whose own name has the dots is what the file wrote: it is read, not the nested one.
    write(dir / "dotted.jsonl", "{\"q.w\": 0, \"q\": {\"w\": 1, \"y\": 0}, \"q.y\": 1, \"x\": 0, \"z\": 0}\n");
    const scene::Scene d = loadValidWithData(dir, "{ file = \"dotted.jsonl\", rate = 10, wxyz = [\"q.w\", \"x\", \"q.y\", \"z\"] }");
    CHECK(test::close(d.objects[0].track.samples->rotations[0], Quatd::fromWxyz(0, 0, 1, 0), 1e-15));

    // A path that stops short, or runs through a number, names the line and the whole path.
    write(dir / "short.jsonl", "{\"pose\": {\"orientation\": {\"w\": 1, \"x\": 0, \"y\": 0, \"z\": 0}}}\n"
                               "{\"pose\": {\"orientation\": 3}}\n");
    const std::string message = onlyErrorWithData(dir, "{ file = \"short.jsonl\", rate = 10, "
                                                       "wxyz = [\"pose.orientation.w\", \"pose.orientation.x\", \"pose.orientation.y\", \"pose.orientation.z\"] }");
    CHECK_CONTAINS(message, "short.jsonl:2:1: error:");
    CHECK_CONTAINS(message, "the object has no field \"pose.orientation.w\", at its top or nested by its dots");

    // A line read by paths is checked whole: a broken number after the fields read, or nesting past 64 levels.
    std::string deep = "{\"pose\": {\"orientation\": {\"w\": 1, \"x\": 0, \"y\": 0, \"z\": 0}}, \"d\": ";
    for (int i = 0; i < 70; ++i) deep += "[";
    for (int i = 0; i < 70; ++i) deep += "]";
    write(dir / "broken.jsonl", "{\"pose\": {\"orientation\": {\"w\": 1, \"x\": 0, \"y\": 0, \"z\": 0 .5}}}\n" + deep + "}\n");
    const std::string broken = onlyErrorWithData(dir, "{ file = \"broken.jsonl\", rate = 10, "
                                                      "wxyz = [\"pose.orientation.w\", \"pose.orientation.x\", \"pose.orientation.y\", \"pose.orientation.z\"] }");
    CHECK_CONTAINS(broken, "broken.jsonl:1:1: error:");
    CHECK_CONTAINS(broken, "broken.jsonl:2:1: error:");
    CHECK_CONTAINS(broken, "not well formed, or nested over 64 deep");

    // A name of 200,000 dots is looked up in as many steps as the line nests, no more.
    std::string dots;
    for (int i = 0; i < 200000; ++i) dots += "a.";
    write(dir / "deep.jsonl", "{\"a\": {\"a\": {\"w\": 1}}, \"x\": 0, \"y\": 0, \"z\": 0}\n");
    CHECK_CONTAINS(onlyErrorWithData(dir, "{ file = \"deep.jsonl\", rate = 10, wxyz = [\"" + dots + "w\", \"x\", \"y\", \"z\"] }"),
                   "deep.jsonl:1:1: error:");
}

TEST_CASE("two sample times one bit apart print as two different numbers, each reading back as itself") {
    const auto dir = scratch("keys-last-bit");
    const std::string keys = "{ file = \"close.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"] }";
    // 1 + 2^-52, the double after 1, then 1: the second row is not after the first.
    write(dir / "close.csv", "t,w,x,y,z\n1.0000000000000002,1,0,0,0\n1,1,0,0,0\n");
    const std::string message = onlyErrorWithData(dir, keys);
    static const std::regex times("time (\\S+) s is not after the previous row's (\\S+) s \\(line 2\\)");
    std::smatch found;
    REQUIRE_MESSAGE(std::regex_search(message, found, times), message);
    const std::string now = found[1], previous = found[2];
    CHECK(now != previous);
    CHECK(std::strtod(now.c_str(), nullptr) == 1.0);
    CHECK(std::strtod(previous.c_str(), nullptr) == std::nextafter(1.0, 2.0));
}

TEST_CASE("bad data files name the data file's line and column and the scene key that named it") {
    const auto dir = scratch("keys-bad");
    const std::string keys = "{ file = \"bad.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"] }";
    const std::string key = "error: object[0].keys.file (" + (dir / "scene.toml").string() + ":4:";
    const auto errorFor = [&](const std::string& csv) {
        write(dir / "bad.csv", csv);
        return onlyErrorWithData(dir, keys);
    };
    CHECK(errorFor("t,w,x,y\n0,1,0,0\n").find("bad.csv:1: " + key) == 0);
    CHECK_CONTAINS(errorFor("t,w,x,y\n0,1,0,0\n"), "no column is named \"z\"; the header names t, w, x, y");
    CHECK(errorFor("t,w,x,y,z\n0,1,0,0,0\n0.1,1,zero,0,0\n").find("bad.csv:3:7: " + key) == 0);
    CHECK_CONTAINS(errorFor("t,w,x,y,z\n0,1,0,0,0\n0.1,1,zero,0,0\n"), "column \"x\": expected a number");
    CHECK(errorFor("t,w,x,y,z\n0,1,0,0,0\n0.1,1,0,0\n").find("bad.csv:3:") == 0);
    CHECK(errorFor("t,w,x,y,z\n0,nan,0,0,0\n").find("bad.csv:2:3: ") == 0);
    CHECK_CONTAINS(errorFor("t,w,x,y,z\n0,1,0,inf,0\n"), "column \"y\": expected a finite number");
    CHECK_CONTAINS(errorFor("t,w,x,y,z\n0,0,0,0,0\n"), "the quaternion is zero");
    CHECK(errorFor("t,w,x,y,z\n0,1,0,0,0\n0,1,0,0,0\n").find("bad.csv:3:1: ") == 0);
    CHECK_CONTAINS(errorFor("t,w,x,y,z\n0,1,0,0,0\n0.5,1,0,0,0\n0.2,1,0,0,0\n"),
                   "time 0.2 s is not after the previous row's 0.5 s (line 3)");
    CHECK_CONTAINS(errorFor(""), "the file is empty");
    CHECK_CONTAINS(errorFor("t,w,x,y,z\n"), "the file has no data rows");
    static const char binary[] = "t,w,x,y,z\n0,1,0,0,0\n\x7f" "ELF\0\0\0";  // NULs in a line: not text
    const std::string notText(binary, sizeof binary - 1);
    CHECK(errorFor(notText).find("bad.csv:3:5: ") == 0);
    CHECK_CONTAINS(errorFor(notText), "this is not a text file");
    CHECK_CONTAINS(errorFor("t,w,x,y,z\n" + std::string(70000, '1') + "\n"), "longer than 65536 bytes");
    // A million bad rows are reported twenty times, not a million.
    std::string many = "t,w,x,y,z\n";
    for (int i = 0; i < 1000; ++i) many += std::to_string(i) + ",a,0,0,0\n";
    write(dir / "bad.csv", many);
    const auto flood = loadWithData(dir, keys);
    CHECK(flood.diagnostics.errorCount() == 20);
    CHECK_CONTAINS(test::messages(flood), "stopped reading after 20 errors");
    // The scene's own keys are checked before any file is read.
    CHECK_CONTAINS(onlyErrorWithData(dir, "{ file = \"bad.csv\", wxyz = [\"w\", \"x\", \"y\", \"z\"] }"), "give a time column");
    CHECK_CONTAINS(onlyErrorWithData(dir, "{ file = \"bad.csv\", time = \"t\", euler = [\"a\", \"b\", \"c\"] }"),
                   "keys.order: missing");
    CHECK_CONTAINS(onlyErrorWithData(dir, "{ file = \"bad.csv\", time = \"t\", euler = [\"a\", \"b\", \"c\"], order = \"zyx\" }"),
                   "in upper case");
    CHECK_CONTAINS(onlyErrorWithData(dir, "{ file = \"../outside.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"] }"),
                   "cannot use the data file");
    CHECK_CONTAINS(onlyErrorWithData(dir, "{ file = \"/dev/zero\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"] }"),
                   "outside the folders this scene may read");
}

TEST_CASE("an object without a mesh is a group its children follow") {
    const auto r = test::loadText("[[object]]\nname = \"group\"\nposition = [2, 0, 0]\nrotation = { axis = [0, 0, 1], angle = 90 }\n"
                                  "[[object]]\nname = \"box\"\nmesh = \"cube\"\nparent = \"group\"\nposition = [1, 0, 0]\n"
                                  "[[object]]\nname = \"arrow\"\nmesh = \"arrow\"\nparent = \"group\"\n");
    INFO(test::messages(r));
    REQUIRE(r.scene);
    CHECK_FALSE(r.scene->objects[0].mesh);
    std::vector<scene::ObjectState> states;
    scene::evaluateScene(*r.scene, 0, states);
    // The box at (1, 0, 0) in the group's frame: turned 90° about Z and moved by (2, 0, 0).
    const glm::dvec4 box = states[1].world * glm::dvec4(0, 0, 0, 1);
    CHECK(box.x == doctest::Approx(2));
    CHECK(box.y == doctest::Approx(1));
    CHECK(test::loadText("[[object]]\nname = \"g\"\npivot = \"center\"\n").diagnostics.errorCount() == 1);
}

TEST_CASE("a data file's times stay finite and increasing once time_scale and time_offset apply") {
    const auto dir = scratch("keys-scaled-times");
    // Rows at ±1.7e308 s scaled by 1e6 were ±inf: "validate" said -inf s to inf s and frames came out NaN.
    write(dir / "far.csv", "t,w,x,y,z\n-1.7e308,1,0,0,0\n1.7e308,0,1,0,0\n");
    const std::string far = "{ file = \"far.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"], time_scale = 1e6 }";
    const auto r = loadWithData(dir, far, "", "[output]\nframes = 4\n");
    CHECK_FALSE(r.scene);
    const std::string m = test::messages(r);
    CHECK(m.find("far.csv:2:1: ") == 0);
    CHECK_CONTAINS(m,
                   "time -1.7e+308 s becomes -inf s with time_scale and time_offset; a sample's time must lie within -1e+12 to 1e+12 s");
    // Unscaled, the same rows are still far beyond any scene time: their difference alone overflows.
    write(dir / "far.csv", "t,w,x,y,z\n-1.7e308,1,0,0,0\n1.7e308,0,1,0,0\n");
    CHECK_CONTAINS(onlyErrorWithData(dir, "{ file = \"far.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"] }"),
                   "must lie within");
    // A rate so low that the second row's time overflows.
    write(dir / "rate.csv", "w,x,y,z\n1,0,0,0\n0,1,0,0\n");
    CHECK(onlyErrorWithData(dir, "{ file = \"rate.csv\", rate = 1e-308, wxyz = [\"w\", \"x\", \"y\", \"z\"] }").find("rate.csv:3:") == 0);
    // A time_scale so small that two distinct times round to one: 1 + 1e-300·(0.5 - 0) is 1 in doubles.
    write(dir / "tiny.csv", "t,w,x,y,z\n0,1,0,0,0\n0.5,0,1,0,0\n");
    const std::string tiny =
        onlyErrorWithData(dir, "{ file = \"tiny.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"], time_scale = 1e-300, time_offset = 1 }");
    CHECK(tiny.find("tiny.csv:3:1: ") == 0);
    CHECK_CONTAINS(tiny, "scaled times must strictly increase");
    // Within the bound all is as before: 1e11 s scaled by 10 is 1e12 s, the edge.
    write(dir / "edge.csv", "t,w,x,y,z\n0,1,0,0,0\n1e11,0,1,0,0\n");
    const auto edge = loadWithData(dir, "{ file = \"edge.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"], time_scale = 10 }", "",
                                   "[output]\nframes = 4\n");
    INFO(test::messages(edge));
    CHECK(edge.scene);
}

TEST_CASE("a data file that is no table is never quoted in a message") {
    const auto dir = scratch("keys-not-quoted");
    const std::string keys = "{ file = \"secrets.env\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"] }";
    for (const std::string env : {"TOKEN=hunter2-abcdef\n", "API_KEY=s3cr3t,DB=postgres://u:p@h\n", "hunter2 is the password, keep it\n"}) {
        CAPTURE(env);
        write(dir / "secrets.env", env);
        const std::string m = onlyErrorWithData(dir, keys);
        CHECK_NOT_CONTAINS(m, "hunter2");
        CHECK_NOT_CONTAINS(m, "s3cr3t");
        CHECK_NOT_CONTAINS(m, "postgres");
        CHECK_CONTAINS(m, "is not a header row of column names");
    }
}

TEST_CASE("quoted CSV fields are read by RFC 4180: doubled quotes and commas inside stay in the field") {
    const auto dir = scratch("keys-rfc4180");
    // An unused "note" column holding a quote and a comma, before and after the used ones.
    write(dir / "log.csv", "\"note\",t,w,x,y,z,\"a \"\"quoted\"\" name\"\n"
                           "\"he said \"\"hi, there\"\"\",0,1,0,0,0,\"x, y\"\n"
                           "plain,1,0,1,0,0,\"\"\n");
    const auto s = loadValidWithData(dir, "{ file = \"log.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"] }");
    REQUIRE(s.objects[0].track.samples);
    CHECK(s.objects[0].track.samples->times == std::vector<double>{0, 1});
    // A column whose quoted name holds a doubled quote is found by its name with one quote.
    const auto named = loadValidWithData(dir, "{ file = \"log.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"] }");
    CHECK(named.objects[0].track.samples->rotations.size() == 2);
    write(dir / "bad.csv", "\"note\",t,w,x,y,z\n\"he said \"\"hi, there\"\"\",0,1,zero,0,0\n");
    // The bad cell is the x column: column 29, after the 26-byte quoted note, ",0,1,".
    const std::string m = onlyErrorWithData(dir, "{ file = \"bad.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"] }");
    CHECK(m.find("bad.csv:2:" + std::to_string(std::string("\"he said \"\"hi, there\"\"\",0,1,").size() + 1) + ": ") == 0);
    CHECK_CONTAINS(m, "column \"x\": expected a number");
}

TEST_CASE("data-file samples 180° apart, or q then -q as given, are warned of as TOML keys are, and q to -q holds the pose") {
    const auto dir = scratch("keys-ambiguous-steps");
    const std::string keys = "{ file = \"q.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"]";
    // Identity, then 180° about X: the direction of the turn is ambiguous.
    write(dir / "q.csv", "t,w,x,y,z\n0,1,0,0,0\n1,0,1,0,0\n2,0,1,0,0\n3,1,0,0,0\n");
    const auto half = loadWithData(dir, keys + " }");
    REQUIRE(half.scene);
    const std::string halfMessages = test::messages(half);
    CHECK(halfMessages.find("q.csv:3:3: warning: ") == 0);
    CHECK_CONTAINS(halfMessages, "is exactly 180° from the previous row's, so the direction of the turn is ambiguous");
    CHECK_CONTAINS(halfMessages, "1 more rows step 180°");
    // The same step as TOML keys, for the same warning.
    write(dir / "scene.toml", "[[object]]\nname = \"k\"\nmesh = \"cube\"\n[[object.keys]]\ntime = 0\nwxyz = [1, 0, 0, 0]\n"
                              "[[object.keys]]\ntime = 1\nwxyz = [0, 1, 0, 0]\n");
    const auto toml = io::loadSceneFile((dir / "scene.toml").string());
    CHECK_CONTAINS(test::messages(toml), "is exactly 180°");

    // q then -q as given: no axis; warned, and every interpolation holds the pose half-way.
    write(dir / "q.csv", "t,w,x,y,z\n0,0.5,0.5,0.5,-0.5\n1,-0.5,-0.5,-0.5,0.5\n2,0.5,0.5,0.5,-0.5\n");
    const Quatd q = Quatd::fromWxyz(0.5, 0.5, 0.5, -0.5);
    for (const char* interp : {"linear", "cubic"}) {
        CAPTURE(interp);
        const auto given = loadWithData(dir, keys + ", signs = \"as-given\", interp = \"" + interp + "\" }");
        REQUIRE(given.scene);
        CHECK_CONTAINS(test::messages(given), "is the previous row's quaternion negated");
        for (const double t : {0.25, 0.5, 0.75, 1.5}) {
            CAPTURE(t);
            // The same orientation as q: its rotation matrix, whichever sign.
            CHECK(angularDistance(q, scene::evaluateRotation(given.scene->objects[0].track, t)).value < 1e-9);
        }
    }
    // With signs = "shortest" the flip is undone and nothing is warned of.
    const auto shortest = loadWithData(dir, keys + " }");
    REQUIRE(shortest.scene);
    CHECK_NOT_CONTAINS(test::messages(shortest), "warning");
}

namespace {
// Two vehicles in one long-format log, rows interleaved in time; vehicle 1
// holds still, vehicle 2 turns 90° about z, and a vehicle 3 row whose
// rotation cells are not numbers, which no filter below keeps.
const char* kFleetLog =
    "t,vehicle,mode,w,x,y,z\n"
    "10,1,auto,1,0,0,0\n"
    "10.5,2,auto,1,0,0,0\n"
    "11,1,manual,1,0,0,0\n"
    "11.25,3,auto,n/a,n/a,n/a,n/a\n"
    "11.5,2,auto,0.7071067811865476,0,0,0.7071067811865476\n"
    "12,1,auto,1,0,0,0\n"
    "12.5,2,manual,0,0,0,1\n";

io::LoadResult loadFleet(const fs::path& dir, const std::vector<std::string>& filters, const std::string& extra = "") {
    std::string text;
    for (std::size_t i = 0; i < filters.size(); ++i)
        text += "[[object]]\nname = \"v" + std::to_string(i) + "\"\nmesh = \"arrow\"\nkeys = { file = \"fleet.csv\", time = \"t\", " +
                "wxyz = [\"w\", \"x\", \"y\", \"z\"], where = " + filters[i] + extra + " }\n";
    write(dir / "fleet.csv", kFleetLog);
    write(dir / "scene.toml", text);
    return io::loadSceneFile((dir / "scene.toml").string());
}
}  // namespace

TEST_CASE("where keeps the rows whose cells equal the values, several columns ANDed, so one log gives several objects") {
    const fs::path dir = scratch("keys-where");
    SUBCASE("one object a vehicle, from the same file") {
        const auto r = loadFleet(dir, {"{ vehicle = 1 }", "{ vehicle = 2 }", "{ vehicle = 2, mode = \"auto\" }"});
        INFO(test::messages(r));
        REQUIRE(r.scene);
        const auto& objects = r.scene->objects;
        CHECK(objects[0].track.samples->times == std::vector<double>{10, 11, 12});
        CHECK(objects[1].track.samples->times == std::vector<double>{10.5, 11.5, 12.5});
        CHECK(objects[2].track.samples->times == std::vector<double>{10.5, 11.5});
        // Vehicle 2's quarter turn about z at 11.5 s of the log, and vehicle 1 still.
        CHECK(test::close(objects[1].track.samples->rotations[1], fromAxisAngle<double>({0, 0, 1}, Radians<double>(std::numbers::pi / 2)), 1e-15));
        CHECK(test::close(scene::evaluateRotation(objects[0].track, 11.5), Quatd(), 1e-15));
    }
    SUBCASE("time_origin = \"first\" counts from the log's first row, so vehicles that start apart keep one clock") {
        // Vehicle 2 starts 0.5 s after the log's first row (vehicle 1's):
        // each time minus 10 s, the first row's.
        const auto r = loadFleet(dir, {"{ vehicle = 1 }", "{ vehicle = 2 }"}, ", time_origin = \"first\"");
        INFO(test::messages(r));
        REQUIRE(r.scene);
        CHECK(r.scene->objects[0].track.samples->times == std::vector<double>{10 - 10., 11 - 10., 12 - 10.});
        CHECK(r.scene->objects[1].track.samples->times == std::vector<double>{10.5 - 10, 11.5 - 10, 12.5 - 10});
        // Only vehicle 2: the origin is still the log's first row, not vehicle 2's.
        const auto alone = loadFleet(dir, {"{ vehicle = 2 }"}, ", time_origin = \"first\", time_offset = 1");
        INFO(test::messages(alone));
        REQUIRE(alone.scene);
        CHECK(alone.scene->objects[0].track.samples->times == std::vector<double>{1.5, 2.5, 3.5});
    }
    SUBCASE("JSON Lines: the origin is the first line with a numeric time, whatever kind of message it is") {
        write(dir / "mixed.jsonl",
              "{\"type\": \"gps\", \"lat\": 48.1}\n"
              "{\"type\": \"baro\", \"t\": 100.25}\n"
              "{\"type\": \"att\", \"t\": 101, \"w\": 1, \"x\": 0, \"y\": 0, \"z\": 0}\n"
              "{\"type\": \"att\", \"t\": 102.5, \"w\": 0, \"x\": 1, \"y\": 0, \"z\": 0}\n");
        const scene::Scene s = loadValidWithData(dir, "{ file = \"mixed.jsonl\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"], "
                                                      "time_origin = \"first\", where = { type = \"att\" } }");
        CHECK(s.objects[0].track.samples->times == std::vector<double>{101 - 100.25, 102.5 - 100.25});
    }
    SUBCASE("a filter no row matches lists the values the column holds") {
        const auto r = loadFleet(dir, {"{ vehicle = 7 }"});
        CHECK_FALSE(r.scene);
        const std::string m = test::messages(r);
        CHECK_CONTAINS(m, "fleet.csv:8: error: ");
        CHECK_CONTAINS(m, "no row has vehicle = 7; column \"vehicle\" holds 1, 2, 3");
        const auto both = loadFleet(dir, {"{ vehicle = 3, mode = \"manual\" }"});
        CHECK_CONTAINS(test::messages(both), "no row has mode = \"manual\" and vehicle = 3; column \"mode\" holds auto, manual; "
                                             "column \"vehicle\" holds 1, 2, 3");
    }
    SUBCASE("an integer is compared exactly, past a double's 53 bits") {
        write(dir / "ids.csv", "id,w,x,y,z\n9007199254740992,1,0,0,0\n9007199254740993,0,0,1,0\n9007199254740994,1,0,0,0\n");
        const scene::Scene s = loadValidWithData(dir, "{ file = \"ids.csv\", rate = 10, wxyz = [\"w\", \"x\", \"y\", \"z\"], where = { id = 9007199254740993 } }");
        REQUIRE(s.objects[0].track.samples->times.size() == 1);
        CHECK(test::close(s.objects[0].track.samples->rotations[0], Quatd::fromWxyz(0, 0, 1, 0), 0.0));
    }
    SUBCASE("JSON Lines: other kinds of message are skipped whatever they hold, and a dotted key names a nested field") {
        write(dir / "bus.jsonl",
              "{\"type\": \"gps\", \"lat\": 48.1}\n"
              "{\"type\": \"att\", \"src\": {\"id\": 4, \"ok\": true}, \"t\": 1, \"w\": 1, \"x\": 0, \"y\": 0, \"z\": 0}\n"
              "{\"type\": \"att\", \"src\": {\"id\": 5, \"ok\": true}, \"t\": 2, \"w\": 0, \"x\": 1, \"y\": 0, \"z\": 0}\n"
              "{\"type\": \"att\", \"src\": {\"id\": 4, \"ok\": false}, \"t\": 3, \"w\": 0, \"x\": 0, \"y\": 1, \"z\": 0}\n"
              "{\"type\": \"att\", \"src\": {\"id\": \"4\", \"ok\": true}, \"t\": 4, \"w\": 0, \"x\": 0, \"y\": 0, \"z\": 1}\n"
              "{\"type\": \"att\", \"src\": {\"id\": 4.0, \"ok\": true}, \"t\": 5, \"w\": 0, \"x\": 0, \"y\": 0, \"z\": 1}\n");
        const scene::Scene s = loadValidWithData(dir, "{ file = \"bus.jsonl\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"], "
                                                      "where = { type = \"att\", src.id = 4, src.ok = true } }");
        // Rows 2 and 6: the string "4" is not the number 4; 4.0 is.
        CHECK(s.objects[0].track.samples->times == std::vector<double>{1, 5});
        const std::string m = onlyErrorWithData(dir, "{ file = \"bus.jsonl\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"], where = { type = \"imu\" } }");
        CHECK_CONTAINS(m, "no row has type = \"imu\"; column \"type\" holds \"gps\", \"att\"");
    }
    SUBCASE("a value that is no number, string or boolean, an empty table, or a column the header lacks, is an error at its place") {
        write(dir / "fleet.csv", kFleetLog);
        const std::string list = onlyErrorWithData(dir, "{ file = \"fleet.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"], where = { vehicle = [1, 2] } }");
        CHECK_CONTAINS(list, "object[0].keys.where.vehicle: expected a number, a string, or true or false for the column's cells to equal, found");
        CHECK_CONTAINS(onlyErrorWithData(dir, "{ file = \"fleet.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"], where = {} }"),
                       "expected a table of column = value");
        const std::string column = onlyErrorWithData(dir, "{ file = \"fleet.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"], where = { fleet = 1 } }");
        CHECK_CONTAINS(column, "fleet.csv:1: error: ");
        CHECK_CONTAINS(column, "no column is named \"fleet\"; the header names t, vehicle, mode, w, x, y, z");
    }
}

TEST_CASE("position columns move the object along the log's path, scaled, linear, cubic or step") {
    const fs::path dir = scratch("keys-position");
    // Uneven times; the object turns 90° about y between the first two rows.
    write(dir / "path.csv", "t,qw,qx,qy,qz,px,py,pz\n"
                            "0,1,0,0,0,0,0,0\n"
                            "1,0.7071067811865476,0,0.7071067811865476,0,2,0,0\n"
                            "3,0.7071067811865476,0,0.7071067811865476,0,2,4,0\n"
                            "4,0.7071067811865476,0,0.7071067811865476,0,2,4,-6\n");
    const std::string keys = "{ file = \"path.csv\", time = \"t\", wxyz = [\"qw\", \"qx\", \"qy\", \"qz\"], position = [\"px\", \"py\", \"pz\"], "
                             "position_scale = 0.5";
    const auto worldAt = [](const scene::Scene& s, double t) {
        std::vector<scene::ObjectState> states;
        scene::evaluateScene(s, t, states);
        return states[0].world;
    };
    const auto translationAt = [&](const scene::Scene& s, double t) {
        const glm::dmat4 m = worldAt(s, t);
        return Vector3<double>(m[3][0], m[3][1], m[3][2]);
    };
    SUBCASE("linear: through every sample, straight between") {
        const scene::Scene s = loadValidWithData(dir, keys + " }");
        CHECK(test::close(translationAt(s, 1), Vector3<double>(1, 0, 0), 0.0));
        CHECK(test::close(translationAt(s, 0.5), Vector3<double>(0.5, 0, 0), 1e-15));
        CHECK(test::close(translationAt(s, 2), Vector3<double>(1, 1, 0), 1e-15));  // halfway from (1, 0, 0) to (1, 2, 0)
        CHECK(test::close(translationAt(s, 9), Vector3<double>(1, 2, -3), 0.0));      // held after the last sample
        // The rotation is the log's too: at 1 s the object's x axis points along -z.
        const glm::dmat4 m = worldAt(s, 1);
        CHECK(test::close(Vector3<double>(m[0][0], m[0][1], m[0][2]), Vector3<double>(0, 0, -1), 1e-15));
    }
    SUBCASE("cubic: through every sample, with Catmull-Rom velocities") {
        const scene::Scene s = loadValidWithData(dir, keys + ", position_interp = \"cubic\" }");
        for (const auto& [t, p] : std::vector<std::pair<double, Vector3<double>>>{{0, {0, 0, 0}}, {1, {1, 0, 0}}, {3, {1, 2, 0}}, {4, {1, 2, -3}}})
            CHECK(test::close(translationAt(s, t), p, 1e-15));
        // Between 1 s and 3 s, the Hermite spline from (1, 0, 0) to (1, 2, 0) with velocities
        // v1 = (p3 - p0) / 3 = (1/3, 2/3, 0) and v3 = (p4 - p1) / 3 = (0, 2/3, -1), each times the 2 s segment:
        // at s = 1/2, p = (p1 + p3) / 2 + (v1 - v3) · 2 / 8.
        const Vector3<double> v1(1.0 / 3, 2.0 / 3, 0), v3(0, 2.0 / 3, -1);
        const Vector3<double> expected = (Vector3<double>(1, 0, 0) + Vector3<double>(1, 2, 0)) / 2.0 + (v1 - v3) * (2.0 / 8);
        CHECK(test::close(translationAt(s, 2), expected, 1e-15));
    }
    SUBCASE("step: each sample's position until the next") {
        const scene::Scene s = loadValidWithData(dir, keys + ", position_interp = \"step\" }");
        CHECK(test::close(translationAt(s, 2.9), Vector3<double>(1, 0, 0), 0.0));
        CHECK(test::close(translationAt(s, 3), Vector3<double>(1, 2, 0), 0.0));
    }
    SUBCASE("a position of the object's own, a loop, or a missing column is an error") {
        CHECK_CONTAINS(test::messages(loadWithData(dir, keys + " }", "position = [1, 0, 0]\n")),
                       "object[0].keys.position: the data file gives the object's position; remove the object's own position");
        CHECK_CONTAINS(test::messages(loadWithData(dir, keys + " }", "loop = \"repeat\"\n")),
                       "a path from a data file plays once; loop = \"repeat\" applies to rotations alone");
        CHECK_CONTAINS(onlyErrorWithData(dir, "{ file = \"path.csv\", time = \"t\", wxyz = [\"qw\", \"qx\", \"qy\", \"qz\"], position = [\"px\", \"py\", \"h\"] }"),
                       "no column is named \"h\"");
    }
}

TEST_CASE("positions on object keys move the object along them, every key or none, played once") {
    const std::string keys = "[[object]]\nname = \"b\"\nmesh = \"cube\"\n%s"
                             "[[object.keys]]\ntime = 0\naxis = [0, 1, 0]\nangle = 0\nposition = [0, 0, 0]\n"
                             "[[object.keys]]\ntime = 2\naxis = [0, 1, 0]\nangle = 90\nposition = [4, 0, -2]\n"
                             "[[object.keys]]\ntime = 3\naxis = [0, 1, 0]\nangle = 90\n%s\n";
    const auto scene = [&](const std::string& object, const std::string& lastKey) {
        std::string text = keys;
        text.replace(text.find("%s"), 2, object);
        text.replace(text.find("%s"), 2, lastKey);
        return text;
    };
    const auto translationAt = [](const scene::Scene& s, double t) {
        std::vector<scene::ObjectState> states;
        scene::evaluateScene(s, t, states);
        return Vector3<double>(states[0].world[3][0], states[0].world[3][1], states[0].world[3][2]);
    };
    const scene::Scene linear = test::loadValid(scene("", "position = [4, 3, -2]"));
    CHECK(test::close(translationAt(linear, 1), Vector3<double>(2, 0, -1), 1e-15));
    CHECK(test::close(translationAt(linear, 2.5), Vector3<double>(4, 1.5, -2), 1e-15));
    CHECK(test::close(translationAt(linear, 7), Vector3<double>(4, 3, -2), 0.0));
    // The rotation is the keys' own: 45° about y at 1 s.
    REQUIRE(linear.objects[0].track.keys.size() == 3);
    CHECK(test::close(scene::evaluateRotation(linear.objects[0].track, 1), fromAxisAngle<double>({0, 1, 0}, Radians<double>(std::numbers::pi / 4)), 1e-15));

    const scene::Scene step = test::loadValid(scene("position_interp = \"step\"\n", "position = [4, 3, -2]"));
    CHECK(test::close(translationAt(step, 1.9), Vector3<double>(0, 0, 0), 0.0));

    const std::string missing = test::messages(test::loadText(scene("", "")));
    CHECK_CONTAINS(missing, "test.toml:14:1: error: object[0].keys[2]: missing position; object[0].keys[0] gives one, so every key must");
    CHECK_CONTAINS(test::messages(test::loadText(scene("position = [1, 0, 0]\n", "position = [4, 3, -2]"))),
                   "object[0].keys[0].position: the keys give the object's position; remove the object's own position");
    CHECK_CONTAINS(test::messages(test::loadText(scene("loop = \"pingpong\"\n", "position = [4, 3, -2]"))),
                   "a path on keys plays once; loop = \"pingpong\" applies to rotations alone");
}
