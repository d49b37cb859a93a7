#include "ui/panels.h"

#include "math/interpolation.h"
#include "ui/input.h"
#include "ui/pane_view.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <numbers>
#include <vector>

namespace rotlab::ui {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr ImU32 kRed = IM_COL32(255, 90, 80, 255);
constexpr ImU32 kGreen = IM_COL32(120, 220, 120, 255);
constexpr ImU32 kSeparator = IM_COL32(87, 92, 107, 255);
const ImVec4 kRedText{1.0f, 0.38f, 0.33f, 1.0f};
const ImVec4 kGreenText{0.5f, 0.88f, 0.5f, 1.0f};
const ImVec4 kDimText{0.7f, 0.72f, 0.76f, 1.0f};
// The fixed panels draw no background (and so, in Dear ImGui, no border): the frame clears the
// whole window to render::kSceneBackground first (a clear is a fill llvmpipe does at memset
// speed; a blended window quad is not), and drawSeparators draws the lines between them.
constexpr ImGuiWindowFlags kFixedPanel =
    ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
    ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoBackground;

void toggleInspector(AppState& state) {
    state.inspector = state.inspector == InspectorVisibility::Shown ? InspectorVisibility::Hidden
                                                                    : InspectorVisibility::Shown;
}

float toFloat(double v) { return static_cast<float>(v); }
ImVec2 toImVec(const Vec2& v) { return {toFloat(v.x), toFloat(v.y)}; }

// A fixed panel exactly over a layout rectangle.
bool beginPanel(const char* name, const Viewport& rect, ImGuiWindowFlags extra = 0) {
    ImGui::SetNextWindowPos({toFloat(rect.x), toFloat(rect.y)});
    ImGui::SetNextWindowSize({toFloat(rect.width), toFloat(rect.height)});
    return ImGui::Begin(name, nullptr, kFixedPanel | extra);
}

// SameLine only if a widget `width` wide still fits on this row, else a new row.
void sameLineIfFits(float width) {
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    ImGui::SameLine();
    if (ImGui::GetCursorScreenPos().x + width > right) ImGui::NewLine();
}

// Rounds what would print as "-0.000" to 0, so signs shown are signs that matter.
double shown(double v, double halfUlpOfFormat = 5e-4) {
    return std::abs(v) < halfUlpOfFormat ? 0.0 : v;
}

void quatText(const char* label, const Quat& q) {
    ImGui::Text("%s[%6.3f %6.3f %6.3f %6.3f]", label, shown(q.w), shown(q.x), shown(q.y),
                shown(q.z));
}

void vecText(const char* label, const Vec3& v) {
    ImGui::Text("%s(%6.3f %6.3f %6.3f)", label, shown(v.x), shown(v.y), shown(v.z));
}

// ω(α) over [0, 1], filling the rest of the panel, with the current α marked.
void speedPlot(const AppState& state, PaneKind pane) {
    const std::vector<double> speed = angularSpeedCurve(state, pane);
    std::vector<float> values(speed.size());
    double peak = 0.0;
    for (std::size_t i = 0; i < speed.size(); ++i) {
        values[i] = toFloat(speed[i]);
        peak = std::max(peak, speed[i]);
    }
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, "ω(α) max %.2f rad", peak);
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float height = std::max(avail.y, 2.6f * ImGui::GetFontSize());
    const float width = std::max(avail.x, 4.0f);
    ImGui::PushStyleColor(ImGuiCol_PlotLines, ImVec4(1.0f, 0.85f, 0.2f, 1.0f));
    // The peak a label's height below the top, so the curve never runs through the label.
    const float labelRoom = 1.4f * ImGui::GetFontSize();
    const double scaleMax = peak * height / std::max(height - labelRoom, 0.3f * height);
    ImGui::PlotLines("##speed", values.data(), static_cast<int>(values.size()), 0, overlay, 0.0f,
                     toFloat(std::max(scaleMax, 1e-3)), {width, height});
    ImGui::PopStyleColor();
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    const float x = lo.x + toFloat(state.alpha) * (hi.x - lo.x);
    ImGui::GetWindowDrawList()->AddLine({x, lo.y}, {x, hi.y}, IM_COL32(120, 200, 255, 200), 2.0f);
}

