#include "versor/io/key_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <simdjson.h>

#include "row_filter.hpp"

#include "versor/quat/rotation.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/number_parsing.hpp"
#include "versor/base/number_text.hpp"

namespace versor::io {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

std::optional<ExactNumber> parseExactNumber(std::string_view text) {
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
    text = base::withoutLeadingPlus(text);
    if (text.empty()) return std::nullopt;
    // A plain decimal whose whole part fits 64 bits: that part exactly, its fraction to a double's precision.
    const bool negative = text.front() == '-';
    const std::string_view digits = negative ? text.substr(1) : text;
    const std::size_t point = digits.find('.');
    const std::string_view whole = digits.substr(0, point);
    const std::string_view fraction = point == std::string_view::npos ? std::string_view() : digits.substr(point + 1);
    const auto allDigits = [](std::string_view d) { return std::all_of(d.begin(), d.end(), [](char c) { return c >= '0' && c <= '9'; }); };
    ExactNumber n;
    bool fits = whole.size() <= 19;
    for (const char c : whole)
        fits = fits && c >= '0' && c <= '9' && !__builtin_mul_overflow(n.whole, 10, &n.whole) && !__builtin_add_overflow(n.whole, c - '0', &n.whole);
    if (!digits.empty() && fits && !(whole.empty() && fraction.empty()) && allDigits(fraction)) {
        if (!fraction.empty()) {
            const std::optional<double> f = base::parseDouble("0." + std::string(fraction));
            if (!f) return std::nullopt;
            n.fraction = *f;
        }
        if (negative) n.whole = -n.whole, n.fraction = -n.fraction;
        return n;
    }
    const std::optional<double> parsed = base::parseDouble(text);
    if (!parsed) return std::nullopt;
    const double v = *parsed;
    if (!(std::abs(v) < 9e18)) return ExactNumber{0, v};  // no whole part fits (or not finite): all in the fraction
    const double w = std::trunc(v);
    return ExactNumber{std::int64_t(w), v - w};  // v - trunc(v) is exact
}

namespace {
constexpr std::size_t kMaxErrors = 20;  // a broken file of a million rows says so twenty times, not a million

bool parseNumber(std::string_view text, double& value) {
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
    const std::optional<double> parsed = base::parseSignedDouble(text);
    if (parsed) value = *parsed;
    return parsed.has_value();
}

// Whether a header cell reads as a column's name: up to 64 bytes of letters,
// digits, spaces and the punctuation of units and indices ("q[0]", "yaw (deg)",
// "t_s"), no '=' or ':' (a setting, a secret, a URL).
bool looksLikeColumnName(std::string_view name) {
    if (name.empty() || name.size() > 64) return false;
    return std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               std::string_view(" _-.()[]/#%").find(c) != std::string_view::npos;
    });
}

// (a − b) in the numbers' own units: exact whole parts first, so two
// nanosecond epoch times 1 ns apart differ by exactly 1.
double difference(const ExactNumber& a, const ExactNumber& b) {
    std::int64_t whole;
    if (__builtin_sub_overflow(a.whole, b.whole, &whole)) return (double(a.whole) - double(b.whole)) + (a.fraction - b.fraction);
    return double(whole) + (a.fraction - b.fraction);
}

// One row's cells as numbers, in the order the parser asks for them.
struct Cell {
    std::string_view text;
    std::uint32_t column = 0;  // 1-based byte column, 0 when not found
};

class Parser {
public:
    Parser(const KeyFileSpec& spec, const KeyFileReport& report) : spec_(spec), report_(report) {
        if (!spec.timeColumn.empty()) names_.push_back(spec.timeColumn);
        names_.insert(names_.end(), spec.columns.begin(), spec.columns.end());
        names_.insert(names_.end(), spec.positionColumns.begin(), spec.positionColumns.end());
        const auto dotted = [](const std::string& n) { return n.find('.') != std::string::npos; };
        nestedNames_ = std::any_of(names_.begin(), names_.end(), dotted) ||
                       std::any_of(spec.where.begin(), spec.where.end(), [&](const RowFilter& f) { return dotted(f.column); });
        seen_.resize(spec.where.size());
        samples_.interp = spec.interp;
    }

