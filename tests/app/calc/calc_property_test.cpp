// The calc surface: for random finite inputs (huge, tiny, subnormal, −0 among
// them), every subcommand either prints a quaternion unit to 4e-16 (and only finite numbers)
// or refuses with one line. In-process (runCalc with stdout sent to a file), so thousands of
// cases cost a fraction of a second; calc_cli_test checks the binary from the outside.
#include "app/calc/calc.h"
#include "app/calc/calc_cli.h"
#include "app/cli/cli_args.h"
#include "math/quat.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

namespace {

using rotlab::app::calc::Subcommand;
using rotlab::app::calc::ValueKind;

// Sends stdout to a file for the life of the object; text() reads what was written.
class CapturedStdout {
public:
    CapturedStdout() : path_("/tmp/rotlab-calc-property-" + std::to_string(::getpid())) {
        std::fflush(stdout);
        saved_ = ::dup(STDOUT_FILENO);
        const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        ::dup2(fd, STDOUT_FILENO);
        ::close(fd);
    }
    ~CapturedStdout() {
        restore();
        ::unlink(path_.c_str());
    }
    std::string text() {
        restore();
        std::ifstream in(path_, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

private:
    void restore() {
        if (saved_ < 0) return;
        std::fflush(stdout);
        ::dup2(saved_, STDOUT_FILENO);
        ::close(saved_);
        saved_ = -1;
    }
    std::string path_;
    int saved_ = -1;
};

class HostileNumbers {
public:
    explicit HostileNumbers(std::uint64_t seed) : rng_(seed) {}

    double number() {
        static const double kSpecial[] = {0.0, -0.0, 1.0, -1.0, 0.5, DBL_MAX, -DBL_MAX, 1e308, 1e300,
                                          -1e200, 1e154, 1e-154, 1e-160, 1e-300, DBL_MIN, -DBL_MIN,
                                          5e-324, -5e-324, 1e-310, 1e16, 1e20, 0x1p53, 180.0, 360.0, 90.0};
        switch (pick(4)) {
            case 0: return kSpecial[pick(std::size(kSpecial))];
            case 1: return std::uniform_real_distribution<double>(-2.0, 2.0)(rng_);
            case 2: {  // any magnitude, any sign
                const double m = std::uniform_real_distribution<double>(1.0, 2.0)(rng_);
                return (pick(2) ? -1 : 1) * std::ldexp(m, static_cast<int>(pick(2098)) - 1074);
            }
            default: return std::uniform_real_distribution<double>(-720.0, 720.0)(rng_);
        }
    }
    std::string numbers(int n) {
        std::string s;
        for (int i = 0; i < n; ++i) s += (i ? "," : "") + text(number());
        return s;
    }
    std::string unitQuat() {
        std::normal_distribution<double> g;
        const rotlab::Quat q = rotlab::normalize(rotlab::Quat{g(rng_), g(rng_), g(rng_), g(rng_)});
        return text(q.w) + "," + text(q.x) + "," + text(q.y) + "," + text(q.z);
    }
    std::string value(ValueKind kind) {
        switch (kind) {
            case ValueKind::Switch: return "";
            case ValueKind::Number:
            case ValueKind::PositiveNumber: return text(number());
            case ValueKind::Quat: return pick(3) ? unitQuat() : numbers(4);
            case ValueKind::UnitQuat: return pick(2) ? unitQuat() : numbers(4);
            case ValueKind::Vec3:
            case ValueKind::NonZeroVec3:
            case ValueKind::EulerAngles: return numbers(3);
            case ValueKind::Pixel: return numbers(2);
            case ValueKind::AxisAngle: return numbers(4);
            case ValueKind::RotationMatrix: return numbers(9);
            case ValueKind::PowerPath: return std::vector<std::string>{"direct", "short", "long"}[pick(3)];
            case ValueKind::EulerOrder: return std::vector<std::string>{"XYZ", "ZYX", "YXZ"}[pick(3)];
            case ValueKind::SplineScheme:
                return std::vector<std::string>{"slerp", "catmull-rom", "squad"}[pick(3)];
            case ValueKind::SampleCount: return pick(2) ? std::to_string(2 + pick(20)) : text(number());
            case ValueKind::Angle: return text(number());
            case ValueKind::File: return "/nonexistent/keys.csv";
            case ValueKind::PixelList: return numbers(2) + " " + numbers(2) + " " + numbers(2);
            case ValueKind::DragStyle: return pick(2) ? "arcball" : "trackball";
            case ValueKind::AxisConstraint:
                return pick(2) ? std::vector<std::string>{"none", "x", "y", "z"}[pick(4)] : numbers(3);
            case ValueKind::SnippetLanguage:
                return std::vector<std::string>{"glm", "eigen", "scipy", "threejs"}[pick(4)];
            case ValueKind::KeysFormat:
                return std::vector<std::string>{"auto", "csv", "tum", "euroc", "kitti"}[pick(5)];
            case ValueKind::Every: return std::to_string(1 + pick(5));
            case ValueKind::TimeList: return pick(2) ? text(number()) + "," + text(number()) : "@/nonexistent/times";
        }
        return "";
    }
    std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }

private:
    static std::string text(double v) {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        return buf;
    }
    std::mt19937_64 rng_;
};

// The subcommands whose quaternion is the input as given, by contract not unit (mul, inv:
// Q1 Q2 and Q⁻¹ of what was typed); every other printed "quat" is a rotation.
bool printsARotation(std::string_view name) { return name != "mul" && name != "inv"; }

TEST(CalcProperty, EveryPrintedQuaternionIsUnitOrTheInputIsRefusedOnOneLine) {
    HostileNumbers gen(0x14c0ffee);
    int printed = 0, refused = 0;
    double worst = 0.0;
    std::string worstCase;
    for (const Subcommand& sub : rotlab::app::calcSubcommands()) {
        for (int trial = 0; trial < 300; ++trial) {
            std::vector<std::string> args{std::string(sub.name)};
            for (const auto& p : sub.positionals) {
                // A repeated last positional (spline's keys) takes one to four values.
                const std::size_t count = p.repeated ? 1 + gen.pick(4) : 1;
                for (std::size_t k = 0; k < count; ++k) args.push_back(gen.value(p.kind));
            }
            for (const auto& o : sub.options) {
                const bool required = o.defaultValue.empty() && o.kind != ValueKind::Switch;
                if (!required && gen.pick(2)) continue;
                args.emplace_back(o.flag);
                if (o.kind != ValueKind::Switch) args.push_back(gen.value(o.kind));
            }
            if (gen.pick(4) == 0) args.emplace_back("--rad");
            args.emplace_back("--json");
            std::string line;
            for (const auto& a : args) line += a + " ";
            std::string out;
            try {
                CapturedStdout capture;
                ASSERT_EQ(rotlab::app::runCalc(args), 0) << line;
                out = capture.text();
            } catch (const rotlab::app::UsageError& e) {
                const std::string message = e.what();
                EXPECT_EQ(message.find('\n'), std::string::npos) << line << "→ " << message;
                EXPECT_FALSE(message.empty()) << line;
                ++refused;
                continue;
            } catch (const std::exception& e) {
                ADD_FAILURE() << line << "→ not a UsageError: " << e.what();
                continue;
            }
            const auto json = nlohmann::json::parse(out, nullptr, false);
            ASSERT_FALSE(json.is_discarded()) << line << "→ " << out;
            ++printed;
            if (json.contains("quat") && printsARotation(sub.name)) {
                const auto& q = json["quat"];
                const double n = rotlab::norm(rotlab::Quat{q[0].get<double>(), q[1].get<double>(),
                                                           q[2].get<double>(), q[3].get<double>()});
                if (std::abs(n - 1.0) > worst) {
                    worst = std::abs(n - 1.0);
                    worstCase = line + "→ " + out;
                }
                EXPECT_LE(std::abs(n - 1.0), 4e-16) << line << "→ " << out;
            }
        }
    }
    std::printf("calc property: %d printed, %d refused; worst | |q| - 1 | = %.3g (%s)\n", printed,
                refused, worst, worstCase.c_str());
    EXPECT_GT(printed, 1000);  // the sweep reaches the math, not only the parsers
}

}  // namespace
