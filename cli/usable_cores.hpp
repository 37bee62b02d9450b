#pragma once
// How many cores this process may keep busy, for the defaults of --jobs and
// --gl-contexts and for llvmpipe's thread count. std::thread's
// hardware_concurrency counts the machine's CPUs, which in a Kubernetes pod
// with a CPU limit of 2 on a 64-core node is 64: 64 encoder threads (each
// holding a frame buffer) and 64 rasterizer threads throttled to 2 CPUs.
#include <filesystem>
#include <optional>
#include <string_view>

namespace versor::cli {

struct CoreLimits {
    unsigned affinity = 1;        ///< CPUs in the affinity mask (taskset, Slurm's cpusets)
    std::optional<double> quota;  ///< the smallest CFS quota on the way to the root, in CPUs
};

/// The affinity count, capped by the quota rounded up; at least 1.
unsigned usableCores(const CoreLimits& limits);

/// This process's limits: sched_getaffinity, and the CPU quota of its
/// cgroup and each ancestor, from cgroup v2's cpu.max or v1's
/// cpu.cfs_quota_us and cpu.cfs_period_us. The paths are parameters for the
/// tests; a file that cannot be read or parsed sets no quota.
CoreLimits readCoreLimits(const std::filesystem::path& procSelfCgroup = "/proc/self/cgroup",
                          const std::filesystem::path& cgroupRoot = "/sys/fs/cgroup");

/// The cores of this process (readCoreLimits, then usableCores), read once.
unsigned usableCores();

/// Where a CPU quota leaves fewer cores than the affinity mask (which is what
/// llvmpipe counts), sets LP_NUM_THREADS to the usable cores unless the user
/// set it. Call before the first GL context, with no other thread running.
void limitLlvmpipeThreads();

/// "150000 100000" (cgroup v2 cpu.max) as 1.5 CPUs; nothing for "max ...".
std::optional<double> quotaFromCpuMax(std::string_view text);
/// cgroup v1: cpu.cfs_quota_us over cpu.cfs_period_us; nothing for -1.
std::optional<double> quotaFromCfs(std::string_view quota, std::string_view period);

}  // namespace versor::cli