    // False once parsing should stop (too many errors, or a fatal one).
    bool line(std::string_view text, std::uint32_t number) {
        if (number == 1 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a UTF-8 byte order mark
        if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
        if (const auto nul = text.find('\0'); nul != std::string_view::npos)
            return fatal(number, std::uint32_t(nul + 1), "a NUL byte: this is not a text file");
        const auto first = text.find_first_not_of(" \t");
        if (first == std::string_view::npos || text[first] == '#') return true;  // blank lines and comments
        if (spec_.format == KeyFileFormat::JsonLines) return jsonRow(text, number);
        if (!headerSeen_) return header(text, number);
        return delimitedRow(text, number);
    }

    void tooLong(std::uint32_t number) {
        fatal(number, 0, "the line is longer than " + std::to_string(kMaxDataLineBytes) + " bytes");
    }

    std::optional<SampledRotations> finish(std::uint32_t lines) {
        if (errors_ == 0 && !stopped_) {
            if (spec_.format != KeyFileFormat::JsonLines && !headerSeen_)
                error(lines, 0, "the file is empty; expected a header row naming the columns, then one row a sample");
            else if (samples_.times.empty() && !spec_.where.empty() && matchedRows_ == 0)
                error(lines, 0, noMatchMessage());
            else if (samples_.times.empty())
                error(lines, 0, spec_.range ? "no row lies in the range given" : "the file has no data rows");
        }
        if (ambiguousSteps_ > 1)
            report_.diagnostics.warning({report_.file, lines, 0}, report_.keyPath,
                                        std::to_string(ambiguousSteps_ - 1) + " more rows step 180° or from q to -q like the one warned of");
        if (errors_ > 0) return std::nullopt;
        // Only a reservation far off is worth a copy to give back.
        if (samples_.times.capacity() > samples_.times.size() + samples_.times.size() / 8) {
            samples_.times.shrink_to_fit();
            samples_.rotations.shrink_to_fit();
            samples_.positions.shrink_to_fit();
        }
        return std::move(samples_);
    }

    bool stopped() const { return stopped_; }

    // Reserves room for the samples a file of `bytes` will hold, judged
    // from the rows read so far, so the arrays are not regrown (and copied)
    // twenty times over a million rows.
    void expectBytes(std::uint64_t bytes, std::uint64_t readSoFar) {
        const std::size_t have = samples_.times.size();
        if (have == 0 || readSoFar == 0) return;
        const double estimate = double(bytes) / double(readSoFar) * double(have) * 1.02 + 16;
        const auto rows = std::size_t(std::min(estimate, double(maxSamples(spec_))));
        samples_.times.reserve(rows);
        samples_.rotations.reserve(rows);
        if (!spec_.positionColumns.empty()) samples_.positions.reserve(rows);
    }

private:
    bool header(std::string_view text, std::uint32_t number) {
        headerSeen_ = true;
        std::vector<std::string> found;
        bool names = true;  // whether the row reads as a header of column names, which messages may show
        forEachField(text, [&](std::string_view field, std::uint32_t) {
            std::string name;
            for (std::size_t i = 0; i < field.size(); ++i) {
                name += field[i];
                if (field[i] == '"' && i + 1 < field.size() && field[i + 1] == '"') ++i;  // "" is one quote
            }
            names = names && looksLikeColumnName(name);
            found.push_back(std::move(name));
            return true;
        });
        // ... and it is this log's header: it names one of the columns asked for.
        names = names && std::any_of(names_.begin(), names_.end(),
                                     [&](const std::string& n) { return std::find(found.begin(), found.end(), n) != found.end(); });
        indices_.clear();
        filterIndices_.clear();
        std::vector<std::string> wanted = names_;
        for (const RowFilter& filter : spec_.where) wanted.push_back(filter.column);
        for (const std::string& name : wanted) {
            const auto it = std::find(found.begin(), found.end(), name);
            if (it == found.end()) {
                // The row is shown only when it reads as column names: a
                // file that is no table (a .env of secrets) is never quoted.
                if (!names) {
                    error(number, 0, "no column is named \"" + base::printable(name, 40) + "\"; line " + std::to_string(number) +
                                         " is not a header row of column names (" + std::to_string(found.size()) +
                                         (found.size() == 1 ? " cell" : " cells") + "), so it is not shown");
                    continue;
                }
                std::string list;
                for (std::size_t i = 0; i < found.size() && i < 12; ++i) list += (i ? ", " : "") + base::printable(found[i], 40);
                if (found.size() > 12) list += ", ...";
                error(number, 0, "no column is named \"" + base::printable(name, 40) + "\"; the header names " + list);
                continue;
            }
            (indices_.size() < names_.size() ? indices_ : filterIndices_).push_back(std::size_t(it - found.begin()));
        }
        if (errors_ > 0) stopped_ = true;
        return !stopped_;
    }

    // Calls visit(field, column) for each field, unquoting "..." fields.
    template <class Visit>
    void forEachField(std::string_view text, Visit visit) const {
        const char delimiter = spec_.format == KeyFileFormat::Tsv ? '\t' : ',';
        std::size_t i = 0;
        while (true) {
            std::size_t start = i, end;
            while (start < text.size() && text[start] == ' ') ++start;
            std::string_view field;
            if (start < text.size() && text[start] == '"') {
                // RFC 4180: a quoted field runs to the quote not followed by
                // another; "" inside is one quote, and commas inside are text.
                end = start + 1;
                while ((end = text.find('"', end)) != std::string_view::npos && end + 1 < text.size() && text[end + 1] == '"') end += 2;
                if (end == std::string_view::npos) end = text.size();
                field = text.substr(start + 1, end - start - 1);
                end = text.find(delimiter, end);
                if (end == std::string_view::npos) end = text.size();
            } else {
                end = text.find(delimiter, i);
                if (end == std::string_view::npos) end = text.size();
                field = text.substr(start, end - start);
                while (!field.empty() && (field.back() == ' ' || field.back() == '\t')) field.remove_suffix(1);
            }
            if (!visit(field, std::uint32_t(start + 1))) return;
            if (end >= text.size()) return;
            i = end + 1;
        }
    }

    bool delimitedRow(std::string_view text, std::uint32_t number) {
        cells_.assign(names_.size() + filterIndices_.size(), Cell{});
        std::size_t needed = 0;
        for (const std::size_t i : indices_) needed = std::max(needed, i + 1);
        for (const std::size_t i : filterIndices_) needed = std::max(needed, i + 1);
        std::size_t index = 0;
        forEachField(text, [&](std::string_view field, std::uint32_t column) {
            for (std::size_t k = 0; k < indices_.size(); ++k)
                if (indices_[k] == index) cells_[k] = {field, column};
            for (std::size_t k = 0; k < filterIndices_.size(); ++k)
                if (filterIndices_[k] == index) cells_[names_.size() + k] = {field, column};
            return ++index < needed;
        });
        const auto missing = [&](const std::string& name) {
            error(number, std::uint32_t(text.size() + 1),
                  "the row has " + std::to_string(index) + " cells; column \"" + base::printable(name, 40) + "\" is missing");
            return errors_ < kMaxErrors;
        };
        // The log's first row with a time sets its time origin, whichever
        // vehicle it is of; a cell that is no number is left to the row's
        // own reading, when the filters keep it.
        if (!spec_.timeColumn.empty() && !originPlaced_ && !spec_.where.empty() && cells_[0].column != 0)
            if (const auto first = parseExactNumber(cells_[0].text); first && std::isfinite(first->fraction)) placeOrigin(*first);
        // The filters first: another vehicle's row is skipped whatever its other cells hold.
        bool keep = true;
        for (std::size_t k = 0; k < spec_.where.size(); ++k) {
            const Cell& cell = cells_[names_.size() + k];
            if (cell.column == 0) return missing(spec_.where[k].column);
            if (matchedRows_ == 0) seen_[k].add(cell.text);  // listed only when no row matches
            keep = keep && detail::cellMatches(spec_.where[k], cell.text);
        }
        if (!keep) return true;
        ++matchedRows_;
        values_.assign(names_.size(), 0.0);
        for (std::size_t k = 0; k < names_.size(); ++k) {
            if (cells_[k].column == 0) return missing(names_[k]);
            if (!parseNumber(cells_[k].text, values_[k])) {
                error(number, cells_[k].column, "column \"" + base::printable(names_[k], 40) + "\": expected a number");
                return errors_ < kMaxErrors;
            }
        }
        if (!spec_.timeColumn.empty()) time_ = parseExactNumber(cells_[0].text).value_or(ExactNumber{0, values_[0]});
        return sample(number, [&](std::size_t k) { return cells_[k].column; });
    }

    bool jsonRow(std::string_view text, std::uint32_t number) {
        // simdjson reads past the end of its input: give it a padded copy.
        padded_.assign(text.data(), text.size());
        padded_.resize(text.size() + simdjson::SIMDJSON_PADDING, '\0');
        values_.assign(names_.size(), 0.0);
        simdjson::ondemand::document document;
        if (json_.iterate(padded_.data(), text.size(), padded_.size()).get(document) != simdjson::SUCCESS) {
            error(number, 1, "expected a JSON object on each line");
            return errors_ < kMaxErrors;
        }
        simdjson::ondemand::object object;
        if (document.get_object().get(object) != simdjson::SUCCESS) {
            error(number, 1, "expected a JSON object on each line");
            return errors_ < kMaxErrors;
        }
        // simdjson's on-demand lookups assume that what they already passed
        // was well formed; going down into nested objects and back up to
        // look again is safe only on a line whose every bracket and comma
        // has been checked. So a line read by paths is walked whole first.
        // The first line with a numeric time sets the origin of a filtered
        // log (below): it is looked up there and then the line is read from
        // its start again, so that line is walked whole first too.
        const bool placesOrigin = !spec_.timeColumn.empty() && !originPlaced_ && !spec_.where.empty();
        if (nestedNames_ || placesOrigin) {
            if (!wellFormed(object, 1)) {
                error(number, 1, "expected a JSON object on each line (this one is not well formed, or nested over " +
                                     std::to_string(kMaxJsonDepth) + " deep)");
                return errors_ < kMaxErrors;
            }
            document.rewind();
            if (document.get_object().get(object) != simdjson::SUCCESS) {
                error(number, 1, "expected a JSON object on each line");
                return errors_ < kMaxErrors;
            }
        }
        // The log's first line with a numeric time sets its time origin,
        // whichever vehicle or kind of message it is of.
        if (placesOrigin) {
            simdjson::ondemand::value value;
            simdjson::ondemand::json_type type;
            if (findField(object, names_[0], value) == simdjson::SUCCESS && value.type().get(type) == simdjson::SUCCESS &&
                type == simdjson::ondemand::json_type::number) {
                std::string_view token = value.raw_json_token();
                while (!token.empty() && (token.back() == ' ' || token.back() == '\t')) token.remove_suffix(1);
                if (const auto first = parseExactNumber(token)) placeOrigin(*first);
            }
            // The filters look from the line's start again.
            document.rewind();
            if (document.get_object().get(object) != simdjson::SUCCESS) {
                error(number, 1, "expected a JSON object on each line");
                return errors_ < kMaxErrors;
            }
        }
        // The filters first: a row of another vehicle, or another kind of
        // message without the rotation's fields, is skipped.
        bool keep = true;
        for (std::size_t k = 0; k < spec_.where.size(); ++k) {
            simdjson::ondemand::value value;
            const auto found = findField(object, spec_.where[k].column, value);
            std::string shown = "(no field)";
            const bool matches = found == simdjson::SUCCESS && detail::jsonMatches(spec_.where[k], value, shown);
            if (found != simdjson::SUCCESS && found != simdjson::NO_SUCH_FIELD) {
                error(number, 1, "expected a JSON object on each line");
                return errors_ < kMaxErrors;
            }
            if (matchedRows_ == 0) seen_[k].add(shown);  // listed only when no row matches
            keep = keep && matches;
        }
        if (!keep) return true;
        ++matchedRows_;
        for (std::size_t k = 0; k < names_.size(); ++k) {
            simdjson::ondemand::value value;
            const auto found = findField(object, names_[k], value);
            if (found == simdjson::NO_SUCH_FIELD) {
                error(number, 1, "the object has no field \"" + base::printable(names_[k], 40) + "\"" +
                                     (names_[k].find('.') != std::string::npos ? ", at its top or nested by its dots" : ""));
                return errors_ < kMaxErrors;
            }
            bool read = found == simdjson::SUCCESS;
            if (read && k == 0 && !spec_.timeColumn.empty()) {
                // The time as written, for nanosecond epoch times beyond a double's 16 digits.
                simdjson::ondemand::json_type type;
                read = value.type().get(type) == simdjson::SUCCESS && type == simdjson::ondemand::json_type::number;
                std::string_view token = read ? value.raw_json_token() : std::string_view();
                while (!token.empty() && (token.back() == ' ' || token.back() == '\t')) token.remove_suffix(1);
                const auto exact = parseExactNumber(token);
                read = read && exact && parseNumber(token, values_[k]);
                if (exact) time_ = *exact;
            } else if (read) {
                read = value.get_double().get(values_[k]) == simdjson::SUCCESS;
            }
            if (!read) {
                error(number, 1, "field \"" + base::printable(names_[k], 40) + "\": expected a number");
                return errors_ < kMaxErrors;
            }
        }
        return sample(number, [](std::size_t) { return std::uint32_t(1); });
    }

    static constexpr int kMaxJsonDepth = 64;

    // Whether an object's fields, and everything in them down to
    // kMaxJsonDepth levels, are well-formed JSON.
    static bool wellFormed(simdjson::ondemand::object& object, int depth) {
        for (auto field : object) {
            simdjson::ondemand::value value;
            if (field.error() != simdjson::SUCCESS || field.value().get(value) != simdjson::SUCCESS) return false;
            if (!wellFormed(value, depth)) return false;
        }
        return true;
    }
    static bool wellFormed(simdjson::ondemand::value& value, int depth) {
        simdjson::ondemand::json_type type;
        if (value.type().get(type) != simdjson::SUCCESS) return false;
        if (type == simdjson::ondemand::json_type::object) {
            simdjson::ondemand::object inner;
            return depth < kMaxJsonDepth && value.get_object().get(inner) == simdjson::SUCCESS && wellFormed(inner, depth + 1);
        }
        if (type == simdjson::ondemand::json_type::array) {
            simdjson::ondemand::array array;
            if (depth >= kMaxJsonDepth || value.get_array().get(array) != simdjson::SUCCESS) return false;
            for (auto element : array) {
                simdjson::ondemand::value item;
                if (element.get(item) != simdjson::SUCCESS || !wellFormed(item, depth + 1)) return false;
            }
            return true;
        }
        if (type == simdjson::ondemand::json_type::string) {
            std::string_view text;
            return value.get_string().get(text) == simdjson::SUCCESS;
        }
        return true;  // numbers, true, false, null: read (and checked) only when asked for
    }

    // A field by name, or, when no field has that name and it has dots, by
    // the path they spell through nested objects ("pose.position.x" is
    // {"pose": {"position": {"x": ...}}}), as ROS and many loggers write.
    // A field whose name holds the dots itself wins: it is what was written.
    static simdjson::error_code findField(simdjson::ondemand::object& object, std::string_view name, simdjson::ondemand::value& value) {
        // A loop, not recursion: a name may hold any number of dots, and the
        // line's objects nest at most kMaxJsonDepth deep (checked first), so
        // the descent ends there whatever the name.
        simdjson::ondemand::object current = object;
        while (true) {
            const auto found = current.find_field_unordered(name).get(value);
            const std::size_t dot = name.find('.');
            if (found != simdjson::NO_SUCH_FIELD || dot == std::string_view::npos) return found;
            simdjson::ondemand::value outer;
            if (const auto head = current.find_field_unordered(name.substr(0, dot)).get(outer); head != simdjson::SUCCESS) return head;
            if (outer.get_object().get(current) != simdjson::SUCCESS) return simdjson::NO_SUCH_FIELD;
            name.remove_prefix(dot + 1);
        }
    }

    // values_ hold this row's numbers (time first when there is a time column).
    template <class ColumnOf>
    bool sample(std::uint32_t number, ColumnOf columnOf) {
        for (std::size_t k = 0; k < names_.size(); ++k)
            if (!std::isfinite(values_[k])) {
                error(number, columnOf(k), "column \"" + base::printable(names_[k], 40) + "\": expected a finite number");
                return errors_ < kMaxErrors;
            }
        const std::size_t first = spec_.timeColumn.empty() ? 0 : 1;
        // A time column's times are taken relative to its first row before
        // they become seconds, so epoch times keep their nanoseconds (a double
        // holds 1.7e9 s only to 2.4e-7 s); the constant that places them is
        // computed once, as exactly as the offset was written.
        double relative, logTime;  // relative: seconds after the first row; logTime: the log's seconds
        if (first) {
            if (!originPlaced_) placeOrigin(time_);
            relative = difference(time_, origin_) / spec_.unitsPerSecond;
            logTime = spec_.origin == TimeOrigin::First ? relative : originSeconds_ + relative;
        } else {
            relative = logTime = double(rows_) / spec_.rate;
        }
        ++rows_;
        if (spec_.range && (logTime < (*spec_.range)[0] || logTime > (*spec_.range)[1])) return true;
        if (hasPrevious_ && !(relative > previousRelative_)) {
            error(number, columnOf(0),
                  "time " + base::roundTripText(logTime) + " s is not after the previous row's " + base::roundTripText(previousTime_) +
                      " s (line " + std::to_string(previousLine_) + "); times must strictly increase");
            return errors_ < kMaxErrors;
        }
        // The scene's time of the sample: finite and within the bound every
        // other time of a scene keeps, so no duration, loop or frame time
        // derived from it can overflow; and still after the previous one,
        // which a tiny time_scale could otherwise round away.
        const double sceneTime = first ? relative * spec_.timeScale + place_ : logTime * spec_.timeScale + spec_.timeOffset;
        if (!(std::abs(sceneTime) <= kMaxKeyFileSeconds)) {
            error(number, columnOf(0),
                  "time " + base::roundTripText(logTime) + " s becomes " + base::roundTripText(sceneTime) + " s with time_scale and time_offset; "
                  "a sample's time must lie within " + base::roundTripText(-kMaxKeyFileSeconds) + " to " + base::roundTripText(kMaxKeyFileSeconds) + " s");
            return errors_ < kMaxErrors;
        }
        if (!samples_.times.empty() && !(sceneTime > samples_.times.back())) {
            error(number, columnOf(0),
                  "time " + base::roundTripText(logTime) + " s becomes " + base::roundTripText(sceneTime) + " s with time_scale and time_offset, "
                  "not after the previous row's " + base::roundTripText(samples_.times.back()) + " s (line " + std::to_string(previousLine_) +
                  "); scaled times must strictly increase");
            return errors_ < kMaxErrors;
        }
        const double* v = values_.data() + first;
        std::optional<Quatd> q;
        switch (spec_.form) {
            case KeyColumns::Wxyz: q = unit(Quatd::fromWxyz(v[0], v[1], v[2], v[3])); break;
            case KeyColumns::Xyzw: q = unit(Quatd::fromXyzw(v[0], v[1], v[2], v[3])); break;
            case KeyColumns::Euler:
                q = fromEuler<double>({Radians<double>(v[0] * spec_.radiansPerUnit), Radians<double>(v[1] * spec_.radiansPerUnit),
                                       Radians<double>(v[2] * spec_.radiansPerUnit)},
                                      spec_.order, spec_.convention);
                break;
            case KeyColumns::AxisAngle: {
                const double largest = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
                if (largest > 0) {
                    Vec3 axis(v[0] / largest, v[1] / largest, v[2] / largest);
                    axis /= glm::length(axis);
                    q = fromAxisAngle(axis, Radians<double>(v[3] * spec_.radiansPerUnit));
                }
                break;
            }
        }
        if (!q) {
            error(number, columnOf(first),
                  spec_.form == KeyColumns::AxisAngle ? "the rotation axis is zero" : "the quaternion is zero");
            return errors_ < kMaxErrors;
        }
        if (!spec_.keepSigns && !samples_.rotations.empty() && dot(samples_.rotations.back(), *q) < 0) {
            *q = -*q;
            ++samples_.signFlips;
        }
        if (!samples_.rotations.empty()) warnOfAmbiguousStep(samples_.rotations.back(), *q, number, columnOf(first));
        if (samples_.times.size() >= maxSamples(spec_))
            return fatal(number, 0, "more than " + std::to_string(maxSamples(spec_)) + " samples in one file" +
                                        (spec_.positionColumns.empty() ? "" : " with positions"));
        samples_.times.push_back(sceneTime);
        samples_.rotations.push_back(*q);
        if (!spec_.positionColumns.empty()) {
            const double* p = v + spec_.columns.size();
            samples_.positions.push_back(Vec3(p[0], p[1], p[2]) * spec_.positionScale);
        }
        hasPrevious_ = true;
        previousTime_ = logTime;
        previousRelative_ = relative;
        previousLine_ = number;
        return true;
    }

    // The log's first row's time is the origin (with a row filter, the first
    // row of any vehicle, so vehicles of one log keep one clock); place_ is
    // the scene time of that row: offset (time_origin = "first"), else its
    // log time · scale + offset, whose whole seconds cancel exactly when
    // scale is 1.
    void placeOrigin(const ExactNumber& time) {
        originPlaced_ = true;
        origin_ = time;
        const ExactNumber& offset = spec_.exactOffset;
        const auto units = std::int64_t(spec_.unitsPerSecond);  // 1, 1e3, 1e6 or 1e9
        const std::int64_t q = origin_.whole / units, r = origin_.whole % units;
        const double part = (double(r) + origin_.fraction) / spec_.unitsPerSecond;  // origin = q + part seconds
        originSeconds_ = double(q) + part;
        std::int64_t whole;
        if (spec_.origin == TimeOrigin::First) place_ = double(offset.whole) + offset.fraction;
        else if (spec_.timeScale == 1 && !__builtin_add_overflow(q, offset.whole, &whole)) place_ = double(whole) + (part + offset.fraction);
        else place_ = originSeconds_ * spec_.timeScale + (double(offset.whole) + offset.fraction);
    }

    // A unit quaternion from any non-zero finite one. Scaled first so huge
    // components cannot overflow, which also lets a plain square root do
    // (norm()'s hypot cost a tenth of the load time).
    static std::optional<Quatd> unit(const Quatd& q) {
        const double largest = std::max({std::abs(q.w()), std::abs(q.x()), std::abs(q.y()), std::abs(q.z())});
        if (!(largest > 0)) return std::nullopt;
        const Quatd scaled = Quatd::fromWxyz(q.w() / largest, q.x() / largest, q.y() / largest, q.z() / largest);
        const double inverse = 1 / std::sqrt(dot(scaled, scaled));
        return Quatd::fromWxyz(scaled.w() * inverse, scaled.x() * inverse, scaled.y() * inverse, scaled.z() * inverse);
    }

    // The same warnings TOML keys get (prepareTrack): a step of exactly 180°
    // turns one way or the other as rounding falls; with signs = "as-given",
    // q then -q is a whole turn about no axis, so the pose holds (every
    // interpolation: evaluateSample). Warned once a file, the rest counted.
    void warnOfAmbiguousStep(const Quatd& a, const Quatd& b, std::uint32_t line, std::uint32_t column) {
        const double d = dot(a, b);
        const char* what = nullptr;
        if (std::abs(d) < 5e-10)  // cos(angle / 2) within 5e-10 of 0: within 1e-9 rad of 180°, as for TOML keys
            what = "is exactly 180° from the previous row's, so the direction of the turn is ambiguous; versor turns about "
                   "the axis it computes, which float rounding can flip. Sample more finely";
        else if (spec_.keepSigns && d < -1 + 1e-12)
            what = "is the previous row's quaternion negated: with signs = \"as-given\" that is a whole turn about no "
                   "defined axis, so versor holds the pose through the step. Use signs = \"shortest\", or sample more finely";
        if (!what) return;
        if (ambiguousSteps_++ == 0)
            report_.diagnostics.warning({report_.file, line, column}, report_.keyPath, std::string("the rotation ") + what);
    }

    // "no row has vehicle = 7; column "vehicle" holds 1, 2, 3".
    std::string noMatchMessage() const {
        std::string message = "no row has ";
        for (std::size_t k = 0; k < spec_.where.size(); ++k) message += (k ? " and " : "") + detail::filterText(spec_.where[k]);
        for (std::size_t k = 0; k < spec_.where.size(); ++k)
            message += "; column \"" + base::printable(spec_.where[k].column, 40) + "\" holds " + seen_[k].list();
        return message;
    }

    void error(std::uint32_t line, std::uint32_t column, std::string message) {
        ++errors_;
        if (errors_ == kMaxErrors) message += "; stopped reading after " + std::to_string(kMaxErrors) + " errors";
        report_.diagnostics.error({report_.file, line, column}, report_.keyPath, std::move(message));
    }

    bool fatal(std::uint32_t line, std::uint32_t column, std::string message) {
        error(line, column, std::move(message));
        stopped_ = true;
        return false;
    }

    const KeyFileSpec& spec_;
    const KeyFileReport& report_;
    std::vector<std::string> names_;   // the time column (if any), then the rotation's
    bool nestedNames_ = false;         // some name has a dot: JSON lines are walked whole before lookups
    std::vector<std::size_t> indices_; // where each of names_ is in a delimited row
    std::vector<std::size_t> filterIndices_;  // where each filter's column is
    std::vector<detail::SeenValues> seen_;    // each filter column's distinct cells, for a filter no row matches
    std::size_t matchedRows_ = 0;
    std::vector<Cell> cells_;
    std::vector<double> values_;
    std::string padded_;
    simdjson::ondemand::parser json_;
    SampledRotations samples_;
    bool headerSeen_ = false, stopped_ = false, hasPrevious_ = false;
    std::size_t errors_ = 0, rows_ = 0, ambiguousSteps_ = 0;
    double previousTime_ = 0, previousRelative_ = 0;
    std::uint32_t previousLine_ = 0;
    ExactNumber time_, origin_;  // this row's time as written, and the first row's
    double originSeconds_ = 0, place_ = 0;
    bool originPlaced_ = false;
};

// Splits a stream of bytes into lines for the parser, holding at most one
// partial line between pieces.
class LineSplitter {
public:
    explicit LineSplitter(Parser& parser) : parser_(parser) {}

