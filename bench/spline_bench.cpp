// rotlab_spline_bench: the cost of one spline evaluation and of one motion sample (q, ω⃗, ω⃗'),
// per scheme, over five keys: what a timeline plot of K samples costs if it is recomputed;
// and at a recording's size: loading a 100,000-row TUM file (app/files/keys_csv.h), and one
// evaluation among N = 100,000 keys at uneven times (the segment found by binary search).
//   build/bench/rotlab_spline_bench
#include "app/files/keys_csv.h"
#include "math/spline.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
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

// ---- a recording's size --------------------------------------------------------------------

constexpr int kRecordingRows = 100'000;

// A TUM file of kRecordingRows rows, written once (8–110 ms apart, four decimals).
const std::string& recordingFile() {
    static const std::string path = [] {
        const std::string p = (std::filesystem::temp_directory_path() / "rotlab_bench_100k.txt").string();
        std::ofstream out(p);
        out << "# timestamp tx ty tz qx qy qz qw\n";
        double t = 1305031098.0;
        char row[160];
        for (int i = 0; i < kRecordingRows; ++i) {
            t += (i % 7 == 0) ? 0.11 : 0.0077 + 0.001 * (i % 5);
            const double a = 0.003 * i;
            std::snprintf(row, sizeof row, "%.4f %.4f %.4f %.4f %.4f %.4f %.4f %.4f\n", t, std::cos(a), std::sin(a),
                          0.1, 0.0, 0.0, std::sin(a / 2), std::cos(a / 2));
            out << row;
        }
        return p;
    }();
    return path;
}

void loadHundredThousandRows(benchmark::State& state) {
    const std::string& path = recordingFile();
    for (auto _ : state) {
        const app::KeysCsv csv = app::readKeysCsv(path);
        if (csv.samples.size() != kRecordingRows) state.SkipWithError("wrong row count");
        benchmark::DoNotOptimize(csv.samples.data());
    }
    state.counters["rows"] = kRecordingRows;
}

void evaluateAtHundredThousandKeys(benchmark::State& state, SplineScheme scheme) {
    const app::KeysCsv csv = app::readKeysCsv(recordingFile());
    std::vector<Quat> keys;
    std::vector<double> times;
    for (const app::KeySample& k : csv.samples) {
        keys.push_back(k.q);
        times.push_back(k.t - csv.samples.front().t);
    }
    const QuatSpline spline = makeQuatSpline(keys, scheme, times);
    std::vector<double> t;  // 1000 times spread over the whole recording
    for (int j = 0; j < 1000; ++j) t.push_back(times.back() * ((j * 389) % 1000) / 999.0);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(evaluate(spline, t[i]));
        i = i + 1 == t.size() ? 0 : i + 1;
    }
    state.counters["keys"] = static_cast<double>(keys.size());
}

BENCHMARK(loadHundredThousandRows)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(evaluateAtHundredThousandKeys, slerp, SplineScheme::Slerp);
BENCHMARK_CAPTURE(evaluateAtHundredThousandKeys, catmull_rom, SplineScheme::CatmullRom);
BENCHMARK_CAPTURE(evaluateAtHundredThousandKeys, squad, SplineScheme::Squad);

}  // namespace

BENCHMARK_MAIN();
