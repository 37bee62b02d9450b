#include "versor/overlays/overlays.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <numbers>

#include <glm/geometric.hpp>

#include "overlay_geometry.hpp"
#include "versor/quat/rotation.hpp"
#include "versor/scene/animation.hpp"

namespace versor::overlays {

// Overlays are objects of the scene model: its types read best unqualified here.
using namespace versor::scene;

namespace {
using detail::OverlayMeshBuilder;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The overlays' colours (sRGB), chosen apart from the axes' red, green and blue.
const Vec3 kAxisColor{1.0, 0.3, 0.85};    // magenta: the rotation axis
const Vec3 kArcColor{0.1, 0.85, 1.0};     // cyan: the arc swept so far
const Vec3 kTrailColor{1.0, 0.85, 0.1};   // yellow: the traced point's path
const Vec3 kMarkerColor{1.0, 0.45, 0.05}; // orange: where the point is now

constexpr std::size_t kMaxTrailSamples = 2000;
constexpr std::size_t kMaxGhosts = 12;
constexpr std::size_t kMaxGhostEdges = 1024;
constexpr std::size_t kMaxAxisSegments = 64;
constexpr std::size_t kMaxSpinTurns = 200;
// A long track's axis follows every frame up to this many (an hour at 60 fps is 216,000).
constexpr std::size_t kMaxFrameAxisSamples = 500'000;
constexpr double kArcPieceRadians = 7.5 * std::numbers::pi / 180;
constexpr int kArcPieces = 48;  // a whole turn

// The farthest a point of the object's scaled mesh lies from its pivot, in
// its parent's units; 1 for a group.
double reachOf(const Object& object) { return axesOverlayLength(object) / 1.5; }

// A step curve of scale 1 during each span [on, off) and 0 outside: how an
// overlay object appears and goes. Spans are sorted and apart.
std::shared_ptr<const Vec3Curve> visibleDuring(const std::vector<std::pair<double, double>>& spans) {
    auto curve = std::make_shared<Vec3Curve>();
    curve->interp = CurveInterpolation::Step;
    curve->channel = "overlay visibility";
    const auto add = [&](double t, double v) {
        if (!curve->times.empty() && t <= curve->times.back()) {  // a span starting where the last ended: one span
            curve->times.pop_back();
            curve->values.pop_back();
            return;
        }
        curve->times.push_back(t);
        curve->values.emplace_back(v);
    };
    const bool fromStart = spans.front().first == -kInfinity;
    const double firstOn = fromStart ? (spans.front().second < kInfinity ? spans.front().second : 0.0) : spans.front().first;
    add(std::min(-1.0, firstOn - 1.0), fromStart ? 1.0 : 0.0);  // before the first key the first value holds
    for (const auto& [on, off] : spans) {
        if (on > -kInfinity) add(on, 1.0);
        if (off < kInfinity) add(off, 0.0);
    }
    return curve;
}

// An overlay object drawn in the frame of `shown`'s parent, from a mesh made there.
Object parentFrameOverlay(const Object& shown, std::size_t index, const std::string& what, Mesh mesh) {
    Object overlay;
    overlay.name = shown.name + " (" + what + ")";
    overlay.mesh = std::make_shared<const Mesh>(std::move(mesh));
    overlay.meshName = what;
    overlay.parent = shown.parent;
    overlay.overlayOf = index;
    return overlay;
}

// An overlay that moves with `shown` itself (its transform, track and curves).
Object followingOverlay(const Object& shown, std::size_t index, const std::string& what, Mesh mesh) {
    Object overlay = shown;
    overlay.name = shown.name + " (" + what + ")";
    overlay.mesh = std::make_shared<const Mesh>(std::move(mesh));
    overlay.meshName = what;
    overlay.showAxes = overlay.showAxis = overlay.showTrail = overlay.showGhosts = false;
    overlay.overlayOf = index;
    return overlay;
}

// The times the frames show, at most kMaxTrailSamples of them spread evenly.
std::vector<double> sampleTimes(const Scene& scene) {
    const std::int64_t frames = std::max<std::int64_t>(scene.output.frameCount, 1);
    const std::int64_t n = std::min<std::int64_t>(frames, std::int64_t(kMaxTrailSamples));
    std::vector<double> times;
    for (std::int64_t i = 0; i < n; ++i)
        times.push_back(scene.output.timeOfFrame(n == 1 ? 0 : (i * (frames - 1)) / (n - 1)));
    return times;
}

Vec3 traced(const Object& o, const Vec3& point, double t) {
    const glm::dvec4 p = localTransform(o, evaluateRotation(o.track, t), t) * glm::dvec4(point, 1.0);
    return Vec3(p);
}

// The key poses of a track, at most kMaxGhosts of them spread evenly: its
// keys, a data file's samples, a glTF channel's keys, or a spin's quarter turns.
std::vector<std::pair<double, Quatd>> keyPoses(const RotationTrack& track) {
    std::vector<std::pair<double, Quatd>> all;
    if (track.curve)
        for (std::size_t k = 0; k < track.curve->keyCount(); ++k)
            all.emplace_back(track.curve->sceneTime(track.curve->times[k]), keyRotation(*track.curve, k));
    else if (track.samples)
        for (std::size_t k = 0; k < track.samples->times.size(); ++k) all.emplace_back(track.samples->times[k], track.samples->rotations[k]);
    else if (track.spin && track.spin->speed != 0)
        for (int k = 0; k < 4; ++k) {
            const double t = (k * std::numbers::pi / 2) / std::abs(track.spin->speed);
            all.emplace_back(t, evaluateRotation(track, t));
        }
    else
        for (const Key& key : track.keys) all.emplace_back(key.time, key.rotation);
    if (all.size() <= kMaxGhosts) return all;
    std::vector<std::pair<double, Quatd>> chosen;
    for (std::size_t i = 0; i < kMaxGhosts; ++i) chosen.push_back(all[i * (all.size() - 1) / (kMaxGhosts - 1)]);
    return chosen;
}

Vec3 defaultTrailPoint(const Object& o) {
    if (!o.mesh) return o.pivot + Vec3(1, 0, 0);
    const Bounds& b = o.mesh->bounds;
    Vec3 best = b.max;
    double farthest = -1;
    for (int c = 7; c >= 0; --c) {  // of equally far corners, the one toward +x, +y, +z
        const Vec3 corner(c & 1 ? b.max.x : b.min.x, c & 2 ? b.max.y : b.min.y, c & 4 ? b.max.z : b.min.z);
        const double d = glm::length(corner - o.pivot);
        if (d > farthest + 1e-12) farthest = d, best = corner;
    }
    return best;
}

void addTrail(Scene& scene, std::size_t i) {
    const Object shown = scene.objects[i];
    const double reach = reachOf(shown);
    const Vec3 point = shown.trailPoint.value_or(defaultTrailPoint(shown));
    std::vector<Vec3> path;
    for (const double t : sampleTimes(scene)) path.push_back(traced(shown, point, t));
    OverlayMeshBuilder trail(kTrailColor);
    trail.tube(path, 0.03 * reach);
    Mesh trailMesh = trail.finish();
    if (!trailMesh.indices.empty()) scene.objects.push_back(parentFrameOverlay(shown, i, "trail", std::move(trailMesh)));
    // The marker is in the object's own coordinates, so it moves with it; its
    // radius is divided by the object's scale to stay round-ish and the same size.
    const double scale = std::max({std::abs(shown.scale.x), std::abs(shown.scale.y), std::abs(shown.scale.z), 1e-12});
    OverlayMeshBuilder marker(kMarkerColor);
    marker.sphere(point, 0.08 * reach / scale);
    scene.objects.push_back(followingOverlay(shown, i, "trail marker", marker.finish()));
}

// The faint feature-edge wireframe a ghost of `o` is drawn with.
std::shared_ptr<const Mesh> ghostWireframe(const Object& o) {
    const double reach = reachOf(o);
    const double scale = std::max({std::abs(o.scale.x), std::abs(o.scale.y), std::abs(o.scale.z), 1e-12});
    OverlayMeshBuilder wire(Vec3(1.0));
    for (const auto& [a, b] : detail::featureEdges(*o.mesh, kMaxGhostEdges)) wire.tube({a, b}, 0.015 * reach / scale, 4);
    Mesh mesh = wire.finish();
    mesh.hasVertexColors = false;  // the ghost's own colour
    return std::make_shared<const Mesh>(std::move(mesh));
}

// `o` held at time t: its rotation, position and scale as they are then,
// no skin or morph motion and no overlays of its own.
Object frozenAt(const Object& o, double t) {
    Object f = o;
    f.showAxes = f.showAxis = f.showTrail = f.showGhosts = false;
    f.track = RotationTrack{};
    f.track.rotation = evaluateRotation(o.track, t);
    if (o.translationCurve) f.position = evaluateCurve(*o.translationCurve, t);
    if (o.scaleCurve) f.scale = evaluateCurve(*o.scaleCurve, t);
    f.translationCurve.reset();
    f.scaleCurve.reset();
    f.skin.reset();
    f.weightsCurve.reset();
    return f;
}

// A group has no mesh of its own: its ghosts are its descendants' meshes
// as they all stand at each of the group's key poses, a copy of the
// subtree held at that key's time. Objects [0, count) are the scene's own.
void addGroupGhosts(Scene& scene, std::size_t i, std::size_t count) {
    const Object shown = scene.objects[i];
    const auto poses = keyPoses(shown.track);
    if (poses.empty()) return;
    const auto below = [&](std::size_t d) {
        for (auto p = scene.objects[d].parent; p; p = scene.objects[*p].parent)
            if (*p == i) return true;
        return false;
    };
    std::vector<std::size_t> descendants;  // parents before children
    for (const std::size_t d : scene.evaluationOrder)
        if (d < count && below(d)) descendants.push_back(d);
    bool anyMesh = false;
    for (const std::size_t d : descendants) anyMesh = anyMesh || scene.objects[d].mesh;
    if (!anyMesh) return;
    const auto& bg = scene.output.background;
    std::map<std::size_t, std::shared_ptr<const Mesh>> wireframes;
    for (std::size_t k = 0; k < poses.size(); ++k) {
        const double t = poses[k].first;
        std::map<std::size_t, std::size_t> copyOf;
        Object group = frozenAt(shown, t);
        group.track.rotation = poses[k].second;
        group.name = shown.name + " (ghost " + std::to_string(k) + ")";
        group.overlayOf = i;
        copyOf[i] = scene.objects.size();
        scene.objects.push_back(std::move(group));
        for (const std::size_t d : descendants) {
            const Object& original = scene.objects[d];
            Object ghost = frozenAt(original, t);
            ghost.name = original.name + " (ghost " + std::to_string(k) + " of " + shown.name + ")";
            ghost.parent = copyOf.at(*original.parent);
            ghost.overlayOf = i;
            if (original.mesh) {
                auto& wire = wireframes[d];
                if (!wire) wire = ghostWireframe(original);
                ghost.mesh = wire;
                ghost.meshName = "ghost";
                ghost.color = 0.45 * original.color + 0.55 * Vec3(bg[0], bg[1], bg[2]);
            }
            copyOf[d] = scene.objects.size();
            scene.objects.push_back(std::move(ghost));
        }
    }
}

void addGhosts(Scene& scene, std::size_t i, std::shared_ptr<const Mesh>& wireframeOf) {
    const Object shown = scene.objects[i];
    if (!shown.mesh) return;
    const auto poses = keyPoses(shown.track);
    if (poses.empty()) return;
    const double reach = reachOf(shown);
    const double scale = std::max({std::abs(shown.scale.x), std::abs(shown.scale.y), std::abs(shown.scale.z), 1e-12});
    if (!wireframeOf) {
        OverlayMeshBuilder wire(Vec3(1.0));
        for (const auto& [a, b] : detail::featureEdges(*shown.mesh, kMaxGhostEdges)) wire.tube({a, b}, 0.015 * reach / scale, 4);
        Mesh mesh = wire.finish();
        mesh.hasVertexColors = false;  // the ghost's own colour
        wireframeOf = std::make_shared<const Mesh>(std::move(mesh));
    }
    // Faint: the object's colour taken most of the way to the background.
    const auto& bg = scene.output.background;
    const Vec3 faint = 0.45 * shown.color + 0.55 * Vec3(bg[0], bg[1], bg[2]);
    for (std::size_t k = 0; k < poses.size(); ++k) {
        Object ghost = shown;
        ghost.name = shown.name + " (ghost " + std::to_string(k) + ")";
        ghost.mesh = wireframeOf;
        ghost.meshName = "ghost";
        ghost.color = faint;
        ghost.showAxes = ghost.showAxis = ghost.showTrail = ghost.showGhosts = false;
        ghost.track = RotationTrack{};
        ghost.track.rotation = poses[k].second;
        // The whole pose at the key: its position and scale too.
        if (shown.translationCurve) ghost.position = evaluateCurve(*shown.translationCurve, poses[k].first);
        if (shown.scaleCurve) ghost.scale = evaluateCurve(*shown.scaleCurve, poses[k].first);
        ghost.translationCurve.reset();
        ghost.scaleCurve.reset();
        ghost.overlayOf = i;
        scene.objects.push_back(std::move(ghost));
    }
}

struct Motion {
    double start = 0, end = 0;  ///< the span this axis is shown; ±infinity at the ends
    Quatd from;                 ///< the rotation at the span's start
    Vec3 axis{0};               ///< in the parent's frame; zero when the span does not turn
    /// Swept angles at sample times within the span (unwrapped, in radians).
    std::vector<std::pair<double, double>> swept;
};

// The rotation axis of each key segment, in the parent's frame: the axis
// of q_(k+1) q̄_k. At most kMaxAxisSegments segments, between keys chosen
// evenly when there are more.
std::vector<Motion> keyMotions(const Scene& scene, const Object& o) {
    std::vector<std::pair<double, Quatd>> keys;
    const RotationTrack& track = o.track;
    if (track.curve)
        for (std::size_t k = 0; k < track.curve->keyCount(); ++k)
            keys.emplace_back(track.curve->sceneTime(track.curve->times[k]), keyRotation(*track.curve, k));
    else if (track.samples)
        for (std::size_t k = 0; k < track.samples->times.size(); ++k) keys.emplace_back(track.samples->times[k], track.samples->rotations[k]);
    else
        for (const Key& key : track.keys) keys.emplace_back(key.time, key.rotation);
    if (keys.size() < 2) return {};
    if (keys.size() > kMaxAxisSegments + 1) {
        std::vector<std::pair<double, Quatd>> chosen;
        for (std::size_t i = 0; i <= kMaxAxisSegments; ++i) chosen.push_back(keys[i * (keys.size() - 1) / kMaxAxisSegments]);
        keys = std::move(chosen);
    }
    const std::vector<double> times = sampleTimes(scene);
    std::vector<Motion> motions;
    for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
        Motion m;
        m.start = k == 0 ? -kInfinity : keys[k].first;
        m.end = k + 2 == keys.size() ? kInfinity : keys[k + 1].first;
        m.from = keys[k].second;
        const Quatd relative = keys[k + 1].second * conjugate(keys[k].second);
        const double sine = glm::length(relative.vector());
        if (sine > 1e-9) m.axis = relative.vector() / sine;
        const double segmentStart = keys[k].first;
        double last = 0;
        for (const double t : times) {
            if (t < segmentStart || t >= m.end) continue;
            const Quatd r = evaluateRotation(track, t) * conjugate(m.from);
            double angle = 2 * std::atan2(glm::dot(r.vector(), m.axis), r.w());
            while (angle - last > std::numbers::pi) angle -= 2 * std::numbers::pi;  // unwrapped: turns beyond 180° count
            while (angle - last < -std::numbers::pi) angle += 2 * std::numbers::pi;
            m.swept.emplace_back(t, angle);
            last = angle;
        }
        // A segment that turns the long way (written angles, turns) goes negative about the short axis.
        if (!m.swept.empty() && m.swept.back().second < 0) {
            m.axis = -m.axis;
            for (auto& s : m.swept) s.second = -s.second;
        }
        motions.push_back(std::move(m));
    }
    return motions;
}

// A spin turns about one axis for ever: its turns are the segments whose
// arcs are drawn (at most kMaxSpinTurns over the scene's length; a faster
// spin shows its axis only).
std::vector<Motion> spinMotions(const Scene& scene, const Spin& spin, bool& arcs) {
    Motion m;
    m.start = -kInfinity;
    m.end = kInfinity;
    m.axis = spin.speed < 0 ? -spin.axis : spin.axis;
    const double speed = std::abs(spin.speed);
    const double duration = double(scene.output.frameCount) / scene.output.fps;
    arcs = speed > 0 && duration * speed / (2 * std::numbers::pi) <= double(kMaxSpinTurns);
    return {m};
}

void addArcPieces(Scene& scene, std::size_t i, const Object& shown, const Vec3& centre, const Vec3& axis,
                  const Vec3& startDirection, double radius, const std::vector<std::vector<std::pair<double, double>>>& spans) {
    Vec3 u = startDirection - axis * glm::dot(startDirection, axis);
    Vec3 v;
    if (glm::length(u) < 1e-9) detail::perpendiculars(axis, u, v);
    u = glm::normalize(u);
    v = glm::cross(axis, u);
    for (int j = 0; j < kArcPieces; ++j) {
        if (spans[std::size_t(j)].empty()) continue;
        std::vector<Vec3> points;
        for (int s = 0; s <= 3; ++s) {
            const double a = (j + s / 3.0) * kArcPieceRadians;
            points.push_back(centre + radius * (std::cos(a) * u + std::sin(a) * v));
        }
        OverlayMeshBuilder piece(kArcColor);
        piece.tube(points, 0.03 * reachOf(shown));
        Object o = parentFrameOverlay(shown, i, "arc", piece.finish());
        o.scaleCurve = visibleDuring(spans[std::size_t(j)]);
        scene.objects.push_back(std::move(o));
    }
}

// The seven segments of a digit in a cell 1 wide and 2 tall (a to g, as
// on a display), and which of them each digit lights.
constexpr double kSegments[7][4] = {{0, 2, 1, 2}, {1, 2, 1, 1}, {1, 1, 1, 0}, {0, 0, 1, 0},
                                    {0, 1, 0, 0}, {0, 2, 0, 1}, {0, 1, 1, 1}};
constexpr const char* kLit[10] = {"abcdef", "bc", "abdeg", "abcdg", "bcfg", "acdfg", "acdefg", "abc", "abcdefg", "abcdfg"};

// Where the angle label stands and which way it faces: in the plane at
// right angles to the view, upright with the camera, above the pivot.
struct LabelFrame {
    Vec3 origin, right, up;
    double cell = 0;  ///< a digit's width
};

LabelFrame labelFrame(const Scene& scene, const Object& shown, const glm::dmat4& parentWorld, double reach) {
    const Vec3 centre = shown.position + shown.pivot;
    const Vec3 worldCentre = Vec3(parentWorld * glm::dvec4(centre, 1.0));
    Vec3 toward{1.0, 0.75, 1.35}, up{0, 1, 0};  // the automatic camera's direction (camera_rig.cpp)
    if (scene.camera && !scene.camera->automatic) {
        toward = scene.camera->position - worldCentre;
        up = scene.camera->up;
    }
    toward = glm::normalize(toward);
    Vec3 right = glm::cross(up, toward);
    if (glm::length(right) < 1e-9) {
        Vec3 v;
        detail::perpendiculars(toward, right, v);
    }
    right = glm::normalize(right);
    up = glm::cross(toward, right);
    // Into the parent's frame, as it stands at time 0.
    const glm::dmat3 toParent = glm::inverse(glm::dmat3(parentWorld));
    LabelFrame f;
    f.right = glm::normalize(toParent * right);
    f.up = glm::normalize(toParent * up);
    f.cell = 0.22 * reach;
    f.origin = centre + 1.75 * reach * f.up - 2.2 * f.cell * f.right;
    return f;
}

// The glyphs of a label cell, as strokes in a cell 1 wide and 2 tall: a
// seven-segment digit, "t" (segments d, e, f, g: the turns) or "+".
std::vector<std::array<double, 4>> glyphStrokes(char glyph) {
    std::vector<std::array<double, 4>> strokes;
    if (glyph == '+') return {{0.1, 1, 0.9, 1}, {0.5, 0.6, 0.5, 1.4}};
    const char* lit = glyph == 't' ? "defg" : kLit[glyph - '0'];
    for (const char c : std::string(lit)) {
        const double* seg = kSegments[c - 'a'];
        strokes.push_back({seg[0], seg[1], seg[2], seg[3]});
    }
    return strokes;
}

// What each cell of the label shows for an angle of `degrees` (whole, from
// 0): the angle modulo 360 right-aligned in cells 0 to 2, and, from the
// first whole turn, the turns before it as "Nt+" in the cells left of 0
// ("1t+ 45" for 405°; at most 999999 turns shown). Cell 3 holds the
// degree sign throughout.
std::map<int, char> labelCells(long degrees) {
    std::map<int, char> cells;
    const std::string angle = std::to_string(degrees % 360);
    for (std::size_t k = 0; k < angle.size(); ++k) cells[3 - int(angle.size()) + int(k)] = angle[k];
    const long turns = std::min(degrees / 360, 999999L);
    if (turns == 0) return cells;
    cells[-1] = '+';
    cells[-2] = 't';
    const std::string count = std::to_string(turns);
    for (std::size_t k = 0; k < count.size(); ++k) cells[-2 - int(count.size()) + int(k)] = count[k];
    return cells;
}

// The angle swept in the current segment, in whole degrees, as glyph
// objects: one per cell and glyph, each shown while the label has that
// glyph there, and a degree sign shown throughout.
void addAngleLabel(Scene& scene, std::size_t i, const Object& shown, const LabelFrame& f,
                   const std::vector<std::pair<double, long>>& degrees) {
    if (degrees.empty()) return;
    const double width = f.cell * 0.72, height = width * 2, thickness = 0.08 * f.cell;
    const auto cellOrigin = [&](int place) { return f.origin + double(place) * f.cell * f.right; };
    // Each (cell, glyph)'s spans of time, in cell and glyph order.
    std::map<std::pair<int, char>, std::vector<std::pair<double, double>>> shows;
    for (std::size_t k = 0; k < degrees.size(); ++k) {
        const double until = k + 1 < degrees.size() ? degrees[k + 1].first : kInfinity;
        for (const auto& [place, glyph] : labelCells(degrees[k].second)) {
            auto& spans = shows[{place, glyph}];
            if (!spans.empty() && spans.back().second == degrees[k].first) spans.back().second = until;
            else spans.emplace_back(degrees[k].first, until);
        }
    }
    // Cells 0 to 2 and their digits first, as the label was built before turns were shown.
    std::vector<std::pair<int, char>> order;
    for (int place = 0; place < 3; ++place)
        for (char digit = '0'; digit <= '9'; ++digit)
            if (shows.count({place, digit})) order.emplace_back(place, digit);
    for (const auto& [cell, spans] : shows)
        if (cell.first < 0) order.push_back(cell);
    for (const auto& cell : order) {
        OverlayMeshBuilder glyph(kAxisColor);
        const Vec3 o = cellOrigin(cell.first);
        for (const auto& seg : glyphStrokes(cell.second))
            glyph.tube({o + seg[0] * width * f.right + seg[1] * (height / 2) * f.up,
                        o + seg[2] * width * f.right + seg[3] * (height / 2) * f.up}, thickness, 4);
        Object label = parentFrameOverlay(shown, i, "angle label", glyph.finish());
        label.scaleCurve = visibleDuring(shows.at(cell));
        scene.objects.push_back(std::move(label));
    }
    OverlayMeshBuilder sign(kAxisColor);
    std::vector<Vec3> ring;
    const Vec3 c = cellOrigin(3) + 0.25 * width * f.right + (height - 0.2 * width) * f.up;
    for (int k = 0; k <= 12; ++k) {
        const double a = 2 * std::numbers::pi * k / 12;
        ring.push_back(c + 0.2 * width * (std::cos(a) * f.right + std::sin(a) * f.up));
    }
    sign.tube(ring, thickness, 4);
    scene.objects.push_back(parentFrameOverlay(shown, i, "angle label", sign.finish()));
}

// The axis of a track with more keys than kMaxAxisSegments + 1 (a data
// file's samples, a long glTF channel), taken from the frames drawn: at
// frame j, the axis of q(t_j) q̄(t_(j−1)), the motion since the frame
// before (frame 0 shows frame 1's). One arrow turned to it frame by frame
// (a step track), so it follows the data however long the scene is. The
// label shows the angle turned along the frames since the first, in whole
// turns and degrees; no arc is drawn (a frame's step sweeps too little).
void addFrameAxis(Scene& scene, std::size_t i, const Object& shown, const glm::dmat4& parentWorld) {
    const RotationTrack& track = shown.track;
    const std::int64_t frames = std::max<std::int64_t>(scene.output.frameCount, 1);
    const std::int64_t n = std::min<std::int64_t>(frames, std::int64_t(kMaxFrameAxisSamples));
    if (n < 2) return;
    auto turned = std::make_shared<SampledRotations>();
    turned->interp = Interpolation::Step;
    turned->file = "the axis overlay";
    std::vector<std::pair<double, long>> degrees;
    Quatd before = evaluateRotation(track, scene.output.timeOfFrame(0));
    std::optional<Vec3> axis;
    std::vector<std::optional<Vec3>> axes;
    double swept = 0;
    for (std::int64_t j = 0; j < n; ++j) {
        const double t = scene.output.timeOfFrame(n == frames ? j : j * (frames - 1) / (n - 1));
        const Quatd now = evaluateRotation(track, t);
        Quatd relative = now * conjugate(before);
        if (relative.w() < 0) relative = -relative;  // the shorter way
        const double sine = glm::length(relative.vector());
        if (sine > 1e-12) axis = relative.vector() / sine;
        swept += 2 * std::atan2(sine, relative.w());
        turned->times.push_back(t);
        axes.push_back(axis);
        degrees.emplace_back(t, std::max(0L, std::lround(swept * 180 / std::numbers::pi)));
        before = now;
    }
    // Frames before the first that turns show the first axis; a track that never turns shows none.
    std::optional<Vec3> first;
    for (const auto& a : axes)
        if (a && !first) first = a;
    if (!first) return;
    for (auto& a : axes) {
        if (!a) a = first;
        first = a;
        // The rotation taking the arrow's +X onto the axis, the shorter way.
        const Vec3 x{1, 0, 0};
        const double c = glm::dot(x, *a);
        const Quatd q = c < -1 + 1e-12 ? Quatd::fromWxyz(0, 0, 1, 0)
                                       : *normalized(Quatd::fromWxyz(1 + c, 0, -a->z, a->y));  // (1 + x·a, x × a)
        turned->rotations.push_back(q);
    }
    const double reach = reachOf(shown);
    OverlayMeshBuilder line(kAxisColor);
    const Vec3 x{1, 0, 0};
    line.tube({-1.45 * reach * x, 1.3 * reach * x}, 0.03 * reach);
    line.cone(1.3 * reach * x, 1.6 * reach * x, 0.08 * reach);
    Object o = parentFrameOverlay(shown, i, "axis", line.finish());
    o.position = shown.position + shown.pivot;
    o.track.samples = std::move(turned);
    scene.objects.push_back(std::move(o));
    addAngleLabel(scene, i, shown, labelFrame(scene, shown, parentWorld, reach), degrees);
}

void addAxis(Scene& scene, std::size_t i, const glm::dmat4& parentWorld) {
    const Object shown = scene.objects[i];
    if (!shown.track.spin && shown.track.keyCount() > kMaxAxisSegments + 1) return addFrameAxis(scene, i, shown, parentWorld);
    const double reach = reachOf(shown);
    const Vec3 centre = shown.position + shown.pivot;  // where the rotation turns about, in the parent's frame
    const Vec3 point = shown.trailPoint.value_or(defaultTrailPoint(shown));
    bool arcs = true;
    const std::vector<Motion> motions = shown.track.spin ? spinMotions(scene, *shown.track.spin, arcs) : keyMotions(scene, shown);
    // The label's value at each sample time: the current segment's swept
    // angle (a spin: since time 0), 0 before the first key; labelCells
    // writes it as whole turns and the angle modulo 360.
    std::vector<std::pair<double, long>> degrees;
    const auto whole = [](double radians) { return std::max(0L, std::lround(radians * 180 / std::numbers::pi)); };
    if (shown.track.spin) {
        const double speed = std::abs(shown.track.spin->speed);
        for (const double t : sampleTimes(scene)) degrees.emplace_back(t, whole(speed * std::max(t, 0.0)));
    } else {
        for (const double t : sampleTimes(scene)) {
            long value = 0;
            for (const Motion& m : motions)
                for (const auto& [when, angle] : m.swept)
                    if (when == t) value = whole(angle);
            degrees.emplace_back(t, value);
        }
    }
    if (!motions.empty()) addAngleLabel(scene, i, shown, labelFrame(scene, shown, parentWorld, reach), degrees);
    for (const Motion& m : motions) {
        if (glm::length(m.axis) == 0) continue;  // a segment between equal keys turns about nothing
        OverlayMeshBuilder line(kAxisColor);
        line.tube({centre - 1.45 * reach * m.axis, centre + 1.3 * reach * m.axis}, 0.03 * reach);
        // The head shows the axis's direction: the rotation turns counter-clockwise seen from it.
        line.cone(centre + 1.3 * reach * m.axis, centre + 1.6 * reach * m.axis, 0.08 * reach);
        Object o = parentFrameOverlay(shown, i, "axis", line.finish());
        if (motions.size() > 1) o.scaleCurve = visibleDuring({{m.start, m.end}});
        scene.objects.push_back(std::move(o));
        if (!arcs) continue;

        // Arc piece j (7.5° each) shows from the first frame whose swept
        // angle has passed its end until the segment ends (a spin: each turn).
        std::vector<std::vector<std::pair<double, double>>> spans(kArcPieces);
        Vec3 start;
        if (shown.track.spin) {
            const double speed = std::abs(shown.track.spin->speed);
            const double turn = 2 * std::numbers::pi / speed;
            const double duration = double(scene.output.frameCount) / scene.output.fps;
            for (int n = 0; n * turn < duration + turn; ++n)
                for (int j = 0; j < kArcPieces; ++j)
                    spans[std::size_t(j)].emplace_back(n * turn + (j + 1) * kArcPieceRadians / speed, (n + 1) * turn);
            start = traced(shown, point, 0) - centre;
        } else {
            for (int j = 0; j < kArcPieces; ++j) {
                const double end = (j + 1) * kArcPieceRadians;
                const auto reached = std::find_if(m.swept.begin(), m.swept.end(), [&](const auto& s) { return s.second >= end - 1e-9; });
                if (reached != m.swept.end()) spans[std::size_t(j)].emplace_back(reached->first, m.end);
            }
            const double segmentStart = m.swept.empty() ? 0.0 : m.swept.front().first;
            start = traced(shown, point, segmentStart) - centre;
        }
        addArcPieces(scene, i, shown, centre, m.axis, start, 1.25 * reach, spans);
    }
}
}  // namespace

