#include "ui/s3_scene.h"

#include "math/spline.h"
#include "ui/panel_style.h"
#include "sandbox/s3_view.h"

#include <glm/geometric.hpp>
#include <numbers>
#include <optional>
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
constexpr ImU32 kHalo = IM_COL32(200, 205, 215, 150);
// Beyond this |p| a curve is off any pane: stop drawing it (and restart when it returns).
constexpr double kDrawRadius = sandbox::kS3DrawRadius;

ImU32 withAlpha(ImU32 colour, int alpha) {
    return (colour & ~IM_COL32_A_MASK) | (static_cast<ImU32>(alpha) << IM_COL32_A_SHIFT);
}

// A curve of the projected ball; the stretches outside the unit sphere (w < 0) thinner and
// fainter, so a curve that leaves the ball is seen to, whatever the view's turn.
void polyline(ImDrawList* draw, const ScreenCircle& c, const Quat& view, const sandbox::S3Polyline& points,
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
        const Vec2 at = sandbox::s3Pixel(c, view, *p);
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

// One of the sphere's great circles (w = 0): its front half (toward the viewer) brighter
// and wider than its back, so the sphere reads as a ball and a point on it as front or back.
void sphereCircle(ImDrawList* draw, const ScreenCircle& c, const Quat& view, int axis) {
    std::vector<Vec2> run;
    bool runFront = true;
    auto flush = [&] {
        if (run.size() >= 2) {
            drawPolyline(draw, run, runFront ? kSphereFaint : withAlpha(kSphereFaint, 25), runFront ? 1.5f : 1.0f);
        }
        run.clear();
    };
    for (int i = 0; i <= 48; ++i) {
        const double t = 2.0 * std::numbers::pi * i / 48;
        Vec3 p{0.0};
        p[(axis + 1) % 3] = std::cos(t);
        p[(axis + 2) % 3] = std::sin(t);
        const bool front = sandbox::s3Depth(view, p) >= 0.0;
        const Vec2 at = sandbox::s3Pixel(c, view, p);
        if (!run.empty() && front != runFront) {
            const Vec2 last = run.back();
            flush();
            run.push_back(last);
        }
        runFront = front;
        run.push_back(at);
    }
    flush();
}

// A key or Q: its size by depth (the sphere's front larger than its back), a halo and the
// tag " w<0" outside the ball, " w=0" on the sphere, so a point drawn inside the outline is
// not read as inside the ball.
void marker(ImDrawList* draw, const ScreenCircle& c, const Quat& view, const std::optional<Vec3>& p,
            ImU32 colour, bool filled, float radius, const std::string& label) {
    if (!p || glm::length(*p) > kDrawRadius) return;
    const ImVec2 at = toImVec(sandbox::s3Pixel(c, view, *p));
    const float r = sandbox::s3MarkerRadius(radius, sandbox::s3Depth(view, *p));
    const std::string tag = sandbox::s3WTag(*p);
    if (!tag.empty()) draw->AddCircle(at, r + 3.0f, kHalo, 16, 1.5f);
    if (filled) {
        draw->AddCircleFilled(at, r, colour, 16);
    } else {
        draw->AddCircle(at, r, colour, 16, 2.0f);
    }
    const std::string text = label + tag;
    draw->AddText({at.x + r + 2.0f, at.y - r - 2.0f}, colour, text.c_str());
}

}  // namespace

void drawS3Scene(ImDrawList* draw, const sandbox::AppState& state, const sandbox::KeyCurves& curves,
                 const Viewport& pane, const UiFonts& fonts) {
    const float font = ImGui::GetFontSize();
    const ScreenCircle c = sandbox::s3Circle(pane, state.fontSize);
    const Quat& view = state.s3View;
    const sandbox::S3View s = sandbox::buildS3View(state, curves);

    // The unit sphere, w = 0 (the half turns): its outline, and three great circles for depth.
    draw->AddCircle(toImVec(c.center), toFloat(c.radius), kSphere, 64, 2.0f);
    for (int axis = 0; axis < 3; ++axis) sphereCircle(draw, c, view, axis);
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
    // The legend: only what is drawn (ui/s3_scene.h s3Legend).
    const std::vector<sandbox::S3LegendEntry> entries = sandbox::s3Legend(s, state);
    const auto swatch = [&](sandbox::S3LegendEntry::Swatch w) -> std::optional<ImU32> {
        using Swatch = sandbox::S3LegendEntry::Swatch;
        switch (w) {
            case Swatch::PaneWay: return kS3QuatColour;
            case Swatch::OtherWay: return withAlpha(kS3QuatColour, 90);
            case Swatch::Matrix: return kS3MatrixColour;
            case Swatch::Euler: return kS3EulerColour;
            case Swatch::Sphere: return kSphere;
            case Swatch::Outside: return withAlpha(kS3QuatColour, 127);
            case Swatch::Drag: return kDragPath;
            case Swatch::None: return std::nullopt;
        }
        return std::nullopt;
    };
    float y = topLeft.y + 0.6f * font + titleSize;
    // A backing under the legend, so curves and markers far out do not run through its text.
    draw->AddRectFilled({topLeft.x, y - 0.2f * font},
                        {topLeft.x + 19.0f * font, y + (1.15f * static_cast<float>(entries.size()) + 0.1f) * font},
                        IM_COL32(28, 31, 36, 210));  // render::kSceneBackground
    for (const sandbox::S3LegendEntry& e : entries) {
        const float x = topLeft.x + 0.5f * font;
        if (const std::optional<ImU32> colour = swatch(e.swatch)) {
            draw->AddLine({x, y + 0.55f * font}, {x + 1.6f * font, y + 0.55f * font}, *colour, 3.0f);
            draw->AddText({x + 2.0f * font, y}, kDim, e.text.c_str());
        } else {
            draw->AddText({x, y}, kDim, e.text.c_str());
        }
        y += 1.15f * font;
    }
    // The one line that says what the ball means.
    const float bottom = toFloat(pane.y + pane.height);
    draw->AddText({topLeft.x + 0.5f * font, bottom - 1.5f * font}, kText,
                  "inside: w > 0   sphere: w = 0   outside: w < 0");
}

}  // namespace rotlab::ui
