// ui::Frame under OSMesa, in process: at every font size from 10 to 48 px, at 1600x900 and
// 1920x1080, with and without the inspector, no panel clips its content (what does not fit
// wraps, shrinks or scrolls), and the pane titles fit their panes.
#include "app/host_osmesa.h"
#include "app/state_file.h"
#include "ui/frame.h"
#include "ui/layout.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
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
    static std::vector<std::string> clippedAt(const Window& w, AppState state, bool drawCard = false) {
        host_->resize(w.width, w.height);
        FrameInput input;
        input.windowSize = {static_cast<double>(w.width), static_cast<double>(w.height)};
        input.framebufferWidth = w.width;
        input.framebufferHeight = w.height;
        input.drawCard = drawCard;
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

// The card's limits (app/state_file.h) keep its window's draw list within 16-bit indices
// whatever the font: Dear ImGui writes each text item as one run of vertices, so no vertex
// offset could split a longer one (a 25 KB text aborted the frame).
TEST_F(FrameFit, ACardAtEveryLimitKeepsItsDrawListWithin16BitIndices) {
    const auto words = [](std::size_t count) {
        std::string text;
        while (text.size() < count) text += "the quaternion power turns at constant speed ";
        return text.substr(0, count);
    };
    // Each string at its limit, and the text alone as the card's last item: the item at the
    // card's foot stays visible, and a visible wrapped item is drawn whole, however tall.
    const DemoCard cards[] = {
        {words(app::kMaxCardTitleBytes), words(app::kMaxCardTextBytes), words(app::kMaxCardClaimBytes)},
        {"t", words(app::kMaxCardTextBytes), ""},
        {"t", "", words(app::kMaxCardClaimBytes)},
    };
    for (const DemoCard& card : cards) {
        for (const Window w : {Window{1600, 900}, Window{1920, 1080}}) {
            for (const float font : {10.0f, 48.0f}) {
                AppState state;
                state.card = card;
                state.fontSize = font;
                clippedAt(w, state, /*drawCard=*/true);
                const ImDrawData* data = ImGui::GetDrawData();
                ASSERT_NE(data, nullptr);
                int largest = 0;
                for (int i = 0; i < data->CmdListsCount; ++i) {
                    largest = std::max(largest, data->CmdLists[i]->VtxBuffer.Size);
                    EXPECT_LT(data->CmdLists[i]->VtxBuffer.Size, 1 << 16)
                        << w.width << "x" << w.height << " font " << font;
                }
                if (card.title == "t" && !card.text.empty()) {
                    // 4 vertices a visible glyph (spaces have none): the text was drawn.
                    EXPECT_GT(largest, 4 * 3000) << w.width << "x" << w.height << " font " << font;
                }
            }
        }
    }
}

}  // namespace
}  // namespace rotlab::ui
