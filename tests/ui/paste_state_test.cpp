// A state pasted into a running window (Ctrl+V, the inspector's Paste JSON) goes through the
// state codec's one validation; a bad one shows the codec's message and leaves the current
// state exactly as it was.
#include "app/files/state_codec.h"
#include "ui/panels.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <string>

namespace {

using rotlab::sandbox::AppState;

std::string gClipboard;

class PasteState : public ::testing::Test {
protected:
    void SetUp() override {
        ImGui::CreateContext();
        ImGui::GetIO().GetClipboardTextFn = [](void*) { return gClipboard.c_str(); };
    }
    void TearDown() override { ImGui::DestroyContext(); }

    // Pastes `json` over a state that differs from the defaults; returns the state after.
    static AppState paste(const std::string& json, const AppState& before) {
        gClipboard = json;
        AppState state = before;
        rotlab::ui::pasteState(state, rotlab::app::stateFileCodec());
        return state;
    }
    static AppState someState() {
        AppState s;
        s.time = 0.25;
        s.fontSize = 22.0f;
        s.keys[0].r = rotlab::fromAxisAngle({1, 2, 3}, 0.7);
        return s;
    }
};

TEST_F(PasteState, ABadStateShowsTheMemberAndRangeAndKeepsTheCurrentState) {
    const AppState before = someState();
    for (const auto& [json, message] : std::vector<std::pair<std::string, std::string>>{
             {R"({"version": 1, "alpha": 2})", "paste: state: alpha: expected a number in [0, 1], got 2"},
             {R"({"version": 1, "alpha": 1e308})", "paste: state: alpha: expected a number in [0, 1]"},
             {R"({"version": 1, "font_size": 1000})", "paste: state: font_size: expected pixels in [10, 48]"},
             {R"({"version": 1, "keys": {"a": {"q": [0.5, 0.5, 0.5, 0.5]}}, "last_drag": {"v0": [0, 0, 0], "v1": [0, 0, 1], "quat": [1, 0, 0, 0]}})",
              "paste: state: last_drag.v0: expected a non-zero vector"},
             {R"({"version": 1, "target": "\u001b[2J"})", "paste: state: target: unknown value '\\x1b[2J'"},
             {R"({"version": 1, "alpha": 0.5, "alpha": 0.9})", "paste: state: alpha: given twice (each member may appear once)"},
             {R"({"version": 1, "card": {"title": ")" + std::string(30000, 'x') + R"("}})",
              "paste: state: card.title: too long: 30000 bytes (at most 256)"},
         }) {
        const AppState after = paste(json, before);
        EXPECT_EQ(after.statusMessage.rfind(message, 0), 0u) << after.statusMessage;
        EXPECT_EQ(after.statusMessage.find('\x1b'), std::string::npos);
        EXPECT_EQ(after.time, before.time);
        EXPECT_EQ(after.fontSize, before.fontSize);
        EXPECT_EQ(after.keys[0].r, before.keys[0].r);  // not even the valid member before the bad one
        EXPECT_EQ(after.lastDrag.has_value(), before.lastDrag.has_value());
    }
}

TEST_F(PasteState, AGoodStateReplacesTheCurrentOne) {
    const AppState after = paste(R"({"version": 1, "alpha": 0.75, "font_size": 30})", someState());
    EXPECT_EQ(after.time, 0.75);
    EXPECT_EQ(after.fontSize, 30.0f);
    EXPECT_EQ(after.statusMessage, "pasted a state from the clipboard");
}

}  // namespace
