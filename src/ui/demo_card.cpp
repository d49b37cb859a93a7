// The Demos menu (in the toolbar), the demo's card over the panes, and the keys that step
// through the demos (a presenter's remote sends Page Up / Page Down).
#include "ui/demo_card.h"

#include "ui/panel_style.h"

#include <algorithm>
#include <string>

namespace rotlab::ui {

namespace {
// A title narrower than this many font sizes beside the card's boxes goes under them instead.
constexpr float kTitleBesideBoxesFonts = 14.0f;
}  // namespace

void drawDemosMenu(sandbox::AppState& state, const sandbox::DemoLibrary& demos) {
    if (demos.entries.empty()) return;
    if (ImGui::Button("Demos ▾")) ImGui::OpenPopup("##demos");
    if (ImGui::BeginPopup("##demos")) {
        if (demos.openKeys) {
            if (ImGui::Selectable("Open keys… (TUM, EuRoC, KITTI, CSV)")) demos.openKeys();
            ImGui::Separator();
        }
        for (std::size_t i = 0; i < demos.entries.size(); ++i) {
            const sandbox::DemoMenuEntry& entry = demos.entries[i];
            ImGui::PushID(static_cast<int>(i));
            if (ImGui::Selectable(sandbox::demoMenuLabel(entry, state).c_str(), entry.name == state.demo)) {
                sandbox::openDemo(state, demos, entry.name);
            }
            ImGui::PopID();
        }
        ImGui::Separator();
        if (state.demo.empty()) ImGui::BeginDisabled();
        if (ImGui::Selectable("Restart the open demo from its start")) sandbox::restartDemo(state, demos);
        if (state.demo.empty()) ImGui::EndDisabled();
        ImGui::TextColored(kDimText, "← / → or Page Up / Page Down: previous / next");
        ImGui::EndPopup();
    }
}

void drawDemoCard(sandbox::AppState& state, const sandbox::Layout& layout, const UiFonts& fonts, const sandbox::DemoLibrary& demos) {
    if (!state.card) return;
    const Viewport& place = layout.card;
    if (place.width <= 0.0 || place.height <= 0.0) return;
    const ImGuiStyle& style = ImGui::GetStyle();
    const float wrap = toFloat(place.width);  // the text's width
    // Wide: in the inspector's column, anchored to its foot. Otherwise over the numbers,
    // anchored top-left. Either way the 3D views (and their trails) stay clear. Never taller
    // than its place: a longer text scrolls inside the card.
    if (layout.cardAnchoredBottom) {
        ImGui::SetNextWindowPos({toFloat(place.x), toFloat(place.y + place.height)}, ImGuiCond_Always,
                                {0.0f, 1.0f});
    } else {
        ImGui::SetNextWindowPos({toFloat(place.x), toFloat(place.y)}, ImGuiCond_Always);
    }
    ImGui::SetNextWindowSizeConstraints(
        {0.0f, 0.0f}, {wrap + 2.0f * style.WindowPadding.x + style.ScrollbarSize, toFloat(place.height)});
    bool open = true;
    const ImGuiWindowFlags flags =
        ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
        ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing;
    if (ImGui::Begin("##demo_card", nullptr, flags)) {
        const ImVec2 start = ImGui::GetCursorPos();
        // The close box at the top right, the fold box left of it, Restart left of that (when
        // the card is a demo's); the title wraps short of them, or, in a card too narrow to
        // leave the title kTitleBesideBoxesFonts beside them, under them at the full width.
        const float box = ImGui::GetFrameHeight();
        const bool restart = !state.demo.empty() && static_cast<bool>(demos.load);
        const float restartWidth =
            restart ? buttonWidth("Restart") + style.ItemSpacing.x : 0.0f;
        const float boxes = 2.0f * box + style.ItemSpacing.x + restartWidth;
        const bool titleUnderBoxes = wrap - boxes < kTitleBesideBoxesFonts * ImGui::GetFontSize();
        ImGui::SetCursorPos({start.x + wrap - boxes, start.y});
        if (restart) {
            bool restarted = false;
            if (ImGui::SmallButton("Restart")) restarted = true;
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("the demo from its start (Reset: the sandbox's default keys)");
            ImGui::SameLine();
            if (restarted) {
                sandbox::restartDemo(state, demos);
                if (!state.card) {
                    ImGui::End();
                    return;
                }
            }
        }
        if (ImGui::SmallButton(state.cardFolded ? "▸" : "▾")) state.cardFolded = !state.cardFolded;
        ImGui::SameLine();
        if (ImGui::SmallButton("×")) open = false;
        if (!titleUnderBoxes) ImGui::SetCursorPos(start);  // else on the line under the boxes
        ImGui::PushTextWrapPos(titleUnderBoxes ? start.x + wrap : start.x + wrap - boxes - style.ItemSpacing.x);
        if (fonts.title) ImGui::PushFont(fonts.title);
        ImGui::TextUnformatted(state.card->title.c_str());
        if (fonts.title) ImGui::PopFont();
        ImGui::PopTextWrapPos();
        if (!state.cardFolded) {
            ImGui::PushTextWrapPos(start.x + wrap);
            // Numbers kept whole across the wrap (cardTextKeepingNumbersWhole).
            if (!state.card->text.empty())
                ImGui::TextUnformatted(sandbox::cardTextKeepingNumbersWhole(state.card->text).c_str());
            if (!state.card->claim.empty()) {
                ImGui::PushStyleColor(ImGuiCol_Text, kGreenText);
                ImGui::TextUnformatted(sandbox::cardTextKeepingNumbersWhole("Shows: " + state.card->claim).c_str());
                ImGui::PopStyleColor();
            }
            ImGui::PopTextWrapPos();
        }
    }
    ImGui::End();
    if (!open) state.card.reset();
}

void handleDemoKeys(sandbox::AppState& state, const sandbox::DemoLibrary& demos) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput || io.KeyCtrl || io.KeyAlt || io.KeyShift || io.KeySuper) return;
    const auto pressed = [](ImGuiKey key) {
        return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key), false);
    };
    int step = 0;
    if (pressed(ImGuiKey_RightArrow) || pressed(ImGuiKey_PageDown)) ++step;
    if (pressed(ImGuiKey_LeftArrow) || pressed(ImGuiKey_PageUp)) --step;
    if (const auto next = sandbox::steppedDemo(demos.entries, state.demo, step)) {
        sandbox::openDemo(state, demos, demos.entries[*next].name);
    }
}

}  // namespace rotlab::ui
