// The semantics of rotation tracks, hierarchy, pivots and frame counts.
#include <cmath>
#include <numbers>

#include "scene_test_support.hpp"
#include "versor/sequence/frames.hpp"
#include "text_checks.hpp"

using namespace versor;
using namespace versor::literals;
using versor::test::loadValid;
using V = Vector3<double>;

namespace {
constexpr double kPi = std::numbers::pi;
std::string object(const std::string& extra = "") { return "[[object]]\nname = \"o\"\nmesh = \"cube\"\n" + extra; }
std::string axisKey(double time, double angle, V axis = V(0, 1, 0), const std::string& extra = "") {
    return "[[object.keys]]\ntime = " + std::to_string(time) + "\naxis = [" + std::to_string(axis.x) + ", " +
           std::to_string(axis.y) + ", " + std::to_string(axis.z) + "]\nangle = " + std::to_string(angle) + "\n" + extra;
}
std::string wxyzKey(double time, const Quatd& q, const std::string& extra = "") {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, "[[object.keys]]\ntime = %.17g\nwxyz = [%.17g, %.17g, %.17g, %.17g]\n", time,
                  q.w(), q.x(), q.y(), q.z());
    return buffer + extra;
}
Quatd at(const scene::Scene& s, double t, std::size_t i = 0) { return scene::evaluateRotation(s.objects[i].track, t); }
}  // namespace

TEST_CASE("keys are reproduced exactly at their times, and every pose is a unit quaternion") {
    std::string text = object("interp = \"cubic\"\n");
    std::vector<Quatd> keys;
    for (int k = 0; k < 6; ++k) {
        keys.push_back(test::randomRotation());
        text += wxyzKey(0.37 * k * k + k, keys.back());
    }
    const scene::Scene s = loadValid(text);
    for (int k = 0; k < 6; ++k) CHECK(at(s, 0.37 * k * k + k) == s.objects[0].track.keys[std::size_t(k)].rotation);
    for (int k = 0; k < 6; ++k) CHECK(test::sameRotation(at(s, 0.37 * k * k + k), keys[std::size_t(k)], 1e-15));
    for (double t = -1; t < 20; t += 0.01) CHECK(isUnit(at(s, t), 1e-13));
}

TEST_CASE("linear keys take the shortest path") {
    // 0° to 270° about Z written as quaternions is a -90° turn, not +270°.
    const Quatd end = fromAxisAngle<double>({0, 0, 1}, 270.0_deg);
    const scene::Scene s = loadValid(object() + wxyzKey(0, Quatd()) + wxyzKey(1, end));
    CHECK(test::sameRotation(at(s, 0.5), fromAxisAngle<double>({0, 0, 1}, -45.0_deg), 1e-14));
    // The same sign flip holds for -q.
    const scene::Scene neg = loadValid(object() + wxyzKey(0, Quatd()) + wxyzKey(1, -end));
    CHECK(test::sameRotation(at(neg, 0.5), fromAxisAngle<double>({0, 0, 1}, -45.0_deg), 1e-14));
    // Constant angular rate along the way.
    for (double t = 0.1; t < 1; t += 0.1) CHECK(angularDistance(Quatd(), at(s, t)).value == doctest::Approx(t * kPi / 2).epsilon(1e-12));
}

TEST_CASE("axis-angle keys about one axis interpolate the angle: 0 to 720 is two turns") {
    const scene::Scene s = loadValid(object() + axisKey(0, 0) + axisKey(2, 720));
    for (double t : {0.125, 0.25, 0.5, 0.75, 1.0, 1.5})
        CHECK(test::sameRotation(at(s, t), fromAxisAngle<double>({0, 1, 0}, Degrees<double>(360 * t)), 1e-13));
    // A reversed axis counts as another axis: quaternion shortest path.
    const scene::Scene other = loadValid(object() + axisKey(0, 0, V(0, 1, 0)) + axisKey(1, 90, V(1, 0, 0)));
    CHECK(test::sameRotation(at(other, 0.5), slerp(Quatd(), fromAxisAngle<double>({1, 0, 0}, 90.0_deg), 0.5), 1e-14));
}