double axesOverlayLength(const Object& object) {
    const double scale = std::max({std::abs(object.scale.x), std::abs(object.scale.y), std::abs(object.scale.z)});
    if (!object.mesh) return 1.5 * scale;
    // The farthest vertex from the pivot, so the arrows clear the mesh on every side.
    double farthest = 0;
    for (const Vertex& v : object.mesh->vertices)
        farthest = std::max(farthest, glm::length(glm::dvec3(v.position) - object.pivot));
    return 1.5 * std::max(farthest, 1e-6) * scale;
}

void addOverlayObjects(Scene& scene) {
    std::shared_ptr<const Mesh> axes;
    const std::size_t n = scene.objects.size();
    // Where each object's parent stands at time 0: the angle label is turned
    // to face the camera from there.
    std::vector<ObjectState> states;
    bool anyAxis = false;
    for (const Object& o : scene.objects) anyAxis = anyAxis || o.showAxis;
    if (anyAxis) evaluateScene(scene, 0.0, states);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t before = scene.objects.size();
        if (scene.objects[i].showAxes) {
            if (!axes) axes = std::make_shared<const Mesh>(makeBuiltinMesh("axes"));
            const Object& shown = scene.objects[i];
            Object overlay;
            overlay.name = shown.name + " (axes)";
            overlay.mesh = axes;
            overlay.meshName = "axes";
            overlay.position = shown.position + shown.pivot;  // where its rotation turns about
            overlay.scale = Vec3(axesOverlayLength(shown));
            overlay.parent = shown.parent;
            overlay.track = shown.track;  // the same q(t); a data file's samples are shared, not copied
            overlay.overlayOf = i;
            scene.objects.push_back(std::move(overlay));
        }
        if (scene.objects[i].showAxis) {
            const auto parent = scene.objects[i].parent;
            addAxis(scene, i, parent ? states[*parent].world : glm::dmat4(1.0));
        }
        if (scene.objects[i].showTrail) addTrail(scene, i);
        std::shared_ptr<const Mesh> wireframe;
        if (scene.objects[i].showGhosts) {
            if (scene.objects[i].mesh) addGhosts(scene, i, wireframe);
            else addGroupGhosts(scene, i, n);
        }
        // Every overlay's parent is an object before it.
        for (std::size_t k = before; k < scene.objects.size(); ++k) scene.evaluationOrder.push_back(k);
    }
}

}  // namespace versor::overlays