void matrixNumbers(const AppState& state) {
    const MatrixLerp m = lerpMatrix(state.keyA.r, state.keyB.r, state.alpha);
    ImGui::TextColored(kDimText, "M = (1−α) R_A + α R_B");
    for (int row = 0; row < 3; ++row) {
        ImGui::Text("[% .3f % .3f % .3f]", shown(m.m[0][row]), shown(m.m[1][row]),
                    shown(m.m[2][row]));
    }
    ImGui::Text("det M      = % .4f", m.det);
    ImGui::Text("‖MᵀM − I‖ = % .4f", m.orthogonalityError);
    if (m.isRotation()) {
        ImGui::TextColored(kGreenText, "a rotation");
    } else {
        ImGui::TextColored(kRedText, "NOT A ROTATION");
    }
}

void eulerNumbers(const AppState& state) {
    const EulerLerp e = lerpEuler(state.keyA.r, state.keyB.r, state.alpha, state.eulerOrder);
    const EulerAngles now = toEuler(e.q, state.eulerOrder);
    ImGui::TextColored(kDimText, "e = (1−α) e_A + α e_B  (deg)");
    auto row = [](const char* label, const Vec3& radians) {
        const Vec3 d = radians * kDegPerRad;
        ImGui::Text("%s % 7.1f % 7.1f % 7.1f", label, shown(d.x, 0.05), shown(d.y, 0.05),
                    shown(d.z, 0.05));
    };
    row("e_A", e.a.angles);
    row("e_B", e.b.angles);
    row("e  ", e.angles);
    const bool locked = now.gimbalLock || e.a.gimbalLock || e.b.gimbalLock;
    const double middleDeg = std::abs(e.angles.y) * kDegPerRad;
    if (locked) {
        ImGui::TextColored(kRedText, "GIMBAL LOCK (middle angle ±90°)");
    } else {
        ImGui::Text("gimbal lock: no (|a2| = %.1f°)", middleDeg);
    }
}

void quatNumbers(AppState& state) {
    const Quat q = slerp(state.keyA.r, state.keyB.r, state.alpha, state.path);
    const AxisAngle aa = toAxisAngle(q);
    quatText("q ", q);
    if (aa.hasAxis) {
        ImGui::Text("â (%6.3f %6.3f %6.3f) θ %.1f°", shown(aa.axis.x), shown(aa.axis.y),
                    shown(aa.axis.z), aa.angle * kDegPerRad);
    } else {
        ImGui::Text("identity: θ = 0, no axis");
    }
    const Quat transition = normalize(state.keyB.r * inverse(state.keyA.r));
    const Quat shortWay = shortWayRepresentative(transition);
    const double shortAngle = 2.0 * std::atan2(glm::length(shortWay.vec()), shortWay.w);
    ImGui::TextColored(kDimText, "R_b R_a⁻¹  θ %.1f° / %.1f°", shortAngle * kDegPerRad,
                       (2.0 * std::numbers::pi - shortAngle) * kDegPerRad);
    quatText("  ", transition);
    int way = state.path == PowerPath::Long ? 1 : 0;
    ImGui::TextUnformatted("way:");
    ImGui::SameLine();
    if (ImGui::RadioButton("short", way == 0)) state.path = PowerPath::Short;
    ImGui::SameLine();
    if (ImGui::RadioButton("long (P)", way == 1)) state.path = PowerPath::Long;
    if (state.path == PowerPath::Long) {
        ImGui::TextColored(kRedText, "powers −q (w ≤ 0), long:");
        quatText("  ", -shortWay);
    } else {
        ImGui::TextColored(kDimText, "powers q (w ≥ 0), short:");
        quatText("  ", shortWay);
    }
}

