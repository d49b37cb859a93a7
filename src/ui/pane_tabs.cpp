// The pane tabs of a narrow layout (a phone, a portrait tablet): one pane at a time, chosen
// here — Matrix · Euler · Quaternion · S³ (the quaternion pane showing the S³ view).
#include "ui/panel_style.h"
#include "ui/panels.h"

#include <array>

namespace rotlab::ui {

namespace {

struct PaneTab {
    const char* label;
    const char* shortLabel;  // when the label does not fit its share of the strip
    sandbox::PaneKind pane;
    bool s3;
};
constexpr std::array<PaneTab, 4> kPaneTabs = {{
    {"Matrix", "M", sandbox::PaneKind::MatrixLerp, false},
    {"Euler", "E", sandbox::PaneKind::EulerLerp, false},
    {"Quaternion", "Quat", sandbox::PaneKind::QuatPower, false},
    {"S³", "S³", sandbox::PaneKind::QuatPower, true},
}};

}  // namespace

void drawPaneTabs(sandbox::AppState& state, const sandbox::Layout& layout) {
    if (layout.tabs.height <= 0.0) return;
    if (beginPanel("##tabs", layout.tabs, ImGuiWindowFlags_NoScrollbar)) {
        const ImGuiStyle& style = ImGui::GetStyle();
        const float spacing = style.ItemSpacing.x;
        const float width =
            (ImGui::GetContentRegionAvail().x - spacing * (kPaneTabs.size() - 1)) / kPaneTabs.size();
        for (std::size_t i = 0; i < kPaneTabs.size(); ++i) {
            const PaneTab& tab = kPaneTabs[i];
            if (i > 0) ImGui::SameLine();
            const bool selected = state.shownPane == tab.pane && state.showS3 == tab.s3;
            const bool fits = buttonWidth(tab.label) <= width;
            ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetColorU32(selected ? ImGuiCol_ButtonActive
                                                                               : ImGuiCol_FrameBg));
            ImGui::PushID(static_cast<int>(i));
            if (ImGui::Button(fits ? tab.label : tab.shortLabel, {width, 0.0f})) {
                state.shownPane = tab.pane;
                state.showS3 = tab.s3;
            }
            ImGui::PopID();
            ImGui::PopStyleColor();
        }
    }
    ImGui::End();
}

}  // namespace rotlab::ui
