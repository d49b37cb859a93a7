// The inspector column: the arcball drag readout, key A and key B editors, and the state's
// copy/paste and reset.
#include "ui/code_panel.h"
#include "ui/drag_style_ui.h"
#include "sandbox/formulas.h"
#include "sandbox/keyframes.h"
#include "ui/panel_style.h"
#include "ui/panels.h"
#include "sandbox/pane_view.h"

#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <string>

namespace rotlab::ui {

namespace {

// DragScalarN over `values` without "-0.000": the widget is shown each value rounded to 0 when
// it is below half the format's last digit (`halfUlp`); on an edit, the components the user
// did not touch keep their exact values (so editing one never rounds the others).
bool dragDoubles(const char* label, double* values, int count, float speed, const char* format,
                 double halfUlp) {
    double seen[4], edited[4];
    for (int i = 0; i < count; ++i) seen[i] = edited[i] = shown(values[i], halfUlp);
    if (!ImGui::DragScalarN(label, ImGuiDataType_Double, edited, count, speed, nullptr, nullptr,
                            format)) {
        return false;
    }
    for (int i = 0; i < count; ++i) {
        if (edited[i] != seen[i]) values[i] = edited[i];
    }
    return true;
}

// The key's rotation as the notes' unit quaternion [cos θ/2, â sin θ/2], with |q| = 1.
void unitQuatLines(const Quat& q, const UiFonts& fonts) {
    const sandbox::UnitQuatReading r = sandbox::unitQuatReading(q);
    if (fonts.mono) ImGui::PushFont(fonts.mono);
    spacedTextColored(kDimText, r.formula);
    spacedText(r.values);
    spacedText(r.normText);
    if (fonts.mono) ImGui::PopFont();
}

// Editors for one key: its translation, quaternion components, axis-angle (degrees), XYZ Euler
// (degrees); with `fonts`, the rotation as [cos θ/2, â sin θ/2] and |q|. Every rotation edit is
// normalized; an edit that names no rotation (a zero quaternion or axis) is ignored and the
// message says why.
void keyEditor(const char* name, Rbt& key, sandbox::AppState& state, const UiFonts* fonts = nullptr) {
    ImGui::PushID(name);
    // Every row ends at the content region's right edge, its label included: the default width
    // (a share of the window's) ran under the vertical scrollbar when one came, and brought a
    // horizontal one with it.
    // "translation" in full: in a key file "t" is the time.
    ImGui::PushItemWidth(-(ImGui::CalcTextSize("translation").x + ImGui::GetStyle().ItemInnerSpacing.x));
    double t[3] = {key.t.x, key.t.y, key.t.z};
    if (dragDoubles("translation", t, 3, 0.01f, "%.3f", 5e-4)) key.t = Vec3{t[0], t[1], t[2]};
    double q[4] = {key.r.w, key.r.x, key.r.y, key.r.z};
    if (dragDoubles("w x y z", q, 4, 0.005f, "%.3f", 5e-4)) {
        try {
            key.r = normalize(Quat{q[0], q[1], q[2], q[3]});
        } catch (const MathError& e) {
            state.statusMessage = std::string(name) + ": " + e.what();
        }
    }
    const AxisAngle aa = toAxisAngle(key.r);
    double axis[3] = {aa.axis.x, aa.axis.y, aa.axis.z};
    double angleDeg[1] = {aa.hasAxis ? aa.angle * kDegPerRad : 0.0};
    bool axisAngleEdited = dragDoubles("axis", axis, 3, 0.005f, "%.3f", 5e-4);
    axisAngleEdited |= dragDoubles("angle°", angleDeg, 1, 0.5f, "%.1f", 0.05);
    if (axisAngleEdited) {
        try {
            key.r = fromAxisAngle({axis[0], axis[1], axis[2]}, angleDeg[0] / kDegPerRad);
        } catch (const MathError& e) {
            state.statusMessage = std::string(name) + ": " + e.what();
        }
    }
    const EulerAngles euler = toEuler(key.r, EulerOrder::XYZ);
    double deg[3] = {euler.angles.x * kDegPerRad, euler.angles.y * kDegPerRad,
                     euler.angles.z * kDegPerRad};
    if (dragDoubles("XYZ°", deg, 3, 0.5f, "%.1f", 0.05)) {
        key.r = normalize(fromEuler(Vec3{deg[0], deg[1], deg[2]} / kDegPerRad, EulerOrder::XYZ));
    }
    if (fonts) unitQuatLines(key.r, *fonts);
    if (ImGui::Button("identity")) key.r = Quat::identity();
    ImGui::SameLine();
    if (ImGui::Button("translation = 0")) key.t = Vec3{0.0};
    ImGui::PopItemWidth();
    ImGui::PopID();
}

}  // namespace

void drawInspector(sandbox::AppState& state, sandbox::KeyCurveCache& curveCache, const sandbox::Layout& layout,
                   const UiFonts& fonts, const sandbox::StateCodec& codec) {
    if (state.inspector == sandbox::InspectorVisibility::Hidden) return;
    // Where the layout makes it a drawer (a large font, a phone), it opens over the panes.
    const bool drawer = layout.inspectorDrawer;
    if (drawer && !state.drawerOpen) return;
    // Never clipped: what does not fit (a large projector font) scrolls, both ways.
    if (beginPanel("##inspector", layout.inspector, ImGuiWindowFlags_HorizontalScrollbar)) {
        if (drawer) {
            // Over a 3D view: its own background, above every other panel, and a close box.
            ImGui::BringWindowToDisplayFront(ImGui::GetCurrentWindow());
            ImGui::GetWindowDrawList()->AddRectFilled(
                ImGui::GetWindowPos(),
                {ImGui::GetWindowPos().x + ImGui::GetWindowSize().x,
                 ImGui::GetWindowPos().y + ImGui::GetWindowSize().y},
                ImGui::GetColorU32(ImGuiCol_WindowBg, 1.0f / ImGui::GetStyle().Colors[ImGuiCol_WindowBg].w));
            const ImVec2 start = ImGui::GetCursorPos();
            const float close = ImGui::GetFrameHeight();
            ImGui::SetCursorPos({ImGui::GetWindowContentRegionMax().x - close, start.y});
            if (ImGui::Button("×##closedrawer", {close, close})) state.drawerOpen = false;
            ImGui::SetCursorPos(start);
        }
        // Wrapped text wraps at the visible right edge. By default it wraps at the work rect's,
        // which with a horizontal scrollbar is as wide as last frame's content: once anything
        // is wider (the vertical scrollbar coming with a drag), the paragraph keeps the
        // content that wide and the horizontal scrollbar stays.
        ImGui::PushTextWrapPos(ImGui::GetWindowContentRegionMax().x + ImGui::GetScrollX());
        if (fonts.title) ImGui::PushFont(fonts.title);
        ImGui::TextUnformatted("Inspector");
        if (fonts.title) ImGui::PopFont();

        if (ImGui::CollapsingHeader("Arcball drag", ImGuiTreeNodeFlags_DefaultOpen)) {
            drawConstraintControls(state);
            if (state.lastDrag) {
                const sandbox::LastDrag& d = *state.lastDrag;
                if (fonts.mono) ImGui::PushFont(fonts.mono);
                // φ and θ of the turn applied: from c0, c1 when the drag is constrained (the
                // pointer's v0, v1 describe an arc the constraint does not turn by).
                const sandbox::DragReadout r = sandbox::dragReadout(d);
                ImGui::TextColored(state.drag ? kGreenText : kDimText,
                                   state.drag ? "dragging" : "last drag");
                drawLoopReadout(state);
                vecText("v0 ", d.v0);
                vecText("v1 ", d.v1);
                if (state.drag) {
                    // How v0 and v1 were lifted from their pixels (the notes' screen-space hack).
                    const ArcballDrag& arcball = state.drag->arcball;
                    const ScreenCircle& circle = arcball.circle();
                    spacedTextColored(kDimText, "lift: x = (p_x − c_x)/r, y = (c_y − p_y)/r, z = √(1 − x² − y²)");
                    char centre[64];
                    std::snprintf(centre, sizeof centre, "c (%.0f, %.0f) px, r %.0f px", circle.center.x,
                                  circle.center.y, circle.radius);
                    spacedText(centre);
                    const sandbox::LiftReading l0 = sandbox::liftReading(circle, arcball.pressPixel());
                    const sandbox::LiftReading l1 = sandbox::liftReading(circle, arcball.pixel());
                    spacedText("v0: " + l0.pixelText);
                    spacedText("  " + l0.liftText);
                    spacedText("v1: " + l1.pixelText);
                    spacedText("  " + l1.liftText);
                }
                if (r.constrained) {
                    ImGui::TextColored(kConstraintText, "constrained: v0, v1 onto the plane ⊥ axis");
                    vecText("c0 ", d.c0);
                    vecText("c1 ", d.c1);
                    ImGui::Text("φ = ∠(c0, c1) = %.2f°   θ = 2φ = %.2f° (applied)", r.phi * kDegPerRad,
                                r.theta * kDegPerRad);
                } else {
                    ImGui::Text("φ = %.2f°   θ = 2φ = %.2f°", r.phi * kDegPerRad, r.theta * kDegPerRad);
                }
                const Vec3 cross = glm::cross(r.from, r.to);
                ImGui::TextUnformatted(r.constrained ? "[c0·c1, c0×c1] =" : "[v0·v1, v0×v1] =");
                quatText("", Quat{std::cos(r.phi), cross.x, cross.y, cross.z});
                // Short enough for the panel at any font (the line below says the eye's order):
                // a wider line would bring in a horizontal scrollbar whenever a drag starts.
                ImGui::TextUnformatted(d.mode == ArcballMode::Eye ? "Q applied (eye order) ="
                                                                  : "Q applied (object order) =");
                quatText("", d.quat);
                if (fonts.mono) ImGui::PopFont();
                ImGui::TextWrapped(
                    "[0,v1][0,v0] = −[v0·v1, v0×v1]: its antipode, the same rotation. "
                    "The eye uses the swapped order [v0·v1, v1×v0].");
            } else {
                ImGui::TextColored(kDimText, "left-drag in a pane");
            }
        }
        // Two keys: an editor for each (key A, key B). More: the selected key's.
        // The selected key's editor also writes its rotation as [cos θ/2, â sin θ/2], |q| = 1.
        if (state.keys.size() == 2) {
            if (ImGui::CollapsingHeader("Key A", ImGuiTreeNodeFlags_DefaultOpen)) {
                keyEditor("A", state.keys[0], state, state.selectedKey == 0 ? &fonts : nullptr);
            }
            if (ImGui::CollapsingHeader("Key B", ImGuiTreeNodeFlags_DefaultOpen)) {
                keyEditor("B", state.keys[1], state, state.selectedKey == 1 ? &fonts : nullptr);
            }
        } else {
            const std::string name = sandbox::keyName(std::min(state.selectedKey, state.keys.size() - 1));
            const std::string header = "Key " + name + " (selected)###selectedkey";
            if (ImGui::CollapsingHeader(header.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
                keyEditor(name.c_str(), sandbox::selectedKeyRbt(state), state, &fonts);
            }
        }
        drawFormulas(state, curveCache, fonts);
        drawCodeSection(state, curveCache);
        if (ImGui::CollapsingHeader("State", ImGuiTreeNodeFlags_DefaultOpen)) {
            const bool canCopy = static_cast<bool>(codec.serialize) && static_cast<bool>(codec.parse);
            if (!canCopy) ImGui::BeginDisabled();
            if (ImGui::Button("Copy JSON")) copyState(state, codec);
            ImGui::SameLine();
            if (ImGui::Button("Paste JSON")) pasteState(state, codec);
            if (!canCopy) ImGui::EndDisabled();
            ImGui::SameLine();
            if (ImGui::Button("Reset")) {
                const sandbox::AppState defaults;
                state.keys = defaults.keys;
                state.selectedKey = defaults.selectedKey;
                state.eye = defaults.eye;
                state.time = defaults.time;
                state.path = defaults.path;
                state.drag.reset();
                state.lastDrag.reset();
                state.statusMessage = "reset keys, eye and α";
            }
            if (ImGui::Button("Reset eye")) state.eye = sandbox::AppState{}.eye;
            // F's framing for a finger or a mouse: a recording opened on a phone starts from the
            // default eye, its path partly out of view.
            sameLineIfFits(buttonWidth("Frame all"));
            if (ImGui::Button("Frame all")) state.eye = sandbox::framingEye(state);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("F: the eye backs off until every key is in view");
            // A host with a link to share (the web page): the address that carries the state.
            if (codec.copyLink) {
                sameLineIfFits(buttonWidth("Copy link"));
                if (ImGui::Button("Copy link")) {
                    codec.copyLink(state);
                    state.statusMessage = "copied a link to this state";
                }
            }
            if (!state.statusMessage.empty()) ImGui::TextWrapped("%s", state.statusMessage.c_str());
        }
        ImGui::PopTextWrapPos();
    }
    ImGui::End();
}
}  // namespace rotlab::ui
