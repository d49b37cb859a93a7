// The toolbar across the top: α (slider and typed entry), play/pause, speed, loop, ping-pong,
// the drag target and frame, font size, Help, Inspector, Formulas and the Demos menu — in the groups of
// sandbox::kToolbarGroups, which wrap where the layout says (sandbox/layout.h).
#include "ui/drag_style_ui.h"
#include "sandbox/formulas.h"
#include "ui/demo_card.h"
#include "sandbox/input.h"
#include "sandbox/keyframes.h"
#include "sandbox/pane_view.h"
#include "ui/panel_style.h"
#include "ui/panels.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace rotlab::ui {

namespace {

// Places the toolbar's groups: each begins on the same line as the last unless the layout's
// wrap says it starts a line, and each is measured against the width the layout assumed.
class ToolbarFlow {
public:
    ToolbarFlow(const sandbox::Layout& layout, std::vector<std::string>& overwide)
        : starts_(sandbox::toolbarLineStarts(layout.toolbar.width / ImGui::GetFontSize() -
                                    2.0 * ImGui::GetStyle().WindowPadding.x / ImGui::GetFontSize())),
          overwide_(overwide) {}

    void begin(sandbox::ToolbarGroup group) {
        index_ = static_cast<std::size_t>(group);
        if (!starts_[index_]) ImGui::SameLine();
        ImGui::BeginGroup();
    }
    void end() {
        ImGui::EndGroup();
        const float width = ImGui::GetItemRectSize().x / ImGui::GetFontSize();
        const double allowed = sandbox::kToolbarGroups[index_].widthFonts;
        if (width > allowed + 1e-3) {
            char what[96];
            std::snprintf(what, sizeof what, "##toolbar: group %zu is %.2f font sizes wide, laid out as %.2f",
                          index_, static_cast<double>(width), allowed);
            overwide_.emplace_back(what);
        }
    }

private:
    std::array<bool, sandbox::kToolbarGroups.size()> starts_;
    std::vector<std::string>& overwide_;
    std::size_t index_ = 0;
};

// Play/Pause and the α (or T) slider `sliderWidth` wide.
// `compact`: the button is a square ▶ / ‖ (the folded toolbar of a phone).
void drawPlayAndSlider(sandbox::AppState& state, float sliderWidth, bool compact = false) {
    const float font = ImGui::GetFontSize();
    const double zero = 0.0, one = 1.0;
    const bool playing = state.playback.playing;
    if (compact ? ImGui::Button(playing ? "‖##play" : "▶##play", {ImGui::GetFrameHeight(), 0.0f})
                : ImGui::Button(playing ? "Pause" : "Play", {5.0f * font, 0.0f})) {
        sandbox::togglePlayback(state);
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(sliderWidth);
    // α with two keys; the time T ∈ [0, N−1] with more (the same slider).
    const double end = sandbox::endTime(state);
    const bool twoKeys = state.keys.size() == 2;
    // With the keys' own times T is in seconds, and says so.
    ImGui::SliderScalar("##alpha", ImGuiDataType_Double, &state.time, &zero, twoKeys ? &one : &end,
                        twoKeys ? "α = %.3f" : sandbox::hasKeyTimes(state) ? "T = %.3f s" : "T = %.3f");
}

// One toolbar group's widgets (the Alpha group: Play, the slider and the typed entry).
void drawGroup(sandbox::ToolbarGroup group, sandbox::AppState& state, const sandbox::Layout& layout, const sandbox::DemoLibrary& demos) {
    const float font = ImGui::GetFontSize();
    const double zero = 0.0;
    switch (group) {
        case sandbox::ToolbarGroup::Alpha: {
            drawPlayAndSlider(state, 14.0f * font);
            ImGui::SameLine();
            ImGui::SetNextItemWidth(5.0f * font);
            const bool twoKeys = state.keys.size() == 2;
            if (ImGui::InputDouble(twoKeys ? "α##typed" : "T##typed", &state.time, 0.0, 0.0, "%.4f")) {
                state.time = sandbox::clampTime(state, state.time);
            }
            break;
        }
        case sandbox::ToolbarGroup::Speed: {
            ImGui::SetNextItemWidth(5.0f * font);
            const double maxSpeed = 4.0;
            // Keys (α) per second; with the keys' own times, seconds of the recording per
            // second: "1.00×" plays it in real time.
            const bool realTime = sandbox::hasKeyTimes(state);
            ImGui::SliderScalar("speed", ImGuiDataType_Double, &state.playback.speed, &zero,
                                &maxSpeed, realTime ? "%.2f×" : "%.2f/s");
            if (realTime && ImGui::IsItemHovered()) ImGui::SetTooltip("× real time (the keys' own seconds)");
            break;
        }
        case sandbox::ToolbarGroup::Loop: ImGui::Checkbox("loop", &state.playback.loop); break;
        case sandbox::ToolbarGroup::PingPong: ImGui::Checkbox("ping-pong", &state.playback.pingPong); break;
        case sandbox::ToolbarGroup::DragStyle: drawDragStyleControls(state); break;
        case sandbox::ToolbarGroup::S3: drawS3Toggle(state); break;
        case sandbox::ToolbarGroup::Target: {
            ImGui::TextUnformatted("drag:");
            ImGui::SameLine();
            const bool keyTarget = state.target == sandbox::DragTarget::Key;
            if (state.keys.size() == 2) {
                if (ImGui::RadioButton("A", keyTarget && state.selectedKey == 0)) sandbox::selectKeyTarget(state, 0);
                ImGui::SameLine();
                if (ImGui::RadioButton("B", keyTarget && state.selectedKey == 1)) sandbox::selectKeyTarget(state, 1);
            } else {  // the timeline selects which key
                const std::string label = "key " + sandbox::keyName(state.selectedKey);
                if (ImGui::RadioButton(label.c_str(), keyTarget)) sandbox::selectKeyTarget(state, state.selectedKey);
            }
            ImGui::SameLine();
            if (ImGui::RadioButton("Eye", state.target == sandbox::DragTarget::Eye)) state.target = sandbox::DragTarget::Eye;
            break;
        }
        case sandbox::ToolbarGroup::Frame: {
            // The frame is the auxiliary frame for moving a key; the eye always orbits the
            // origin with the swapped order, so while it is the target the choice does not apply.
            const bool frameApplies = sandbox::arcballFrameApplies(state);
            if (!frameApplies) ImGui::BeginDisabled();
            ImGui::TextUnformatted("frame:");
            ImGui::SameLine();
            if (ImGui::RadioButton("object-eye", state.frame == sandbox::ArcballFrame::ObjectEye)) {
                state.frame = sandbox::ArcballFrame::ObjectEye;
            }
            ImGui::SameLine();
            if (ImGui::RadioButton("world-eye", state.frame == sandbox::ArcballFrame::WorldEye)) {
                state.frame = sandbox::ArcballFrame::WorldEye;
            }
            if (!frameApplies) ImGui::EndDisabled();
            break;
        }
        case sandbox::ToolbarGroup::Font:
            ImGui::TextUnformatted("font");
            ImGui::SameLine();
            if (ImGui::Button("−")) state.fontSize = std::max(kMinFontSize, state.fontSize - 2.0f);
            ImGui::SameLine();
            ImGui::Text("%.0f", static_cast<double>(state.fontSize));
            ImGui::SameLine();
            if (ImGui::Button("+")) state.fontSize = std::min(kMaxFontSize, state.fontSize + 2.0f);
            break;
        case sandbox::ToolbarGroup::Help:
            if (ImGui::Button("Help")) state.showHelp = !state.showHelp;
            break;
        case sandbox::ToolbarGroup::Inspector:
            if (ImGui::Button("Inspector")) toggleInspector(state, layout);
            break;
        case sandbox::ToolbarGroup::Formulas:
            if (ImGui::Button("Formulas")) sandbox::toggleFormulas(state, layout);
            break;
        case sandbox::ToolbarGroup::Demos: drawDemosMenu(state, demos); break;
    }
}

// The folded toolbar: Play, the slider across the rest of the row, and a menu with every
// other group, one a line.
void drawFoldedToolbar(sandbox::AppState& state, const sandbox::Layout& layout, const sandbox::DemoLibrary& demos) {
    const ImGuiStyle& style = ImGui::GetStyle();
    const char* menu = "≡";
    const float menuWidth = buttonWidth(menu);
    // Play's label where the row has room for it and a slider of 12 font sizes, else ▶.
    const float font = ImGui::GetFontSize();
    const float room = ImGui::GetContentRegionAvail().x - menuWidth - 2.0f * style.ItemSpacing.x;
    const bool compact = room < 17.0f * font;
    const float playWidth = compact ? ImGui::GetFrameHeight() : 5.0f * font;
    drawPlayAndSlider(state, std::max(room - playWidth, 2.0f * font), compact);
    ImGui::SameLine();
    if (ImGui::Button(menu)) ImGui::OpenPopup("##toolbarmenu");
    if (ImGui::BeginPopup("##toolbarmenu")) {
        for (const sandbox::ToolbarGroupSpec& spec : sandbox::kToolbarGroups) {
            if (spec.group == sandbox::ToolbarGroup::Alpha) continue;
            drawGroup(spec.group, state, layout, demos);
        }
        ImGui::EndPopup();
    }
}

}  // namespace

std::vector<std::string> drawToolbar(sandbox::AppState& state, const sandbox::Layout& layout, const UiFonts& fonts,
                                     const sandbox::DemoLibrary& demos) {
    (void)fonts;
    std::vector<std::string> overwide;
    // The layout makes the toolbar as tall as its lines (two at most; past that it folds into
    // one row with a menu), up to 40% of the window; past that it scrolls rather than clip.
    if (beginPanel("##toolbar", layout.toolbar)) {
        if (layout.toolbarFolded) {
            drawFoldedToolbar(state, layout, demos);
        } else {
            ToolbarFlow flow(layout, overwide);
            for (const sandbox::ToolbarGroupSpec& spec : sandbox::kToolbarGroups) {
                flow.begin(spec.group);
                drawGroup(spec.group, state, layout, demos);
                flow.end();
            }
        }
    }
    ImGui::End();
    return overwide;
}

}  // namespace rotlab::ui
