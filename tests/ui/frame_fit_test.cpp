// ui::Frame under OSMesa, in process: at every font size from 10 to 48 px, at 1600x900 and
// 1920x1080, with and without the inspector, no panel clips its content (what does not fit
// wraps, shrinks or scrolls), and the pane titles fit their panes.
#include "app/host_osmesa.h"
#include "render/scene.h"
#include "ui/frame.h"
#include "ui/layout.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>
#include <cstdlib>
#include <iterator>
#include <string>
#include <vector>

namespace rotlab::ui {
namespace {

struct Window {
    int width, height;
};

// One OSMesa context, one Dear ImGui context and one Frame for the whole sweep.
class FrameFit : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        host_ = new app::OsMesaHost(1920, 1080);
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;
        frame_ = new Frame();
    }
    static void TearDownTestSuite() {
        delete frame_;
        ImGui::DestroyContext();
        delete host_;
    }

    // Runs the frame until it settles (as capture does: four frames size a window and its
    // scrollbars, app/capture.cpp) and returns what clipped.
    static std::vector<std::string> clippedAt(const Window& w, AppState state) {
        host_->resize(w.width, w.height);
        FrameInput input;
        input.windowSize = {static_cast<double>(w.width), static_cast<double>(w.height)};
        input.framebufferWidth = w.width;
        input.framebufferHeight = w.height;
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = {static_cast<float>(w.width), static_cast<float>(w.height)};
        io.DeltaTime = 1.0f / 60.0f;
        for (int i = 0; i < 5; ++i) frame_->run(state, input);
        return frame_->clippedPanels();
    }

    static app::OsMesaHost* host_;
    static Frame* frame_;
};
app::OsMesaHost* FrameFit::host_ = nullptr;
Frame* FrameFit::frame_ = nullptr;

std::string joined(const std::vector<std::string>& lines) {
    std::string all;
    for (const std::string& line : lines) all += "\n  " + line;
    return all;
}

TEST_F(FrameFit, NoPanelClipsFromFont10To48AtBothSizesWithAndWithoutTheInspector) {
    for (const Window w : {Window{1600, 900}, Window{1920, 1080}}) {
        for (const InspectorVisibility inspector :
             {InspectorVisibility::Shown, InspectorVisibility::Hidden}) {
            for (float font = 10.0f; font <= 48.0f; font += 2.0f) {
                AppState state;
                state.fontSize = font;
                state.inspector = inspector;
                state.showFormulas = true;
                const std::vector<std::string> clipped = clippedAt(w, state);
                EXPECT_TRUE(clipped.empty())
                    << w.width << "x" << w.height << " font " << font
                    << (inspector == InspectorVisibility::Shown ? " inspector" : " no inspector")
                    << joined(clipped);
            }
        }
    }
}

TEST_F(FrameFit, WithFiveKeysTheTimelineAndEveryPanelFitFromFont10To48) {
    for (float font = 10.0f; font <= 48.0f; font += 6.0f) {
        AppState state;
        state.keys.resize(5);  // the timeline strip appears under the toolbar
        state.time = 2.5;
        state.selectedKey = 4;
        state.fontSize = font;
        const std::vector<std::string> clipped = clippedAt(Window{1600, 900}, state);
        EXPECT_TRUE(clipped.empty()) << "font " << font << joined(clipped);
    }
}

// How many pixels of `rect` differ from the background the frame clears to: a panel that drew
// its widgets and text has hundreds, a panel that drew nothing has none.
int drawnPixels(const render::RgbaView& pixels, const Viewport& rect) {
    const auto channel = [](float v) { return static_cast<int>(std::lround(v * 255.0f)); };
    const int r = channel(render::kSceneBackground.r), g = channel(render::kSceneBackground.g),
              b = channel(render::kSceneBackground.b);
    int drawn = 0;
    for (int y = static_cast<int>(rect.y); y < static_cast<int>(rect.y + rect.height); ++y) {
        for (int x = static_cast<int>(rect.x); x < static_cast<int>(rect.x + rect.width); ++x) {
            const render::Rgba p = pixels.pixel(x, y);
            drawn += std::abs(p.r - r) + std::abs(p.g - g) + std::abs(p.b - b) > 6;
        }
    }
    return drawn;
}

// Font + and − as a lecturer presses them, one state throughout: each change rebuilds the font
// atlas between frames, and after every one of them each panel is drawn again (a rebuild once
// left the backend's buffers without storage, and every panel drew nothing from then on).
TEST_F(FrameFit, EveryPanelIsDrawnAfterEachOfTwelveFontChangesUpAndDown) {
    const Window w{1600, 900};
    AppState state;
    const float steps[] = {+2, +2, +2, -2, -2, -2, -2, -2, +2, +2, +2, -2};
    for (std::size_t i = 0; i < std::size(steps); ++i) {
        state.fontSize += steps[i];
        clippedAt(w, state);
        const render::RgbaView pixels = host_->finishedPixels();
        const Layout layout = computeLayout({1600.0, 900.0}, state);
        const std::string when = "after change " + std::to_string(i + 1) + " (font " +
                                 std::to_string(static_cast<int>(state.fontSize)) + ")";
        EXPECT_GT(drawnPixels(pixels, layout.toolbar), 500) << "toolbar " << when;
        EXPECT_GT(drawnPixels(pixels, layout.inspector), 500) << "inspector " << when;
        for (const Viewport& numbers : layout.numbers) {
            EXPECT_GT(drawnPixels(pixels, numbers), 500) << "numbers panel " << when;
        }
    }
}

}  // namespace
}  // namespace rotlab::ui
