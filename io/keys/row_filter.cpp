#include "row_filter.hpp"

#include <algorithm>

#include "versor/base/file_access.hpp"
#include "versor/base/number_parsing.hpp"
#include "versor/base/number_text.hpp"

namespace versor::io::detail {
namespace {
std::string_view trimmed(std::string_view text) {
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
    return text;
}

// A number written in `text` against an Integer or Number filter.
bool numberMatches(const RowFilter& filter, std::string_view text) {
    if (filter.kind == RowFilter::Kind::Integer) {
        // Whole and fraction apart, so 9007199254740993 is not 9007199254740992.
        const auto exact = parseExactNumber(text);
        return exact && exact->fraction == 0 && exact->whole == filter.integer;
    }
    const auto value = base::parseDouble(base::withoutLeadingPlus(trimmed(text)));
    return value && *value == filter.number;
}
}  // namespace

bool cellMatches(const RowFilter& filter, std::string_view cell) {
    switch (filter.kind) {
        case RowFilter::Kind::Integer:
        case RowFilter::Kind::Number: return numberMatches(filter, cell);
        case RowFilter::Kind::Text:
        case RowFilter::Kind::Boolean: return cell == filter.text;
    }
    return false;
}

bool jsonMatches(const RowFilter& filter, simdjson::ondemand::value& value, std::string& shown) {
    simdjson::ondemand::json_type type;
    if (value.type().get(type) != simdjson::SUCCESS) {
        shown = "(not JSON)";
        return false;
    }
    switch (type) {
        case simdjson::ondemand::json_type::number: {
            const std::string_view token = trimmed(value.raw_json_token());
            shown = token;
            return (filter.kind == RowFilter::Kind::Integer || filter.kind == RowFilter::Kind::Number) && numberMatches(filter, token);
        }
        case simdjson::ondemand::json_type::string: {
            std::string_view text;
            if (value.get_string().get(text) != simdjson::SUCCESS) {
                shown = "(not JSON)";
                return false;
            }
            shown = "\"" + std::string(text) + "\"";
            return filter.kind == RowFilter::Kind::Text && text == filter.text;
        }
        case simdjson::ondemand::json_type::boolean: {
            bool flag = false;
            if (value.get_bool().get(flag) != simdjson::SUCCESS) {
                shown = "(not JSON)";
                return false;
            }
            shown = flag ? "true" : "false";
            return filter.kind == RowFilter::Kind::Boolean && shown == filter.text;
        }
        case simdjson::ondemand::json_type::null: shown = "null"; return false;
        case simdjson::ondemand::json_type::object: shown = "an object"; return false;
        case simdjson::ondemand::json_type::array: shown = "an array"; return false;
    }
    return false;
}

std::string filterText(const RowFilter& filter) {
    const std::string column = base::printable(filter.column, 40);
    switch (filter.kind) {
        case RowFilter::Kind::Integer: return column + " = " + std::to_string(filter.integer);
        case RowFilter::Kind::Number: return column + " = " + base::roundTripText(filter.number);
        case RowFilter::Kind::Text: return column + " = \"" + base::printable(filter.text, 40) + "\"";
        case RowFilter::Kind::Boolean: return column + " = " + filter.text;
    }
    return column;
}

void SeenValues::add(std::string_view value) {
    value = value.substr(0, 1024);
    if (std::find(values_.begin(), values_.end(), value) != values_.end()) return;
    if (values_.size() == kShownValues) {
        more_ = true;
        return;
    }
    values_.emplace_back(value);
}

std::string SeenValues::list() const {
    if (values_.empty()) return "no value";
    std::string text;
    for (std::size_t i = 0; i < values_.size(); ++i) text += (i ? ", " : "") + base::printable(values_[i], 40);
    if (more_) text += ", ... (more than " + std::to_string(kShownValues) + " values)";
    return text;
}

}  // namespace versor::io::detail
