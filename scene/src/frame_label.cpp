#include "versor/scene/frame_label.hpp"

#include <cmath>
#include <cstdio>

#include "versor/quat/rotation.hpp"
#include "versor/scene/animation.hpp"
#include "versor/scene/scene.hpp"

namespace versor::scene {

namespace {

constexpr const char* kFieldsExpected =
    "expected time, frame, or OBJECT.angle, OBJECT.speed, OBJECT.euler.ORDER[i] (ORDER as in `order`, such as ZYX; "
    "OBJECT.euler.ORDER.extrinsic[i] for the extrinsic sequence; i 0, 1 or 2)";
constexpr const char* kSpecExpected = "expected [+][0][width][.precision][f|d], such as .2f, +06.1f or 4d";

std::string shown(std::string_view text) { return "\"" + std::string(text.substr(0, 60)) + (text.size() > 60 ? "...\"" : "\""); }

double degrees(double radians) { return radians * (180.0 / 3.14159265358979323846); }

// A run of digits at `at`, at most 2 of them; its value, or nullopt.
std::optional<int> digits(std::string_view text, std::size_t& at) {
    const std::size_t start = at;
    int value = 0;
    while (at < text.size() && text[at] >= '0' && text[at] <= '9' && at - start < 3) value = value * 10 + (text[at++] - '0');
    if (at == start) return std::nullopt;
    return value;
}

// Parses a spec; a problem message when it is not one.
std::optional<std::string> parseSpec(std::string_view spec, LabelField& field) {
    LabelNumberFormat& f = field.format;
    std::size_t at = 0;
    if (at < spec.size() && spec[at] == '+') f.plus = true, ++at;
    if (at < spec.size() && spec[at] == '0') f.zeroPad = true, ++at;
    if (const auto width = digits(spec, at)) {
        if (*width > kMaxLabelWidth) return "format spec " + shown(spec) + ": a width of at most " + std::to_string(kMaxLabelWidth);
        f.width = *width;
    }
    bool precisionGiven = false;
    if (at < spec.size() && spec[at] == '.') {
        ++at;
        const auto precision = digits(spec, at);
        if (!precision) return "format spec " + shown(spec) + ": a digit after '.'; " + kSpecExpected;
        if (*precision > kMaxLabelPrecision)
            return "format spec " + shown(spec) + ": a precision of at most " + std::to_string(kMaxLabelPrecision);
        f.precision = *precision;
        precisionGiven = true;
    }
    if (at < spec.size() && (spec[at] == 'f' || spec[at] == 'd')) {
        const bool integer = spec[at++] == 'd';
        if (integer && field.quantity != LabelQuantity::Frame)
            return "format spec " + shown(spec) + ": 'd' prints whole numbers, for frame only; use f";
        if (integer && precisionGiven) return "format spec " + shown(spec) + ": 'd' takes no precision";
        f.integer = integer;
    } else if (field.quantity == LabelQuantity::Frame) {
        f.integer = !precisionGiven;
    }
    if (at != spec.size()) return "format spec " + shown(spec) + ": " + kSpecExpected;
    return std::nullopt;
}

// Parses a field's name; a problem message when it names nothing.
std::optional<std::string> parseField(std::string_view name, const std::vector<std::string>& objectNames, LabelField& field) {
    if (name == "time") return field.quantity = LabelQuantity::Time, std::nullopt;
    if (name == "frame") return field.quantity = LabelQuantity::Frame, std::nullopt;
    std::string_view object;
    if (const std::size_t euler = name.rfind(".euler."); euler != std::string_view::npos) {
        object = name.substr(0, euler);
        std::string_view rest = name.substr(euler + 7);
        field.quantity = LabelQuantity::Euler;
        const std::size_t bracket = rest.find('[');
        std::string_view sequence = rest.substr(0, bracket);
        if (sequence.size() > 10 && sequence.substr(sequence.size() - 10) == ".extrinsic") {
            field.convention = EulerConvention::Extrinsic;
            sequence.remove_suffix(10);
        }
        const auto order = parseEulerOrder(sequence);
        if (!order) {
            const bool otherCase = parseEulerOrderIgnoringCase(sequence).has_value();
            return "field " + shown(name) + ": " + shown(sequence) + " is no Euler sequence; expected one of XYZ XZY YXZ YZX ZXY ZYX XYX "
                   "XZX YXY YZY ZXZ ZYZ" + (otherCase ? " (upper case, as `order` is)" : "");
        }
        field.order = *order;
        const std::string_view index = bracket == std::string_view::npos ? std::string_view() : rest.substr(bracket);
        if (index.size() != 3 || index[0] != '[' || index[2] != ']' || index[1] < '0' || index[1] > '2')
            return "field " + shown(name) + ": expected the angle's index after the sequence, [0], [1] or [2]";
        field.index = index[1] - '0';
    } else if (name.size() > 6 && (name.substr(name.size() - 6) == ".angle" || name.substr(name.size() - 6) == ".speed")) {
        object = name.substr(0, name.size() - 6);
        field.quantity = name.substr(name.size() - 6) == ".angle" ? LabelQuantity::Angle : LabelQuantity::Speed;
    } else {
        return "unknown field " + shown(name) + "; " + kFieldsExpected;
    }
    for (std::size_t i = 0; i < objectNames.size(); ++i)
        if (!objectNames[i].empty() && objectNames[i] == object) return field.object = i, std::nullopt;
    if (object == "object")
        for (std::size_t i = 0; i < objectNames.size(); ++i)
            if (!objectNames[i].empty()) return field.object = i, std::nullopt;
    std::string known;
    int listed = 0;
    for (const std::string& n : objectNames)
        if (!n.empty() && listed++ < 8) known += (known.empty() ? "" : ", ") + shown(n);
    return "field " + shown(name) + ": no object is named " + shown(object) +
           (known.empty() ? " (the scene has no objects)" : "; the objects are " + known + (listed > 8 ? ", ..." : "") +
                                                               ", and `object` names the first");
}

std::string formatted(const LabelNumberFormat& f, double value) {
    // Literal conversions, one for each pair of flags, so the compiler checks every one.
    char buffer[400];  // the widest: 40 digits of width, or a double's 309 digits and 12 of precision
    const int w = f.width, p = f.precision;
    if (value == 0) value = 0;  // an exact zero is printed without a sign ("-0.0" of an identity's Euler angle says nothing)
    int n;
    if (f.integer) {
        const auto v = static_cast<long long>(value);
        n = f.plus ? (f.zeroPad ? std::snprintf(buffer, sizeof buffer, "%+0*lld", w, v) : std::snprintf(buffer, sizeof buffer, "%+*lld", w, v))
                   : (f.zeroPad ? std::snprintf(buffer, sizeof buffer, "%0*lld", w, v) : std::snprintf(buffer, sizeof buffer, "%*lld", w, v));
    } else {
        n = f.plus ? (f.zeroPad ? std::snprintf(buffer, sizeof buffer, "%+0*.*f", w, p, value) : std::snprintf(buffer, sizeof buffer, "%+*.*f", w, p, value))
                   : (f.zeroPad ? std::snprintf(buffer, sizeof buffer, "%0*.*f", w, p, value) : std::snprintf(buffer, sizeof buffer, "%*.*f", w, p, value));
    }
    return n < 0 ? std::string("?") : std::string(buffer, std::min<std::size_t>(std::size_t(n), sizeof buffer - 1));
}

double rotationDegrees(const Quatd& q) { return degrees(toAxisAngle(q).angle.value); }

}  // namespace

std::string_view nameOf(LabelCorner corner) {
    switch (corner) {
        case LabelCorner::TopLeft: return "top-left";
        case LabelCorner::TopRight: return "top-right";
        case LabelCorner::BottomLeft: return "bottom-left";
        case LabelCorner::BottomRight: return "bottom-right";
    }
    return "top-left";
}

std::optional<LabelCorner> parseLabelCorner(std::string_view name) {
    for (const LabelCorner c : {LabelCorner::TopLeft, LabelCorner::TopRight, LabelCorner::BottomLeft, LabelCorner::BottomRight})
        if (nameOf(c) == name) return c;
    return std::nullopt;
}

ParsedLabel parseLabel(std::string_view text, const std::vector<std::string>& objectNames) {
    ParsedLabel parsed;
    if (text.size() > kMaxLabelBytes) {
        parsed.problems.push_back({kMaxLabelBytes, "a label of at most " + std::to_string(kMaxLabelBytes) + " bytes, found " +
                                                       std::to_string(text.size())});
        return parsed;
    }
    LabelPiece piece;
    std::size_t fields = 0;
    for (std::size_t i = 0; i < text.size();) {
        const char c = text[i];
        if ((c == '{' || c == '}') && i + 1 < text.size() && text[i + 1] == c) {
            piece.text += c;
            i += 2;
            continue;
        }
        if (c == '}') {
            parsed.problems.push_back({i, "a '}' that closes no field; write '}}' for a brace"});
            ++i;
            continue;
        }
        if (c != '{') {
            piece.text += c;
            ++i;
            continue;
        }
        const std::size_t close = text.find_first_of("{}", i + 1);
        if (close == std::string_view::npos || text[close] != '}') {
            parsed.problems.push_back({i, "a '{' whose field is not closed by '}'; write '{{' for a brace"});
            if (close == std::string_view::npos) break;
            i = close;
            continue;
        }
        const std::string_view inside = text.substr(i + 1, close - i - 1);
        const std::size_t colon = inside.find(':');
        const std::string_view name = inside.substr(0, colon);
        LabelField field;
        if (const auto problem = parseField(name, objectNames, field)) {
            parsed.problems.push_back({i + 1, *problem});
        } else if (colon != std::string_view::npos) {
            if (const auto specProblem = parseSpec(inside.substr(colon + 1), field)) parsed.problems.push_back({i + 2 + colon, *specProblem});
        } else if (field.quantity == LabelQuantity::Frame) {
            field.format.integer = true;
        }
        if (++fields == kMaxLabelFields + 1)
            parsed.problems.push_back({i, "at most " + std::to_string(kMaxLabelFields) + " fields in a label"});
        piece.field = field;
        parsed.pieces.push_back(std::move(piece));
        piece = {};
        i = close + 1;
    }
    if (!piece.text.empty()) parsed.pieces.push_back(std::move(piece));
    if (!parsed.problems.empty()) parsed.pieces.clear();
    return parsed;
}

double labelValue(const LabelField& field, const Scene& scene, std::int64_t frame, double time, const std::vector<ObjectState>& states) {
    switch (field.quantity) {
        case LabelQuantity::Time: return time;
        case LabelQuantity::Frame: return double(frame);
        case LabelQuantity::Angle: return rotationDegrees(states[field.object].rotation);
        case LabelQuantity::Speed: {
            const RotationTrack& track = scene.objects[field.object].track;
            const Quatd before = evaluateRotation(track, time - kLabelSpeedStep);
            const Quatd after = evaluateRotation(track, time + kLabelSpeedStep);
            return rotationDegrees(conjugate(before) * after) / (2 * kLabelSpeedStep);
        }
        case LabelQuantity::Euler: {
            const EulerAngles<double> e = toEuler(states[field.object].rotation, field.order, field.convention);
            const Radians<double> angles[3] = {e.first, e.second, e.third};
            return degrees(angles[field.index].value);
        }
    }
    return 0;
}

std::string labelText(const FrameLabel& label, const Scene& scene, std::int64_t frame, double time,
                      const std::vector<ObjectState>& states) {
    std::string text;
    for (const LabelPiece& piece : label.pieces) {
        text += piece.text;
        if (piece.field) text += formatted(piece.field->format, labelValue(*piece.field, scene, frame, time, states));
    }
    if (text.size() > kMaxLabelTextBytes) {
        text.resize(kMaxLabelTextBytes - 3);
        // Cut on a character's first byte, so the text stays UTF-8.
        while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0) == 0x80) text.pop_back();
        if (!text.empty() && static_cast<unsigned char>(text.back()) >= 0xC0) text.pop_back();
        text += "...";
    }
    return text;
}

}  // namespace versor::scene
