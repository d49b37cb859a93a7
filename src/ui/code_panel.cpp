#include "ui/code_panel.h"

#include "math/code_snippet.h"
#include "math/power.h"
#include "sandbox/keyframes.h"
#include "sandbox/pane_view.h"
#include "ui/panel_style.h"

#include <algorithm>
#include <string>

namespace rotlab::ui {

Quat snippetRotation(const sandbox::AppState& state, const sandbox::KeyCurves& curves) {
    if (state.snippet.source == sandbox::SnippetSource::Key) {
        return state.keys[std::min(state.snippet.key, state.keys.size() - 1)].r;
    }
    return sandbox::paneQuatAt(state, curves, sandbox::clampTime(state, state.time));
}

void drawCodeSection(sandbox::AppState& state, sandbox::KeyCurveCache& curveCache) {
    if (!ImGui::CollapsingHeader("Copy as code")) return;
    constexpr SnippetLanguage kLanguages[] = {SnippetLanguage::Glm, SnippetLanguage::Eigen,
                                              SnippetLanguage::Scipy, SnippetLanguage::Threejs};
    constexpr const char* kNames[] = {"GLM", "Eigen", "SciPy", "three.js"};
    for (int i = 0; i < 4; ++i) {
        if (i > 0) ImGui::SameLine();
        if (ImGui::RadioButton(kNames[i], state.snippet.language == kLanguages[i]))
            state.snippet.language = kLanguages[i];
    }
    // Two keys: key A, key B or q(α). More: the selected key or q(T).
    const bool key = state.snippet.source == sandbox::SnippetSource::Key;
    if (state.keys.size() == 2) {
        if (ImGui::RadioButton("key A", key && state.snippet.key == 0)) {
            state.snippet = {state.snippet.language, sandbox::SnippetSource::Key, 0};
        }
        ImGui::SameLine();
        if (ImGui::RadioButton("key B", key && state.snippet.key == 1)) {
            state.snippet = {state.snippet.language, sandbox::SnippetSource::Key, 1};
        }
        ImGui::SameLine();
        if (ImGui::RadioButton("q(α)", !key)) state.snippet.source = sandbox::SnippetSource::Interpolant;
    } else {
        if (key) state.snippet.key = state.selectedKey;
        const std::string label = "key " + sandbox::keyName(state.selectedKey);
        if (ImGui::RadioButton(label.c_str(), key)) {
            state.snippet = {state.snippet.language, sandbox::SnippetSource::Key, state.selectedKey};
        }
        ImGui::SameLine();
        if (ImGui::RadioButton("q(T)", !key)) state.snippet.source = sandbox::SnippetSource::Interpolant;
    }
    const std::string text = codeSnippet(snippetRotation(state, curveCache.curves(state)), state.snippet.language);
    if (ImGui::Button("Copy code")) {
        ImGui::SetClipboardText(text.c_str());
        state.statusMessage = "copied the snippet to the clipboard";
    }
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kDimText, "%s", text.c_str());
    ImGui::PopTextWrapPos();
}

}  // namespace rotlab::ui