TEST_CASE("turns add whole turns to the segment leaving the key") {
    const scene::Scene s = loadValid(object() + axisKey(0, 0, V(0, 0, 1), "turns = 1\n") + axisKey(1, 90, V(0, 0, 1)));
    // 90° + 360° over one second: at t = 0.5, 225°.
    CHECK(test::sameRotation(at(s, 0.5), fromAxisAngle<double>({0, 0, 1}, 225.0_deg), 1e-13));
    CHECK(s.objects[0].track.segments[0].angle == doctest::Approx(2.5 * kPi));
    // On quaternion keys the turns follow the shortest arc's direction.
    const scene::Scene q = loadValid(object() + wxyzKey(0, Quatd(), "turns = 2\n") +
                                     wxyzKey(1, fromAxisAngle<double>({0, 0, 1}, -60.0_deg)));
    // -60° plus two turns the same way: -780° in all, -390° half-way.
    CHECK(test::sameRotation(at(q, 0.5), fromAxisAngle<double>({0, 0, 1}, -390.0_deg), 1e-12));
    CHECK(std::abs(q.objects[0].track.segments[0].angle) == doctest::Approx(kPi / 3 + 4 * kPi));
}

TEST_CASE("step holds each key until the next") {
    const Quatd b = fromAxisAngle<double>({1, 0, 0}, 50.0_deg);
    const scene::Scene s = loadValid(object("interp = \"step\"\n") + wxyzKey(0, Quatd()) + wxyzKey(1, b));
    CHECK(at(s, 0.999) == Quatd());
    CHECK(at(s, 1.0) == s.objects[0].track.keys[1].rotation);
}

TEST_CASE("easing curves match the CSS definitions") {
    using scene::Easing;
    const Easing ease = Easing::parse("ease").value(), in = Easing::parse("ease-in").value(),
                 out = Easing::parse("ease-out").value(), inOut = Easing::parse("ease-in-out").value();
    CHECK(ease(0.5) == doctest::Approx(0.8024033877).epsilon(1e-8));
    CHECK(in(0.5) == doctest::Approx(0.3153568).epsilon(1e-6));
    CHECK(inOut(0.5) == doctest::Approx(0.5).epsilon(1e-12));
    for (double s = 0; s <= 1; s += 0.05) {
        CHECK(out(s) == doctest::Approx(1 - in(1 - s)).epsilon(1e-10));  // point-symmetric control points
        CHECK(inOut(s) == doctest::Approx(1 - inOut(1 - s)).epsilon(1e-10));
    }
    // Any cubic-bezier: y(u) at the u where x(u) = s, checked by an independent bisection.
    const Easing custom = Easing::parse("cubic-bezier(0.1, 0.7, 1.0, 0.1)").value();
    for (double s = 0.05; s < 1; s += 0.1) {
        const auto bez = [](double a, double b, double u) { return 3 * (1 - u) * (1 - u) * u * a + 3 * (1 - u) * u * u * b + u * u * u; };
        double lo = 0, hi = 1;
        for (int i = 0; i < 200; ++i) (bez(0.1, 1.0, (lo + hi) / 2) < s ? lo : hi) = (lo + hi) / 2;
        CHECK(custom(s) == doctest::Approx(bez(0.7, 0.1, lo)).epsilon(1e-9));
    }
    const Easing steps = Easing::parse("steps(4)").value();
    CHECK(steps(0.2) == 0.0);
    CHECK(steps(0.3) == 0.25);
    CHECK(steps(0.99) == 0.75);
    CHECK(steps(1.0) == 1.0);
    for (const Easing& e : {ease, in, out, inOut, custom, steps}) {
        CHECK(e(0.0) == 0.0);
        CHECK(e(1.0) == 1.0);
    }
    CHECK_FALSE(Easing::parse("steps(0)"));
    CHECK_FALSE(Easing::parse("bounce"));
}

TEST_CASE("an easing that cannot be parsed is bad input that says what was expected") {
    using scene::Easing;
    const auto steps = Easing::parse("steps(0)");
    REQUIRE_FALSE(steps);
    CHECK(steps.error().isBadInput());
    CHECK(steps.error().message == "expected steps(n) with a whole number n from 1 to 10000");
    const auto bezier = Easing::parse("cubic-bezier(1.5, 0, 0.5, 1)");
    REQUIRE_FALSE(bezier);
    CHECK(bezier.error().isBadInput());
    CHECK(bezier.error().message.find("x1 and x2 must lie in [0, 1]") != std::string::npos);
    const auto unknown = Easing::parse("bounce");
    REQUIRE_FALSE(unknown);
    CHECK(unknown.error().isBadInput());
    CHECK(unknown.error().message == "expected linear, ease, ease-in, ease-out, ease-in-out, cubic-bezier(x1, y1, x2, y2) or steps(n)");
}

