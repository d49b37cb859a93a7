// rotlab_spline_bench: the cost of one spline evaluation and of one motion sample (q, ω⃗, ω⃗'),
// per scheme, over five keys: what a timeline plot of K samples costs if it is recomputed.
//   build/bench/rotlab_spline_bench
#include "math/spline.h"

#include <benchmark/benchmark.h>

#include <vector>

namespace {

using namespace rotlab;

QuatSpline fiveKeys(SplineScheme scheme) {
    std::vector<Quat> keys;
    for (int i = 0; i < 5; ++i) keys.push_back(fromAxisAngle({1.0, 0.3 * i, 0.2 - 0.1 * i}, 0.7 * i));
    return makeQuatSpline(keys, scheme);
}

// 1000 times spread over [0, 4], cycled, so no two neighbouring calls share a segment's u.
std::vector<double> times() {
    std::vector<double> t;
    for (int j = 0; j < 1000; ++j) t.push_back(4.0 * ((j * 389) % 1000) / 999.0);
    return t;
}

void evaluateBench(benchmark::State& state, SplineScheme scheme) {
    const QuatSpline spline = fiveKeys(scheme);
    const std::vector<double> t = times();
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(evaluate(spline, t[i]));
        i = i + 1 == t.size() ? 0 : i + 1;
    }
}

void sampleBench(benchmark::State& state, SplineScheme scheme) {
    const QuatSpline spline = fiveKeys(scheme);
    const std::vector<double> t = times();
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(sampleAt(spline, t[i]));
        i = i + 1 == t.size() ? 0 : i + 1;
    }
}

BENCHMARK_CAPTURE(evaluateBench, slerp, SplineScheme::Slerp);
BENCHMARK_CAPTURE(evaluateBench, catmull_rom, SplineScheme::CatmullRom);
BENCHMARK_CAPTURE(evaluateBench, squad, SplineScheme::Squad);
BENCHMARK_CAPTURE(sampleBench, slerp, SplineScheme::Slerp);
BENCHMARK_CAPTURE(sampleBench, catmull_rom, SplineScheme::CatmullRom);
BENCHMARK_CAPTURE(sampleBench, squad, SplineScheme::Squad);

}  // namespace

BENCHMARK_MAIN();
