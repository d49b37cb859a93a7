#include "ui/panel_style.h"

namespace rotlab::ui {

bool beginPanel(const char* name, const Viewport& rect, ImGuiWindowFlags extra) {
    ImGui::SetNextWindowPos({toFloat(rect.x), toFloat(rect.y)});
    ImGui::SetNextWindowSize({toFloat(rect.width), toFloat(rect.height)});
    return ImGui::Begin(name, nullptr, kFixedPanel | extra);
}

void sameLineIfFits(float width) {
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    ImGui::SameLine();
    if (ImGui::GetCursorScreenPos().x + width > right) ImGui::NewLine();
}

void quatText(const char* label, const Quat& q) {
    ImGui::Text("%s[%6.3f %6.3f %6.3f %6.3f]", label, shown(q.w), shown(q.x), shown(q.y),
                shown(q.z));
}

void vecText(const char* label, const Vec3& v) {
    ImGui::Text("%s(%6.3f %6.3f %6.3f)", label, shown(v.x), shown(v.y), shown(v.z));
}

}  // namespace rotlab::ui