TEST_CASE("easing shapes the motion of a segment") {
    const scene::Scene s = loadValid(object("ease = \"ease-in\"\n") + axisKey(0, 0) + axisKey(1, 90));
    const double eased = scene::Easing::parse("ease-in").value()(0.3);
    CHECK(test::sameRotation(at(s, 0.3), fromAxisAngle<double>({0, 1, 0}, Degrees<double>(90 * eased)), 1e-13));
}

TEST_CASE("before the first key the first holds, and hold keeps the last") {
    const scene::Scene s = loadValid(object() + axisKey(1, 10) + axisKey(2, 80));
    CHECK(at(s, -5) == s.objects[0].track.keys[0].rotation);
    CHECK(at(s, 0.5) == s.objects[0].track.keys[0].rotation);
    CHECK(at(s, 2.5) == s.objects[0].track.keys[1].rotation);
    CHECK(at(s, 1e6) == s.objects[0].track.keys[1].rotation);
}

TEST_CASE("repeat starts over: time modulo the track length") {
    const scene::Scene s = loadValid(object("loop = \"repeat\"\n") + axisKey(1, 0) + axisKey(3, 120));
    for (double x : {0.25, 0.5, 1.5, 1.99})
        for (int cycle = 1; cycle <= 3; ++cycle) CHECK(test::close(at(s, 1 + 2 * cycle + x), at(s, 1 + x), 1e-12));
    // Around the seam: just before the end it is near the last key, just after near the first.
    CHECK(angularDistance(at(s, 3 - 1e-9), s.objects[0].track.keys[1].rotation).value < 1e-6);
    CHECK(angularDistance(at(s, 3 + 1e-9), s.objects[0].track.keys[0].rotation).value < 1e-6);
}

TEST_CASE("repeat wraps alike at every wrap: t = 1, 2, 3 all show the first key (q(t0 + (t - t0) mod L))") {
    // Keys 0° then 90° about y over 1 s, drawn at 4 fps for 3 s: frames 4, 8 (t = 1, 2) are each 0 mod 1.
    const scene::Scene s = loadValid("[output]\nfps = 4\nduration = 3\n" + object("loop = \"repeat\"\n") + axisKey(0, 0) + axisKey(1, 90));
    CHECK(s.output.frameCount == 12);
    for (std::int64_t f = 0; f < s.output.frameCount; ++f) {
        CAPTURE(f);
        const double t = s.output.timeOfFrame(f);
        const double phase = std::fmod(t, 1.0);  // the documented formula, with t0 = 0 and L = 1
        CHECK(test::sameRotation(at(s, t), fromAxisAngle<double>({0, 1, 0}, Degrees<double>(90 * phase)), 1e-15));
    }
    CHECK(at(s, 1) == s.objects[0].track.keys[0].rotation);
    CHECK(at(s, 2) == s.objects[0].track.keys[0].rotation);
}

TEST_CASE("pingpong plays back and forth") {
    const scene::Scene s = loadValid(object("loop = \"pingpong\"\n") + axisKey(0, 0) + axisKey(2, 90));
    for (double x : {0.1, 0.5, 1.0, 1.9}) {
        CHECK(test::close(at(s, 2 + x), at(s, 2 - x), 1e-12));      // backwards in the second cycle
        CHECK(test::close(at(s, 4 + x), at(s, x), 1e-12));          // forwards again in the third
    }
    CHECK(angularDistance(at(s, 2 - 1e-9), at(s, 2 + 1e-9)).value < 1e-6);  // continuous at the turn
}

