// Capture and the window draw the same frame: the same state captured headless and
// screenshotted from the GLFW window under Xvfb (Mesa's llvmpipe through GLX) gives the same
// pixels, and a replayed drag gives the same state as the same drag done with xdotool.
#include "app/files/state_file.h"
#include "support/pixel_checks.h"
#include "support/run_process.h"
#include "support/temp_folder.h"

#include <gtest/gtest.h>

namespace rotlab::testing {
namespace {

// xvfb-run with a screen larger than the window's default 1600x900, running `script` in sh.
// In the sanitizer build LeakSanitizer is off for this side only (the window and X tools):
// Mesa's GLX driver, unloaded before exit, leaves strdup'd strings LSan cannot attribute to
// a module, so no suppression can name them. The capture side stays checked.
ProcessResult underXvfb(const std::string& script) {
    return runProcess("/usr/bin/xvfb-run", {"-a", "-s", "-screen 0 1920x1080x24", "/bin/sh", "-c", script},
                      {.environment = {"ASAN_OPTIONS=detect_leaks=0"}});
}

sandbox::AppState demoState() {
    sandbox::AppState state;
    state.keys[1].r = fromAxisAngle(glm::normalize(Vec3(0.3, 1.0, 0.6)), glm::radians(160.0));
    state.time = 0.5;
    return state;
}

// Identical, not merely close: both run the same frame code on llvmpipe. (The pointer is
// parked outside the window so no widget is hovered.)
TEST(WindowParity, CaptureEqualsTheWindowsScreenshotPixelForPixel) {
    TempFolder folder;
    app::saveStateFile(folder / "state.json", demoState());
    const ProcessResult window = underXvfb("xdotool mousemove 1910 1070 && " +
                                       std::string(ROTLAB_BINARY) + " --state " +
                                       (folder / "state.json") +
                                       " --frames 4 --screenshot " + (folder / "window.png"));
    ASSERT_EQ(window.exitCode, 0) << window.err;
    const ProcessResult capture = runRotlab({"capture", "-o", folder / "capture.png", "--state",
                                         folder / "state.json", "--size", "1600x900"});
    ASSERT_EQ(capture.exitCode, 0) << capture.err;
    const render::RgbaImage windowImage = readPng(folder / "window.png");
    const render::RgbaImage captureImage = readPng(folder / "capture.png");
    ASSERT_EQ(windowImage.width, captureImage.width);
    ASSERT_EQ(windowImage.height, captureImage.height);
    EXPECT_EQ(render::testing::maxChannelDifference(windowImage, captureImage), 0);
}

// The same press and path replayed by capture --input and done by xdotool in the window give
// the same last_drag and key B. The window may merge moves between frames; by path
// independence only the press and the last position matter.
TEST(WindowParity, ReplayedDragGivesTheWindowsLastDragAndKeys) {
    TempFolder folder;
    app::saveStateFile(folder / "state.json", demoState());
    const std::vector<std::pair<int, int>> path = {{990, 430}, {1005, 415}, {1030, 390},
                                                    {1060, 360}, {1080, 340}};
    std::string drag = "xdotool mousemove " + std::to_string(path[0].first) + " " +
                       std::to_string(path[0].second) + " && sleep 0.3 && xdotool mousedown 1";
    std::string script = "0 left press " + std::to_string(path[0].first) + " " +
                         std::to_string(path[0].second) + "\n";
    for (std::size_t i = 1; i < path.size(); ++i) {
        drag += " && sleep 0.1 && xdotool mousemove " + std::to_string(path[i].first) + " " +
                std::to_string(path[i].second);
        script += std::to_string(i) + " left move " + std::to_string(path[i].first) + " " +
                  std::to_string(path[i].second) + "\n";
    }
    drag += " && sleep 0.3 && xdotool mouseup 1 && sleep 0.3";
    script += std::to_string(path.size()) + " left release " +
              std::to_string(path.back().first) + " " + std::to_string(path.back().second) + "\n";
    writeFile(folder / "drag.input", script);

    const ProcessResult window = underXvfb(
        std::string(ROTLAB_BINARY) + " --state " + (folder / "state.json") + " --state-out " +
        (folder / "window.json") + " & pid=$!; sleep 1.5; " + drag + "; kill -TERM $pid; wait $pid");
    ASSERT_EQ(window.exitCode, 0) << window.err;
    const ProcessResult capture = runRotlab({"capture", "-o", folder / "capture.png", "--state",
                                         folder / "state.json", "--size", "1600x900", "--input",
                                         folder / "drag.input", "--state-out",
                                         folder / "capture.json"});
    ASSERT_EQ(capture.exitCode, 0) << capture.err;

    const sandbox::AppState fromWindow = app::loadStateFile(folder / "window.json");
    const sandbox::AppState fromCapture = app::loadStateFile(folder / "capture.json");
    ASSERT_TRUE(fromWindow.lastDrag.has_value());
    ASSERT_TRUE(fromCapture.lastDrag.has_value());
    constexpr double kTolerance = 1e-12;  // the same doubles through the same code
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(fromWindow.lastDrag->v0[i], fromCapture.lastDrag->v0[i], kTolerance);
        EXPECT_NEAR(fromWindow.lastDrag->v1[i], fromCapture.lastDrag->v1[i], kTolerance);
    }
    EXPECT_NEAR(fromWindow.lastDrag->quat.w, fromCapture.lastDrag->quat.w, kTolerance);
    EXPECT_NEAR(fromWindow.lastDrag->quat.x, fromCapture.lastDrag->quat.x, kTolerance);
    const Quat& a = fromWindow.keys[1].r;
    const Quat& b = fromCapture.keys[1].r;
    EXPECT_NEAR(std::abs(dot(a, b)), 1.0, kTolerance) << toString(a) << " vs " << toString(b);
    EXPECT_EQ(fromWindow.keys[0].r, fromCapture.keys[0].r);  // the target was key B only
    EXPECT_GT(angleBetween(fromCapture.keys[1].r, demoState().keys[1].r), 0.1);  // it did move
}

}  // namespace
}  // namespace rotlab::testing
