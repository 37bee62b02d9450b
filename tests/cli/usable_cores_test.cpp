// The cores versor takes for its defaults: the affinity mask, capped by a
// cgroup CPU quota (v2 cpu.max, v1 cpu.cfs_quota_us), read from fake
// /proc/self/cgroup files and cgroup trees; and, whole, under taskset.
#include <doctest/doctest.h>

#include <string>

#include "run_command.hpp"
#include "usable_cores.hpp"
#include "text_checks.hpp"

using versor::cli::CoreLimits;
using versor::cli::quotaFromCfs;
using versor::cli::quotaFromCpuMax;
using versor::cli::readCoreLimits;
using versor::cli::usableCores;
using versor::test::runVersor;
using versor::test::scratchDirectory;
using versor::test::writeFile;
namespace fs = std::filesystem;

TEST_CASE("cores: a CPU quota caps the affinity mask, rounded up, and never below one core") {
    CHECK(usableCores(CoreLimits{8, std::nullopt}) == 8);
    CHECK(usableCores(CoreLimits{8, 2.0}) == 2);
    CHECK(usableCores(CoreLimits{8, 1.5}) == 2);
    CHECK(usableCores(CoreLimits{8, 0.25}) == 1);
    CHECK(usableCores(CoreLimits{2, 16.0}) == 2);  // a quota above the mask leaves the mask
    CHECK(usableCores(CoreLimits{0, std::nullopt}) == 1);
}

TEST_CASE("cores: cpu.max and the CFS files parse their quotas, and anything else sets none") {
    CHECK(quotaFromCpuMax("200000 100000\n") == 2.0);
    CHECK(quotaFromCpuMax("150000 100000") == 1.5);
    CHECK_FALSE(quotaFromCpuMax("max 100000\n"));
    for (const char* bad : {"", "200000", "x 100000", "200000 0", "-5 100000", "200000 100000 7", "1e9 100000"}) {
        CAPTURE(bad);
        CHECK_FALSE(quotaFromCpuMax(bad));
    }
    CHECK(quotaFromCfs("50000\n", "100000\n") == 0.5);
    CHECK_FALSE(quotaFromCfs("-1\n", "100000\n"));
    CHECK_FALSE(quotaFromCfs("", "100000"));
    CHECK_FALSE(quotaFromCfs("50000", "zero"));
}

TEST_CASE("cores: the smallest quota of a cgroup and its ancestors counts, in cgroup v2 and v1 trees") {
    const fs::path dir = scratchDirectory("usable-cores");
    // v2: a pod limited to 3 CPUs, its container to 1.5.
    fs::create_directories(dir / "v2" / "kubepods" / "pod" / "c");
    writeFile(dir / "v2" / "kubepods" / "cpu.max", "max 100000\n");
    writeFile(dir / "v2" / "kubepods" / "pod" / "cpu.max", "300000 100000\n");
    writeFile(dir / "v2" / "kubepods" / "pod" / "c" / "cpu.max", "150000 100000\n");
    writeFile(dir / "cgroup-v2", "0::/kubepods/pod/c\n");
    const CoreLimits v2 = readCoreLimits(dir / "cgroup-v2", dir / "v2");
    REQUIRE(v2.quota);
    CHECK(*v2.quota == 1.5);
    // The same with the parent tighter than the child.
    writeFile(dir / "v2" / "kubepods" / "pod" / "cpu.max", "100000 100000\n");
    CHECK(readCoreLimits(dir / "cgroup-v2", dir / "v2").quota == 1.0);
    // A namespaced view ("0::/"): the root is the container's own cgroup.
    writeFile(dir / "v2" / "cpu.max", "250000 100000\n");
    writeFile(dir / "cgroup-root", "0::/\n");
    CHECK(readCoreLimits(dir / "cgroup-root", dir / "v2").quota == 2.5);
    // A path that climbs out of the root is read at the root only.
    writeFile(dir / "cgroup-climb", "0::/../../elsewhere\n");
    CHECK(readCoreLimits(dir / "cgroup-climb", dir / "v2").quota == 2.5);

    // v1: the cpu controller mounted with cpuacct.
    fs::create_directories(dir / "v1" / "cpu,cpuacct" / "docker" / "abc");
    writeFile(dir / "v1" / "cpu,cpuacct" / "docker" / "abc" / "cpu.cfs_quota_us", "200000\n");
    writeFile(dir / "v1" / "cpu,cpuacct" / "docker" / "abc" / "cpu.cfs_period_us", "100000\n");
    writeFile(dir / "v1" / "cpu,cpuacct" / "cpu.cfs_quota_us", "-1\n");
    writeFile(dir / "v1" / "cpu,cpuacct" / "cpu.cfs_period_us", "100000\n");
    writeFile(dir / "cgroup-v1", "12:memory:/docker/abc\n4:cpu,cpuacct:/docker/abc\n0::/\n");
    CHECK(readCoreLimits(dir / "cgroup-v1", dir / "v1").quota == 2.0);

    // No quota anywhere, or files that cannot be read: none, and the mask alone.
    writeFile(dir / "cgroup-none", "0::/nowhere\n1:name=systemd:/\n");
    const CoreLimits none = readCoreLimits(dir / "cgroup-none", dir / "v1");
    CHECK_FALSE(none.quota);
    CHECK(none.affinity >= 1);
    CHECK_FALSE(readCoreLimits(dir / "no-such-file", dir / "no-such-root").quota);
}

TEST_CASE("cores: under taskset to one CPU, render defaults to one encoder thread") {
    const fs::path dir = scratchDirectory("usable-cores-taskset");
    // runVersor puts its second argument before the command: here, taskset.
    const auto r = runVersor("render --demo --frame 0 --size 32x24 --timings -o " + dir.string(), "taskset -c 0");
    REQUIRE(r.status == 0);
    CHECK_CONTAINS(r.out, "GL contexts 1, frames drawn by each: 1; encoder threads 1\n");
}
