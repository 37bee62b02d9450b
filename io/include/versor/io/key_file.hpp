#pragma once
// Keys from a data file: attitude logs (IMUs, spacecraft, motion capture) as
// CSV, TSV or JSON Lines, one sample a row, read into scene::SampledRotations.
//
// A log may hold millions of rows, so it is read in pieces (never whole),
// numbers are parsed with std::from_chars (base::parseDouble) and JSON lines with simdjson, and each
// sample costs 40 bytes. Every bad cell is reported at the data file's line
// and column, with the scene key that named the file.
#include <array>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "versor/quat/euler.hpp"
#include "versor/base/diagnostics.hpp"
#include "versor/scene/scene.hpp"

namespace versor::io {


enum class KeyFileFormat { Csv, Tsv, JsonLines };
/// How a row writes its rotation.
enum class KeyColumns { Wxyz, Xyzw, Euler, AxisAngle };

/// Where a time column's log time counts from: the column's own zero, or
/// its first data row (time_origin = "first", for epoch timestamps).
enum class TimeOrigin { Log, First };

/// A number kept as whole + fraction, so a decimal with 19 significant
/// digits (a nanosecond epoch time, an offset of -1700000000.123456789 s)
/// loses nothing before two of them are subtracted.
struct ExactNumber {
    std::int64_t whole = 0;
    double fraction = 0;  ///< |fraction| < 1, the sign of the number's
};
/// A plain decimal ("-12", "1700000000.123456789") exactly, else any number
/// base::parseDouble reads, split into whole and fraction. Empty when not a number.
std::optional<ExactNumber> parseExactNumber(std::string_view text);

/// `where = { vehicle = 2, mode = "auto" }`: a data file row is read only
/// when each named column's cell equals the value (several columns ANDed),
/// so one long-format log gives several objects.
struct RowFilter {
    enum class Kind { Integer, Number, Text, Boolean };
    std::string column;
    Kind kind = Kind::Integer;
    std::int64_t integer = 0;  ///< Integer: compared exactly, however many digits
    double number = 0;         ///< Number: compared as doubles
    std::string text;          ///< Text: the cell's text; Boolean: "true" or "false"
};

/// What the scene says about its data file.
struct KeyFileSpec {
    KeyFileFormat format = KeyFileFormat::Csv;
    std::string timeColumn;         ///< empty: rows are 1/rate seconds apart, the first at 0
    double rate = 0;                ///< samples a second, when there is no time column
    double unitsPerSecond = 1;      ///< of the time column: 1 (s), 1e3 (ms), 1e6 (us), 1e9 (ns)
    KeyColumns form = KeyColumns::Wxyz;
    /// The rotation's columns: w x y z, x y z w, three Euler angles, or the
    /// axis' x y z and the angle.
    std::vector<std::string> columns;
    EulerOrder order = EulerOrder::XYZ;
    EulerConvention convention = EulerConvention::Intrinsic;
    double radiansPerUnit = std::numbers::pi / 180;  ///< of Euler and angle columns
    bool keepSigns = false;         ///< false: each sample on the hemisphere of the one before
    double timeOffset = 0;          ///< scene time = log time · timeScale + timeOffset
    /// timeOffset as written, exactly (whole + fraction); the loader sets both.
    ExactNumber exactOffset;
    double timeScale = 1;
    TimeOrigin origin = TimeOrigin::Log;
    std::optional<std::array<double, 2>> range;  ///< log seconds kept, inclusive
    std::vector<RowFilter> where;                ///< rows kept: all of these match
    /// position = ["x", "y", "z"]: the object's position at each sample,
    /// times positionScale (units: metres to scene units, say).
    std::vector<std::string> positionColumns;
    double positionScale = 1;
    scene::Interpolation interp = scene::Interpolation::Linear;
};

/// Where messages about a data file go.
struct KeyFileReport {
    base::Diagnostics& diagnostics;
    std::string file;     ///< the data file as messages name it
    std::string keyPath;  ///< the scene key that named it, with its place: "object[0].keys (scene.toml:5:8)"
};

/// The most samples one data file may give (40 bytes each: 800 MB).
inline constexpr std::size_t kMaxSamplesPerFile = 20'000'000;
/// The same 800 MB when each sample has a position too (64 bytes a sample).
inline constexpr std::size_t kMaxSamplesWithPositions = 12'500'000;
inline std::size_t maxSamples(const KeyFileSpec& spec) {
    return spec.positionColumns.empty() ? kMaxSamplesPerFile : kMaxSamplesWithPositions;
}
/// The largest scene time, in seconds either side of 0, a data file's sample
/// may have once time_scale and time_offset are applied (time_offset's own
/// range): every duration and loop derived from such times stays finite.
inline constexpr double kMaxKeyFileSeconds = 1e12;
/// The longest line a data file may have.
inline constexpr std::size_t kMaxDataLineBytes = 64 * 1024;

/// Reads the data file at `path` (already allowed by the scene's ReadPolicy)
/// in pieces. Empty when it had errors, all of them reported.
std::optional<scene::SampledRotations> readKeyFile(const std::filesystem::path& path, const KeyFileSpec& spec,
                                            const KeyFileReport& report);

/// The same for a whole file's bytes already in memory (tests, fuzzing).
std::optional<scene::SampledRotations> parseKeyText(std::string_view bytes, const KeyFileSpec& spec,
                                             const KeyFileReport& report);

}  // namespace versor::io
