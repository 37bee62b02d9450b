#include "usable_cores.hpp"

#include <sched.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

namespace versor::cli {

namespace fs = std::filesystem;

namespace {
// A short system file's text; empty when it cannot be read. Bounded: these
// files are a line or two, and /sys could in principle hold anything.
std::string smallFile(const fs::path& path) {
    std::ifstream in(path);
    std::string text(4096, '\0');
    in.read(text.data(), std::streamsize(text.size()));
    text.resize(std::size_t(in.gcount()));
    return text;
}

std::optional<long long> wholeNumber(std::string_view text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.remove_suffix(1);
    long long value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

void keepSmaller(std::optional<double>& quota, std::optional<double> found) {
    if (found && (!quota || *found < *quota)) quota = found;
}

// The quota of the cgroup at `relative` under one hierarchy's `root`, and of
// each ancestor up to the root. A path that climbs above the root ("..", as
// a cgroup namespace shows a cgroup outside it) is read at the root only.
template <class Read>
void walkUp(const fs::path& root, const fs::path& relative, std::optional<double>& quota, Read read) {
    fs::path dir = relative;
    for (const fs::path& part : relative)
        if (part == "..") dir.clear();
    for (;; dir = dir.parent_path()) {
        keepSmaller(quota, read(root / dir));
        if (dir.empty()) break;
    }
}
}  // namespace

std::optional<double> quotaFromCpuMax(std::string_view text) {
    const auto space = text.find(' ');
    if (space == std::string_view::npos || text.substr(0, space) == "max") return std::nullopt;
    const auto quota = wholeNumber(text.substr(0, space)), period = wholeNumber(text.substr(space + 1));
    if (!quota || !period || *quota <= 0 || *period <= 0) return std::nullopt;
    return double(*quota) / double(*period);
}

std::optional<double> quotaFromCfs(std::string_view quotaText, std::string_view periodText) {
    const auto quota = wholeNumber(quotaText), period = wholeNumber(periodText);
    if (!quota || !period || *quota <= 0 || *period <= 0) return std::nullopt;
    return double(*quota) / double(*period);
}

unsigned usableCores(const CoreLimits& limits) {
    unsigned cores = std::max(1u, limits.affinity);
    if (limits.quota && *limits.quota > 0) cores = std::min(cores, unsigned(std::max(1.0, std::ceil(*limits.quota))));
    return cores;
}

CoreLimits readCoreLimits(const fs::path& procSelfCgroup, const fs::path& cgroupRoot) {
    CoreLimits limits;
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) == 0) limits.affinity = unsigned(std::max(1, CPU_COUNT(&set)));
    else limits.affinity = std::max(1u, std::thread::hardware_concurrency());

    // Lines "ID:CONTROLLERS:PATH": "0::/x" for cgroup v2, "4:cpu,cpuacct:/x" for v1.
    const std::string cgroups = smallFile(procSelfCgroup);
    std::string_view rest = cgroups;
    while (!rest.empty()) {
        const auto end = rest.find('\n');
        const std::string_view line = rest.substr(0, end);
        rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
        const auto first = line.find(':');
        const auto second = first == std::string_view::npos ? first : line.find(':', first + 1);
        if (second == std::string_view::npos) continue;
        const std::string_view controllers = line.substr(first + 1, second - first - 1);
        const fs::path relative = fs::path(std::string(line.substr(second + 1))).relative_path();
        if (controllers.empty()) {  // v2: the unified hierarchy, at the root or (hybrid) at unified/
            for (const fs::path& root : {cgroupRoot, cgroupRoot / "unified"})
                walkUp(root, relative, limits.quota, [](const fs::path& dir) { return quotaFromCpuMax(smallFile(dir / "cpu.max")); });
            continue;
        }
        bool cpu = false;
        for (std::string_view list = controllers; !list.empty();) {
            const auto comma = list.find(',');
            cpu = cpu || list.substr(0, comma) == "cpu";
            list = comma == std::string_view::npos ? std::string_view() : list.substr(comma + 1);
        }
        if (!cpu) continue;
        for (const fs::path& root : {cgroupRoot / std::string(controllers), cgroupRoot / "cpu"})
            walkUp(root, relative, limits.quota, [](const fs::path& dir) {
                return quotaFromCfs(smallFile(dir / "cpu.cfs_quota_us"), smallFile(dir / "cpu.cfs_period_us"));
            });
    }
    return limits;
}

unsigned usableCores() {
    static const unsigned cores = usableCores(readCoreLimits());
    return cores;
}

void limitLlvmpipeThreads() {
    const CoreLimits limits = readCoreLimits();
    const unsigned cores = usableCores(limits);
    // One core: 0, llvmpipe drawing on the calling thread, as it does by
    // itself when its mask has one CPU.
    if (cores < limits.affinity && !std::getenv("LP_NUM_THREADS"))
        ::setenv("LP_NUM_THREADS", std::to_string(cores > 1 ? cores : 0).c_str(), 0);
}

}  // namespace versor::cli
