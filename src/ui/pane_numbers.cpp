// Under each pane its live numbers: the lerped matrix with det M and ‖MᵀM − I‖, the Euler
// angles, the quaternion with its transition and way; and each method's angular-speed plot.
#include "math/interpolation.h"
#include "sandbox/euler_view.h"
#include "sandbox/keyframes.h"
#include "sandbox/pane_view.h"
#include "ui/panel_style.h"
#include "ui/panels.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <glm/geometric.hpp>
#include <numbers>
#include <optional>
#include <vector>

namespace rotlab::ui {

namespace {

// Narrower than this many font sizes, a numbers panel scrolls sideways (its radio buttons'
// labels, "short 140.0°", do not break).
constexpr float kNumbersScrollSidewaysFonts = 11.0f;
constexpr ImU32 kSpeedCurve = IM_COL32(255, 217, 51, 255);
constexpr ImU32 kSpeedGap = IM_COL32(255, 90, 80, 70);
constexpr ImU32 kAlphaCursor = IM_COL32(120, 200, 255, 200);
constexpr ImU32 kAcceleration = IM_COL32(255, 120, 220, 230);  // ω′, more than two keys
constexpr ImU32 kKeyTick = IM_COL32(200, 204, 214, 90);

// The Euler pane's speed plot's least height, in font sizes: a panel with less room left
// scrolls to it (near gimbal lock, with the rings or the turns one by one, its lines left the
// plot a sliver where its speed matters most). The other panes' plots take what is left, a
// sliver at least, so their numbers stay on screen without scrolling.
constexpr float kMinEulerSpeedPlotFonts = 4.0f;
constexpr float kMinSpeedPlotFonts = 0.5f;

// ω(α) over [0, 1], filling the rest of the panel: a header line (what is plotted, its unit and
// peak, or where it is undefined), then the curve under it, with the current α marked. The
// header is above the plot, so neither the curve nor the α cursor ever runs through it.
// More than two keys, on the quaternion pane: |ω⃗′| too (pink), on the y-axis the three schemes
// share (labelled at its top right), and piecewise slerp's jumps of ω⃗ at the keys as markers
// with their Δω (accelerationPlot).
void speedPlot(const sandbox::AppState& state, sandbox::KeyCurveCache& curveCache, sandbox::PaneKind pane) {
    const sandbox::SpeedCurve& curve = curveCache.speedCurve(state, pane);
    double peak = 0.0;
    for (const std::optional<double>& w : curve.omega) peak = std::max(peak, w.value_or(0.0));
    // More than two keys: ω′ too, and the keys marked (with two, the plot is as it was).
    const bool manyKeys = state.keys.size() > 2;
    // |ω′| on the quaternion pane's plot only: the other two show ω with the keys marked (a
    // trace is ~400 vertices, and the frame budget is tight).
    const bool acceleration = manyKeys && pane == sandbox::PaneKind::QuatPower;
    const double end = sandbox::endTime(state);  // the plot spans [0, N−1] (α ∈ [0, 1] with two keys)
    const std::size_t n = curve.omega.size();
    static const sandbox::AccelerationPlot kNoPlot{};
    const sandbox::AccelerationPlot& accel = acceleration ? curveCache.accelerationPlot(state) : kNoPlot;
    const bool jumps = !accel.jumps.empty();
    // Slerp's jump markers crowd where keys are closer than a label ("Δω 0.12"): the largest alone.
    const float plotWidth = std::max(ImGui::GetContentRegionAvail().x, 4.0f);
    const bool crowdedJumps = jumps && accel.shortestSegment * plotWidth / end < 5.0 * ImGui::GetFontSize();
    const std::string unit = sandbox::rateUnit(state);
    const char* rate = unit.c_str();
    if (curve.undefinedAlpha) {
        textColoredf(kRedText, manyKeys ? "ω undefined at T = %.2f: det M = %.2g" : "ω undefined at α = %.2f: det M = %.2g",
                           *curve.undefinedAlpha, shown(curve.undefinedDet, 5e-13));
    } else if (acceleration && accel.pending) {
        textColoredf(kDimText, "ω, %s: max %.2f; |ω′| when the drag ends", rate, peak);
    } else if (acceleration && crowdedJumps) {
        textColoredf(kDimText, "ω, %s: max %.2f; |ω′| (pink) 0 between keys, at a key ω jumps: ▲ the largest, Δω", rate,
                     peak);
    } else if (acceleration && jumps) {
        textColoredf(kDimText, "ω, %s: max %.2f; |ω′| (pink) 0 between keys, at a key ω jumps by Δω (▲)", rate, peak);
    } else if (acceleration) {
        textColoredf(kDimText, "ω, %s: max %.2f; |ω′| (pink) max %.2f, axis 0 … %g %s shared by the schemes", rate, peak,
                     accel.peak, accel.axis, sandbox::rateRateUnit(state).c_str());
    } else {
        textColoredf(kDimText, "ω, %s: max %.2f", rate, peak);
    }
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float font = ImGui::GetFontSize();
    // The rest of the panel, but never less than a readable height (the panel then scrolls).
    const float least = pane == sandbox::PaneKind::EulerLerp ? kMinEulerSpeedPlotFonts : kMinSpeedPlotFonts;
    const ImVec2 size{std::max(avail.x, 4.0f), std::max(avail.y, least * font)};
    const ImVec2 lo = ImGui::GetCursorScreenPos();
    const ImVec2 hi{lo.x + size.x, lo.y + size.y};
    ImGui::Dummy(size);
    // The height drawn, for the frame tests (Dear ImGui's per-window storage, no allocation).
    ImGui::GetStateStorage()->SetFloat(ImGui::GetID("##speedplotheight"), size.y);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(lo, hi, ImGui::GetColorU32(ImGuiCol_FrameBg));
    const float pad = 0.15f * font;
    const float top = lo.y + pad, bottom = hi.y - pad;
    const double scale = std::max(1.1 * peak, 1e-3);
    auto xAt = [&](double time) { return lo.x + toFloat(time / end) * size.x; };
    if (manyKeys) {
        // A tick at each interior key's time; where keys crowd (a recording's thousands), one
        // tick at least 4 font sizes on from the last, as the timeline labels its keys.
        const double perPixel = end / std::max(size.x, 1.0f);
        const bool crowded = size.x < 6.0f * static_cast<float>(state.keys.size() - 1);  // under 6 px a key
        for (const double time : sandbox::interiorKeyTimes(state, crowded ? 4.0 * font * perPixel : 0.0)) {
            const float x = xAt(time);
            draw->AddLine({x, lo.y}, {x, hi.y}, kKeyTick, 1.0f);
        }
    }
    auto yAt = [&](double w) { return bottom - toFloat(w / scale) * (bottom - top); };
    // Each interval's speed at its middle; a run of defined intervals is one polyline, an
    // undefined interval is a shaded gap.
    std::vector<Vec2> run;
    auto flush = [&] {
        drawPolyline(draw, run, kSpeedCurve, 2.0f);
        run.clear();
    };
    for (std::size_t i = 0; i < n; ++i) {
        const double a0 = end * static_cast<double>(i) / static_cast<double>(n);
        const double a1 = end * static_cast<double>(i + 1) / static_cast<double>(n);
        if (const std::optional<double>& w = curve.omega[i]) {
            if (run.empty()) run.push_back({xAt(a0), yAt(*w)});
            run.push_back({xAt(0.5 * (a0 + a1)), yAt(*w)});
            if (i + 1 == n || !curve.omega[i + 1]) run.push_back({xAt(a1), yAt(*w)});
        } else {
            flush();
            draw->AddRectFilled({xAt(a0), lo.y}, {xAt(a1), hi.y}, kSpeedGap);
        }
    }
    flush();
    if (acceleration && !accel.pending) {
        // |ω⃗′| from the bottom on the shared axis, labelled at the top right.
        auto yAccel = [&](double a) {
            return bottom - toFloat(std::min(a / accel.axis, 1.0)) * (bottom - top);
        };
        for (std::size_t j = 0; j < accel.times.size(); ++j) run.push_back({xAt(accel.times[j]), yAccel(accel.magnitude[j])});
        drawPolyline(draw, run, kAcceleration, 1.5f);
        run.clear();
        char label[32];
        std::snprintf(label, sizeof label, "|ω′| %g", accel.axis);
        const ImVec2 labelSize = ImGui::CalcTextSize(label);
        draw->AddText({hi.x - labelSize.x - pad, lo.y + pad}, kAcceleration, label);
        // Slerp's jumps: a marker at each key (ω⃗ is discontinuous there), with Δω; where the
        // keys are closer than a label's width, the largest jump's alone.
        const auto marker = [&](const sandbox::AccelerationPlot::Jump& j) {
            const float x = xAt(sandbox::keyTime(state, j.key));
            const float h = 0.5f * font;
            draw->AddTriangleFilled({x, bottom - h}, {x - 0.4f * h, bottom}, {x + 0.4f * h, bottom}, kAcceleration);
            std::snprintf(label, sizeof label, "Δω %.2f", j.jump);
            const float width = ImGui::CalcTextSize(label).x;
            const float textX = std::clamp(x - 0.5f * width, lo.x, hi.x - width);
            draw->AddText({textX, bottom - h - font}, kAcceleration, label);
        };
        if (crowdedJumps) {
            marker(accel.jumps[accel.largestJump]);
        } else {
            for (const sandbox::AccelerationPlot::Jump& j : accel.jumps) marker(j);
        }
    }
    const float x = xAt(sandbox::shownTime(state));
    draw->AddLine({x, lo.y}, {x, hi.y}, kAlphaCursor, 2.0f);
}

void matrixNumbers(const sandbox::AppState& state, sandbox::KeyCurveCache& curveCache) {
    const MatrixLerp m = sandbox::paneMatrixAt(state, curveCache.curves(state), sandbox::shownTime(state));
    textColoredf(kDimText, "%s", sandbox::matrixFormulaText(state).data());
    for (int row = 0; row < 3; ++row) {
        textf("[% .3f % .3f % .3f]", shown(m.m[0][row]), shown(m.m[1][row]),
                    shown(m.m[2][row]));
    }
    // Past the tolerance yet under "0.0000": two significant digits, so the deviation that
    // makes NOT A ROTATION is on screen beside it.
    textf("det M      = %s", sandbox::determinantText(m.det).c_str());
    textf("‖MᵀM − I‖ = %s", sandbox::deviationText(m.orthogonalityError).c_str());
    if (m.isRotation()) {
        textColoredf(kGreenText, "a rotation");
    } else {
        textColoredf(kRedText, "NOT A ROTATION");
    }
}

// The Euler pane's header: the order (combo), intrinsic/extrinsic (toggle) and the three
// turns one by one (toggle and slider), then the convention's formula. (The rings: key G.)
void eulerHeader(sandbox::AppState& state) {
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
    sameLineIfFits(toggleWidth("extrinsic"));
    bool extrinsicFrame = state.euler.frame == EulerFrame::Extrinsic;
    if (ImGui::Checkbox("extrinsic", &extrinsicFrame))
        state.euler.frame = extrinsicFrame ? EulerFrame::Extrinsic : EulerFrame::Intrinsic;
    sameLineIfFits(toggleWidth("1 by 1"));
    ImGui::Checkbox("1 by 1", &state.turns.shown);
    if (state.turns.shown) {
        // Beside the toggle when its text fits there, else on a row of its own (beside it, it
        // would be cut at the pane's edge at the default font).
        const ImGuiStyle& style = ImGui::GetStyle();
        sameLineIfFits(ImGui::CalcTextSize("turns 3.00").x + 2.0f * style.FramePadding.x + font);
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
        float step = toFloat(state.turns.step);
        if (ImGui::SliderFloat("##turnstep", &step, 0.0f, 3.0f, "turns %.2f"))
            state.turns.step = step;
    }
    textColoredf(kDimText, "%s", eulerFormula(state.euler).c_str());
}

void eulerNumbers(sandbox::AppState& state, sandbox::KeyCurveCache& curveCache) {
    eulerHeader(state);
    const sandbox::EulerReadout readout = sandbox::eulerReadout(state, curveCache.curves(state));
    const EulerLerp& e = readout.lerp;
    textColoredf(kDimText, "%s", sandbox::eulerFormulaText(state).data());
    auto row = [](const char* label, const Vec3& radians) {
        const Vec3 d = radians * kDegPerRad;
        textf("%s % 7.1f % 7.1f % 7.1f", label, shown(d.x, 0.05), shown(d.y, 0.05),
                    shown(d.z, 0.05));
    };
    if (state.keys.size() == 2) {
        row("e_A", e.a.angles);
        row("e_B", e.b.angles);
    } else {  // the segment's two keys
        const std::size_t i = sandbox::keySegment(state, sandbox::shownTime(state)).index;
        row(("e_" + sandbox::keyName(i)).c_str(), e.a.angles);
        row(("e_" + sandbox::keyName(i + 1)).c_str(), e.b.angles);
    }
    row("e  ", e.angles);
    // About the angles shown now, e(α): not keys A and B.
    const double singularDeg = readout.singular * kDegPerRad;
    const double distanceDeg = readout.distance * kDegPerRad;
    char ratio[48] = "ω = 0";
    if (readout.ratio) {
        std::snprintf(ratio, sizeof ratio, state.keys.size() > 2 ? "‖de/dT‖/ω = %.1f" : "‖de/dα‖/ω = %.1f",
                      *readout.ratio);
    }
    if (readout.locked) {
        textColoredf(kRedText, "GIMBAL LOCK (a2 = %.0f°)", singularDeg);
    } else if (readout.nearLock) {
        textColoredf(kRedText, "near gimbal lock: %.1f° from a2 = %.0f°", distanceDeg, singularDeg);
    } else {
        // The distance to the lock, not a2 itself: "a2 90.0° from 90°" read as a2 = 90°.
        textf("gimbal lock: no (%.1f° from a2 = %.0f°)", distanceDeg, singularDeg);
    }
    if (readout.nearLock) {
        textColoredf(kRedText, "%s", ratio);
        textColoredf(kRedText, "%s", sandbox::lostAxisText(state.euler, e.angles).c_str());
    } else {
        textColoredf(kDimText, "%s", ratio);
    }
}

// More than two keys: the scheme, chosen in the quaternion pane's header (the other panes
// follow: piecewise lerp with slerp, Catmull-Rom per channel otherwise).
void schemeHeader(sandbox::AppState& state) {
    constexpr SplineScheme kSchemes[] = {SplineScheme::Slerp, SplineScheme::CatmullRom, SplineScheme::Squad};
    for (std::size_t i = 0; i < 3; ++i) {
        const std::string label(toString(kSchemes[i]));
        if (i > 0) sameLineIfFits(toggleWidth(label.c_str()));
        if (ImGui::RadioButton(label.c_str(), state.scheme == kSchemes[i]))
            state.scheme = kSchemes[i];
    }
}

// The quaternion pane's q at T as â θ (the axis the pane's way round; "no axis" at θ = 0).
void axisAngleText(const sandbox::AppState& state, const sandbox::KeyCurves& curves, double time) {
    const AxisAngle aa = sandbox::quatPaneAxisAngle(state, curves, time);
    if (aa.hasAxis) {
        textf("â (%6.3f %6.3f %6.3f) θ %.1f°", shown(aa.axis.x), shown(aa.axis.y),
                    shown(aa.axis.z), aa.angle * kDegPerRad);
    } else {
        textf("θ = %.0f°, no axis", aa.angle * kDegPerRad);
    }
}

// Catmull-Rom or squad: the spline's formula, q(T), its segment and the control points used.
void splineNumbers(const sandbox::AppState& state, const sandbox::KeyCurves& curves, double time) {
    const sandbox::KeySegment segment = sandbox::keySegment(state, time);
    const std::size_t i = segment.index;
    const bool squad = state.scheme == SplineScheme::Squad;
    // (The whole formulas: math/spline.h and `rotlab calc spline --help`.)
    textColoredf(kDimText, "%s", sandbox::splineFormulaText(state).data());
    quatText("q ", sandbox::paneQuatAt(state, curves, time));
    axisAngleText(state, curves, time);
    textf("segment %s → %s, u = %.3f", sandbox::keyName(i).c_str(), sandbox::keyName(i + 1).c_str(), segment.u);
    if (squad) {
        quatText("s_i     ", curves.quat.outer[i]);
        quatText("s_{i+1} ", curves.quat.outer[i + 1]);
    } else {  // Catmull-Rom's inner Bézier points, named apart from the Euler angles' e
        quatText((std::string(sandbox::kBezierAfterName) + "    ").c_str(), curves.quat.outer[i]);
        quatText((std::string(sandbox::kBezierBeforeName) + " ").c_str(), curves.quat.inner[i + 1]);
    }
}

// `label value` on one line when it fits the panel, else `label` with `value` on the next
// (a quaternion is never split between its label's line and the next).
void labelledText(const std::string& label, const std::string& value) {
    const std::string line = label + " " + value;
    if (ImGui::CalcTextSize(line.c_str()).x <= ImGui::GetContentRegionAvail().x) {
        ImGui::TextUnformatted(line.c_str());
    } else {
        spacedText(label);
        spacedText(value);
    }
}

std::string quatString(const Quat& q) {
    char text[64];
    std::snprintf(text, sizeof text, "[%6.3f %6.3f %6.3f %6.3f]", shown(q.w), shown(q.x), shown(q.y), shown(q.z));
    return text;
}

void quatNumbers(sandbox::AppState& state, sandbox::KeyCurveCache& curveCache) {
    const double time = sandbox::shownTime(state);
    if (state.keys.size() > 2) {
        schemeHeader(state);
        if (state.scheme != SplineScheme::Slerp) return splineNumbers(state, curveCache.curves(state), time);
    }
    const sandbox::KeyCurves& curves = curveCache.curves(state);  // the scheme chosen above
    // The notes' power written out: T = R_b R_a⁻¹ named with its numbers, the way, θ read
    // from the powered quaternion, T^α with αθ, then q and its axis-angle.
    const sandbox::QuatPowerReadout r = sandbox::quatPowerReadout(state, curves);
    spacedTextColored(kDimText, r.formula);
    labelledText(r.transitionName, quatString(r.transition));
    // The two ways of T = R_b R_a⁻¹ (the readout's labels carry the angles, ±â at the flip;
    // in a pane too narrow for a label even on a row of its own, just the way and its angle);
    // the one in use is marked.
    const float room = ImGui::GetContentRegionAvail().x;
    const char* shortShown = toggleWidth(r.shortWay.c_str()) <= room ? r.shortWay.c_str() : r.shortWayCompact.c_str();
    const char* longShown = toggleWidth(r.longWay.c_str()) <= room ? r.longWay.c_str() : r.longWayCompact.c_str();
    if (ImGui::RadioButton(shortShown, state.path != PowerPath::Long)) state.path = PowerPath::Short;
    sameLineIfFits(toggleWidth(longShown));
    if (ImGui::RadioButton(longShown, state.path == PowerPath::Long)) state.path = PowerPath::Long;
    // Exactly what is powered: T itself or its antipode −T, and why.
    textColoredf(state.path == PowerPath::Long ? kRedText : kDimText, "%s", r.poweredLine.c_str());
    spacedTextColored(kDimText, r.thetaFormula);
    spacedText(r.thetaValues);
    spacedTextColored(kDimText, r.powerFormula);
    spacedText(r.powerValues);
    spacedText("q " + quatString(r.q));
    axisAngleText(state, curves, time);
    if (r.antipodeOfKey) {
        spacedTextColored(kGreenText, r.antipode);
        spacedTextColored(kGreenText, r.antipodeAngle);
    }
}

}  // namespace

void drawNumbers(sandbox::AppState& state, sandbox::KeyCurveCache& curveCache, const sandbox::Layout& layout,
                 const UiFonts& fonts) {
    for (const sandbox::PaneKind pane : sandbox::kAllPanes) {
        if (!sandbox::isShown(layout, pane)) continue;
        char name[32];
        std::snprintf(name, sizeof name, "##numbers%d", sandbox::paneIndex(pane));
        // Never clipped, never cut mid-number: a line too wide for a narrow pane at a projector
        // font wraps at its spaces (spacedText), and what is then too tall scrolls.
        // Only a panel narrower than its widest unbroken label (a phone at a projector font)
        // scrolls sideways; its text still wraps at the visible edge.
        const Viewport& rect = layout.numbers[sandbox::paneIndex(pane)];
        const bool sideways = rect.width < kNumbersScrollSidewaysFonts * ImGui::GetFontSize();
        if (beginPanel(name, rect, sideways ? ImGuiWindowFlags_HorizontalScrollbar : 0)) {
            if (fonts.mono) ImGui::PushFont(fonts.mono);
            switch (pane) {
                case sandbox::PaneKind::MatrixLerp: matrixNumbers(state, curveCache); break;
                case sandbox::PaneKind::EulerLerp: eulerNumbers(state, curveCache); break;
                case sandbox::PaneKind::QuatPower: quatNumbers(state, curveCache); break;
            }
            speedPlot(state, curveCache, pane);
            if (fonts.mono) ImGui::PopFont();
        }
        ImGui::End();
    }
}

}  // namespace rotlab::ui
