#include "toml/rotation_forms.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "versor/quat/euler.hpp"
#include "versor/quat/rotation.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/number_parsing.hpp"

namespace versor::io::detail {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

namespace {
constexpr double kDegree = std::numbers::pi / 180;

std::optional<Quatd> checkedUnit(const TableReader& table, std::string_view key, const Quatd& q) {
    // The norm of [1e200, 1e200, 0, 0] overflows, so scale first: the
    // largest component becomes ±1 and the direction is kept exactly.
    const double largest = std::max({std::abs(q.w()), std::abs(q.x()), std::abs(q.y()), std::abs(q.z())});
    const Quatd scaled = largest > 0 ? Quatd::fromWxyz(q.w() / largest, q.x() / largest, q.y() / largest, q.z() / largest) : q;
    const double n = largest * norm(scaled);
    if (!isFinite(q) || !(n >= 1e-9)) {
        table.error(key, "a rotation quaternion needs a norm of at least 1e-9, found " + base::roundTripText(n));
        return std::nullopt;
    }
    if (std::abs(n - 1) > 1e-3)
        table.warning(key, "quaternion has norm " + base::roundTripText(n) + ", not 1; versor normalizes it");
    return *normalized(scaled);
}
}  // namespace

std::optional<WrittenRotation> readRotation(const TableReader& table) {
    std::vector<std::string_view> forms;
    for (std::string_view form : {"wxyz", "xyzw", "axis", "euler"})
        if (table.has(form) || (form == "axis" && table.has("angle"))) forms.push_back(form);
    if (forms.empty()) {
        table.tableError("missing a rotation; expected one of wxyz = [w, x, y, z], xyzw = [x, y, z, w], axis + angle, or euler + order");
        return std::nullopt;
    }
    if (forms.size() > 1) {
        table.error(forms[1], "give one rotation form; found both " + std::string(forms[0]) + " and " +
                                  std::string(forms[1]));
        return std::nullopt;
    }
    const std::string_view form = forms[0];
    if (form != "euler")
        for (std::string_view key : {"order", "convention"})
            if (table.has(key)) table.error(key, "only applies to euler angles");
    WrittenRotation result;
    if (form == "wxyz" || form == "xyzw") {
        const auto v = table.numbers(form, {4});
        if (!v) return std::nullopt;
        const Quatd q = form == "wxyz" ? Quatd::fromWxyz((*v)[0], (*v)[1], (*v)[2], (*v)[3])
                                       : Quatd::fromXyzw((*v)[0], (*v)[1], (*v)[2], (*v)[3]);
        const auto unit = checkedUnit(table, form, q);
        if (!unit) return std::nullopt;
        result.rotation = *unit;
        return result;
    }
    if (form == "axis") {
        if (!table.has("axis")) table.missing("axis", "the rotation axis [x, y, z] that goes with angle");
        if (!table.has("angle")) table.missing("angle", "the rotation angle in degrees that goes with axis");
        const auto axis = table.direction("axis", "a rotation axis");
        const auto angle = table.number("angle");
        if (!axis || !angle) return std::nullopt;
        result.axis = *axis;
        result.angle = *angle * kDegree;
        result.rotation = fromAxisAngle(*result.axis, Radians<double>(result.angle));
        return result;
    }
    // euler + order (+ convention)
    const auto angles = table.vec3("euler");
    std::optional<EulerOrder> order;
    if (!table.has("order")) {
        table.missing("order", "the Euler sequence, e.g. order = \"YXZ\" (any of the 12: XYZ ... ZYZ)");
    } else if (const auto text = table.string("order")) {
        order = parseEulerOrder(*text);
        if (!order) {
            if (const auto anyCase = parseEulerOrderIgnoringCase(*text)) {
                const std::string upper(name(*anyCase));
                table.error("order", "the sequence \"" + base::printable(*text) + "\" is not upper case, and lower case means "
                                     "different things to different tools (scipy reads it as extrinsic); write order = \"" + upper + "\" with convention = \"intrinsic\" (rotating axes, the "
                                     "default) or convention = \"extrinsic\" (fixed axes)");
            } else {
                table.error("order", "expected one of the 12 Euler sequences XYZ, XZY, YXZ, YZX, ZXY, ZYX, XYX, XZX, YXY, "
                                     "YZY, ZXZ, ZYZ; found " + describe(*table.node("order")));
            }
        }
    }
    EulerConvention convention = EulerConvention::Intrinsic;
    if (const auto text = table.choice("convention", {"intrinsic", "extrinsic"})) convention = *parseEulerConvention(*text);
    else if (table.has("convention")) return std::nullopt;
    if (!angles || !order) return std::nullopt;
    result.rotation = fromEuler<double>({Radians<double>(angles->x * kDegree), Radians<double>(angles->y * kDegree),
                                         Radians<double>(angles->z * kDegree)},
                                        *order, convention);
    return result;
}

std::optional<WrittenRotation> readRotationTable(LoadContext& context, const TableReader& parent, std::string_view key) {
    const toml::table* t = parent.subtable(key);
    if (!t) return std::nullopt;
    return readRotation(TableReader(context, *t, parent.pathOf(key), {VERSOR_ROTATION_KEYS}));
}

}  // namespace versor::io::detail
