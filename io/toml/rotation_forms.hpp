#pragma once
// The ways a scene file writes a rotation: wxyz, xyzw, axis + angle
// (degrees), or euler + order (+ convention).
#include <optional>

#include "toml/toml_reader.hpp"

namespace versor::io::detail {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

struct WrittenRotation {
    Quatd rotation;            ///< unit
    std::optional<Vec3> axis;  ///< when written as axis + angle
    double angle = 0;          ///< radians, with axis
};

/// The keys a rotation form may use, for TableReader's lists of allowed keys.
#define VERSOR_ROTATION_KEYS "wxyz", "xyzw", "axis", "angle", "euler", "order", "convention"

/// Reads the one rotation form in `table`. Reports a missing form, two forms
/// at once, a zero or non-finite quaternion (error) and one off unit length
/// by more than 1e-3 (warning: it is normalized).
std::optional<WrittenRotation> readRotation(const TableReader& table);

/// `key` = { one rotation form } as an inline table.
std::optional<WrittenRotation> readRotationTable(LoadContext& context, const TableReader& parent, std::string_view key);

}  // namespace versor::io::detail
