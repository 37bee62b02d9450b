#pragma once
// A CI repository's policy for `versor check` (`--policy FILE`): the loosest
// tolerances and the largest ignored share any scene may ask for.
//
// Scenes arrive in pull requests, and a scene's [check] table can loosen its
// own test. The policy file belongs to the CI repository, not to the pull
// request: a scene that asks for more than it allows is bad input, named by
// its file, line and column, and is not checked.
//
//     # versor-policy.toml
//     fail = 0.02          # the largest `fail` a scene or region may set
//     fail_percent = 0.5
//     hard_fail = 0.3
//     mean_fail = 0.002
//     max_ignored = 0.25   # the largest share of a frame a scene may leave out
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "versor/base/diagnostics.hpp"
#include "versor/scene/scene.hpp"

namespace versor::io {

struct CheckPolicy {
    std::string file;
    /// The loosest value of each tolerance (in the order of
    /// scene::kCheckMetrics); none: any.
    std::array<std::optional<double>, scene::kCheckMetrics.size()> loosest;
    std::optional<double> maxIgnored;  ///< 0..1; none: --max-ignored alone decides
    /// "strict": no scene or region may tolerate anti-aliasing; none or "tolerate": any may.
    std::optional<scene::AntialiasingMode> antialiasing;
    /// "pixels": no scene or region may be judged by SSIM instead; none or "ssim": any may.
    std::optional<scene::CompareMetric> metric;
};

/// Reads a policy file. Its errors (file:line:column) go to `diagnostics`;
/// nothing when there are any.
std::optional<CheckPolicy> loadCheckPolicy(const std::string& path, base::Diagnostics& diagnostics);

/// Every tolerance of the scene's [check] table and its regions that is
/// looser than `policy` allows, as errors at the value's place.
std::vector<base::Diagnostic> policyViolations(const CheckPolicy& policy, const scene::CheckSettings& check);

}  // namespace versor::io
