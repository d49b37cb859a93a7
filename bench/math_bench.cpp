// rotlab_bench: the math core beside GLM and Eigen, in double.
//
//   build/bench/rotlab_bench                      all benchmarks, then a summary with ratios
//   build/bench/rotlab_bench --benchmark_filter=slerp
//   build/bench/rotlab_bench --benchmark_repetitions=1 --benchmark_min_time=0.001
//       --paired_rounds=2                                          (the smoke test, one line)
//
// Each benchmark walks a table of 64K fresh inputs (seeded random unit quaternions, vectors,
// α ∈ [0, 1]), one element per iteration: a single repeated pair would let the branch
// predictor learn it and flatter every figure. Every library reads the same table (converted
// once to its own types before timing). Two summaries at the end print ns/op per library and
// the ratio rotlab/GLM (< 1 is faster than GLM): Google Benchmark's best repetition, and an
// interleaved measurement (libraries alternating on the same chunks; see runPaired) that
// stays fair when the machine's load changes between runs.
#include "math/power.h"
#include "math/quat.h"

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <glm/ext/quaternion_exponential.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace {

using rotlab::Quat;
using rotlab::Vec3;

constexpr std::size_t kTableSize = std::size_t{1} << 16;  // 64K
constexpr std::size_t kMask = kTableSize - 1;

// The shared input table, in each library's types.
struct Table {
    std::vector<Quat> a, b;
    std::vector<glm::dquat> ga, gb;
    std::vector<Eigen::Quaterniond> ea, eb;
    std::vector<Vec3> v;
    std::vector<Eigen::Vector3d> ev;
    std::vector<double> alpha;

    Table() {
        std::mt19937_64 gen(0x5eed2026u);
        std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
        auto quat = [&] {
            for (;;) {
                const Quat q{u(gen), u(gen), u(gen), u(gen)};
                const double n2 = rotlab::norm2(q);
                if (n2 > 1e-4 && n2 <= 1.0) return rotlab::normalize(q);
            }
        };
        for (std::size_t i = 0; i < kTableSize; ++i) {
            a.push_back(quat());
            b.push_back(quat());
            v.push_back({u(gen), u(gen), u(gen)});
            alpha.push_back(unit(gen));
            ga.emplace_back(a[i].w, a[i].x, a[i].y, a[i].z);  // GLM 0.9.9.8: (w, x, y, z)
            gb.emplace_back(b[i].w, b[i].x, b[i].y, b[i].z);
            ea.emplace_back(a[i].w, a[i].x, a[i].y, a[i].z);  // Eigen: (w, x, y, z)
            eb.emplace_back(b[i].w, b[i].x, b[i].y, b[i].z);
            ev.emplace_back(v[i].x, v[i].y, v[i].z);
        }
    }
};

const Table& table() {
    static const Table t;
    return t;
}

// One benchmark: `op(i)` on table element i, i cycling through the 64K.
template <typename Op>
void run(benchmark::State& state, Op op) {
    std::size_t i = 0;
    for (auto _ : state) {
        auto r = op(i);
        benchmark::DoNotOptimize(r);
        i = (i + 1) & kMask;
    }
    state.SetItemsProcessed(state.iterations());
}

// The interleaved measurement: each op's libraries take turns on the same 4096-element chunk,
// round after round, and each keeps its fastest chunk. On a shared machine whose load comes
// and goes this compares the libraries under the same conditions, which separate runs of
// Google Benchmark cannot promise.
constexpr std::size_t kChunk = 4096;
struct Paired {
    std::string name;
    std::function<double(std::size_t)> timeChunk;  // ns per element over the chunk at start
};
std::vector<Paired>& paired() {
    static std::vector<Paired> list;
    return list;
}

template <typename Op>
double timeChunk(const Op& op, std::size_t start) {
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = start; i < start + kChunk; ++i) {
        auto r = op(i);
        benchmark::DoNotOptimize(r);
    }
    const auto t1 = std::chrono::steady_clock::now();
    return std::chrono::duration<double, std::nano>(t1 - t0).count() / double(kChunk);
}

std::map<std::string, double> runPaired(int rounds) {
    std::map<std::string, double> best;
    for (int round = 0; round < rounds; ++round) {
        const std::size_t start = (std::size_t(round) * kChunk) & kMask;
        for (const Paired& p : paired()) {
            const double ns = p.timeChunk(start);
            const auto it = best.find(p.name);
            if (it == best.end() || ns < it->second) best[p.name] = ns;
        }
    }
    return best;
}

// The console output plus a record of ns/op per benchmark, for the summary: the "min"
// aggregate over the repetitions when there are several (the run least disturbed by the
// other processes on a shared machine), else the single run's real time.
class SummaryReporter : public benchmark::ConsoleReporter {
  public:
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& r : runs) {
            if (r.error_occurred) continue;
            const std::string name = r.run_name.function_name;
            if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "min")
                minimum[name] = r.GetAdjustedRealTime();
            else if (r.run_type == Run::RT_Iteration)
                single[name] = r.GetAdjustedRealTime();
        }
    }
    std::map<std::string, double> nsPerOp() const {
        std::map<std::string, double> out = single;
        for (const auto& [name, ns] : minimum) out[name] = ns;
        return out;
    }

  private:
    std::map<std::string, double> single, minimum;
};

