#include "ui/s3_view.h"

#include "math/spline.h"
#include "ui/panel_style.h"
#include "ui/s3_scene.h"

#include <glm/geometric.hpp>
#include <numbers>
#include <string>

namespace rotlab::ui {

namespace {

constexpr ImU32 kSphere = IM_COL32(200, 205, 215, 170);
constexpr ImU32 kSphereFaint = IM_COL32(200, 205, 215, 55);
constexpr ImU32 kKeyA = IM_COL32(140, 235, 140, 255);
constexpr ImU32 kKeyB = IM_COL32(255, 140, 225, 255);
constexpr ImU32 kText = IM_COL32(235, 235, 240, 255);
constexpr ImU32 kDragPath = IM_COL32(120, 255, 140, 255);
constexpr ImU32 kDim = IM_COL32(180, 184, 194, 255);
// Beyond this |p| a curve is off any pane: stop drawing it (and restart when it returns).
constexpr double kDrawRadius = 40.0;

ImU32 withAlpha(ImU32 colour, int alpha) {
    return (colour & ~IM_COL32_A_MASK) | (static_cast<ImU32>(alpha) << IM_COL32_A_SHIFT);
}

// A curve of the projected ball; the stretches outside the unit sphere (w < 0) thinner and
// fainter, so a curve that leaves the ball is seen to, whatever the view's turn.
void polyline(ImDrawList* draw, const ScreenCircle& c, const Quat& view, const S3Polyline& points,
              ImU32 colour, float thickness) {
    std::vector<Vec2> run;
    run.reserve(points.size());
    bool runOutside = false;
    auto flush = [&] {
        if (run.size() >= 2) {
            const int alpha = static_cast<int>((colour >> IM_COL32_A_SHIFT) & 0xFFu);
            const ImU32 col = runOutside ? withAlpha(colour, alpha / 2) : colour;
            drawPolyline(draw, run, col, runOutside ? 0.6f * thickness : thickness);
        }
        run.clear();
    };
    for (const std::optional<Vec3>& p : points) {
        if (!p || glm::length(*p) > kDrawRadius) {
            flush();
            continue;
        }
        const Vec2 at = s3Pixel(c, view, *p);
        const bool outside = glm::dot(*p, *p) > 1.0;
        if (!run.empty() && outside != runOutside) {
            flush();
            run.push_back(at);  // no gap: the next run starts where this one ended
        }
        runOutside = outside;
        if (run.empty() || run.back() != at) run.push_back(at);
    }
    flush();
}

void marker(ImDrawList* draw, const ScreenCircle& c, const Quat& view, const std::optional<Vec3>& p,
            ImU32 colour, bool filled, float radius, const std::string& label) {
    if (!p || glm::length(*p) > kDrawRadius) return;
    const ImVec2 at = toImVec(s3Pixel(c, view, *p));
    if (filled) {
        draw->AddCircleFilled(at, radius, colour, 16);
    } else {
        draw->AddCircle(at, radius, colour, 16, 2.0f);
    }
    draw->AddText({at.x + radius + 2.0f, at.y - radius - 2.0f}, colour, label.c_str());
}

}  // namespace

void drawS3View(ImDrawList* draw, const AppState& state, const Viewport& pane, const UiFonts& fonts) {
    const float font = ImGui::GetFontSize();
    const ScreenCircle c = s3Circle(pane, state.fontSize);
    const Quat& view = state.s3View;
    const S3Scene s = s3Scene(state);

    // The unit sphere, w = 0 (the half turns): its outline, and three great circles for depth.
    draw->AddCircle(toImVec(c.center), toFloat(c.radius), kSphere, 64, 2.0f);
    for (int axis = 0; axis < 3; ++axis) {
        S3Polyline circle;
        for (int i = 0; i <= 48; ++i) {
            const double t = 2.0 * std::numbers::pi * i / 48;
            Vec3 p{0.0};
            p[(axis + 1) % 3] = std::cos(t);
            p[(axis + 2) % 3] = std::sin(t);
            circle.push_back(p);
        }
        polyline(draw, c, view, circle, kSphereFaint, 1.0f);
    }
    // The other panes' paths, then the quaternion pane's two arcs (its own way bright), or,
    // with a spline scheme, its spline bright and both arcs faint.
    const bool spline = !s.splinePath.empty();
    polyline(draw, c, view, s.matrixPath, kS3MatrixColour, 2.0f);
    polyline(draw, c, view, s.eulerPath, kS3EulerColour, 2.0f);
    if (!spline) {
        polyline(draw, c, view, s.longHighlighted ? s.shortArc : s.longArc, withAlpha(kS3QuatColour, 90), 1.5f);
        polyline(draw, c, view, s.longHighlighted ? s.longArc : s.shortArc, kS3QuatColour, 4.0f);
    } else {  // a spline's Q(T) leaves the slerp arc between the keys: both arcs faint
        polyline(draw, c, view, s.longArc, withAlpha(kS3QuatColour, 90), 1.5f);
        polyline(draw, c, view, s.shortArc, withAlpha(kS3QuatColour, 90), 1.5f);
        polyline(draw, c, view, s.splinePath, kS3QuatColour, 4.0f);
    }
    polyline(draw, c, view, s.dragPath, kDragPath, 3.0f);
    marker(draw, c, view, s.keyA, kKeyA, true, 6.0f, s.nameA);
    marker(draw, c, view, s.keyB, kKeyB, true, 6.0f, s.nameB);
    marker(draw, c, view, s.minusA, kKeyA, false, 6.0f, "−" + s.nameA);
    marker(draw, c, view, s.minusB, kKeyB, false, 6.0f, "−" + s.nameB);
    marker(draw, c, view, s.current, kS3QuatColour, true, 7.0f, s.nameQ);
    marker(draw, c, view, s.minusCurrent, kS3QuatColour, false, 7.0f, "−" + s.nameQ);

    // Title, legend, caption.
    ImFont* titleFont = fonts.title ? fonts.title : ImGui::GetFont();
    const float titleSize = fonts.title ? fonts.title->FontSize * ImGui::GetIO().FontGlobalScale : font;  // logical pixels
    const ImVec2 topLeft{toFloat(pane.x), toFloat(pane.y)};
    draw->AddText(titleFont, titleSize, {topLeft.x + 0.5f * font, topLeft.y + 0.3f * font}, kText,
                  "S³ from −1: p = v/(1+w)");
    struct Entry { ImU32 colour; std::string text; };
    const Entry entries[] = {
        {kS3QuatColour, spline ? std::string(toString(state.scheme)) + " (the pane's way)"
                        : s.longHighlighted ? "long arc (the pane's way)" : "short arc (the pane's way)"},
        {withAlpha(kS3QuatColour, 90), spline ? "slerp arcs, short and long" : s.longHighlighted ? "short arc" : "long arc"},
        // With a spline scheme the matrix entries and Euler angles follow Catmull-Rom.
        {kS3MatrixColour, spline ? "matrix by Catmull-Rom, nearest" : "matrix lerp, nearest rotation"},
        {kS3EulerColour, spline ? "Euler angles by Catmull-Rom" : "Euler lerp"},
        {kSphere, "sphere w = 0: the half turns"},
        {withAlpha(kS3QuatColour, 127), "thin, faint: outside the ball, w < 0"},
    };
    float y = topLeft.y + 0.6f * font + titleSize;
    // A backing under the legend, so curves and markers far out do not run through its text.
    draw->AddRectFilled({topLeft.x, y - 0.2f * font}, {topLeft.x + 19.0f * font, y + (s.dragPath.empty() ? 9.1f : 10.25f) * font},
                        IM_COL32(28, 31, 36, 210));  // render::kSceneBackground
    for (const Entry& e : entries) {
        const float x = topLeft.x + 0.5f * font;
        draw->AddLine({x, y + 0.55f * font}, {x + 1.6f * font, y + 0.55f * font}, e.colour, 3.0f);
        draw->AddText({x + 2.0f * font, y}, kDim, e.text.c_str());
        y += 1.15f * font;
    }
    if (!s.dragPath.empty()) {
        const float x = topLeft.x + 0.5f * font;
        draw->AddLine({x, y + 0.55f * font}, {x + 1.6f * font, y + 0.55f * font}, kDragPath, 3.0f);
        draw->AddText({x + 2.0f * font, y}, kDim, "the dragged key, press → now");
        y += 1.15f * font;
    }
    const std::string dots = "dots " + s.nameA + ", " + s.nameB + ", " + s.nameQ + "; rings −" + s.nameA +
                             ", −" + s.nameB + ", −" + s.nameQ;
    draw->AddText({topLeft.x + 0.5f * font, y}, kDim, dots.c_str());
    draw->AddText({topLeft.x + 0.5f * font, y + 1.15f * font}, kDim, "−Q at −p/|p|²: the same rotation");
    // The one line that says what the ball means.
    const float bottom = toFloat(pane.y + pane.height);
    draw->AddText({topLeft.x + 0.5f * font, bottom - 1.5f * font}, kText,
                  "inside: w > 0   sphere: w = 0   outside: w < 0");
}

}  // namespace rotlab::ui
