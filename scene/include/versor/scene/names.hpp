#pragma once
// The names of the scene model's enums, each set spelled once: what a scene
// file or a glTF asset writes, and what listings (validate, sample, plots)
// print. Loaders parse with these tables and their messages list the
// names from them, so a name added here is read, printed and offered at once.
#include <optional>
#include <string>
#include <string_view>

#include "versor/base/name_table.hpp"
#include "versor/scene/scene.hpp"

namespace versor::scene {

/// A key's `interp` in a scene file.
inline constexpr base::NameTable<Interpolation, 3> kInterpolations{{
    {Interpolation::Step, "step", ""},
    {Interpolation::Linear, "linear", ""},
    {Interpolation::Cubic, "cubic", ""},
}};

/// A glTF sampler's `interpolation` (glTF 2.0, 3.11: "STEP", "LINEAR",
/// "CUBICSPLINE"; absent means LINEAR), with the words a plot's legend uses.
inline constexpr base::NameTable<CurveInterpolation, 3> kCurveInterpolations{{
    {CurveInterpolation::Step, "STEP", "step"},
    {CurveInterpolation::Linear, "LINEAR", "linear"},
    {CurveInterpolation::CubicSpline, "CUBICSPLINE", "cubic spline"},
}};

/// An object's `loop`: what its track does after its last key.
inline constexpr base::NameTable<LoopMode, 4> kLoopModes{{
    {LoopMode::Hold, "hold", ""},
    {LoopMode::Repeat, "repeat", ""},
    {LoopMode::PingPong, "pingpong", ""},
    {LoopMode::Continue, "continue", ""},
}};

/// [camera] `projection`, and a glTF camera's `type` (the same words).
inline constexpr base::NameTable<Projection, 2> kProjections{{
    {Projection::Perspective, "perspective", ""},
    {Projection::Orthographic, "orthographic", ""},
}};

/// An object's (or [scene]'s) `frame`: the axes its data are written in.
inline constexpr base::NameTable<DataFrame, 5> kDataFrames{{
    {DataFrame::Ned, "ned", "north, east, down"},
    {DataFrame::Enu, "enu", "east, north, up"},
    {DataFrame::Nwu, "nwu", "north, west, up"},
    {DataFrame::YUp, "y-up", "versor's own axes"},
    {DataFrame::ZUp, "z-up", "x, y level, z up"},
}};

/// An object's (or [scene]'s) `body`: a vehicle's body axes.
inline constexpr base::NameTable<BodyAxes, 2> kBodyAxes{{
    {BodyAxes::Frd, "frd", "forward, right, down"},
    {BodyAxes::Flu, "flu", "forward, left, up"},
}};

/// [camera] `follow`, with `parent`.
inline constexpr base::NameTable<CameraFollow, 2> kCameraFollows{{
    {CameraFollow::Pose, "pose", ""},
    {CameraFollow::Position, "position", ""},
}};

/// [[light]] `type`.
inline constexpr base::NameTable<LightType, 2> kLightTypes{{
    {LightType::Directional, "directional", ""},
    {LightType::Ambient, "ambient", ""},
}};

/// An object's `shading`.
inline constexpr base::NameTable<Shading, 2> kShadings{{
    {Shading::Smooth, "smooth", ""},
    {Shading::Flat, "flat", ""},
}};

constexpr std::string_view nameOf(Interpolation v) { return base::nameIn(kInterpolations, v); }
constexpr std::string_view nameOf(CurveInterpolation v) { return base::nameIn(kCurveInterpolations, v); }
constexpr std::string_view nameOf(LoopMode v) { return base::nameIn(kLoopModes, v); }
constexpr std::string_view nameOf(Projection v) { return base::nameIn(kProjections, v); }
constexpr std::string_view nameOf(LightType v) { return base::nameIn(kLightTypes, v); }
constexpr std::string_view nameOf(Shading v) { return base::nameIn(kShadings, v); }
constexpr std::string_view nameOf(DataFrame v) { return base::nameIn(kDataFrames, v); }
constexpr std::string_view nameOf(BodyAxes v) { return base::nameIn(kBodyAxes, v); }
constexpr std::string_view nameOf(CameraFollow v) { return base::nameIn(kCameraFollows, v); }

/// "cubic spline" where nameOf says "CUBICSPLINE": the words of a legend.
constexpr std::string_view descriptionOf(CurveInterpolation v) { return base::descriptionIn(kCurveInterpolations, v); }

constexpr std::optional<Interpolation> parseInterpolation(std::string_view text) { return base::parseIn(kInterpolations, text); }
constexpr std::optional<CurveInterpolation> parseCurveInterpolation(std::string_view text) {
    return base::parseIn(kCurveInterpolations, text);
}
constexpr std::optional<LoopMode> parseLoopMode(std::string_view text) { return base::parseIn(kLoopModes, text); }
constexpr std::optional<Projection> parseProjection(std::string_view text) { return base::parseIn(kProjections, text); }
constexpr std::optional<LightType> parseLightType(std::string_view text) { return base::parseIn(kLightTypes, text); }
constexpr std::optional<Shading> parseShading(std::string_view text) { return base::parseIn(kShadings, text); }

}  // namespace versor::scene
