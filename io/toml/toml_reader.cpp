#include "toml/toml_reader.hpp"

#include "versor/base/file_access.hpp"
#include "versor/base/number_text.hpp"
#include "versor/io/scene_loader.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace versor::io::detail {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

namespace {

std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string joinChoices(const std::vector<std::string>& choices) {
    std::string out;
    for (std::size_t i = 0; i < choices.size(); ++i) {
        if (i) out += i + 1 == choices.size() ? " or " : ", ";
        out += "\"" + choices[i] + "\"";
    }
    return out;
}
}  // namespace

base::SourceLocation locate(const LoadContext& context, const toml::source_region& region) {
    return {context.file, region.begin.line, region.begin.column};
}

std::string describe(const toml::node& node) {
    switch (node.type()) {
        case toml::node_type::string: return "the string \"" + base::printable(node.as_string()->get()) + "\"";
        case toml::node_type::integer: return "the integer " + std::to_string(node.as_integer()->get());
        case toml::node_type::floating_point: return "the number " + base::roundTripText(node.as_floating_point()->get());
        case toml::node_type::boolean: return node.as_boolean()->get() ? "true" : "false";
        case toml::node_type::array: {
            const std::size_t n = node.as_array()->size();
            return "an array of " + std::to_string(n) + (n == 1 ? " value" : " values");
        }
        case toml::node_type::table: return "a table";
        default: return "a date or time";
    }
}

std::optional<std::string> closestMatch(std::string_view word, const std::vector<std::string>& candidates) {
    // Edit distance is quadratic: typos are short, so long words and long
    // lists get no suggestion rather than seconds of work.
    constexpr std::size_t kLongest = 64, kMostCandidates = 1000;
    if (word.size() > kLongest || candidates.size() > kMostCandidates) return std::nullopt;
    std::optional<std::string> best;
    std::size_t bestDistance = std::max<std::size_t>(2, word.size() / 3) + 1;
    for (const std::string& c : candidates) {
        if (c.size() > kLongest) continue;
        // The distance is at least the difference in length.
        if ((c.size() > word.size() ? c.size() - word.size() : word.size() - c.size()) >= bestDistance) continue;
        const std::size_t d = editDistance(word, c);
        if (d < bestDistance) bestDistance = d, best = c;
    }
    return best;
}

TableReader::TableReader(LoadContext& context, const toml::table& table, std::string path,
                         const std::vector<std::string_view>& allowed)
    : context_(context), table_(table), path_(std::move(path)) {
    const std::vector<std::string> names(allowed.begin(), allowed.end());
    for (const auto& [key, value] : table) {
        if (std::find(names.begin(), names.end(), key.str()) != names.end()) continue;
        std::string message = "unknown key \"" + std::string(key.str()) + "\"";
        if (const auto suggestion = closestMatch(key.str(), names)) message += "; did you mean \"" + *suggestion + "\"?";
        else message += "; expected one of " + joinChoices(names);
        context_.diagnostics.error(locate(context_, key.source()), pathOf(key.str()), message);
    }
}

