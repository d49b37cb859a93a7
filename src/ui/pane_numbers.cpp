// Under each pane its live numbers: the lerped matrix with det M and ‖MᵀM − I‖, the Euler
// angles, the quaternion with its transition and way; and each method's angular-speed plot.
#include "math/interpolation.h"
#include "ui/euler_view.h"
#include "ui/pane_view.h"
#include "ui/panel_style.h"
#include "ui/panels.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <glm/geometric.hpp>
#include <vector>

namespace rotlab::ui {

namespace {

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

// The Euler pane's header: the order (combo), intrinsic/extrinsic (toggle) and the three
// turns one by one (toggle and slider), then the convention's formula. (The rings: key G.)
void eulerHeader(AppState& state) {
    const float font = ImGui::GetFontSize();
    ImGui::SetNextItemWidth(4.2f * font);
    if (ImGui::BeginCombo("##eulerorder", std::string(toString(state.euler.order)).c_str())) {
        for (EulerOrder o : kAllEulerOrders) {
            const bool selected = o == state.euler.order;
            if (ImGui::Selectable(std::string(toString(o)).c_str(), selected)) state.euler.order = o;
            if (selected) ImGui::SetItemDefaultFocus();
        }
        ImGui::EndCombo();
    }
    ImGui::SameLine();
    bool extrinsicFrame = state.euler.frame == EulerFrame::Extrinsic;
    if (ImGui::Checkbox("extrinsic", &extrinsicFrame))
        state.euler.frame = extrinsicFrame ? EulerFrame::Extrinsic : EulerFrame::Intrinsic;
    sameLineIfFits(5.0f * font);
    ImGui::Checkbox("1 by 1", &state.turns.shown);
    if (state.turns.shown) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(std::max(3.0f * font, ImGui::GetContentRegionAvail().x));
        float step = toFloat(state.turns.step);
        if (ImGui::SliderFloat("##turnstep", &step, 0.0f, 3.0f, "turns %.2f"))
            state.turns.step = step;
    }
    ImGui::TextColored(kDimText, "%s", eulerFormula(state.euler).c_str());
}

void eulerNumbers(AppState& state) {
    eulerHeader(state);
    const EulerReadout readout = eulerReadout(state);
    const EulerLerp& e = readout.lerp;
    ImGui::TextColored(kDimText, "e = (1−α) e_A + α e_B  (deg)");
    auto row = [](const char* label, const Vec3& radians) {
        const Vec3 d = radians * kDegPerRad;
        ImGui::Text("%s % 7.1f % 7.1f % 7.1f", label, shown(d.x, 0.05), shown(d.y, 0.05),
                    shown(d.z, 0.05));
    };
    row("e_A", e.a.angles);
    row("e_B", e.b.angles);
    row("e  ", e.angles);
    // About the angles shown now, e(α): not keys A and B.
    const double singularDeg = readout.singular * kDegPerRad;
    const double distanceDeg = readout.distance * kDegPerRad;
    char ratio[48] = "ω = 0";
    if (readout.ratio) std::snprintf(ratio, sizeof ratio, "‖de/dα‖/ω = %.1f", *readout.ratio);
    if (readout.locked) {
        ImGui::TextColored(kRedText, "GIMBAL LOCK (a2 = %.0f°)", singularDeg);
    } else if (readout.nearLock) {
        ImGui::TextColored(kRedText, "near gimbal lock: a2 %.1f° from %.0f°", distanceDeg, singularDeg);
    } else {
        ImGui::Text("gimbal lock: no (a2 %.1f° from %.0f°)", distanceDeg, singularDeg);
    }
    if (readout.nearLock) {
        ImGui::TextColored(kRedText, "%s", ratio);
        ImGui::TextColored(kRedText, "%s", lostAxisText(state.euler, e.angles).c_str());
    } else {
        ImGui::TextColored(kDimText, "%s", ratio);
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

}  // namespace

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

}  // namespace rotlab::ui
