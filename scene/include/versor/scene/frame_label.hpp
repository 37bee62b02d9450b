#pragma once
// A label drawn onto every frame ([output] label): a line of text with
// fields that are filled in per frame, such as
//
//   "{time:.2f} s  frame {frame}  {box.angle:.1f} deg  {box.euler.ZYX[0]:+.1f}"
//
// The grammar (docs/scene-format.md, "Labels"):
//
//   label  := ( text | "{{" | "}}" | "{" field [ ":" spec ] "}" )*
//   field  := "time" | "frame" | OBJECT "." ( "angle" | "speed" | "euler." ORDER [ ".extrinsic" ] "[" 0|1|2 "]" )
//   spec   := [ "+" ] [ "0" ] [ width ] [ "." precision ] [ "f" | "d" ]
//
// Parsing lives here, below the TOML reader, so that a scene's label is
// checked when it loads (each fault at its column of the string) and the
// same grammar gives the same text to the renderer and to the tests.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "versor/quat/euler.hpp"

namespace versor::scene {

struct Scene;
struct ObjectState;

enum class LabelCorner { TopLeft, TopRight, BottomLeft, BottomRight };

enum class LabelQuantity {
    Time,   ///< the frame's scene time, seconds
    Frame,  ///< the frame number
    Angle,  ///< the angle of an object's rotation q(t), degrees in [0, 180]
    Speed,  ///< its angular speed, degrees per second (labelSpeedStep)
    Euler,  ///< one of its Euler angles in a named sequence, degrees
};

/// A field's number format: the printf conversion "%[+][0][width].[precision](f|d)".
struct LabelNumberFormat {
    bool plus = false;
    bool zeroPad = false;
    int width = 0;
    int precision = 2;
    bool integer = false;  ///< "d": only for `frame`
};

struct LabelField {
    LabelQuantity quantity = LabelQuantity::Time;
    std::size_t object = 0;  ///< index into Scene::objects (angle, speed, euler)
    EulerOrder order = EulerOrder::ZYX;
    EulerConvention convention = EulerConvention::Intrinsic;
    int index = 0;  ///< which Euler angle, as the sequence is written
    LabelNumberFormat format;
};

/// Literal text, then optionally a field.
struct LabelPiece {
    std::string text;
    std::optional<LabelField> field;
};

struct FrameLabel {
    std::string source;  ///< as written
    std::vector<LabelPiece> pieces;
    LabelCorner corner = LabelCorner::TopLeft;
};

/// Bounds that keep a label one short line (base/limits.hpp keeps the others).
inline constexpr std::size_t kMaxLabelBytes = 256;   ///< of the label as written
inline constexpr std::size_t kMaxLabelFields = 16;
inline constexpr int kMaxLabelWidth = 40;            ///< a field's width
inline constexpr int kMaxLabelPrecision = 12;
inline constexpr std::size_t kMaxLabelTextBytes = 256;  ///< of a frame's text; longer is cut, ending "..."

/// Half the interval of the speed's central difference, seconds:
/// speed(t) = angle(q(t − h)⁻¹ q(t + h)) / 2h.
inline constexpr double kLabelSpeedStep = 0.0005;

struct LabelProblem {
    std::size_t offset = 0;  ///< byte offset into the label's text where the fault starts
    std::string message;
};

struct ParsedLabel {
    std::vector<LabelPiece> pieces;
    std::vector<LabelProblem> problems;  ///< empty when the label is well formed
};

/// The label's pieces, or every fault found (each naming the field or the
/// spec at fault and what was expected). `objectNames` are the scene's
/// objects by index (overlays left out by passing an empty name); `object`
/// names the first object when no object is called so.
ParsedLabel parseLabel(std::string_view text, const std::vector<std::string>& objectNames);

/// The corner's name ("top-left", ...), and the corner of a name.
std::string_view nameOf(LabelCorner corner);
std::optional<LabelCorner> parseLabelCorner(std::string_view name);

/// The label's text for one frame: `states` are the scene's evaluated at
/// `time` (evaluateScene). ASCII and UTF-8 text is kept as written; the
/// result is at most kMaxLabelTextBytes.
std::string labelText(const FrameLabel& label, const Scene& scene, std::int64_t frame, double time,
                      const std::vector<ObjectState>& states);

/// One field's value as a number, before formatting (for tests and `sample`).
double labelValue(const LabelField& field, const Scene& scene, std::int64_t frame, double time,
                  const std::vector<ObjectState>& states);

}  // namespace versor::scene
