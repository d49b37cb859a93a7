// The Help window (every shortcut of kShortcuts), the shortcuts themselves, and the state's
// copy/paste through the clipboard that Ctrl+C / Ctrl+V and the inspector's buttons share.
#include "ui/drag_style_ui.h"
#include "sandbox/formulas.h"
#include "sandbox/input.h"
#include "ui/panel_style.h"
#include "sandbox/keyframes.h"
#include "sandbox/pane_view.h"
#include "ui/panels.h"

#include <algorithm>
#include <string>

namespace rotlab::ui {

void toggleInspector(sandbox::AppState& state, const sandbox::Layout& layout) {
    if (layout.inspectorDrawer && state.inspector == sandbox::InspectorVisibility::Shown) {
        state.drawerOpen = !state.drawerOpen;
    } else if (state.inspector == sandbox::InspectorVisibility::Shown) {
        state.inspector = sandbox::InspectorVisibility::Hidden;
    } else {
        // Shown again: as a column where it fits, else as a drawer, open.
        state.inspector = sandbox::InspectorVisibility::Shown;
        state.drawerOpen = true;
    }
}

std::vector<Shortcut> helpShortcuts() { return {kShortcuts.begin(), kShortcuts.end()}; }

void drawHelp(sandbox::AppState& state, const UiFonts& fonts) {
    if (!state.showHelp) return;
    const float font = ImGui::GetFontSize();
    ImGui::SetNextWindowPos({4.0f * font, 6.0f * font}, ImGuiCond_FirstUseEver);
    // Always sized to its table, whatever the font size (imgui.ini keeps only its position).
    if (ImGui::Begin("Help", &state.showHelp, ImGuiWindowFlags_AlwaysAutoResize)) {
        if (fonts.title) ImGui::PushFont(fonts.title);
        ImGui::TextUnformatted("Shortcuts");
        if (fonts.title) ImGui::PopFont();
        if (ImGui::BeginTable("##shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                                    ImGuiTableFlags_SizingFixedFit)) {
            auto rows = [](const auto& shortcuts) {
                for (const Shortcut& s : shortcuts) {
                    ImGui::TableNextRow();
                    ImGui::TableNextColumn();
                    ImGui::TextUnformatted(s.keys.data(), s.keys.data() + s.keys.size());
                    ImGui::TableNextColumn();
                    ImGui::TextUnformatted(s.action.data(), s.action.data() + s.action.size());
                }
            };
            rows(helpShortcuts());
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

void copyState(sandbox::AppState& state, const sandbox::StateCodec& codec) {
    if (!codec.serialize) return;
    ImGui::SetClipboardText(codec.serialize(state).c_str());
    state.statusMessage = "copied the state to the clipboard";
}

void pasteState(sandbox::AppState& state, const sandbox::StateCodec& codec) {
    if (!codec.parse) return;
    const char* text = ImGui::GetClipboardText();
    if (text == nullptr || *text == '\0') {
        state.statusMessage = "paste: the clipboard is empty";
        return;
    }
    try {
        sandbox::AppState pasted = codec.parse(text, state);
        pasted.drag.reset();
        pasted.showHelp = state.showHelp;
        pasted.statusMessage = "pasted a state from the clipboard";
        state = std::move(pasted);
    } catch (const std::exception& e) {
        state.statusMessage = std::string("paste: ") + e.what();
    }
}

void handleShortcuts(sandbox::AppState& state, const sandbox::StateCodec& codec, const sandbox::Layout& layout) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput) return;
    if (io.KeyCtrl) {
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_C), false)) copyState(state, codec);
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_V), false)) pasteState(state, codec);
        return;
    }
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete), false)) sandbox::deleteSelectedKey(state);
    for (const ImWchar c : io.InputQueueCharacters) {
        switch (c) {
            case ' ': sandbox::togglePlayback(state); break;
            case 'a': case 'A': sandbox::selectKeyTarget(state, 0); break;
            case 'b': case 'B': sandbox::selectKeyTarget(state, 1); break;
            case 'e': case 'E': state.target = sandbox::DragTarget::Eye; break;
            case 'k': case 'K': sandbox::addKeyAtCurrentPose(state); break;
            case 'f': case 'F': state.eye = sandbox::framingEye(state); break;
            case 'w': case 'W':
                state.frame = state.frame == sandbox::ArcballFrame::ObjectEye ? sandbox::ArcballFrame::WorldEye
                                                                     : sandbox::ArcballFrame::ObjectEye;
                break;
            case 'p': case 'P':
                state.path = state.path == PowerPath::Long ? PowerPath::Short : PowerPath::Long;
                break;
            case '+': case '=': state.fontSize = std::min(kMaxFontSize, state.fontSize + 2.0f); break;
            case '-': case '_': state.fontSize = std::max(kMinFontSize, state.fontSize - 2.0f); break;
            case 'h': case 'H': case '?': state.showHelp = !state.showHelp; break;
            case 'i': case 'I': toggleInspector(state, layout); break;
            case 'm': case 'M': sandbox::toggleFormulas(state, layout); break;
            case 'g': case 'G': state.showGimbalRings = !state.showGimbalRings; break;
            case 't': case 'T': toggleDragStyle(state); break;
            case 's': case 'S': state.showS3 = !state.showS3; break;
            default: break;
        }
    }
}

}  // namespace rotlab::ui