void registerAll() {
    const Table& t = table();
    auto add = [](const char* name, auto op) {
        paired().push_back({name, [op](std::size_t start) { return timeChunk(op, start); }});
        benchmark::RegisterBenchmark(name, [op](benchmark::State& s) { run(s, op); })
            ->Unit(benchmark::kNanosecond)
            ->ComputeStatistics("min", [](const std::vector<double>& v) {
                return *std::min_element(v.begin(), v.end());
            });
    };
    // slerp(a, b, α), short way.
    add("slerp/rotlab", [&t](std::size_t i) { return rotlab::slerp(t.a[i], t.b[i], t.alpha[i]); });
    add("slerp/glm", [&t](std::size_t i) { return glm::slerp(t.ga[i], t.gb[i], t.alpha[i]); });
    add("slerp/eigen", [&t](std::size_t i) { return t.ea[i].slerp(t.alpha[i], t.eb[i]); });
    // Q^α of a random unit quaternion (either sign of w), as given.
    add("pow/rotlab", [&t](std::size_t i) { return rotlab::pow(t.a[i], t.alpha[i]); });
    add("pow/glm", [&t](std::size_t i) { return glm::pow(t.ga[i], t.alpha[i]); });
    // Q1 Q2
    add("product/rotlab", [&t](std::size_t i) { return t.a[i] * t.b[i]; });
    add("product/glm", [&t](std::size_t i) { return t.ga[i] * t.gb[i]; });
    add("product/eigen", [&t](std::size_t i) { return Eigen::Quaterniond(t.ea[i] * t.eb[i]); });
    // c' = R(Q) c of a unit Q: rotlab's sandwich Q[0,c]Q⁻¹ and its matrix form.
    add("rotate/rotlab", [&t](std::size_t i) { return rotlab::rotate(t.a[i], t.v[i]); });
    add("rotate/rotlab-matrix",
        [&t](std::size_t i) { return rotlab::rotateByMatrix(t.a[i], t.v[i]); });
    add("rotate/glm", [&t](std::size_t i) { return t.ga[i] * t.v[i]; });
    add("rotate/eigen", [&t](std::size_t i) { return Eigen::Vector3d(t.ea[i] * t.ev[i]); });
    // The notes' 3x3 matrix of Q.
    add("to-matrix/rotlab", [&t](std::size_t i) { return rotlab::toMat3(t.a[i]); });
    add("to-matrix/glm", [&t](std::size_t i) { return glm::mat3_cast(t.ga[i]); });
    add("to-matrix/eigen",
        [&t](std::size_t i) { return Eigen::Matrix3d(t.ea[i].toRotationMatrix()); });
}

void printSummary(const char* title, const std::map<std::string, double>& ns) {
    std::printf("\n%s (ns/op; ratio = rotlab / glm, < 1 is faster than GLM)\n", title);
    std::printf("%-10s %10s %10s %10s %8s\n", "op", "rotlab", "glm", "eigen", "ratio");
    for (const char* op : {"slerp", "pow", "product", "rotate", "to-matrix"}) {
        auto get = [&](const char* lib) {
            const auto it = ns.find(std::string(op) + "/" + lib);
            return it == ns.end() ? -1.0 : it->second;
        };
        const double r = get("rotlab"), g = get("glm"), e = get("eigen");
        if (r < 0 || g < 0) continue;  // filtered out
        char eigen[16] = "-";
        if (e >= 0) std::snprintf(eigen, sizeof eigen, "%.2f", e);
        std::printf("%-10s %10.2f %10.2f %10s %7.2fx\n", op, r, g, eigen, r / g);
    }
    const auto m = ns.find("rotate/rotlab-matrix");
    const auto g = ns.find("rotate/glm");
    if (m != ns.end() && g != ns.end())
        std::printf("%-10s %10.2f %10.2f %10s %7.2fx   (rotlab's matrix form)\n", "rotate-mat",
                    m->second, g->second, "", m->second / g->second);
}

}  // namespace

int main(int argc, char** argv) {
    // Defaults, overridable on the command line (later flags win): 5 repetitions of 0.2 s
    // each, aggregates only; the summary takes the best repetition.
    // --paired_rounds=N (ours): rounds of the interleaved measurement; 0 skips it.
    int pairedRounds = 300;
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i) {
        const std::string a = argv[i];
        if (a.rfind("--paired_rounds=", 0) == 0) {
            pairedRounds = std::atoi(a.c_str() + std::strlen("--paired_rounds="));
        } else {
            args.push_back(argv[i]);
        }
    }
    char repetitions[] = "--benchmark_repetitions=5";
    char minTime[] = "--benchmark_min_time=0.2";
    char aggregatesOnly[] = "--benchmark_report_aggregates_only=true";
    args.insert(args.begin() + 1, {repetitions, minTime, aggregatesOnly});
    argc = static_cast<int>(args.size());
    argv = args.data();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    table();  // build the inputs before any timing
    registerAll();
    SummaryReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    printSummary("summary, Google Benchmark: best of the repetitions", reporter.nsPerOp());
    if (pairedRounds > 0) {
        char title[96];
        std::snprintf(title, sizeof title,
                      "summary, interleaved: best %zu-element chunk of %d rounds", kChunk,
                      pairedRounds);
        printSummary(title, runPaired(pairedRounds));
    }
    benchmark::Shutdown();
    return 0;
}
