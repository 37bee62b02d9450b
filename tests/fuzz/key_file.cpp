// Fuzz target: a data file of keys (CSV, TSV or JSON Lines), as the loader
// reads one that a scene names in `keys = { file = ... }`, then the rotation
// of the sampled track at times around and between its samples. The first
// two bytes choose what the scene would have said about the file; the rest
// is the file:
//   byte 0: bits 0-1 format (CSV, TSV, JSON Lines, CSV), bits 2-3 the
//           rotation's columns (qw qx qy qz; qx qy qz qw; roll pitch yaw; ax
//           ay az angle), bit 4 a time column "t" (else 100 samples a
//           second), bit 5 signs as given, bits 6-7 interpolation (linear,
//           step, cubic, linear)
//   byte 1: bits 0-1 loop mode, bit 2 Euler order ZYX (else XYZ), bit 3
//           extrinsic, bit 4 the range [0.5, 2] s, bit 5 times in ms, bit 6
//           every column named by a path through nested JSON objects
//           ("p.o.qw", time "h.t"), bit 7 the row filter where = { v = 1 }
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>

#include "versor/io/key_file.hpp"
#include "versor/scene/animation.hpp"

using namespace versor;  // the libraries by their own names: io::, sequence::, image::, base::

namespace {

io::KeyFileSpec specFrom(std::uint8_t a, std::uint8_t b) {
    using io::KeyColumns;
    using io::KeyFileFormat;
    io::KeyFileSpec spec;
    constexpr KeyFileFormat formats[] = {KeyFileFormat::Csv, KeyFileFormat::Tsv, KeyFileFormat::JsonLines, KeyFileFormat::Csv};
    spec.format = formats[a & 3];
    switch ((a >> 2) & 3) {
        case 0: spec.form = KeyColumns::Wxyz, spec.columns = {"qw", "qx", "qy", "qz"}; break;
        case 1: spec.form = KeyColumns::Xyzw, spec.columns = {"qx", "qy", "qz", "qw"}; break;
        case 2: spec.form = KeyColumns::Euler, spec.columns = {"roll", "pitch", "yaw"}; break;
        default: spec.form = KeyColumns::AxisAngle, spec.columns = {"ax", "ay", "az", "angle"}; break;
    }
    if (a & 0x10) spec.timeColumn = "t";
    else spec.rate = 100;
    spec.keepSigns = (a & 0x20) != 0;
    constexpr scene::Interpolation interps[] = {scene::Interpolation::Linear, scene::Interpolation::Step,
                                                scene::Interpolation::Cubic, scene::Interpolation::Linear};
    spec.interp = interps[a >> 6];
    spec.order = (b & 0x04) ? versor::EulerOrder::ZYX : versor::EulerOrder::XYZ;
    if (b & 0x08) spec.convention = versor::EulerConvention::Extrinsic;
    if (b & 0x10) spec.range = std::array<double, 2>{0.5, 2.0};
    if (b & 0x20) spec.unitsPerSecond = 1e3;
    if (b & 0x40) {
        for (auto& column : spec.columns) column = "p.o." + column;
        if (!spec.timeColumn.empty()) spec.timeColumn = "h." + spec.timeColumn;
    }
    if (b & 0x80) spec.where.push_back({"v", io::RowFilter::Kind::Integer, 1, 0, ""});
    return spec;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 2) return 0;
    const io::KeyFileSpec spec = specFrom(data[0], data[1]);
    const std::string_view text(reinterpret_cast<const char*>(data + 2), size - 2);
    base::Diagnostics diagnostics;
    const io::KeyFileReport report{diagnostics, "fuzz.csv", "object[0].keys (fuzz.toml:1:1)"};
    auto samples = io::parseKeyText(text, spec, report);
    for (const base::Diagnostic& d : diagnostics.all()) (void)base::format(d);
    // Samples come back exactly when there is no error.
    if (samples.has_value() == diagnostics.hasErrors()) __builtin_trap();
    if (!samples) return 0;
    if (samples->times.empty() || samples->times.size() != samples->rotations.size()) __builtin_trap();

    scene::RotationTrack track;
    constexpr scene::LoopMode loops[] = {scene::LoopMode::Hold, scene::LoopMode::Repeat, scene::LoopMode::PingPong,
                                         scene::LoopMode::Continue};
    track.loop = loops[data[1] & 3];
    track.samples = std::make_shared<const scene::SampledRotations>(std::move(*samples));
    const auto& times = track.samples->times;
    const double first = times.front(), last = times.back(), middle = times[times.size() / 2];
    for (const double t : {first - 1, first, (first + middle) / 2, middle, last, last + (last - first) * 2.5 + 0.1})
        (void)scene::evaluateRotation(track, t);
    return 0;
}
