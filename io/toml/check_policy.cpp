#include "versor/io/check_policy.hpp"

#include <toml++/toml.h>

#include "toml/toml_reader.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/number_text.hpp"
#include "versor/io/scene_loader.hpp"

namespace versor::io {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

namespace {
constexpr std::size_t kMaxPolicyBytes = 64 << 10;

// One table's tolerances against the policy's.
template <class Settings>
void judge(const CheckPolicy& policy, const Settings& settings, const ToleranceSources& where, const std::string& table,
           std::vector<base::Diagnostic>& out) {
    for (const CheckMetric m : kAllCheckMetrics) {
        const std::size_t i = std::size_t(m);
        const std::optional<double>& value = fieldOf(settings, m);
        if (!value || !policy.loosest[i]) continue;
        const bool atLeast = infoOf(m).atLeast;  // a similarity: the smaller is the looser
        if (atLeast ? *value >= *policy.loosest[i] : *value <= *policy.loosest[i]) continue;
        const std::string key(infoOf(m).key);
        // Both as written (they read back as themselves): a value a hair looser than the policy never reads as equal to it.
        out.push_back({base::Severity::Error, where[i], table + "." + key,
                       "asks for " + key + " = " + base::roundTripText(*value) + ", looser than the CI policy " +
                           base::printable(policy.file, 4096) + " allows (" + (atLeast ? "at least " : "at most ") +
                           base::roundTripText(*policy.loosest[i]) + ")"});
    }
    const auto refuse = [&](const base::SourceLocation& at, const std::string& key, std::string_view asked, std::string_view allowed) {
        out.push_back({base::Severity::Error, at, table + "." + key,
                       "asks for " + key + " = \"" + std::string(asked) + "\", which the CI policy " + base::printable(policy.file, 4096) +
                           " does not allow (only \"" + std::string(allowed) + "\")"});
    };
    if (policy.antialiasing == AntialiasingMode::Strict && settings.antialiasing == AntialiasingMode::Tolerate)
        refuse(settings.antialiasingWhere, "antialiasing", "tolerate", "strict");
    if (policy.metric == CompareMetric::Pixels && settings.metric == CompareMetric::Ssim)
        refuse(settings.metricWhere, "metric", "ssim", "pixels");
}
}  // namespace

std::optional<CheckPolicy> loadCheckPolicy(const std::string& path, base::Diagnostics& diagnostics) {
    const auto text = base::readWholeFile(path, kMaxPolicyBytes);
    if (!text) {
        diagnostics.error({path, 0, 0}, "", "cannot read the policy file: " + text.error().message);
        return std::nullopt;
    }
    detail::LoadContext context{path, diagnostics};
    toml::table root;
    try {
        root = toml::parse(*text, path);
    } catch (const toml::parse_error& e) {
        diagnostics.error(detail::locate(context, e.source()), "", "not valid TOML: " + base::printable(e.description(), 300));
        return std::nullopt;
    }
    std::vector<std::string_view> keys;
    for (const CheckMetricInfo& info : kCheckMetrics) keys.push_back(info.key);
    keys.push_back(kMaxIgnored.key);
    keys.push_back("antialiasing");
    keys.push_back("metric");
    const detail::TableReader t(context, root, "", keys);
    CheckPolicy policy;
    policy.file = path;
    for (const CheckMetric m : kAllCheckMetrics) {
        const CheckMetricInfo& info = infoOf(m);
        policy.loosest[std::size_t(m)] = t.number(info.key, info.low, info.high);
    }
    policy.maxIgnored = t.number(kMaxIgnored.key, kMaxIgnored.low, kMaxIgnored.high);
    policy.antialiasing = t.choice("antialiasing", kAntialiasingModes);
    policy.metric = t.choice("metric", kCompareMetrics);
    if (diagnostics.hasErrors()) return std::nullopt;
    return policy;
}

std::vector<base::Diagnostic> policyViolations(const CheckPolicy& policy, const CheckSettings& check) {
    std::vector<base::Diagnostic> out;
    judge(policy, check, check.toleranceSources, "check", out);
    for (const CheckRegion& r : check.regions) judge(policy, r, r.toleranceSources, r.source.path, out);
    return out;
}

}  // namespace versor::io
