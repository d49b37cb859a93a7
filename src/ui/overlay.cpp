// Over the 3D panes: the separator lines between the regions, each pane's title (and the
// matrix pane's NOT A ROTATION), and the arcball's circle, v0, v1 and arc.
#include "math/interpolation.h"
#include "sandbox/keyframes.h"
#include "sandbox/pane_view.h"
#include "ui/panel_style.h"
#include "ui/panels.h"
#include "ui/drag_style_ui.h"
#include "ui/s3_scene.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <cfloat>
#include <iterator>
#include <numbers>
#include <string_view>
#include <vector>

namespace rotlab::ui {

namespace {

// The arc from v0 to v1 on the unit sphere, seen through the screen-space hack: a point v
// of the hemisphere sits at pixel c + r (v.x, −v.y).
Vec2 spherePoint(const ScreenCircle& c, const Vec3& v) { return c.center + c.radius * Vec2{v.x, -v.y}; }
ImVec2 spherePixel(const ScreenCircle& c, const Vec3& v) { return toImVec(spherePoint(c, v)); }

// The fewest segments n whose chords stay within half a pixel of a circle of radius r (the
// circle is a 2 px anti-aliased line; each segment is six triangles to rasterize): the
// sagitta r (1 − cos(π/n)) ≤ ½ px, so n = ⌈π / acos(1 − 1/(2r))⌉, within [24, 128].
int circleSegments(double radiusPixels) {
    constexpr double kMaxSagittaPixels = 0.5;
    if (!(radiusPixels > kMaxSagittaPixels)) return 24;
    const double n = std::ceil(std::numbers::pi / std::acos(1.0 - kMaxSagittaPixels / radiusPixels));
    return static_cast<int>(std::clamp(n, 24.0, 128.0));
}

// One-pixel lines along the edges the panes, numbers panels, toolbar and inspector share.
void drawSeparators(ImDrawList* draw, const sandbox::Layout& layout) {
    // Pixel row y (or column x) from a to b, as a one-pixel rectangle: two triangles, where an
    // anti-aliased line is six that each cross the screen (llvmpipe's cost is per triangle
    // and tile), for the same pixels.
    auto horizontal = [&](double y, double a, double b) {
        draw->AddRectFilled({toFloat(a), toFloat(y)}, {toFloat(b), toFloat(y + 1.0)}, kSeparator);
    };
    auto vertical = [&](double x, double a, double b) {
        draw->AddRectFilled({toFloat(x), toFloat(a)}, {toFloat(x + 1.0), toFloat(b)}, kSeparator);
    };
    const Viewport& toolbar = layout.toolbar;
    horizontal(toolbar.y + toolbar.height - 1.0, toolbar.x, toolbar.x + toolbar.width);
    if (const Viewport& t = layout.timeline; t.height > 0.0) horizontal(t.y + t.height - 1.0, t.x, t.x + t.width);
    if (const Viewport& t = layout.tabs; t.height > 0.0) horizontal(t.y + t.height - 1.0, t.x, t.x + t.width);
    bool firstShown = true;
    for (const sandbox::PaneKind pane : sandbox::kAllPanes) {
        if (!sandbox::isShown(layout, pane)) continue;
        const Viewport& vp = layout.panes[sandbox::paneIndex(pane)];
        const Viewport& numbers = layout.numbers[sandbox::paneIndex(pane)];
        // The numbers under the pane (or beside it, in a landscape one-pane layout).
        if (numbers.y > vp.y) {
            horizontal(numbers.y - 1.0, numbers.x, numbers.x + numbers.width);
        } else if (numbers.width > 0.0) {
            vertical(numbers.x - 1.0, numbers.y, numbers.y + numbers.height);
        }
        if (!firstShown) vertical(vp.x - 1.0, vp.y, numbers.y + numbers.height);
        firstShown = false;
    }
    if (layout.inspector.width > 0.0 && !layout.inspectorDrawer) {
        vertical(layout.inspector.x - 1.0, layout.inspector.y, layout.inspector.y + layout.inspector.height);
    }
}

// More than two keys: each key's point on the trail as a dot (every pane's trail passes through
// it: each scheme interpolates the keys), the selected key's ringed, one dot a dot's width
// where keys crowd (sandbox::keyDots). With two keys the trail's ends are the keys.
void drawKeyDots(ImDrawList* draw, const sandbox::AppState& state, const Viewport& vp, float font) {
    for (const sandbox::KeyDot& dot : sandbox::keyDots(state, vp, font)) {
        const ImVec2 at = toImVec(dot.pixel);
        draw->AddCircleFilled(at, 0.28f * font, IM_COL32(255, 255, 255, 230), 8);
        if (dot.selected) draw->AddCircle(at, 0.5f * font, IM_COL32(255, 217, 51, 255), 12, 2.0f);
    }
}

}  // namespace

namespace {

constexpr ImU32 kTitleColor = IM_COL32(235, 235, 240, 255);
constexpr ImU32 kV0Color = IM_COL32(90, 200, 255, 255);
constexpr ImU32 kV1Color = IM_COL32(255, 110, 220, 255);
// The pointer's path on the sphere and the great-circle arc v0 → v1: colours of their own,
// apart from the trail's yellow (render::PaneScene::trailColor).
constexpr ImU32 kPointerPathColor = IM_COL32(120, 230, 140, 255);
constexpr ImU32 kGreatArcColor = IM_COL32(255, 255, 255, 150);

// `text` at `pos` in `font` at `size`, shrunk (never below the text font) so it fits `width`.
void fittedText(ImDrawList* draw, ImFont* font, float size, float minSize, ImVec2 pos, float width,
                ImU32 color, std::string_view text) {
    const float natural = font->CalcTextSizeA(size, FLT_MAX, 0.0f, text.data(),
                                              text.data() + text.size()).x;
    const float fitted = natural > width && natural > 0.0f ? std::max(minSize, size * width / natural)
                                                           : size;
    draw->AddText(font, fitted, pos, color, text.data(), text.data() + text.size());
}

// While dragging in a pane: the radii to v0 and v1, the path the pointer took on the sphere,
// the great-circle arc from v0 to v1 (its angle is φ, the rotation asked for θ = 2φ), the two
// labels (apart when v0 and v1 meet), and a legend in the pane's lower left.
void drawDrag(ImDrawList* draw, const sandbox::ActiveDrag& drag, const ScreenCircle& circle,
              const Viewport& vp, ImFont* labelFont, float labelSize) {
    const float font = ImGui::GetFontSize();
    const Vec3& v0 = drag.arcball.v0();
    const Vec3& v1 = drag.arcball.v1();
    const ImVec2 c = toImVec(circle.center);
    const ImVec2 p0 = spherePixel(circle, v0);
    const ImVec2 p1 = spherePixel(circle, v1);
    draw->AddLine(c, p0, kV0Color, 3.0f);
    draw->AddLine(c, p1, kV1Color, 3.0f);
    // The great-circle arc from c0 to c1 (v0 → v1; constrained, along the constraint's
    // circle), thin.
    auto pixels = [&](const std::vector<Vec3>& onSphere) {
        std::vector<Vec2> points;
        points.reserve(onSphere.size());
        for (const Vec3& v : onSphere) points.push_back(spherePoint(circle, v));
        return points;
    };
    drawPolyline(draw, pixels(sandbox::dragArc(drag.arcball, 49)), kGreatArcColor, 1.5f);
    // The path the pointer took, lifted onto the sphere (outside the circle: along the rim).
    drawPolyline(draw, pixels(drag.pointerPath), kPointerPathColor, 3.0f);
    // Labels beside their tips; when the tips (nearly) meet, v0 goes left and v1 right.
    const ImVec2 v0Size = labelFont->CalcTextSizeA(labelSize, FLT_MAX, 0.0f, "v0");
    const float dx = p1.x - p0.x, dy = p1.y - p0.y;
    const bool apart = dx * dx + dy * dy >= labelSize * labelSize * 2.0f;
    draw->AddText(labelFont, labelSize, apart ? ImVec2{p0.x + 4.0f, p0.y} : ImVec2{p0.x - 4.0f - v0Size.x, p0.y},
                  kV0Color, "v0");
    draw->AddText(labelFont, labelSize, {p1.x + 4.0f, p1.y}, kV1Color, "v1");
    // The legend, one entry a line, bottom left of the pane.
    struct Entry {
        ImU32 color;
        const char* text;
    };
    const bool constrained = drag.arcball.axis().has_value();
    const Entry entries[] = {{kV0Color, "v0: the press point"},
                             {kV1Color, "v1: the pointer now"},
                             {kPointerPathColor, "the pointer's path on the sphere"},
                             {kGreatArcColor, constrained ? "arc c0 → c1: φ, θ = 2φ applied"
                                                          : "great circle v0 → v1: φ, θ = 2φ"},
                             {kConstraintColour, "constraint circle ⊥ axis, c0, c1"}};
    const std::size_t shownEntries = constrained ? std::size(entries) : std::size(entries) - 1;
    const float line = 1.2f * font;
    float y = toFloat(vp.y + vp.height) - line * static_cast<float>(shownEntries) - 0.4f * font;
    const float x = toFloat(vp.x) + 0.5f * font;
    for (std::size_t i = 0; i < shownEntries; ++i) {
        const Entry& e = entries[i];
        draw->AddLine({x, y + 0.55f * font}, {x + 1.5f * font, y + 0.55f * font}, e.color, 3.0f);
        draw->AddText({x + 2.0f * font, y}, kTitleColor, e.text);
        y += line;
    }
}

}  // namespace

void drawOverlay(const sandbox::AppState& state, sandbox::KeyCurveCache& curveCache, const sandbox::Layout& layout,
                 const UiFonts& fonts) {
    // Dear ImGui's background draw list: over the 3D panes (drawn before Dear ImGui), under
    // every window — so the floating Help window covers the overlay instead of the reverse.
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    drawSeparators(draw, layout);
    const float font = ImGui::GetFontSize();
    const sandbox::KeyCurves& curves = curveCache.curves(state);
    const MatrixLerp matrix = sandbox::paneMatrixAt(state, curves, sandbox::shownTime(state));
    ImFont* titleFont = fonts.title ? fonts.title : ImGui::GetFont();
    const float titleSize = fonts.title ? fonts.title->FontSize * ImGui::GetIO().FontGlobalScale : font;  // logical pixels
    for (const sandbox::PaneKind pane : sandbox::kAllPanes) {
        if (!sandbox::isShown(layout, pane)) continue;
        const Viewport& vp = layout.panes[sandbox::paneIndex(pane)];
        const ImVec2 topLeft{toFloat(vp.x), toFloat(vp.y)};
        const float textWidth = toFloat(vp.width) - font;
        draw->PushClipRect(topLeft, {toFloat(vp.x + vp.width), toFloat(vp.y + vp.height)}, true);
        if (state.showS3 && pane == sandbox::PaneKind::QuatPower) {  // the S³ view instead of the pane
            drawS3Scene(draw, state, curves, vp, fonts);
            draw->PopClipRect();
            continue;
        }
        drawKeyDots(draw, state, vp, font);
        // The title, and the matrix pane's warning, large enough for the back of the room and
        // shrunk to fit a narrow pane (never clipped).
        float y = topLeft.y + 0.3f * font;
        // The full title shrunk to fit, or where even shrunk it is too wide, the short one.
        const std::string title = sandbox::paneTitle(pane, state);
        const bool fits = titleFont->CalcTextSizeA(font, FLT_MAX, 0.0f, title.c_str()).x <= textWidth;
        fittedText(draw, titleFont, titleSize, font, {topLeft.x + 0.5f * font, y}, textWidth,
                   kTitleColor, fits ? title : sandbox::paneShortTitle(pane, state));
        y += titleSize + 0.1f * font;
        if (pane == sandbox::PaneKind::MatrixLerp && !matrix.isRotation()) {
            fittedText(draw, titleFont, titleSize, font, {topLeft.x + 0.5f * font, y}, textWidth,
                       kRed, "NOT A ROTATION");
            y += titleSize + 0.1f * font;
        }
        // While a key is dragged every pane shows that key (shownTime): say so.
        if (state.drag && state.drag->target != sandbox::DragTarget::Eye) {
            fittedText(draw, ImGui::GetFont(), font, 0.75f * font, {topLeft.x + 0.5f * font, y},
                       textWidth, kGreenTextU32, sandbox::draggedKeyText(state, state.drag->key));
        }
        // The arcball sphere's circle; while dragging in this pane, v0, v1 and the arc.
        const bool draggingHere = state.drag && state.drag->pane == pane;
        std::optional<ScreenCircle> circle =
            draggingHere ? std::optional<ScreenCircle>(state.drag->arcball.circle())
                         : sandbox::arcballCircle(state, vp);
        if (circle) {
            draw->AddCircle(toImVec(circle->center), toFloat(circle->radius),
                            IM_COL32(255, 255, 255, draggingHere ? 200 : 90),
                            circleSegments(circle->radius), 2.0f);
        }
        if (draggingHere && circle) {
            drawDrag(draw, *state.drag, *circle, vp, titleFont, titleSize);
            if (const ArcballDrag& a = state.drag->arcball; a.axis()) {
                drawConstraintCircle(draw, *circle, *a.axis(), a.constrainedV0(), a.constrainedV1());
            }
        }
        draw->PopClipRect();
    }
}

}  // namespace rotlab::ui
