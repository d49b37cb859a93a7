#include "ui/code_panel.h"

#include "math/code_snippet.h"
#include "math/power.h"
#include "ui/panel_style.h"

#include <string>

namespace rotlab::ui {

Quat snippetRotation(const AppState& state) {
    switch (state.snippet.source) {
        case SnippetSource::KeyA: return state.keyA.r;
        case SnippetSource::KeyB: return state.keyB.r;
        case SnippetSource::Interpolant: break;
    }
    return slerp(state.keyA.r, state.keyB.r, state.alpha, state.path);
}

void drawCodeSection(AppState& state) {
    if (!ImGui::CollapsingHeader("Copy as code")) return;
    constexpr SnippetLanguage kLanguages[] = {SnippetLanguage::Glm, SnippetLanguage::Eigen,
                                              SnippetLanguage::Scipy, SnippetLanguage::Threejs};
    constexpr const char* kNames[] = {"GLM", "Eigen", "SciPy", "three.js"};
    for (int i = 0; i < 4; ++i) {
        if (i > 0) ImGui::SameLine();
        if (ImGui::RadioButton(kNames[i], state.snippet.language == kLanguages[i]))
            state.snippet.language = kLanguages[i];
    }
    int source = static_cast<int>(state.snippet.source);
    ImGui::RadioButton("key A", &source, 0);
    ImGui::SameLine();
    ImGui::RadioButton("key B", &source, 1);
    ImGui::SameLine();
    ImGui::RadioButton("q(α)", &source, 2);
    state.snippet.source = static_cast<SnippetSource>(source);
    const std::string text = codeSnippet(snippetRotation(state), state.snippet.language);
    if (ImGui::Button("Copy code")) {
        ImGui::SetClipboardText(text.c_str());
        state.statusMessage = "copied the snippet to the clipboard";
    }
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kDimText, "%s", text.c_str());
    ImGui::PopTextWrapPos();
}

}  // namespace rotlab::ui
