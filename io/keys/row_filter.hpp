#pragma once
// `where = { column = value }` of a data file: whether a row's cell matches,
// and the words messages use for a filter and for the cells seen.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <simdjson.h>

#include "versor/io/key_file.hpp"

namespace versor::io::detail {

/// A CSV or TSV cell (unquoted) against the filter: an integer matches a
/// cell whose number is that integer exactly ("2", "2.0", "+2"), a number a
/// cell of the same double, text the same text, a boolean "true" or "false".
bool cellMatches(const RowFilter& filter, std::string_view cell);

/// A JSON value against the filter: numbers match numbers as above, text a
/// string, a boolean true or false; a value of another type never matches.
/// `shown` gets the value as messages list it.
bool jsonMatches(const RowFilter& filter, simdjson::ondemand::value& value, std::string& shown);

/// "vehicle = 2", "mode = \"auto\"": the filter as the scene wrote it.
std::string filterText(const RowFilter& filter);

/// The distinct cells of one filter's column, as a message lists them: at
/// most kShownValues of them, each at most 40 characters.
class SeenValues {
public:
    static constexpr std::size_t kShownValues = 12;
    void add(std::string_view value);
    /// "1, 3, 4" or "1, 3, 4, ... (more than 12 values)"; "no value" when empty.
    std::string list() const;

private:
    std::vector<std::string> values_;
    bool more_ = false;
};

}  // namespace versor::io::detail
