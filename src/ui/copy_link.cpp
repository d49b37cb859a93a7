#include "ui/copy_link.h"

#include <imgui.h>

namespace rotlab::ui {

void drawCopyLinkButton(AppState& state, const StateCodec& codec) {
    if (!codec.copyLink || state.inspector == InspectorVisibility::Hidden) return;
    // Begin on a window already begun this frame appends to it (the inspector, ui/panels.cpp).
    if (ImGui::Begin("##inspector")) {
        if (ImGui::Button("Copy link")) {
            codec.copyLink(state);
            state.statusMessage = "copied a link to this state";
        }
    }
    ImGui::End();
}

}  // namespace rotlab::ui
