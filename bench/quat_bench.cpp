// Nanoseconds per operation of the quaternion core beside GLM's equivalents.
// Prints figures; never fails on time. Run: build/bin/quat_bench
#include <benchmark/benchmark.h>

#include <glm/gtc/quaternion.hpp>
#include <random>
#include <vector>

#include "versor/quat/glm.hpp"
#include "versor/quat/quat.hpp"

namespace {
using versor::Quatd;
using V = versor::Vector3<double>;

// 1024 random inputs, cycled, so the compiler cannot fold the work away.
struct Inputs {
    std::vector<Quatd> q;
    std::vector<V> v;
    std::vector<double> t;
    Inputs() {
        std::mt19937_64 rng(42);
        std::normal_distribution<double> n(0, 1);
        std::uniform_real_distribution<double> u(0, 1);
        for (int i = 0; i < 1024; ++i) {
            q.push_back(*versor::normalized(Quatd::fromWxyz(n(rng), n(rng), n(rng), n(rng))));
            v.push_back({n(rng), n(rng), n(rng)});
            t.push_back(u(rng));
        }
    }
};
const Inputs& inputs() {
    static const Inputs in;
    return in;
}

void versorRotate(benchmark::State& state) {
    const auto& in = inputs();
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(versor::rotate(in.q[i & 1023], in.v[i & 1023]));
        ++i;
    }
}
void glmRotate(benchmark::State& state) {
    const auto& in = inputs();
    std::vector<glm::dquat> g;
    for (const auto& q : in.q) g.push_back(versor::toGlm(q));
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(g[i & 1023] * in.v[i & 1023]);
        ++i;
    }
}
void versorProduct(benchmark::State& state) {
    const auto& in = inputs();
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(in.q[i & 1023] * in.q[(i + 1) & 1023]);
        ++i;
    }
}
void glmProduct(benchmark::State& state) {
    const auto& in = inputs();
    std::vector<glm::dquat> g;
    for (const auto& q : in.q) g.push_back(versor::toGlm(q));
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(g[i & 1023] * g[(i + 1) & 1023]);
        ++i;
    }
}
void versorSlerp(benchmark::State& state) {
    const auto& in = inputs();
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(versor::slerp(in.q[i & 1023], in.q[(i + 1) & 1023], in.t[i & 1023]));
        ++i;
    }
}
void glmSlerp(benchmark::State& state) {
    const auto& in = inputs();
    std::vector<glm::dquat> g;
    for (const auto& q : in.q) g.push_back(versor::toGlm(q));
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(glm::slerp(g[i & 1023], g[(i + 1) & 1023], in.t[i & 1023]));
        ++i;
    }
}
void versorFromEuler(benchmark::State& state) {
    const auto& in = inputs();
    std::size_t i = 0;
    for (auto _ : state) {
        const V& a = in.v[i & 1023];
        benchmark::DoNotOptimize(versor::fromEuler<double>(
            {versor::Radians<double>(a.x), versor::Radians<double>(a.y), versor::Radians<double>(a.z)},
            versor::EulerOrder::YXZ));
        ++i;
    }
}
void glmFromEuler(benchmark::State& state) {
    // glm::dquat(vec3) is the XYZ-extrinsic (pitch, yaw, roll) construction.
    const auto& in = inputs();
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(glm::dquat(in.v[i & 1023]));
        ++i;
    }
}
void versorToMatrix(benchmark::State& state) {
    const auto& in = inputs();
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(versor::toMatrix3(in.q[i & 1023]));
        ++i;
    }
}
void glmToMatrix(benchmark::State& state) {
    const auto& in = inputs();
    std::vector<glm::dquat> g;
    for (const auto& q : in.q) g.push_back(versor::toGlm(q));
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(glm::mat3_cast(g[i & 1023]));
        ++i;
    }
}
}  // namespace

BENCHMARK(versorRotate);
BENCHMARK(glmRotate);
BENCHMARK(versorProduct);
BENCHMARK(glmProduct);
BENCHMARK(versorSlerp);
BENCHMARK(glmSlerp);
BENCHMARK(versorFromEuler);
BENCHMARK(glmFromEuler);
BENCHMARK(versorToMatrix);
BENCHMARK(glmToMatrix);
BENCHMARK_MAIN();