// The arc from v0 to v1 on the unit sphere, seen through the screen-space hack: a point v
// of the hemisphere sits at pixel c + r (v.x, −v.y).
ImVec2 spherePixel(const ScreenCircle& c, const Vec3& v) {
    return toImVec(c.center + c.radius * Vec2{v.x, -v.y});
}

}  // namespace

void drawToolbar(AppState& state, const Layout& layout, const UiFonts& fonts) {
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

void drawNumbers(AppState& state, const Layout& layout, const UiFonts& fonts) {
    for (const PaneKind pane : kAllPanes) {
        char name[32];
        std::snprintf(name, sizeof name, "##numbers%d", paneIndex(pane));
        if (beginPanel(name, layout.numbers[paneIndex(pane)])) {
            if (fonts.mono) ImGui::PushFont(fonts.mono);
            switch (pane) {
                case PaneKind::MatrixLerp: matrixNumbers(state); break;
                case PaneKind::EulerLerp: eulerNumbers(state); break;
                case PaneKind::QuatPower: quatNumbers(state); break;
            }
            speedPlot(state, pane);
            if (fonts.mono) ImGui::PopFont();
        }
        ImGui::End();
    }
}

namespace {

// Editors for one key: quaternion components, axis-angle (degrees), XYZ Euler (degrees).
// Every edit is normalized; an edit that names no rotation (a zero quaternion or axis) is
// ignored and the message says why.
void keyEditor(const char* name, Rbt& key, AppState& state) {
    ImGui::PushID(name);
    // shown(·, 1e-12): no "-0.000" for an exact or rounding-level zero.
    double q[4] = {shown(key.r.w, 1e-12), shown(key.r.x, 1e-12), shown(key.r.y, 1e-12),
                   shown(key.r.z, 1e-12)};
    if (ImGui::DragScalarN("w x y z", ImGuiDataType_Double, q, 4, 0.005f, nullptr, nullptr,
                           "%.3f")) {
        try {
            key.r = normalize(Quat{q[0], q[1], q[2], q[3]});
        } catch (const MathError& e) {
            state.statusMessage = std::string(name) + ": " + e.what();
        }
    }
    const AxisAngle aa = toAxisAngle(key.r);
    double axis[3] = {aa.axis.x, aa.axis.y, aa.axis.z};
    double angleDeg = aa.hasAxis ? aa.angle * kDegPerRad : 0.0;
    bool axisAngleEdited =
        ImGui::DragScalarN("axis", ImGuiDataType_Double, axis, 3, 0.005f, nullptr, nullptr, "%.3f");
    axisAngleEdited |= ImGui::DragScalar("angle°", ImGuiDataType_Double, &angleDeg, 0.5f, nullptr,
                                         nullptr, "%.1f");
    if (axisAngleEdited) {
        try {
            key.r = fromAxisAngle({axis[0], axis[1], axis[2]}, angleDeg / kDegPerRad);
        } catch (const MathError& e) {
            state.statusMessage = std::string(name) + ": " + e.what();
        }
    }
    const EulerAngles euler = toEuler(key.r, EulerOrder::XYZ);
    double deg[3] = {shown(euler.angles.x * kDegPerRad, 1e-12),
                     shown(euler.angles.y * kDegPerRad, 1e-12),
                     shown(euler.angles.z * kDegPerRad, 1e-12)};
    if (ImGui::DragScalarN("XYZ°", ImGuiDataType_Double, deg, 3, 0.5f, nullptr, nullptr, "%.1f")) {
        key.r = normalize(fromEuler(Vec3{deg[0], deg[1], deg[2]} / kDegPerRad, EulerOrder::XYZ));
    }
    if (ImGui::Button("identity")) key.r = Quat::identity();
    ImGui::PopID();
}

}  // namespace

void drawInspector(AppState& state, const Layout& layout, const UiFonts& fonts,
                   const StateCodec& codec) {
    if (state.inspector == InspectorVisibility::Hidden) return;
    if (beginPanel("##inspector", layout.inspector)) {
        if (fonts.title) ImGui::PushFont(fonts.title);
        ImGui::TextUnformatted("Inspector");
        if (fonts.title) ImGui::PopFont();

        if (ImGui::CollapsingHeader("Arcball drag", ImGuiTreeNodeFlags_DefaultOpen)) {
            if (state.lastDrag) {
                const LastDrag& d = *state.lastDrag;
                if (fonts.mono) ImGui::PushFont(fonts.mono);
                const double cosPhi = std::clamp(glm::dot(d.v0, d.v1), -1.0, 1.0);
                const double phi = std::acos(cosPhi);
                ImGui::TextColored(state.drag ? kGreenText : kDimText,
                                   state.drag ? "dragging" : "last drag");
                vecText("v0 ", d.v0);
                vecText("v1 ", d.v1);
                ImGui::Text("φ = %.2f°   θ = 2φ = %.2f°", phi * kDegPerRad, 2.0 * phi * kDegPerRad);
                const Vec3 cross = glm::cross(d.v0, d.v1);
                ImGui::TextUnformatted("[v0·v1, v0×v1] =");
                quatText(" ", Quat{cosPhi, cross.x, cross.y, cross.z});
                ImGui::TextUnformatted(d.quat == arcballRotation(d.v0, d.v1, ArcballMode::Eye)
                                           ? "Q applied (eye: [v0·v1, v1×v0]) ="
                                           : "Q applied =");
                quatText(" ", d.quat);
                if (fonts.mono) ImGui::PopFont();
                ImGui::TextWrapped(
                    "[0,v1][0,v0] = −[v0·v1, v0×v1]: its antipode, the same rotation. "
                    "The eye uses the swapped order [v0·v1, v1×v0].");
            } else {
                ImGui::TextColored(kDimText, "left-drag in a pane");
            }
        }
        if (ImGui::CollapsingHeader("Key A", ImGuiTreeNodeFlags_DefaultOpen)) {
            keyEditor("A", state.keyA, state);
        }
        if (ImGui::CollapsingHeader("Key B", ImGuiTreeNodeFlags_DefaultOpen)) {
            keyEditor("B", state.keyB, state);
        }
        if (ImGui::CollapsingHeader("State", ImGuiTreeNodeFlags_DefaultOpen)) {
            const bool canCopy = static_cast<bool>(codec.serialize) && static_cast<bool>(codec.parse);
            if (!canCopy) ImGui::BeginDisabled();
            if (ImGui::Button("Copy JSON")) copyState(state, codec);
            ImGui::SameLine();
            if (ImGui::Button("Paste JSON")) pasteState(state, codec);
            if (!canCopy) ImGui::EndDisabled();
            ImGui::SameLine();
            if (ImGui::Button("Reset")) {
                const AppState defaults;
                state.keyA = defaults.keyA;
                state.keyB = defaults.keyB;
                state.eye = defaults.eye;
                state.alpha = defaults.alpha;
                state.path = defaults.path;
                state.drag.reset();
                state.lastDrag.reset();
                state.statusMessage = "reset keys, eye and α";
            }
            if (ImGui::Button("Reset eye")) state.eye = AppState{}.eye;
            if (!state.statusMessage.empty()) ImGui::TextWrapped("%s", state.statusMessage.c_str());
        }
    }
    ImGui::End();
}

namespace {

// The fewest segments n whose chords stay within a quarter pixel of a circle of radius r:
// the sagitta r (1 − cos(π/n)) ≤ ¼ px, so n = ⌈π / acos(1 − 1/(4r))⌉, within [24, 128].
int circleSegments(double radiusPixels) {
    constexpr double kMaxSagittaPixels = 0.25;
    if (!(radiusPixels > kMaxSagittaPixels)) return 24;
    const double n = std::ceil(std::numbers::pi / std::acos(1.0 - kMaxSagittaPixels / radiusPixels));
    return static_cast<int>(std::clamp(n, 24.0, 128.0));
}

// One-pixel lines along the edges the panes, numbers panels, toolbar and inspector share.
void drawSeparators(ImDrawList* draw, const Layout& layout) {
    // Pixel row y (or column x) from a to b: AddLine itself moves to the pixels' centres.
    auto horizontal = [&](double y, double a, double b) {
        draw->AddLine({toFloat(a), toFloat(y)}, {toFloat(b), toFloat(y)}, kSeparator);
    };
    auto vertical = [&](double x, double a, double b) {
        draw->AddLine({toFloat(x), toFloat(a)}, {toFloat(x), toFloat(b)}, kSeparator);
    };
    const Viewport& toolbar = layout.toolbar;
    const Viewport& first = layout.panes.front();
    const Viewport& last = layout.panes.back();
    const double bottom = layout.numbers.front().y + layout.numbers.front().height;
    horizontal(toolbar.y + toolbar.height - 1.0, toolbar.x, toolbar.x + toolbar.width);
    horizontal(layout.numbers.front().y - 1.0, first.x, last.x + last.width);
    for (std::size_t i = 1; i < layout.panes.size(); ++i) {
        vertical(layout.panes[i].x - 1.0, first.y, bottom);
    }
    if (layout.inspector.width > 0.0) vertical(layout.inspector.x - 1.0, first.y, bottom);
}

}  // namespace

void drawOverlay(const AppState& state, const Layout& layout, const UiFonts& fonts) {
    // Dear ImGui's background draw list: over the 3D panes (drawn before Dear ImGui), under
    // every window — so the floating Help window covers the overlay instead of the reverse.
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    drawSeparators(draw, layout);
    const float font = ImGui::GetFontSize();
    const MatrixLerp matrix = lerpMatrix(state.keyA.r, state.keyB.r, state.alpha);
    for (const PaneKind pane : kAllPanes) {
        const Viewport& vp = layout.panes[paneIndex(pane)];
        const ImVec2 topLeft{toFloat(vp.x), toFloat(vp.y)};
        draw->PushClipRect(topLeft, {toFloat(vp.x + vp.width), toFloat(vp.y + vp.height)}, true);
        // The title, and the matrix pane's warning, large enough for the back of the room.
        ImFont* titleFont = fonts.title ? fonts.title : ImGui::GetFont();
        const float titleSize = fonts.title ? fonts.title->FontSize : font;
        const std::string_view title = paneTitle(pane);
        draw->AddText(titleFont, titleSize, {topLeft.x + 0.5f * font, topLeft.y + 0.3f * font},
                      IM_COL32(235, 235, 240, 255), title.data(), title.data() + title.size());
        if (pane == PaneKind::MatrixLerp && !matrix.isRotation()) {
            draw->AddText(titleFont, titleSize,
                          {topLeft.x + 0.5f * font, topLeft.y + 0.4f * font + titleSize}, kRed,
                          "NOT A ROTATION");
        }
        // The arcball sphere's circle; while dragging in this pane, v0, v1 and the arc.
        const bool draggingHere = state.drag && state.drag->pane == pane;
        std::optional<ScreenCircle> circle =
            draggingHere ? std::optional<ScreenCircle>(state.drag->arcball.circle())
                         : arcballCircle(state, vp);
        if (circle) {
            draw->AddCircle(toImVec(circle->center), toFloat(circle->radius),
                            IM_COL32(255, 255, 255, draggingHere ? 200 : 90),
                            circleSegments(circle->radius), 2.0f);
        }
        if (draggingHere && circle) {
            const Vec3& v0 = state.drag->arcball.v0();
            const Vec3& v1 = state.drag->arcball.v1();
            const ImVec2 c = toImVec(circle->center);
            const ImVec2 p0 = spherePixel(*circle, v0);
            const ImVec2 p1 = spherePixel(*circle, v1);
            draw->AddLine(c, p0, IM_COL32(90, 200, 255, 255), 3.0f);
            draw->AddLine(c, p1, IM_COL32(255, 110, 220, 255), 3.0f);
            // The great-circle arc: v(t) = (sin((1−t)φ) v0 + sin(tφ) v1) / sin φ.
            const double phi = std::acos(std::clamp(glm::dot(v0, v1), -1.0, 1.0));
            constexpr int kArcPoints = 48;
            ImVec2 points[kArcPoints + 1];
            for (int i = 0; i <= kArcPoints; ++i) {
                const double t = static_cast<double>(i) / kArcPoints;
                Vec3 v = phi > 1e-9 ? (std::sin((1.0 - t) * phi) * v0 + std::sin(t * phi) * v1) /
                                          std::sin(phi)
                                    : v0;
                points[i] = spherePixel(*circle, v);
            }
            draw->AddPolyline(points, kArcPoints + 1, IM_COL32(255, 215, 60, 255), 0, 3.0f);
            draw->AddText(titleFont, titleSize, {p0.x + 4.0f, p0.y}, IM_COL32(90, 200, 255, 255), "v0");
            draw->AddText(titleFont, titleSize, {p1.x + 4.0f, p1.y}, IM_COL32(255, 110, 220, 255), "v1");
        }
        draw->PopClipRect();
    }
    (void)kGreen;
}

void drawHelp(AppState& state, const UiFonts& fonts) {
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
            for (const Shortcut& s : kShortcuts) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(s.keys.data(), s.keys.data() + s.keys.size());
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(s.action.data(), s.action.data() + s.action.size());
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

void copyState(AppState& state, const StateCodec& codec) {
    if (!codec.serialize) return;
    ImGui::SetClipboardText(codec.serialize(state).c_str());
    state.statusMessage = "copied the state to the clipboard";
}

void pasteState(AppState& state, const StateCodec& codec) {
    if (!codec.parse) return;
    const char* text = ImGui::GetClipboardText();
    if (text == nullptr || *text == '\0') {
        state.statusMessage = "paste: the clipboard is empty";
        return;
    }
    try {
        AppState pasted = codec.parse(text, state);
        pasted.drag.reset();
        pasted.showHelp = state.showHelp;
        pasted.statusMessage = "pasted a state from the clipboard";
        state = std::move(pasted);
    } catch (const std::exception& e) {
        state.statusMessage = std::string("paste: ") + e.what();
    }
}

void handleShortcuts(AppState& state, const StateCodec& codec) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput) return;
    if (io.KeyCtrl) {
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_C), false)) copyState(state, codec);
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_V), false)) pasteState(state, codec);
        return;
    }
    for (const ImWchar c : io.InputQueueCharacters) {
        switch (c) {
            case ' ': togglePlayback(state); break;
            case 'a': case 'A': state.target = DragTarget::KeyA; break;
            case 'b': case 'B': state.target = DragTarget::KeyB; break;
            case 'e': case 'E': state.target = DragTarget::Eye; break;
            case 'f': case 'F':
                state.frame = state.frame == ArcballFrame::ObjectEye ? ArcballFrame::WorldEye
                                                                     : ArcballFrame::ObjectEye;
                break;
            case 'p': case 'P':
                state.path = state.path == PowerPath::Long ? PowerPath::Short : PowerPath::Long;
                break;
            case '+': case '=': state.fontSize = std::min(kMaxFontSize, state.fontSize + 2.0f); break;
            case '-': case '_': state.fontSize = std::max(kMinFontSize, state.fontSize - 2.0f); break;
            case 'h': case 'H': case '?': state.showHelp = !state.showHelp; break;
            case 'i': case 'I': toggleInspector(state); break;
            default: break;
        }
    }
}

}  // namespace rotlab::ui
