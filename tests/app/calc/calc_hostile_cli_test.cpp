// Hostile numbers through the built binary: huge, tiny and subnormal arguments, each giving a
// unit quaternion (to 4e-16) or one line and exit 2.
#include "support/run_process.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

using rotlab::testing::ProcessResult;

double quatNormMinusOne(const std::vector<std::string>& args) {
    std::vector<std::string> all{"calc"};
    all.insert(all.end(), args.begin(), args.end());
    all.emplace_back("--json");
    const ProcessResult r = rotlab::testing::runProcess(ROTLAB_BINARY, all);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    const auto q = nlohmann::json::parse(r.out)["quat"];
    double n2 = 0.0;
    for (int i = 0; i < 4; ++i) n2 += q[i].get<double>() * q[i].get<double>();
    return std::abs(std::sqrt(n2) - 1.0);
}

TEST(CalcHostile, TheIssuesCommandsPrintUnitQuaternions) {
    EXPECT_LE(quatNormMinusOne({"from-axis-angle", "1e200,0,0,90"}), 4e-16);
    EXPECT_LE(quatNormMinusOne({"from-axis-angle", "1e-160,0,0,90"}), 4e-16);
    EXPECT_LE(quatNormMinusOne({"from-axis-angle", "5e-324,5e-324,-0.0,90"}), 4e-16);
    EXPECT_LE(quatNormMinusOne({"pow", "0.6,0.8,0,0", "1e16"}), 4e-16);
    EXPECT_LE(quatNormMinusOne({"pow", "0.6,0.8,0,0", "1e20", "--path", "long"}), 4e-16);
    EXPECT_LE(quatNormMinusOne({"slerp", "1,0,0,0", "0.6,0.8,0,0", "-1e300"}), 4e-16);
    EXPECT_LE(quatNormMinusOne({"arcball", "--center", "100,100", "--radius", "100", "--from", "100,100",
                                "--to", "1e300,1e300"}),
              4e-16);
}

TEST(CalcHostile, AnAngleBeyondTheLargestDoubleIsOneLineAndExit2) {
    const ProcessResult r = rotlab::testing::runProcess(
        ROTLAB_BINARY, {"calc", "pow", "0,1,0,0", "1.7976931348623157e308"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("alpha is too large"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
