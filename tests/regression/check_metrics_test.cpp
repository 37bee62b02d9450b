// The one table of check metrics (scene/check_metrics.hpp) against what reads
// it and what documents it: docs/regression-testing.md's table of tolerances
// lists exactly its keys, flags, ranges and defaults, and regression's
// Tolerances start from its defaults and refuse what lies outside its ranges.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "versor/regression/golden_check.hpp"
#include "versor/regression/tolerances.hpp"
#include "versor/scene/check_metrics.hpp"

using namespace versor;

namespace {
// The rows of the first Markdown table after `heading`, cells trimmed, header
// and rule left out.
std::vector<std::vector<std::string>> tableAfter(const std::string& text, const std::string& heading) {
    std::istringstream in(text.substr(text.find(heading)));
    std::vector<std::vector<std::string>> rows;
    std::string line;
    bool inTable = false;
    while (std::getline(in, line)) {
        if (line.rfind("|", 0) != 0) {
            if (inTable) break;
            continue;
        }
        inTable = true;
        std::vector<std::string> cells;
        std::size_t start = 1;
        for (std::size_t bar; (bar = line.find('|', start)) != std::string::npos; start = bar + 1) {
            std::string cell = line.substr(start, bar - start);
            cell.erase(0, cell.find_first_not_of(' '));
            cell.erase(cell.find_last_not_of(' ') + 1);
            cells.push_back(cell);
        }
        rows.push_back(cells);
    }
    REQUIRE(rows.size() >= 2);
    rows.erase(rows.begin(), rows.begin() + 2);
    return rows;
}

std::string unquoted(std::string cell) {
    if (cell.size() >= 2 && cell.front() == '`' && cell.back() == '`') cell = cell.substr(1, cell.size() - 2);
    return cell;
}

// "4/255 ≈ 0.0157" is 4/255; "0.05" is 0.05.
double defaultOf(const std::string& cell) {
    const std::string exact = cell.substr(0, cell.find(' '));
    if (const auto slash = exact.find('/'); slash != std::string::npos)
        return std::stod(exact.substr(0, slash)) / std::stod(exact.substr(slash + 1));
    return std::stod(exact);
}

// "0 to 100" as its two ends.
std::pair<double, double> rangeOf(const std::string& cell) {
    const auto to = cell.find(" to ");
    REQUIRE(to != std::string::npos);
    return {std::stod(cell.substr(0, to)), std::stod(cell.substr(to + 4))};
}
}  // namespace

TEST_CASE("docs/regression-testing.md lists exactly the check metrics, with their flags, ranges and defaults") {
    std::ifstream file(std::string(VERSOR_DOCS_DIR) + "/regression-testing.md");
    REQUIRE(file);
    std::ostringstream text;
    text << file.rdbuf();
    const auto rows = tableAfter(text.str(), "## What the tolerances mean");

    std::vector<scene::CheckMetricInfo> metrics(scene::kCheckMetrics.begin(), scene::kCheckMetrics.end());
    metrics.push_back(scene::kMaxIgnored);
    REQUIRE(rows.size() == metrics.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const auto& row = rows[i];
        const auto& m = metrics[i];
        CAPTURE(m.key);
        REQUIRE(row.size() == 5);  // option | key | range | default | meaning
        CHECK(unquoted(row[0]) == m.flag);
        CHECK(unquoted(row[1]) == m.key);
        const auto [low, high] = rangeOf(row[2]);
        CHECK(low == m.low);
        CHECK(high == m.high);
        CHECK(defaultOf(row[3]) == m.defaultValue);
        CHECK(row[4] == m.description);
    }
}

TEST_CASE("the check metrics' keys and flags are one spelling: the key with - for _") {
    std::vector<scene::CheckMetricInfo> metrics(scene::kCheckMetrics.begin(), scene::kCheckMetrics.end());
    metrics.push_back(scene::kMaxIgnored);
    for (const auto& m : metrics) {
        std::string flag = "--" + std::string(m.key);
        for (char& c : flag)
            if (c == '_') c = '-';
        CHECK(m.flag == flag);
        CHECK(m.low <= m.defaultValue);
        CHECK(m.defaultValue <= m.high);
    }
    // The order ToleranceSources and a policy's `loosest` rely on.
    CHECK(scene::infoOf(scene::CheckMetric::Fail).key == "fail");
    CHECK(scene::infoOf(scene::CheckMetric::FailPercent).key == "fail_percent");
    CHECK(scene::infoOf(scene::CheckMetric::HardFail).key == "hard_fail");
    CHECK(scene::infoOf(scene::CheckMetric::MeanFail).key == "mean_fail");
}

TEST_CASE("Tolerances start from the table's defaults and refuse a value just past either end of its range") {
    const regression::Tolerances d;
    CHECK(d.fail == 4.0 / 255);  // four 8-bit levels
    CHECK(d.failPercent == 0.05);
    CHECK(d.hardFail == 0.25);
    CHECK(d.meanFail == 0.001);
    CHECK(regression::kDefaultMaxIgnored == 0.5);
    CHECK_FALSE(d.problem());
    for (const scene::CheckMetric m : scene::kAllCheckMetrics) {
        const auto& info = scene::infoOf(m);
        CAPTURE(info.key);
        for (const double inside : {info.low, info.high}) {
            regression::Tolerances t;
            scene::fieldOf(t, m) = inside;
            CHECK_FALSE(t.problem());
        }
        for (const double outside : {std::nextafter(info.low, -1e9), std::nextafter(info.high, 1e9), std::nan("")}) {
            regression::Tolerances t;
            scene::fieldOf(t, m) = outside;
            const auto problem = t.problem();
            REQUIRE(problem);
            CHECK(problem->find("the tolerance " + std::string(info.key) + " is ") == 0);
        }
    }
}

TEST_CASE("ToleranceOverrides set exactly the metrics given, over any base") {
    for (const scene::CheckMetric m : scene::kAllCheckMetrics) {
        regression::ToleranceOverrides o;
        scene::fieldOf(o, m) = 0.125;
        const regression::Tolerances t = o.over({});
        for (const scene::CheckMetric other : scene::kAllCheckMetrics)
            CHECK(scene::fieldOf(t, other) == (other == m ? 0.125 : scene::infoOf(other).defaultValue));
    }
}
