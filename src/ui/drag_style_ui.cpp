#include "ui/drag_style_ui.h"

#include "sandbox/pane_view.h"
#include "ui/panel_style.h"

#include <glm/geometric.hpp>
#include <numbers>

namespace rotlab::ui {

void toggleDragStyle(sandbox::AppState& state) {
    state.dragStyle = state.dragStyle == DragStyle::Arcball ? DragStyle::Trackball : DragStyle::Arcball;
}

namespace {

// A button that reads as one side of a switch: lit (the active button colour) when `on`.
bool switchButton(const char* label, bool on) {
    if (on) {
        ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4{1.0f, 1.0f, 1.0f, 1.0f});
    } else {
        ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_FrameBg));
        ImGui::PushStyleColor(ImGuiCol_Text, kDimText);
    }
    const bool pressed = ImGui::Button(label);
    ImGui::PopStyleColor(2);
    return pressed;
}

}  // namespace

void drawDragStyleControls(sandbox::AppState& state) {
    // A two-way switch, "arcball|trackball", the style in use lit (a group of sandbox::kToolbarGroups).
    ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, {0.0f, ImGui::GetStyle().ItemSpacing.y});
    if (switchButton(kDragStyleLabels[0], state.dragStyle == DragStyle::Arcball)) state.dragStyle = DragStyle::Arcball;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("T: the arcball, path independent");
    ImGui::SameLine();
    if (switchButton(kDragStyleLabels[1], state.dragStyle == DragStyle::Trackball))
        state.dragStyle = DragStyle::Trackball;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("T: the trackball, path dependent");
    ImGui::PopStyleVar();
}

void drawS3Toggle(sandbox::AppState& state) {
    if (switchButton(state.showS3 ? kS3ToggleLabels[1] : kS3ToggleLabels[0], state.showS3)) state.showS3 = !state.showS3;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("S: the unit quaternions, stereographically");
}

void drawConstraintControls(sandbox::AppState& state) {
    const float font = ImGui::GetFontSize();
    ImGui::TextUnformatted("axis");
    ImGui::SameLine();
    static constexpr const char* kAxes[] = {"free", "eye", "object"};
    static constexpr const char* kPicks[] = {"nearest", "x", "y", "z"};
    // The axes a drag pressed now would use (Shift, Ctrl held) or the drag in progress uses:
    // the box follows the keys; choosing in it sets the default for unmodified drags.
    const ImGuiIO& io = ImGui::GetIO();
    const sandbox::ConstraintAxes active = sandbox::activeConstraintAxes(state, io.KeyShift, io.KeyCtrl);
    int axes = static_cast<int>(active);
    ImGui::SetNextItemWidth(5.0f * font);
    if (ImGui::Combo("##axes", &axes, kAxes, 3)) state.constraintAxes = static_cast<sandbox::ConstraintAxes>(axes);
    ImGui::SameLine();
    int pick = static_cast<int>(state.constraintPick);
    ImGui::SetNextItemWidth(5.5f * font);
    if (ImGui::Combo("##pick", &pick, kPicks, 4)) state.constraintPick = static_cast<sandbox::ConstraintPick>(pick);
    ImGui::TextColored(kDimText, "Shift: eye axes, Ctrl: object");
}

void drawLoopReadout(const sandbox::AppState& state) {
    if (!state.drag) return;
    const ArcballDrag& d = state.drag->arcball;
    const bool arcball = d.style() == DragStyle::Arcball;
    ImGui::Text("%s: %.1f px from press", arcball ? "arcball" : "trackball", d.distanceFromPress());
    if (d.axis()) vecText("axis ", *d.axis());
    if (!d.loopClosed()) return;
    const double residual = signedAngleAbout(d.rotation(), d.v0());
    ImGui::TextColored(kGreenText, "back at the press point:");
    ImGui::Text("turn left about v0 %.3f°", shown(residual * kDegPerRad));
    ImGui::Text("enclosed area %.4f sr = %.3f°", shown(d.enclosedArea(), 5e-5),
                shown(d.enclosedArea() * kDegPerRad));
    ImGui::PushStyleColor(ImGuiCol_Text, kDimText);
    ImGui::TextWrapped(arcball ? "arcball: path independent, a closed loop leaves no turn"
                               : "trackball: a closed loop leaves its enclosed area as a turn");
    ImGui::PopStyleColor();
}

void drawConstraintCircle(ImDrawList* draw, const ScreenCircle& circle, const Vec3& axis, const Vec3& c0,
                          const Vec3& c1) {
    const Vec3 u = perpendicularTo(axis);
    const Vec3 w = glm::cross(axis, u);
    constexpr int kPoints = 64;
    ImVec2 previous{};
    bool previousFront = false;
    for (int i = 0; i <= kPoints; ++i) {
        const double t = 2.0 * std::numbers::pi * i / kPoints;
        const Vec3 v = std::cos(t) * u + std::sin(t) * w;
        const ImVec2 p = toImVec(circle.center + circle.radius * Vec2{v.x, -v.y});
        const bool front = v.z >= 0.0;
        if (i > 0) {
            const bool bright = front && previousFront;
            draw->AddLine(previous, p, bright ? kConstraintColour : (kConstraintColour & ~IM_COL32_A_MASK) | IM_COL32(0, 0, 0, 80),
                          bright ? 3.0f : 1.5f);
        }
        previous = p;
        previousFront = front;
    }
    // The projections c0, c1 of v0, v1: the points the constrained rotation carries, named.
    const float font = ImGui::GetFontSize();
    const char* names[] = {"c0", "c1"};
    for (int i = 0; i < 2; ++i) {
        const Vec3& c = i == 0 ? c0 : c1;
        const ImVec2 at = toImVec(circle.center + circle.radius * Vec2{c.x, -c.y});
        draw->AddCircleFilled(at, 5.0f, kConstraintColour, 12);
        draw->AddText({at.x + 6.0f, at.y - font - 2.0f}, kConstraintColour, names[i]);
    }
}

}  // namespace rotlab::ui
