#include "ui/layout.h"

#include <algorithm>
#include <cmath>

namespace rotlab::ui {

namespace {

// ImGui's line height is the font size plus the item spacing; the frame padding makes a
// widget row a little taller. These factors are the font-relative sizes of the panels.
// Dear ImGui's default style, scaled with the font (ui::Frame scales it by font / 13 px):
// FramePadding.y 3, ItemSpacing.y 4, WindowPadding.y 8 at 13 px. A widget row is the font plus
// two frame paddings; rows are parted by the item spacing; the window pads top and bottom.
constexpr double kStyleFont = 13.0;
constexpr double kWidgetRowPerFont = 1.0 + 2.0 * 3.0 / kStyleFont;
constexpr double kItemSpacingPerFont = 4.0 / kStyleFont;
constexpr double kWindowPaddingPerFont = 8.0 / kStyleFont;
constexpr double kItemSpacingXPerFont = 8.0 / kStyleFont;
constexpr double kNumbersLines = 9.0;  // 8 text lines and a widget row
constexpr double kTextLinePerFont = 1.3;
constexpr double kPlotLines = 2.4;
constexpr double kInspectorFonts = 20.0;
constexpr double kInspectorFraction = 0.22;
constexpr double kMinPaneSize = 40.0;

}  // namespace

Layout computeLayout(const Vec2& windowSize, const AppState& state) {
    return computeLayout(windowSize, state.fontSize, state.inspector, state.keys.size());
}

Layout computeLayout(const Vec2& windowSize, float fontSize, InspectorVisibility inspector,
                     std::size_t keyCount) {
    const double w = std::max(windowSize.x, 1.0);
    const double h = std::max(windowSize.y, 1.0);
    const double f = std::max(static_cast<double>(fontSize), 6.0);

    Layout layout;
    // The toolbar spans the window, as many widget lines tall as its groups wrap into.
    double rows = 0.0;
    for (const bool starts : toolbarLineStarts(w / f - 2.0 * kWindowPaddingPerFont)) rows += starts;
    const double toolbarHeight = std::round(std::min(
        (rows * (kWidgetRowPerFont + kItemSpacingPerFont) - kItemSpacingPerFont +
         2.0 * kWindowPaddingPerFont) * f,
        0.4 * h));
    const double inspectorWidth =
        inspector == InspectorVisibility::Hidden
            ? 0.0
            : std::round(std::min(std::max(kInspectorFonts * f, kInspectorFraction * w),
                                  std::max(w - kPaneCount * kMinPaneSize, 0.0)));
    const double panesWidth = w - inspectorWidth;
    // The timeline: one widget row (its buttons and track) within the window's padding.
    const double timelineHeight =
        keyCount > 2 ? std::round(std::min((kWidgetRowPerFont + 2.0 * kWindowPaddingPerFont) * f,
                                           std::max(h - toolbarHeight, 0.0)))
                     : 0.0;
    const double top = toolbarHeight + timelineHeight;
    const double below = std::max(h - top, 0.0);
    const double numbersHeight = std::round(std::min(
        (kNumbersLines + kPlotLines) * kTextLinePerFont * f + f, std::max(below - kMinPaneSize, 0.0)));
    const double paneHeight = std::max(below - numbersHeight, 0.0);

    layout.toolbar = {0.0, 0.0, w, toolbarHeight};
    layout.timeline = {0.0, toolbarHeight, w, timelineHeight};
    layout.inspector = {panesWidth, top, inspectorWidth, below};
    for (int i = 0; i < kPaneCount; ++i) {
        const double x0 = std::round(panesWidth * i / kPaneCount);
        const double x1 = std::round(panesWidth * (i + 1) / kPaneCount);
        layout.panes[i] = {x0, top, x1 - x0, paneHeight};
        layout.numbers[i] = {x0, top + paneHeight, x1 - x0, numbersHeight};
    }
    return layout;
}

std::array<bool, kToolbarGroups.size()> toolbarLineStarts(double roomFonts) {
    std::array<bool, kToolbarGroups.size()> starts{};
    double used = 0.0;
    for (std::size_t i = 0; i < kToolbarGroups.size(); ++i) {
        const ToolbarGroupSpec& g = kToolbarGroups[i];
        starts[i] = i == 0 || g.startsRow || used + kItemSpacingXPerFont + g.widthFonts > roomFonts;
        used = starts[i] ? g.widthFonts : used + kItemSpacingXPerFont + g.widthFonts;
    }
    return starts;
}

bool contains(const Viewport& r, const Vec2& p) {
    return p.x >= r.x && p.x < r.x + r.width && p.y >= r.y && p.y < r.y + r.height;
}

std::optional<PaneKind> paneAt(const Layout& layout, const Vec2& pixel) {
    for (const PaneKind pane : kAllPanes) {
        if (contains(layout.panes[paneIndex(pane)], pixel)) return pane;
    }
    return std::nullopt;
}

render::PixelRect toFramebufferRect(const Viewport& rect, const Vec2& windowSize,
                                    int framebufferWidth, int framebufferHeight) {
    const double sx = framebufferWidth / std::max(windowSize.x, 1.0);
    const double sy = framebufferHeight / std::max(windowSize.y, 1.0);
    const int x0 = static_cast<int>(std::lround(rect.x * sx));
    const int x1 = static_cast<int>(std::lround((rect.x + rect.width) * sx));
    const int yTop = static_cast<int>(std::lround(rect.y * sy));
    const int yBottom = static_cast<int>(std::lround((rect.y + rect.height) * sy));
    return {x0, framebufferHeight - yBottom, std::max(x1 - x0, 1), std::max(yBottom - yTop, 1)};
}

}  // namespace rotlab::ui
