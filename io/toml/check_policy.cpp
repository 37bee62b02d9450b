#include "versor/io/check_policy.hpp"

#include <toml++/toml.h>

#include <sstream>

#include "toml/toml_reader.hpp"
#include "versor/base/file_access.hpp"
#include "versor/io/scene_loader.hpp"

namespace versor::io {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

namespace {
constexpr const char* kKeys[] = {"fail", "fail_percent", "hard_fail", "mean_fail"};
constexpr double kHigh[] = {1, 100, 1, 1};
constexpr std::size_t kMaxPolicyBytes = 64 << 10;

std::string number(double v) {
    std::ostringstream out;
    out.precision(6);
    out << v;
    return out.str();
}

// One table's four tolerances against the policy's.
void judge(const CheckPolicy& policy, const std::array<std::optional<double>, 4>& values, const ToleranceSources& where,
           const std::string& table, std::vector<base::Diagnostic>& out) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (!values[i] || !policy.loosest[i] || *values[i] <= *policy.loosest[i]) continue;
        out.push_back({base::Severity::Error, where[i], table + "." + kKeys[i],
                       "asks for " + std::string(kKeys[i]) + " = " + number(*values[i]) + ", looser than the CI policy " +
                           base::printable(policy.file, 4096) + " allows (at most " + number(*policy.loosest[i]) + ")"});
    }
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
    const detail::TableReader t(context, root, "", {"fail", "fail_percent", "hard_fail", "mean_fail", "max_ignored"});
    CheckPolicy policy;
    policy.file = path;
    for (std::size_t i = 0; i < policy.loosest.size(); ++i) policy.loosest[i] = t.number(kKeys[i], 0, kHigh[i]);
    policy.maxIgnored = t.number("max_ignored", 0, 1);
    if (diagnostics.hasErrors()) return std::nullopt;
    return policy;
}

std::vector<base::Diagnostic> policyViolations(const CheckPolicy& policy, const CheckSettings& check) {
    std::vector<base::Diagnostic> out;
    judge(policy, {check.fail, check.failPercent, check.hardFail, check.meanFail}, check.toleranceSources, "check", out);
    for (const CheckRegion& r : check.regions)
        judge(policy, {r.fail, r.failPercent, r.hardFail, r.meanFail}, r.toleranceSources, r.source.path, out);
    return out;
}

}  // namespace versor::io
