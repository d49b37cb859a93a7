// `rotlab calc spline` from the outside: the three schemes against closed forms (keys about
// one axis, where every scheme reduces to the same scheme on the angle), the samples, the
// key CSV, the help, and every bad input as one line and exit 2.
#include "calc_process.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

namespace {

using nlohmann::json;
using rotlab::testing::ProcessResult;
using rotlab::testing::calc;
using rotlab::testing::calcJson;

using rotlab::testing::kPi;
constexpr double kDeg = kPi / 180.0;

// "W,X,Y,Z" of a turn of `degrees` about z, 17 digits.
std::string aboutZ(double degrees) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.17g,0,0,%.17g", std::cos(degrees * kDeg / 2), std::sin(degrees * kDeg / 2));
    return buf;
}

// Expects quat = ±[cos(φ/2), 0, 0, sin(φ/2)] (the same rotation, either sign).
void expectAboutZ(const json& quat, double phiRadians, double tolerance) {
    ASSERT_TRUE(quat.is_array() && quat.size() == 4) << quat.dump();
    const double sign = quat[0].get<double>() * std::cos(phiRadians / 2) + quat[3].get<double>() * std::sin(phiRadians / 2) < 0 ? -1 : 1;
    EXPECT_NEAR(sign * quat[0].get<double>(), std::cos(phiRadians / 2), tolerance) << quat.dump();
    EXPECT_NEAR(quat[1].get<double>(), 0.0, tolerance) << quat.dump();
    EXPECT_NEAR(quat[2].get<double>(), 0.0, tolerance) << quat.dump();
    EXPECT_NEAR(sign * quat[3].get<double>(), std::sin(phiRadians / 2), tolerance) << quat.dump();
}

// Key angles about z (degrees), each step under 180° so every short way is the plain one.
const std::vector<double> kAngles = {0, 40, 130, 150, 300};

std::vector<std::string> keyArgs(const std::vector<double>& angles) {
    std::vector<std::string> out;
    for (double a : angles) out.push_back(aboutZ(a));
    return out;
}

// The schemes on one axis, on the angle θ(T) (radians), and its derivatives by T:
//   slerp: lerp; Catmull-Rom: the Bézier θ_i, θ_i + (θ_{i+1} − θ_{i−1})/6, θ_{i+1} −
//   (θ_{i+2} − θ_i)/6, θ_{i+1}; squad: lerp(lerp(θ_i, θ_{i+1}, u), lerp(σ_i, σ_{i+1}, u),
//   2u(1−u)), σ_i = θ_i − ((θ_{i+1} − θ_i) + (θ_{i−1} − θ_i))/4, σ at the ends = θ.
struct AngleMotion {
    double angle, rate, accel;
};
AngleMotion oneAxis(const std::string& scheme, const std::vector<double>& degrees, double t) {
    std::vector<double> th;
    for (double d : degrees) th.push_back(d * kDeg);
    const std::size_t n = th.size(), i = std::min(static_cast<std::size_t>(t), n - 2);
    const double u = t - static_cast<double>(i);
    const auto at = [&](long k) { return th[static_cast<std::size_t>(std::clamp<long>(k, 0, static_cast<long>(n) - 1))]; };
    const long ii = static_cast<long>(i);
    if (scheme == "slerp") return {at(ii) + u * (at(ii + 1) - at(ii)), at(ii + 1) - at(ii), 0.0};
    if (scheme == "catmull-rom") {
        const double p0 = at(ii), p3 = at(ii + 1);
        const double p1 = p0 + (p3 - at(ii - 1)) / 6, p2 = p3 - (at(ii + 2) - p0) / 6;
        const double v = 1 - u;
        return {v * v * v * p0 + 3 * u * v * v * p1 + 3 * u * u * v * p2 + u * u * u * p3,
                3 * (v * v * (p1 - p0) + 2 * u * v * (p2 - p1) + u * u * (p3 - p2)),
                6 * (v * (p2 - 2 * p1 + p0) + u * (p3 - 2 * p2 + p1))};
    }
    const auto sigma = [&](long k) {
        if (k == 0 || k == static_cast<long>(n) - 1) return at(k);
        return at(k) - ((at(k + 1) - at(k)) + (at(k - 1) - at(k))) / 4;
    };
    // f = a + w (b − a) with a = θ_i + u Δ, b = σ_i + u Δσ, w = 2u(1−u).
    const double d = at(ii + 1) - at(ii), ds = sigma(ii + 1) - sigma(ii);
    const double a = at(ii) + u * d, b = sigma(ii) + u * ds;
    const double w = 2 * u * (1 - u), w1 = 2 - 4 * u, w2 = -4;
    const double gap = b - a, gap1 = ds - d;
    return {a + w * gap, d + w1 * gap + w * gap1, w2 * gap + 2 * w1 * gap1};
}

