// `rotlab capture --demo`, `rotlab --list-demos` as a user runs them: every demo renders
// headless with its card, its state is the loader's, and a bad demo file is one line, exit 2.
#include "app/files/demo.h"
#include "app/files/state_file.h"
#include "support/pixel_checks.h"
#include "support/run_process.h"
#include "support/temp_folder.h"
#include "sandbox/layout.h"

#include <gtest/gtest.h>

#include <sstream>

namespace rotlab::app {
// gtest prints a parameter by its name.
inline void PrintTo(const DemoInfo& info, std::ostream* os) {
    *os << info.name;
}
}  // namespace rotlab::app

namespace rotlab::testing {
namespace {

// The scene's background (render::kSceneBackground) as the PNG holds it.
bool isBackground(const render::RgbaImage& image, int x, int y) {
    const render::Rgba p = image.pixel(x, y);
    return std::abs(p.r - 28) <= 3 && std::abs(p.g - 31) <= 3 && std::abs(p.b - 36) <= 3;
}

// One test per built-in demo (ctest runs them in parallel).
class EveryDemo : public ::testing::TestWithParam<app::DemoInfo> {};

TEST_P(EveryDemo, RendersHeadlessWithItsCardAndTheLoadersState) {
    const TempFolder folder;
    {
        const app::DemoInfo& info = GetParam();
        const std::string png = folder / (info.name + ".png");
        const std::string state = folder / (info.name + ".json");
        // Small and at font 10, so ten captures stay quick (the demo's replay does not depend
        // on the size: the loader replays it in its reference window).
        const ProcessResult run = runRotlab({"capture", "--demo", info.name, "-o", png, "--state-out",
                                         state, "--size", "800x450", "--font-size", "10"});
        ASSERT_EQ(run.exitCode, 0) << run.err;
        EXPECT_EQ(run.err, "");
        const render::RgbaImage image = readPng(png);
        ASSERT_EQ(image.width, 800);
        ASSERT_EQ(image.height, 450);
        // The card sits at the foot of the inspector's column (the layout's card place): its
        // opaque background differs from the scene's along a row just inside its foot.
        const sandbox::Layout layout = sandbox::computeLayout({800.0, 450.0}, 10.0f);
        const Viewport& place = layout.card;
        ASSERT_TRUE(layout.cardAnchoredBottom);
        const int row = static_cast<int>(place.y + place.height) - 4;
        int card = 0, samples = 0;
        for (int x = static_cast<int>(place.x) + 5; x < static_cast<int>(place.x + place.width) - 5; x += 10, ++samples)
            card += isBackground(image, x, row) ? 0 : 1;
        EXPECT_GE(samples, 15);
        EXPECT_EQ(card, samples) << "the card is drawn along row " << row;
        // The capture's state is the loader's: the hosts share loadDemo.
        const sandbox::AppState saved = app::loadStateFile(state);
        const sandbox::AppState loaded = app::loadDemo(info.name).state;
        EXPECT_EQ(saved.keys[0].r, loaded.keys[0].r);
        EXPECT_EQ(saved.keys[1].r, loaded.keys[1].r);
        EXPECT_EQ(saved.keys[1].t, loaded.keys[1].t);
        EXPECT_EQ(saved.eye.r, loaded.eye.r);
        EXPECT_EQ(saved.eye.t, loaded.eye.t);
        EXPECT_EQ(saved.time, loaded.time);
        EXPECT_EQ(saved.path, loaded.path);
        EXPECT_EQ(saved.lastDrag.has_value(), loaded.lastDrag.has_value());
    }
}

INSTANTIATE_TEST_SUITE_P(Capture, EveryDemo, ::testing::ValuesIn(app::listDemos()),
                         [](const ::testing::TestParamInfo<app::DemoInfo>& param) {
                             std::string name = param.param.name;
                             for (char& c : name) c = c == '-' ? '_' : c;
                             return name;
                         });

TEST(DemoCapture, ListDemosPrintsEachNameAndTitleOnALine) {
    const ProcessResult run = runRotlab({"--list-demos"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    std::istringstream lines(run.out);
    std::string line;
    for (const app::DemoInfo& info : app::listDemos()) {
        ASSERT_TRUE(std::getline(lines, line));
        EXPECT_EQ(line.rfind(info.name + " ", 0), 0u) << line;
        EXPECT_EQ(line.substr(line.size() - info.title.size()), info.title) << line;
    }
    EXPECT_FALSE(std::getline(lines, line)) << "one line per demo";
}

TEST(DemoCapture, AOnePaneCropOfADemoIsThePictureOfItsStateWithoutTheCard) {
    // The card spans the panes from the first: a crop of the Euler pane showed half of it.
    // Cropped, the demo's picture is its state's (saved by --state-out), card left out.
    const TempFolder folder;
    const std::string state = folder / "state.json";
    const std::vector<std::string> common{"--pane", "euler", "--size", "800x450", "--font-size", "10"};
    std::vector<std::string> demo{"capture", "--demo", "gimbal-rings", "-o", folder / "demo.png",
                                  "--state-out", state};
    demo.insert(demo.end(), common.begin(), common.end());
    ProcessResult run = runRotlab(demo);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    std::vector<std::string> plain{"capture", "--state", state, "-o", folder / "plain.png"};
    plain.insert(plain.end(), common.begin(), common.end());
    run = runRotlab(plain);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(readFile(folder / "demo.png") == readFile(folder / "plain.png"))
        << "the cropped demo differs from its state's picture";
}

TEST(DemoCapture, ABadDemoFileIsOneLineNamingTheFileAndNoPng) {
    const TempFolder folder;
    const std::string demo = folder / "bad.json";
    writeFile(demo, R"({"version": 1, "card": {"title": "x", "claim": 7}})");
    const ProcessResult run = runRotlab({"capture", "--demo", demo, "-o", folder / "out.png"});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_EQ(run.err,
              "rotlab: demo file '" + demo + "': card.claim: expected a string, got a number\n");
    EXPECT_EQ(folder.files(), std::vector<std::string>{"bad.json"});
}

TEST(DemoCapture, AnUnknownDemoOrDemoWithStateIsOneLineExit2) {
    const TempFolder folder;
    ProcessResult run = runRotlab({"capture", "--demo", "nope", "-o", folder / "out.png"});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_EQ(run.err.rfind("rotlab: unknown demo 'nope'", 0), 0u) << run.err;
    run =
        runRotlab({"capture", "--demo", "long-way", "--state", "x.json", "-o", folder / "out.png"});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.err.find("exclude each other"), std::string::npos) << run.err;
    EXPECT_TRUE(folder.files().empty());
}

}  // namespace
}  // namespace rotlab::testing
