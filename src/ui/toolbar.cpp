// The toolbar across the top: α (slider and typed entry), play/pause, speed, loop, ping-pong,
// the drag target and frame, font size, Help and Inspector, and the Demos menu.
#include "ui/demo_card.h"
#include "ui/input.h"
#include "ui/panel_style.h"
#include "ui/panels.h"

#include <algorithm>

namespace rotlab::ui {

void drawToolbar(AppState& state, const Layout& layout, const UiFonts& fonts,
                 const DemoLibrary& demos) {
    (void)fonts;
    if (beginPanel("##toolbar", layout.toolbar, ImGuiWindowFlags_NoScrollbar)) {
        const float font = ImGui::GetFontSize();
        if (ImGui::Button(state.playback.playing ? "Pause" : "Play", {5.0f * font, 0.0f})) {
            togglePlayback(state);
        }
        ImGui::SameLine();
        ImGui::SetNextItemWidth(14.0f * font);
        const double zero = 0.0, one = 1.0;
        ImGui::SliderScalar("##alpha", ImGuiDataType_Double, &state.alpha, &zero, &one,
                            "α = %.3f");
        ImGui::SameLine();
        ImGui::SetNextItemWidth(5.0f * font);
        if (ImGui::InputDouble("α##typed", &state.alpha, 0.0, 0.0, "%.4f")) {
            state.alpha = std::clamp(state.alpha, 0.0, 1.0);
        }
        sameLineIfFits(9.0f * font);
        ImGui::SetNextItemWidth(5.0f * font);
        const double maxSpeed = 4.0;
        ImGui::SliderScalar("speed", ImGuiDataType_Double, &state.playback.speed, &zero,
                            &maxSpeed, "%.2f/s");
        sameLineIfFits(4.0f * font);
        ImGui::Checkbox("loop", &state.playback.loop);
        sameLineIfFits(6.0f * font);
        ImGui::Checkbox("ping-pong", &state.playback.pingPong);

        if (!demos.entries.empty()) {
            drawDemosMenu(state, demos);
            ImGui::SameLine();
        }
        ImGui::TextUnformatted("drag:");
        ImGui::SameLine();
        if (ImGui::RadioButton("A", state.target == DragTarget::KeyA)) state.target = DragTarget::KeyA;
        ImGui::SameLine();
        if (ImGui::RadioButton("B", state.target == DragTarget::KeyB)) state.target = DragTarget::KeyB;
        ImGui::SameLine();
        if (ImGui::RadioButton("Eye", state.target == DragTarget::Eye)) state.target = DragTarget::Eye;
        sameLineIfFits(20.0f * font);
        ImGui::TextUnformatted("  frame:");
        ImGui::SameLine();
        if (ImGui::RadioButton("object-eye", state.frame == ArcballFrame::ObjectEye)) {
            state.frame = ArcballFrame::ObjectEye;
        }
        ImGui::SameLine();
        if (ImGui::RadioButton("world-eye", state.frame == ArcballFrame::WorldEye)) {
            state.frame = ArcballFrame::WorldEye;
        }
        sameLineIfFits(12.0f * font);
        ImGui::TextUnformatted("  font");
        ImGui::SameLine();
        if (ImGui::Button("−")) state.fontSize = std::max(kMinFontSize, state.fontSize - 2.0f);
        ImGui::SameLine();
        ImGui::Text("%.0f", static_cast<double>(state.fontSize));
        ImGui::SameLine();
        if (ImGui::Button("+")) state.fontSize = std::min(kMaxFontSize, state.fontSize + 2.0f);
        sameLineIfFits(4.0f * font);
        if (ImGui::Button("Help")) state.showHelp = !state.showHelp;
        sameLineIfFits(6.0f * font);
        if (ImGui::Button("Inspector")) toggleInspector(state);
    }
    ImGui::End();
}

}  // namespace rotlab::ui