TEST_CASE("continue repeats while carrying the net rotation on, without a jump") {
    const scene::Scene s = loadValid(object("loop = \"continue\"\n") + axisKey(0, 0, V(0, 0, 1)) + axisKey(1, 90, V(0, 0, 1)));
    // An endless quarter-turn per second: at t = 2.5 it has turned 225°.
    CHECK(test::sameRotation(at(s, 2.5), fromAxisAngle<double>({0, 0, 1}, 225.0_deg), 1e-12));
    CHECK(test::sameRotation(at(s, 7.0), fromAxisAngle<double>({0, 0, 1}, 630.0_deg), 1e-12));
    for (int seam = 1; seam < 6; ++seam)
        CHECK(angularDistance(at(s, seam - 1e-9), at(s, seam + 1e-9)).value < 1e-6);
    // With keys that are not about one axis the carried rotation composes in the world frame.
    const Quatd a = test::randomRotation(), b = test::randomRotation();
    const scene::Scene r = loadValid(object("loop = \"continue\"\n") + wxyzKey(0, a) + wxyzKey(1, b));
    const Quatd net = r.objects[0].track.keys[1].rotation * conjugate(r.objects[0].track.keys[0].rotation);
    CHECK(test::sameRotation(at(r, 1.25), net * at(r, 0.25), 1e-12));
    CHECK(angularDistance(at(r, 1 - 1e-9), at(r, 1 + 1e-9)).value < 1e-6);
}

TEST_CASE("cubic keys give an angular velocity continuous across keys") {
    std::string text = object("interp = \"cubic\"\n");
    const double times[] = {0, 0.5, 1.6, 2.0};
    for (double t : times) text += wxyzKey(t, test::randomRotation());
    const scene::Scene s = loadValid(text);
    const double h = 1e-7;
    for (int k = 1; k < 3; ++k) {
        const double t = times[k];
        const V before = arcVelocity(at(s, t - 2 * h), at(s, t - h), h);
        const V after = arcVelocity(at(s, t + h), at(s, t + 2 * h), h);
        CHECK(test::close(before, after, 1e-4));
    }
}

TEST_CASE("a spin turns at its speed for any time") {
    const scene::Scene s = loadValid(object("spin = { axis = [0, 2, 0], speed = 90 }\n"));
    CHECK(test::sameRotation(at(s, 1.0), fromAxisAngle<double>({0, 1, 0}, 90.0_deg), 1e-14));
    CHECK(test::sameRotation(at(s, 10.5), fromAxisAngle<double>({0, 1, 0}, 945.0_deg), 1e-12));
}

TEST_CASE("frame counts: frames, duration, last key, seamless loops") {
    CHECK(loadValid("[output]\nframes = 17\n" + object()).output.frameCount == 17);
    // duration without a seamless loop draws the last pose: round(D·fps) + 1.
    CHECK(loadValid("[output]\nfps = 30\nduration = 2\n" + object() + axisKey(0, 0) + axisKey(2, 90)).output.frameCount == 61);
    // repeat or continue on every animated object: round(D·fps), no duplicate frame at the seam.
    CHECK(loadValid("[output]\nfps = 30\nduration = 2\n" + object("loop = \"repeat\"\n") + axisKey(0, 0) + axisKey(2, 90))
              .output.frameCount == 60);
    CHECK(loadValid("[output]\nfps = 30\nduration = 2\n" + object("spin = { axis = [0, 1, 0], speed = 180 }\n"))
              .output.frameCount == 60);
    // one object that holds makes the loop not seamless
    CHECK(loadValid("[output]\nfps = 30\nduration = 2\n" + object("loop = \"repeat\"\n") + axisKey(0, 0) + axisKey(2, 90) +
                    "[[object]]\nname = \"p\"\nmesh = \"cube\"\n" + axisKey(0, 0) + axisKey(1, 10))
              .output.frameCount == 61);
    // neither given: up to the last key time.
    CHECK(loadValid("[output]\nfps = 24\n" + object() + axisKey(0, 0) + axisKey(1.5, 90)).output.frameCount == 37);
    CHECK(loadValid(object()).output.frameCount == 1);
    CHECK(scene::frameCountForDuration(2.0, 30, false) == 61);
    CHECK(scene::frameCountForDuration(2.0, 30, true) == 60);
    const scene::Scene s = loadValid("[output]\nfps = 30\n" + object());
    CHECK(s.output.timeOfFrame(45) == 1.5);
}