std::string TableReader::pathOf(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

base::SourceLocation TableReader::where(std::string_view key) const {
    if (const toml::node* n = node(key)) return locate(context_, n->source());
    return where();
}

base::SourceLocation TableReader::where() const { return locate(context_, table_.source()); }

void TableReader::error(std::string_view key, std::string message) const {
    context_.diagnostics.error(where(key), pathOf(key), std::move(message));
}

void TableReader::warning(std::string_view key, std::string message) const {
    context_.diagnostics.warning(where(key), pathOf(key), std::move(message));
}

void TableReader::tableError(std::string message) const {
    context_.diagnostics.error(where(), path_, std::move(message));
}

void TableReader::missing(std::string_view key, std::string_view expected) const {
    context_.diagnostics.error(where(), pathOf(key), "missing; expected " + std::string(expected));
}

std::optional<double> TableReader::number(std::string_view key) const {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    if (!n->is_number()) {
        error(key, "expected a number, found " + describe(*n));
        return std::nullopt;
    }
    const double v = *n->value<double>();
    if (!std::isfinite(v)) {
        error(key, "expected a finite number, found " + describe(*n));
        return std::nullopt;
    }
    return v;
}

std::optional<double> TableReader::number(std::string_view key, double lo, double hi, bool openLow) const {
    const auto v = number(key);
    if (!v) return std::nullopt;
    if ((openLow ? *v <= lo : *v < lo) || *v > hi) {
        error(key, "expected a number " + std::string(openLow ? "above " : "from ") + base::roundTripText(lo) +
                       (openLow ? " up to " : " to ") + base::roundTripText(hi) + ", found " + describe(*node(key)));
        return std::nullopt;
    }
    return v;
}

std::optional<std::int64_t> TableReader::integer(std::string_view key, std::int64_t lo, std::int64_t hi) const {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    if (!n->is_integer()) {
        error(key, "expected a whole number, found " + describe(*n));
        return std::nullopt;
    }
    const std::int64_t v = n->as_integer()->get();
    if (v < lo || v > hi) {
        error(key, "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", found " +
                       describe(*n));
        return std::nullopt;
    }
    return v;
}

std::optional<std::string> TableReader::string(std::string_view key) const {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    if (!n->is_string()) {
        error(key, "expected a string, found " + describe(*n));
        return std::nullopt;
    }
    return n->as_string()->get();
}

std::optional<bool> TableReader::boolean(std::string_view key) const {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    if (!n->is_boolean()) {
        error(key, "expected true or false, found " + describe(*n));
        return std::nullopt;
    }
    return n->as_boolean()->get();
}

std::optional<std::string> TableReader::choice(std::string_view key, const std::vector<std::string>& choices) const {
    const auto s = string(key);
    if (!s) return std::nullopt;
    if (std::find(choices.begin(), choices.end(), *s) != choices.end()) return s;
    std::string message = "expected " + joinChoices(choices) + ", found " + describe(*node(key));
    if (const auto suggestion = closestMatch(*s, choices)) message += "; did you mean \"" + *suggestion + "\"?";
    error(key, message);
    return std::nullopt;
}

std::optional<std::vector<double>> readNumbers(LoadContext& context, const toml::node& node, const std::string& path,
                                               std::initializer_list<std::size_t> counts) {
    std::string expected;
    for (std::size_t c : counts) expected += (expected.empty() ? "" : " or ") + std::to_string(c);
    const toml::array* array = node.as_array();
    if (!array || std::find(counts.begin(), counts.end(), array->size()) == counts.end()) {
        context.diagnostics.error(locate(context, node.source()), path,
                                  "expected an array of " + expected + " numbers, found " + describe(node));
        return std::nullopt;
    }
    std::vector<double> values;
    bool ok = true;
    for (std::size_t i = 0; i < array->size(); ++i) {
        const toml::node& element = *array->get(i);
        const auto v = element.value<double>();
        if (!element.is_number() || !v || !std::isfinite(*v)) {
            context.diagnostics.error(locate(context, element.source()), path + "[" + std::to_string(i) + "]",
                                      "expected a finite number, found " + describe(element));
            ok = false;
            continue;
        }
        values.push_back(*v);
    }
    if (!ok) return std::nullopt;
    return values;
}

std::optional<std::vector<double>> TableReader::numbers(std::string_view key, std::initializer_list<std::size_t> counts) const {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    return readNumbers(context_, *n, pathOf(key), counts);
}

std::optional<Vec3> TableReader::vec3(std::string_view key) const {
    const auto v = numbers(key, {3});
    if (!v) return std::nullopt;
    return Vec3((*v)[0], (*v)[1], (*v)[2]);
}

std::optional<Vec3> unitVector(const Vec3& v) {
    const double largest = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (!(largest > 0) || !std::isfinite(largest)) return std::nullopt;
    const Vec3 scaled = v / largest;  // largest component ±1: its length cannot overflow
    return scaled / glm::length(scaled);
}

std::optional<Vec3> TableReader::point(std::string_view key) const {
    const auto v = vec3(key);
    if (!v) return std::nullopt;
    for (int i = 0; i < 3; ++i)
        if (std::abs((*v)[i]) > base::Limits::maxCoordinate) {
            error(key, "coordinates lie within ±" + base::roundTripText(base::Limits::maxCoordinate) + ", found " + base::roundTripText((*v)[i]));
            return std::nullopt;
        }
    return v;
}

std::optional<Vec3> TableReader::direction(std::string_view key, std::string_view what) const {
    const auto v = vec3(key);
    if (!v) return std::nullopt;
    const auto unit = unitVector(*v);
    if (!unit) error(key, std::string(what) + " must not be zero");
    return unit;
}

const toml::table* TableReader::subtable(std::string_view key) const {
    const toml::node* n = node(key);
    if (!n) return nullptr;
    if (!n->is_table()) {
        error(key, "expected a table, found " + describe(*n));
        return nullptr;
    }
    return n->as_table();
}

}  // namespace versor::io::detail
