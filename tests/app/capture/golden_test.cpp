// Golden PNGs: each case of tests/golden/cases.txt captured now equals its committed PNG.
// Tolerance: every channel of every pixel within kChannelTolerance levels (llvmpipe is
// deterministic on one machine, where the difference is 0; the slack absorbs rounding
// differences of other CPUs' SIMD paths). Regenerate: tests/golden/regenerate.sh BUILD_DIR.
#include "support/pixel_checks.h"
#include "support/run_process.h"
#include "support/temp_folder.h"

#include <gtest/gtest.h>

#include <sstream>

namespace rotlab::testing {
namespace {

constexpr int kChannelTolerance = 3;

struct GoldenCase {
    std::string name;
    std::vector<std::string> args;
};

std::vector<GoldenCase> loadCases() {
    std::istringstream lines(readFile(std::string(ROTLAB_GOLDEN_DIR) + "/cases.txt"));
    std::vector<GoldenCase> cases;
    for (std::string line; std::getline(lines, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        GoldenCase c;
        fields >> c.name;
        for (std::string arg; fields >> arg;) {
            if (const auto at = arg.find("@GOLDEN_DIR@"); at != std::string::npos) {
                arg.replace(at, 12, ROTLAB_GOLDEN_DIR);
            }
            c.args.push_back(arg);
        }
        cases.push_back(c);
    }
    return cases;
}

TEST(Golden, CasesFileListsAtLeastThreeCases) { EXPECT_GE(loadCases().size(), 3u); }

TEST(Golden, EveryCaseMatchesItsCommittedPng) {
    TempFolder folder;
    for (const GoldenCase& c : loadCases()) {
        SCOPED_TRACE(c.name);
        std::vector<std::string> args = {"capture", "-o", folder / (c.name + ".png")};
        args.insert(args.end(), c.args.begin(), c.args.end());
        const ProcessResult run = runRotlab(args);
        ASSERT_EQ(run.exitCode, 0) << run.err;
        const render::RgbaImage now = readPng(folder / (c.name + ".png"));
        const render::RgbaImage golden =
            readPng(std::string(ROTLAB_GOLDEN_DIR) + "/" + c.name + ".png");
        ASSERT_EQ(now.width, golden.width);
        ASSERT_EQ(now.height, golden.height);
        EXPECT_LE(render::testing::maxChannelDifference(now, golden), kChannelTolerance);
    }
}

}  // namespace
}  // namespace rotlab::testing