TEST_CASE("the last key is drawn: ceil(D·fps) + 1 frames, the last clamped to the last key") {
    // Keys at 0 and 1.016 s at 30 fps: D·fps = 30.48, so frames 0..31, and
    // frame 31 (due at 1.0333 s) shows the last key, 90° about y.
    const double last = 1.016;
    const scene::Scene s = loadValid("[output]\nfps = 30\n" + object() + axisKey(0, 0) + axisKey(last, 90));
    const std::int64_t expected = std::int64_t(std::ceil(last * 30)) + 1;
    CHECK(expected == 32);
    CHECK(s.output.frameCount == expected);
    CHECK(s.output.timeOfFrame(expected - 1) == last);
    CHECK(s.output.timeOfFrame(expected - 2) == 30.0 / 30);
    CHECK(test::sameRotation(at(s, s.output.timeOfFrame(expected - 1)), fromAxisAngle<double>({0, 1, 0}, 90.0_deg), 1e-15));
    // A duration that is not a whole number of frames: its end is drawn too.
    const scene::Scene d = loadValid("[output]\nfps = 24\nduration = 0.5\n" + object() + axisKey(0, 0) + axisKey(2, 90));
    CHECK(d.output.frameCount == 13);
    CHECK(d.output.timeOfFrame(12) == 0.5);
    // A whole number of frames gains none (D·fps a hair above 3 by rounding):
    CHECK(scene::frameCountForDuration(0.1, 30, false) == 4);  // 0.1·30 = 3.0000000000000004
    CHECK(scene::frameCountForDuration(1.016, 30, false) == 32);
    // frames given: no clamp, frame f at f/fps.
    const scene::Scene f = loadValid("[output]\nfps = 30\nframes = 40\n" + object() + axisKey(0, 0) + axisKey(last, 90));
    CHECK(f.output.timeOfFrame(39) == 39.0 / 30);
}

TEST_CASE("an --fps override keeps the animation's seconds: keys by frame number, durations and frames = N") {
    io::LoadOptions options;
    options.fps = 60;
    const auto load = [&](const std::string& text) {
        auto r = io::loadSceneText(text, "test.toml", ".", options);
        INFO(test::messages(r));
        REQUIRE(r.scene);
        return std::move(*r.scene);
    };
    // Keys at frames 0 and 45 of a 30 fps scene: 0 and 1.5 s, drawn at 60 fps as 1.5·60 + 1 frames.
    const scene::Scene k = load("[output]\nfps = 30\n" + object() + "[[object.keys]]\nframe = 0\naxis = [0, 1, 0]\nangle = 0\n"
                                "[[object.keys]]\nframe = 45\naxis = [0, 1, 0]\nangle = 90\n");
    CHECK(k.output.fps == 60);
    CHECK(k.output.frameCount == 91);
    CHECK(test::sameRotation(at(k, k.output.timeOfFrame(45)), fromAxisAngle<double>({0, 1, 0}, 45.0_deg), 1e-15));
    // frames = 61 at 30 fps spans 2 s: 121 frames at 60 fps; 60 frames of a seamless loop span 2 s too: 120.
    CHECK(load("[output]\nfps = 30\nframes = 61\n" + object() + axisKey(0, 0) + axisKey(1, 90)).output.frameCount == 121);
    CHECK(load("[output]\nfps = 30\nframes = 60\n" + object("spin = { axis = [0, 1, 0], speed = 90 }\n")).output.frameCount == 120);
    // A bad rate is an error naming the option.
    options.fps = 0;
    const auto bad = io::loadSceneText(object(), "test.toml", ".", options);
    CHECK_FALSE(bad.scene);
    CHECK_CONTAINS(test::messages(bad), "--fps expects frames a second above 0");
}

TEST_CASE("frame lists without a scene parse A-B and N") {
    CHECK(sequence::parseFrameList("3-7").value() == std::vector<sequence::FrameRange>{{3, 7}});
    CHECK(sequence::parseFrameList("12").value() == std::vector<sequence::FrameRange>{{12, 12}});
    const auto backwards = sequence::parseFrameList("7-3");
    REQUIRE_FALSE(backwards);
    CHECK_CONTAINS(backwards.error().message, "ends before it starts");
    CHECK_FALSE(sequence::parseFrameList("a-b"));
    CHECK_FALSE(sequence::parseFrameList("-3"));
    CHECK_FALSE(sequence::parseFrameList(""));
}