    // False once the parser has stopped.
    bool feed(std::string_view piece) {
        while (!piece.empty()) {
            const auto newline = piece.find('\n');
            const std::string_view part = piece.substr(0, newline);
            if (partial_.size() + part.size() > kMaxDataLineBytes) {
                parser_.tooLong(number_ + 1);
                return false;
            }
            if (newline == std::string_view::npos) {
                partial_.append(part);
                return true;
            }
            ++number_;
            bool go;
            if (partial_.empty()) {
                go = parser_.line(part, number_);
            } else {
                partial_.append(part);
                go = parser_.line(partial_, number_);
                partial_.clear();
            }
            if (!go) return false;
            piece.remove_prefix(newline + 1);
        }
        return true;
    }

    // The last line, when the file does not end with a newline; the count of lines.
    std::uint32_t end() {
        if (!partial_.empty() && !parser_.stopped()) parser_.line(partial_, ++number_);
        return number_;
    }

private:
    Parser& parser_;
    std::string partial_;
    std::uint32_t number_ = 0;
};
}  // namespace

std::optional<SampledRotations> readKeyFile(const std::filesystem::path& path, const KeyFileSpec& spec,
                                            const KeyFileReport& report) {
    auto file = base::InputFile::open(path);
    if (!file) {
        report.diagnostics.error({report.file, 0, 0}, report.keyPath, file.error().message);
        return std::nullopt;
    }
    Parser parser(spec, report);
    LineSplitter lines(parser);
    std::vector<char> buffer(1 << 20);
    std::uint64_t read = 0;
    for (bool first = true;; first = false) {
        const base::Result<std::size_t> n = file->read(buffer.data(), buffer.size());
        if (!n) {
            report.diagnostics.error({report.file, 0, 0}, report.keyPath, n.error().message);
            return std::nullopt;
        }
        read += std::uint64_t(*n);
        if (*n == 0 || !lines.feed({buffer.data(), *n})) break;
        if (first) parser.expectBytes(file->size(), read);
    }
    return parser.finish(lines.end());
}

std::optional<SampledRotations> parseKeyText(std::string_view bytes, const KeyFileSpec& spec, const KeyFileReport& report) {
    Parser parser(spec, report);
    LineSplitter lines(parser);
    lines.feed(bytes);
    return parser.finish(lines.end());
}

}  // namespace versor::io