// ---- good input ---------------------------------------------------------------------------

TEST(CalcSpline, EverySchemeOnOneAxisIsThatSchemeOnTheAngle) {
    for (const std::string scheme : {"slerp", "catmull-rom", "squad"}) {
        for (double t : {0.0, 0.3, 1.0, 1.75, 2.5, 3.2, 4.0}) {
            SCOPED_TRACE(scheme + " t " + std::to_string(t));
            std::vector<std::string> args = {"spline", "--scheme", scheme, "--t", std::to_string(t)};
            for (const std::string& k : keyArgs(kAngles)) args.push_back(k);
            expectAboutZ(calcJson(args)["quat"], oneAxis(scheme, kAngles, t).angle, 1e-14);
        }
    }
}

TEST(CalcSpline, TextNamesTheSegmentAndU) {
    std::vector<std::string> args = {"spline", "--scheme", "slerp", "--t", "2.25"};
    for (const std::string& k : keyArgs(kAngles)) args.push_back(k);
    const ProcessResult r = calc(args);
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.out.find("quat [w, x, y, z]: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("segment 2 (keys 2 to 3), u = 0.25"), std::string::npos) << r.out;
}

TEST(CalcSpline, SamplesGiveSpeedItsRateAndTheAccelerationsLengthAsTheAnglesDerivatives) {
    for (const std::string scheme : {"slerp", "catmull-rom", "squad"}) {
        SCOPED_TRACE(scheme);
        std::vector<std::string> args = {"spline", "--scheme", scheme, "--samples", "17"};
        for (const std::string& k : keyArgs(kAngles)) args.push_back(k);
        args.push_back("--json");
        const ProcessResult r = calc(args);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const nlohmann::ordered_json j = nlohmann::ordered_json::parse(r.out);
        ASSERT_EQ(j.size(), 1u);
        const auto& samples = j["samples"];
        ASSERT_EQ(samples.size(), 17u);
        for (std::size_t s = 0; s < samples.size(); ++s) {
            const auto& sample = samples[s];
            std::vector<std::string> keys;
            for (const auto& [key, value] : sample.items()) keys.push_back(key);
            EXPECT_EQ(keys, (std::vector<std::string>{"t", "quat", "omega", "omega_dot", "angular_acceleration"}));
            const double t = sample["t"].get<double>();
            EXPECT_DOUBLE_EQ(t, 0.25 * static_cast<double>(s));
            const AngleMotion m = oneAxis(scheme, kAngles, t);
            expectAboutZ(sample["quat"], m.angle, 1e-14);
            // Degrees per unit T: ω = |θ'|, ω' = θ'' sign(θ'). The differences are good to
            // ~1e-11 rad (ω) and ~1e-8 rad (ω'); in degrees, ×57.
            EXPECT_NEAR(sample["omega"].get<double>(), std::abs(m.rate) / kDeg, 1e-9) << "t " << t;
            EXPECT_NEAR(sample["omega_dot"].get<double>(), (m.rate < 0 ? -m.accel : m.accel) / kDeg, 1e-6)
                << "t " << t;
            // About one axis ω⃗' = θ'' ẑ: its length |θ''|.
            EXPECT_NEAR(sample["angular_acceleration"].get<double>(), std::abs(m.accel) / kDeg, 1e-6) << "t " << t;
        }
    }
}

TEST(CalcSpline, SlerpSpeedJumpsAtAKeyAndTheKeyBelongsToTheSegmentItStarts) {
    // Piecewise slerp over 0°, 40°, 130°: 40 then 90 deg per unit T; the sample at key 1
    // takes its derivatives in segment 1, the last key in the last segment.
    std::vector<std::string> args = {"spline", "--scheme", "slerp", "--samples", "3", "--rad"};
    for (const std::string& k : keyArgs({0, 40, 130})) args.push_back(k);
    const json j = calcJson(args);
    EXPECT_NEAR(j["samples"][0]["omega"].get<double>(), 40 * kDeg, 1e-11);
    EXPECT_NEAR(j["samples"][1]["omega"].get<double>(), 90 * kDeg, 1e-11);
    EXPECT_NEAR(j["samples"][2]["omega"].get<double>(), 90 * kDeg, 1e-11);
}

TEST(CalcSpline, RadPrintsSpeedsInRadians) {
    std::vector<std::string> args = {"spline", "--scheme", "slerp", "--samples", "2"};
    for (const std::string& k : keyArgs({0, 90})) args.push_back(k);
    EXPECT_NEAR(calcJson(args)["samples"][0]["omega"].get<double>(), 90.0, 1e-9);
    args.push_back("--rad");
    EXPECT_NEAR(calcJson(args)["samples"][0]["omega"].get<double>(), kPi / 2, 1e-11);
}

TEST(CalcSpline, TextSamplesAreOneRowEach) {
    std::vector<std::string> args = {"spline", "--scheme", "squad", "--samples", "4"};
    for (const std::string& k : keyArgs(kAngles)) args.push_back(k);
    const ProcessResult r = calc(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 5) << r.out;  // header + 4 rows
    EXPECT_NE(r.out.find("omega (deg/unit t)"), std::string::npos) << r.out;
}

TEST(CalcSpline, HelpStatesEachFormula) {
    const ProcessResult r = calc({"spline", "--help"});
    EXPECT_EQ(r.exitCode, 0);
    for (const char* formula : {
             "usage: rotlab calc spline Q0 Q1 ... --scheme slerp|catmull-rom|squad",
             "slerp(c_i, c_{i+1}, u), short way",
             "d_i = (c_{i+1} c_{i-1}^-1)^(1/6) c_i",
             "e_i = (c_{i+1} c_{i-1}^-1)^(-1/6) c_i",
             "phantom\n                 keys c_{-1} = c_0, c_N = c_{N-1}",
             "c_{i+1} -> -c_{i+1} when c_i.c_{i+1} < 0",
             "slerp(slerp(c_i, c_{i+1}, u), slerp(s_i, s_{i+1}, u), 2u(1-u))",
             "s_i = c_i exp(-(log(c_i^-1 c_{i+1}) + log(c_i^-1 c_{i-1}))/4)",
             "omega_dot = d omega/dT",
             "angular_acceleration = |dw/dT|",
             "(--json keys: quat samples)",
         })
        EXPECT_NE(r.out.find(formula), std::string::npos) << formula << "\n" << r.out;
    EXPECT_NE(calc({"--help"}).out.find("\n  spline "), std::string::npos);
}

// ---- keys from a CSV ------------------------------------------------------------------------

class CalcSplineKeys : public ::testing::Test {
  protected:
    std::string write(const std::string& name, const std::string& text) {
        const std::filesystem::path p = std::filesystem::path(::testing::TempDir()) / ("rotlab_spline_" + name);
        std::ofstream(p) << text;
        files_.push_back(p);
        return p.string();
    }
    void TearDown() override {
        for (const auto& p : files_) std::filesystem::remove(p);
    }

  private:
    std::vector<std::filesystem::path> files_;
};

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST_F(CalcSplineKeys, ReadsTheKeysAndGivesTheSameAnswerAsListingThem) {
    std::string csv = "t,w,x,y,z\n";
    const std::vector<std::string> keys = keyArgs(kAngles);
    for (std::size_t i = 0; i < keys.size(); ++i) csv += std::to_string(i) + "," + keys[i] + "\n";
    const std::string file = write("listed.csv", csv);
    std::vector<std::string> listed = {"spline", "--scheme", "catmull-rom", "--t", "1.6", "--json"};
    listed.insert(listed.end(), keys.begin(), keys.end());
    const ProcessResult fromArgs = calc(listed);
    const ProcessResult fromFile = calc({"spline", "--scheme", "catmull-rom", "--t", "1.6", "--keys", file,
                                          "--max-jump", "179", "--json"});
    EXPECT_EQ(fromFile.exitCode, 0) << fromFile.err;
    EXPECT_EQ(fromFile.err, "");
    EXPECT_EQ(fromFile.out, fromArgs.out);
}

TEST_F(CalcSplineKeys, WarnsOnStderrOneLinePerKindAndFixesSignFlipsWhenAsked) {
    // Line 3 is −q of 30° about z (written as 390°): a sign flip. Line 4 is twice 60° about z:
    // not unit, and a flip against line 3 as given. Line 5, 180°, jumps 120° from line 4.
    const std::string file = write("imu.csv", "w,x,y,z\n" + aboutZ(0) + "\n" + aboutZ(390) +
                                                  "\n1.7320508075688772,0,0,1\n" + aboutZ(180) + "\n");
    const std::vector<std::string> base = {"spline", "--scheme", "slerp", "--t", "1", "--keys", file, "--json"};
    const ProcessResult r = calc(base);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find(":3: sign flip from line 2"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(":4: not a unit quaternion"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("; 1 more like it (line 4)"), std::string::npos) << r.err;  // the second flip
    EXPECT_NE(r.err.find(":5: jump of 120 deg from line 4 (more than 45 deg)"), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err), 3) << r.err;
    // Every line is a warning; stdout stays clean JSON.
    std::size_t start = 0;
    while (start < r.err.size()) {
        EXPECT_EQ(r.err.compare(start, 17, "rotlab: warning: "), 0) << r.err.substr(start);
        start = r.err.find('\n', start) + 1;
    }
    EXPECT_TRUE(json::accept(r.out)) << r.out;

    std::vector<std::string> fixed = base;
    fixed.push_back("--fix-flips");
    const ProcessResult f = calc(fixed);
    EXPECT_EQ(f.exitCode, 0) << f.err;
    EXPECT_NE(f.err.find(":3: sign flip from line 2 (dot -0.965926): fixed, rows from here negated; 1 more like "
                         "it (line 4)"),
              std::string::npos)
        << f.err;
    EXPECT_EQ(lines(f.err), 3) << f.err;  // row 3 negated; row 4 flips back, so it is kept as given
    // The fixed key 1 is +30° about z: at T = 1 the spline is at it, with w > 0.
    const json q = json::parse(f.out)["quat"];
    EXPECT_NEAR(q[0].get<double>(), std::cos(15 * kDeg), 1e-15);
    EXPECT_NEAR(q[3].get<double>(), std::sin(15 * kDeg), 1e-15);

    std::vector<std::string> wide = base;
    wide.insert(wide.end(), {"--max-jump", "130"});
    EXPECT_EQ(calc(wide).err.find("jump"), std::string::npos);
}

TEST_F(CalcSplineKeys, TheKeysSitAtTheirTimesInSeconds) {
    const std::string file = write("uneven.csv", "t,w,x,y,z\n0,1,0,0,0\n0.5," + aboutZ(20) + "\n2," + aboutZ(40) + "\n");
    const ProcessResult r = calc({"spline", "--scheme", "slerp", "--t", "2", "--keys", file, "--json"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    expectAboutZ(json::parse(r.out)["quat"], 40 * kDeg, 1e-15);  // t = 2 s is the third key
    // 1.25 s is halfway from the key at 0.5 s to the one at 2 s: 30°, and 20°/1.5 s between.
    const ProcessResult mid = calc({"spline", "--scheme", "slerp", "--at", "1.25,0.25", "--keys", file, "--json", "--rad"});
    ASSERT_EQ(mid.exitCode, 0) << mid.err;
    const json samples = json::parse(mid.out)["samples"];
    ASSERT_EQ(samples.size(), 2u);
    EXPECT_EQ(samples[0]["t"].get<double>(), 1.25);
    expectAboutZ(samples[0]["quat"], 30 * kDeg, 1e-14);
    EXPECT_NEAR(samples[0]["omega"].get<double>(), 20 * kDeg / 1.5, 1e-9) << "rad per second";
    EXPECT_NEAR(samples[1]["omega"].get<double>(), 20 * kDeg / 0.5, 1e-9);
    // The text output says per second.
    const ProcessResult text = calc({"spline", "--scheme", "slerp", "--samples", "2", "--keys", file});
    EXPECT_NE(text.out.find("omega (deg/s), omega_dot (deg/s^2)"), std::string::npos) << text.out;
}

TEST_F(CalcSplineKeys, AtReadsTimesFromAFileOneALine) {
    const std::string keys = write("k.csv", "t,w,x,y,z\n0,1,0,0,0\n0.5," + aboutZ(20) + "\n2," + aboutZ(40) + "\n");
    const std::string times = write("times.txt", "# seconds\n1.25\n\n0.25\r\n");
    const ProcessResult r = calc({"spline", "--scheme", "slerp", "--at", "@" + times, "--keys", keys, "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json samples = json::parse(r.out)["samples"];
    ASSERT_EQ(samples.size(), 2u);
    EXPECT_EQ(samples[1]["t"].get<double>(), 0.25);
    const std::string bad = write("bad.txt", "1\n9\n");
    const ProcessResult b = calc({"spline", "--scheme", "slerp", "--at", "@" + bad, "--keys", keys});
    EXPECT_EQ(b.exitCode, 2);
    EXPECT_NE(b.err.find("bad.txt:2: 9 is outside [0, 2] (the keys' times in seconds from the first)"),
              std::string::npos)
        << b.err;
}

TEST_F(CalcSplineKeys, ReadsATumFileAsPublished) {
    const std::string file = write("groundtruth.txt",
                                   "# timestamp tx ty tz qx qy qz qw\n"
                                   "1305031098.5 1 2 3 0 0 0 1\n"
                                   "1305031098.75 1 2 3 0 0 0.3826834 0.9238795\n");
    const ProcessResult r = calc({"spline", "--scheme", "squad", "--t", "0.125", "--keys", file, "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    expectAboutZ(json::parse(r.out)["quat"], 22.5 * kDeg, 1e-6);  // halfway in time, xyzw read as such
    const ProcessResult asCsv =
        calc({"spline", "--scheme", "squad", "--t", "0", "--keys", file, "--keys-format", "csv"});
    EXPECT_EQ(asCsv.exitCode, 2);
    EXPECT_NE(asCsv.err.find("separated by blanks, not commas"), std::string::npos) << asCsv.err;
}

TEST_F(CalcSplineKeys, ABadRowIsItsLineNumberAndReasonAndExitTwo) {
    const std::string file = write("bad.csv", "w,x,y,z\n1,0,0,0\n\n1,0,0\n");
    const ProcessResult r = calc({"spline", "--scheme", "squad", "--t", "0", "--keys", file});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("bad.csv:4: expected 4 comma-separated numbers, got 3"), std::string::npos) << r.err;
}

TEST_F(CalcSplineKeys, MoreThanAHundredThousandSamplesIsRefusedAndEveryThinsThem) {
    std::string csv;
    for (int i = 0; i < 100'001; ++i) csv += "1,0,0,0\n";
    const std::string file = write("long.csv", csv);
    const ProcessResult r = calc({"spline", "--scheme", "slerp", "--t", "0", "--keys", file});
    EXPECT_EQ(r.exitCode, 2);
    // Refused at the first row past the limit.
    EXPECT_NE(r.err.find("long.csv:100001: more than 100000 samples"), std::string::npos) << r.err;
    // Every 2nd row: rows 0, 2, ..., 100000 at their indices, so --t runs to 100000.
    const ProcessResult thinned = calc({"spline", "--scheme", "slerp", "--t", "100000", "--keys", file, "--every", "2"});
    EXPECT_EQ(thinned.exitCode, 0) << thinned.err;
}

// ---- bad input: exit 2, one line on stderr naming what is wrong, nothing on stdout ----------

struct BadSpline {
    const char* property;
    std::vector<std::string> args;  // after "calc spline"
    std::string named;
};
void PrintTo(const BadSpline& c, std::ostream* os) { *os << c.property; }

class CalcSplineBadInput : public ::testing::TestWithParam<BadSpline> {};

TEST_P(CalcSplineBadInput, ExitsTwoWithOneLineAndNoOutput) {
    const BadSpline& c = GetParam();
    std::vector<std::string> args = c.args;
    args.insert(args.begin(), "spline");
    const ProcessResult r = calc(args);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.out, "");
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_EQ(r.err.rfind("rotlab: calc spline: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.named), std::string::npos) << r.err;
}


const BadSpline kBadSplines[] = {
    {"OneKey", {"--scheme", "slerp", "--t", "0", "1,0,0,0"}, "a spline needs at least 2 keys, got 1"},
    {"NoKeys", {"--scheme", "slerp", "--t", "0"}, "missing keys"},
    {"ZeroKeyIsNamed", {"--scheme", "squad", "--t", "0", "1,0,0,0", "0,0,0,0", "0,1,0,0"}, "Q1: the zero quaternion"},
    {"MalformedKeyIsNamed", {"--scheme", "squad", "--t", "0", "1,0,0,0", "1,0,0"}, "Q1: expected 4"},
    {"TimeBelowZero", {"--scheme", "slerp", "--t", "-0.5", "1,0,0,0", "0,1,0,0"}, "--t: -0.5 is outside [0, N-1] = [0, 1]"},
    {"TimeAfterTheLastKey", {"--scheme", "catmull-rom", "--t", "2.0001", "1,0,0,0", "0,1,0,0", "0,0,1,0"},
     "--t: 2.0001 is outside [0, N-1] = [0, 2]"},
    {"TimeNotANumber", {"--scheme", "slerp", "--t", "mid", "1,0,0,0", "0,1,0,0"}, "--t: 'mid' is not a number"},
    {"UnknownScheme", {"--scheme", "bezier", "--t", "0", "1,0,0,0", "0,1,0,0"}, "--scheme: unknown scheme 'bezier'"},
    {"MissingScheme", {"--t", "0", "1,0,0,0", "0,1,0,0"}, "--scheme: missing"},
    {"NeitherTimeNorSamples", {"--scheme", "slerp", "1,0,0,0", "0,1,0,0"}, "missing --t T, --samples K or --at T1,T2,..."},
    {"BothTimeAndSamples", {"--scheme", "slerp", "--t", "0", "--samples", "3", "1,0,0,0", "0,1,0,0"}, "give one of --t T, --samples K and --at"},
    {"OneSample", {"--scheme", "slerp", "--samples", "1", "1,0,0,0", "0,1,0,0"}, "--samples: '1' is not a whole number from 2 to 10000"},
    {"TooManySamples", {"--scheme", "slerp", "--samples", "10001", "1,0,0,0", "0,1,0,0"}, "from 2 to 10000"},
    {"FractionalSamples", {"--scheme", "slerp", "--samples", "2.5", "1,0,0,0", "0,1,0,0"}, "--samples: '2.5'"},
    {"KeysListedAndFromAFile", {"--scheme", "slerp", "--t", "0", "--keys", "k.csv", "1,0,0,0", "0,1,0,0"}, "not both"},
    {"MissingKeyFile", {"--scheme", "slerp", "--t", "0", "--keys", "/nonexistent/k.csv"}, "cannot read key file '/nonexistent/k.csv': No such file or directory"},
    {"FixFlipsWithoutKeyFile", {"--scheme", "slerp", "--t", "0", "--fix-flips", "1,0,0,0", "0,1,0,0"}, "apply to --keys FILE only"},
    {"MaxJumpWithoutKeyFile", {"--scheme", "slerp", "--t", "0", "--max-jump", "10", "1,0,0,0", "0,1,0,0"}, "apply to --keys FILE only"},
};

INSTANTIATE_TEST_SUITE_P(AllKinds, CalcSplineBadInput, ::testing::ValuesIn(kBadSplines),
                         [](const ::testing::TestParamInfo<BadSpline>& param) {
                             return std::string(param.param.property);
                         });

}  // namespace
