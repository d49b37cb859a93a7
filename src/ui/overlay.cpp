// Over the 3D panes: the separator lines between the regions, each pane's title (and the
// matrix pane's NOT A ROTATION), and the arcball's circle, v0, v1 and arc.
#include "math/interpolation.h"
#include "ui/pane_view.h"
#include "ui/panel_style.h"
#include "ui/panels.h"
#include "ui/drag_style_ui.h"
#include "ui/s3_view.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace rotlab::ui {

namespace {

// The arc from v0 to v1 on the unit sphere, seen through the screen-space hack: a point v
// of the hemisphere sits at pixel c + r (v.x, −v.y).
ImVec2 spherePixel(const ScreenCircle& c, const Vec3& v) {
    return toImVec(c.center + c.radius * Vec2{v.x, -v.y});
}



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
        if (state.showS3 && pane == PaneKind::QuatPower) {  // the S³ view instead of the pane
            drawS3View(draw, state, vp, fonts);
            draw->PopClipRect();
            continue;
        }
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
            if (const ArcballDrag& a = state.drag->arcball; a.axis()) {
                drawConstraintCircle(draw, *circle, *a.axis(), a.constrainedV0(), a.constrainedV1());
            }
            draw->AddPolyline(points, kArcPoints + 1, IM_COL32(255, 215, 60, 255), 0, 3.0f);
            draw->AddText(titleFont, titleSize, {p0.x + 4.0f, p0.y}, IM_COL32(90, 200, 255, 255), "v0");
            draw->AddText(titleFont, titleSize, {p1.x + 4.0f, p1.y}, IM_COL32(255, 110, 220, 255), "v1");
        }
        draw->PopClipRect();
    }
}

}  // namespace rotlab::ui