TEST_CASE("the transform: world = parent · T(position) · T(pivot) · R(q) · R(orient) · S(scale) · T(-pivot)") {
    const scene::Scene s = loadValid(
        "[[object]]\nname = \"base\"\nmesh = \"cube\"\nposition = [1, 2, 3]\nrotation = { axis = [0, 0, 1], angle = 90 }\n"
        "[[object]]\nname = \"child\"\nmesh = \"cube\"\nparent = \"base\"\nposition = [2, 0, 0]\nscale = [2, 1, 1]\n"
        "pivot = [1, 0, 0]\norient = { axis = [1, 0, 0], angle = 90 }\nrotation = { axis = [0, 1, 0], angle = 90 }\n");
    std::vector<scene::ObjectState> states;
    scene::evaluateScene(s, 0, states);
    const auto apply = [](const glm::dmat4& m, V p) { return V(m * glm::dvec4(p, 1.0)); };
    // Built by hand from the formula.
    const auto& child = s.objects[1];
    const V p(0.3, -0.7, 0.2);
    V expected = p - child.pivot;
    expected = V(2 * expected.x, expected.y, expected.z);
    expected = rotate(child.orient, expected);
    expected = rotate(states[1].rotation, expected);
    expected += child.pivot + child.position;
    expected = apply(states[0].world, expected);
    CHECK(test::close(apply(states[1].world, p), expected, 1e-12));
    // The pivot point itself only moves by position and the parent.
    CHECK(test::close(apply(states[1].world, child.pivot), apply(states[0].world, child.pivot + child.position), 1e-12));
    // The base maps (1, 0, 0) to (1, 1, 0) + its position.
    CHECK(test::close(apply(states[0].world, V(1, 0, 0)), V(1, 3, 3), 1e-12));
}

TEST_CASE("pivot = center rotates about the mesh's bounding-box centre") {
    const scene::Scene s = loadValid("[[object]]\nname = \"a\"\nmesh = \"arrow\"\npivot = \"center\"\n"
                                     "rotation = { axis = [0, 0, 1], angle = 180 }\n");
    const V c = s.objects[0].pivot;
    CHECK(c.x == doctest::Approx(0.5).epsilon(1e-6));
    std::vector<scene::ObjectState> states;
    scene::evaluateScene(s, 0, states);
    CHECK(test::close(V(states[0].world * glm::dvec4(c, 1.0)), c, 1e-12));
}

TEST_CASE("the essay's example scene: q = 1/2 + 1/2 i + 1/2 j - 1/2 k maps (1,1,1) to (1,-1,-1)") {
    const auto r = io::loadSceneFile(std::string(VERSOR_SCENES_DIR) + "/essay-rotation.toml");
    INFO(test::messages(r));
    REQUIRE(r.scene);
    const scene::Scene& s = *r.scene;
    std::size_t cube = 0;
    while (s.objects[cube].name != "cube") ++cube;
    std::vector<scene::ObjectState> states;
    scene::evaluateScene(s, s.output.timeOfFrame(s.output.frameCount - 1), states);
    CHECK(test::close(states[cube].rotation, Quatd::fromWxyz(0.5, 0.5, 0.5, -0.5), 1e-15));
    CHECK(test::close(V(states[cube].world * glm::dvec4(1, 1, 1, 1)), V(1, -1, -1), 1e-14));
}

TEST_CASE("loop = continue over keys too close together to count their cycles holds the last key, finite") {
    // Two samples 1e-320 s apart: at t = 0.1 that is 1e319 cycles, beyond a double.
    auto samples = std::make_shared<scene::SampledRotations>();
    samples->times = {0, 1e-320};
    samples->rotations = {Quatd(), fromAxisAngle(V(0, 0, 1), 90.0_deg)};
    scene::RotationTrack track;
    track.samples = samples;
    track.loop = scene::LoopMode::Continue;
    const Quatd q = scene::evaluateRotation(track, 0.1);
    CHECK(q == samples->rotations[1]);
    for (const scene::LoopMode loop : {scene::LoopMode::Repeat, scene::LoopMode::PingPong}) {
        track.loop = loop;
        const Quatd r = scene::evaluateRotation(track, 0.1);
        CHECK(std::isfinite(r.w()));
        CHECK(std::abs(norm(r) - 1) < 1e-12);
    }
}
