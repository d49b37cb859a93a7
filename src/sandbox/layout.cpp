#include "sandbox/layout.h"

#include <algorithm>
#include <cmath>

namespace rotlab::sandbox {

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
// The numbers: 12 text lines and a widget row where the window has the room (the quaternion
// pane writes its power out: T, θ = 2·atan2(|v|, w), T^α, q); the layout turns Projector only
// once they get less than a fifth under 8 text lines and a widget row.
constexpr double kNumbersLines = 13.0;
constexpr double kNumbersLinesBeforeProjector = 9.0;
constexpr double kTextLinePerFont = 1.3;
constexpr double kPlotLines = 2.4;
constexpr double kInspectorFonts = 20.0;
constexpr double kInspectorFraction = 0.22;
constexpr double kMinPaneSize = 40.0;
// Three panes side by side only while each is at least this many font sizes wide (their
// numbers' widest unbroken labels fit).
constexpr double kPaneMinFonts = 11.0;
// The 3D views' share of the window's height that the numbers never take.
constexpr double kViewsShareOfHeight = 0.5;
constexpr double kNumbersCappedShare = 0.8;
// One pane: its numbers beside it when the window is this much wider than tall.
constexpr double kLandscapeAspect = 1.2;
constexpr double kSideNumbersFonts = 26.0;
// The inspector drawer: at least 20 font sizes, or this share of the width.
constexpr double kDrawerFraction = 0.3;
// A card's window around its text: two window paddings and a scrollbar (8, 8 and 14 at 13 px).
constexpr double kCardChromePerFont = (2.0 * 8.0 + 14.0) / kStyleFont;

}  // namespace

LayoutRequest layoutRequest(const Vec2& windowSize, const AppState& state) {
    LayoutRequest request;
    request.windowSize = windowSize;
    request.fontSize = state.fontSize;
    request.inspector = state.inspector;
    request.keyCount = state.keys.size();
    request.shownPane = state.shownPane;
    request.soloPane = state.soloPane;
    return request;
}

Layout computeLayout(const Vec2& windowSize, const AppState& state) {
    return computeLayout(layoutRequest(windowSize, state));
}

Layout frameLayout(const AppState& state, const FrameInput& input) {
    return computeLayout(layoutRequest(input.windowSize, state));
}

Layout computeLayout(const Vec2& windowSize, float fontSize, InspectorVisibility inspector,
                     std::size_t keyCount) {
    LayoutRequest request;
    request.windowSize = windowSize;
    request.fontSize = fontSize;
    request.inspector = inspector;
    request.keyCount = keyCount;
    return computeLayout(request);
}

bool isShown(const Layout& layout, PaneKind pane) {
    const Viewport& vp = layout.panes[paneIndex(pane)];
    return vp.width > 0.0 && vp.height > 0.0;
}

Layout computeLayout(const LayoutRequest& request) {
    const double w = std::max(request.windowSize.x, 1.0);
    const double h = std::max(request.windowSize.y, 1.0);
    const double f = std::max(static_cast<double>(request.fontSize), 6.0);
    const double widgetRow = (kWidgetRowPerFont + 2.0 * kWindowPaddingPerFont) * f;  // one row, padded

    Layout layout;
    layout.request = request;
    constexpr Viewport kEmpty{0.0, 0.0, 0.0, 0.0};  // a pane the layout does not show
    layout.panes.fill(kEmpty);
    layout.numbers.fill(kEmpty);
    // Three panes side by side when each is still a usable view; beside the inspector column
    // if that leaves them room, else with the inspector as a drawer; else one pane.
    const double paneMin = kPaneMinFonts * f;
    const double column =
        request.inspector == InspectorVisibility::Hidden
            ? 0.0
            : std::round(std::min(std::max(kInspectorFonts * f, kInspectorFraction * w),
                                  std::max(w - kPaneCount * kMinPaneSize, 0.0)));
    const bool threeBesideColumn = (w - column) / kPaneCount >= paneMin;
    const bool three = !request.soloPane && (threeBesideColumn || w / kPaneCount >= paneMin);
    if (request.soloPane) {
        layout.mode = LayoutMode::Solo;
    } else if (!three) {
        layout.mode = LayoutMode::Narrow;
    }
    layout.inspectorDrawer = !three || (column > 0.0 && !threeBesideColumn);
    const double inspectorWidth = layout.inspectorDrawer ? 0.0 : column;

    // The toolbar spans the window, as many widget lines tall as its groups wrap into; past
    // two lines (or with one pane) it folds into one row.
    double rows = 0.0;
    for (const bool starts : toolbarLineStarts(w / f - 2.0 * kWindowPaddingPerFont)) rows += starts;
    layout.toolbarFolded = rows > 2.0 || !three;
    if (layout.toolbarFolded) rows = 1.0;
    const double toolbarHeight = std::round(std::min(
        (rows * (kWidgetRowPerFont + kItemSpacingPerFont) - kItemSpacingPerFont +
         2.0 * kWindowPaddingPerFont) * f,
        0.4 * h));
    // The timeline: one widget row (its buttons and track) within the window's padding.
    const double timelineHeight =
        request.keyCount > 2 ? std::round(std::min(widgetRow, std::max(h - toolbarHeight, 0.0))) : 0.0;
    const double tabsHeight =
        layout.mode == LayoutMode::Narrow
            ? std::round(std::min(widgetRow, std::max(h - toolbarHeight - timelineHeight, 0.0)))
            : 0.0;
    const double top = toolbarHeight + timelineHeight + tabsHeight;
    const double below = std::max(h - top, 0.0);
    layout.toolbar = {0.0, 0.0, w, toolbarHeight};
    layout.timeline = {0.0, toolbarHeight, w, timelineHeight};
    layout.tabs = {0.0, toolbarHeight + timelineHeight, w, tabsHeight};

    // The numbers: 12 text lines and a plot, but never at the cost of the 3D views' half of the
    // window's height.
    const auto numbersHeight = [&](double lines) { return (lines + kPlotLines) * kTextLinePerFont * f + f; };
    const double numbersWanted = numbersHeight(kNumbersLines);
    const double viewsAtLeast = std::max(kViewsShareOfHeight * h, kMinPaneSize);
    const double numbersUnder = std::round(std::min(numbersWanted, std::max(below - viewsAtLeast, 0.0)));
    // Projector proportions once the numbers had to give up a fifth of 8 lines and a plot.
    const bool numbersCapped = numbersUnder < kNumbersCappedShare * numbersHeight(kNumbersLinesBeforeProjector);

    if (three) {
        if (layout.inspectorDrawer || layout.toolbarFolded || numbersCapped) layout.mode = LayoutMode::Projector;
        const double panesWidth = w - inspectorWidth;
        const double paneHeight = std::max(below - numbersUnder, 0.0);
        for (int i = 0; i < kPaneCount; ++i) {
            const double x0 = std::round(panesWidth * i / kPaneCount);
            const double x1 = std::round(panesWidth * (i + 1) / kPaneCount);
            layout.panes[i] = {x0, top, x1 - x0, paneHeight};
            layout.numbers[i] = {x0, top + paneHeight, x1 - x0, numbersUnder};
        }
        layout.inspector = layout.inspectorDrawer
                               ? Viewport{w - column, top, column, below}
                               : Viewport{panesWidth, top, inspectorWidth, below};
    } else {
        // One pane: its numbers under it, or beside it when the window is landscape.
        const int shown = paneIndex(request.shownPane);
        const bool landscape = w > kLandscapeAspect * h;
        if (landscape) {
            // The tabs head the numbers' column instead of spanning the window.
            const double side = std::round(std::min(0.5 * w, kSideNumbersFonts * f));
            const double strips = toolbarHeight + timelineHeight;
            layout.tabs = {w - side, strips, side, tabsHeight};
            layout.panes[shown] = {0.0, strips, w - side, h - strips};
            layout.numbers[shown] = {w - side, top, side, below};
        } else {
            layout.panes[shown] = {0.0, top, w, std::max(below - numbersUnder, 0.0)};
            layout.numbers[shown] = {0.0, top + below - numbersUnder, w, numbersUnder};
        }
        const double drawer = std::round(std::min(w, std::max(kInspectorFonts * f, kDrawerFraction * w)));
        layout.inspector = {w - drawer, top - tabsHeight, drawer, below + tabsHeight};
    }

    // The card never over a 3D view (the class compares their trails, ghosts and curves): in
    // the Wide layout the inspector's column, anchored to its foot (the drag readout at its
    // top stays in sight while the card is short enough); without the column, and in every
    // other layout, over the numbers, anchored to their top-left.
    const bool inColumn = layout.mode == LayoutMode::Wide && inspectorWidth > 0.0;
    double x0 = w, x1 = 0.0, y0 = h, y1 = 0.0;
    if (inColumn) {
        x0 = layout.inspector.x;
        x1 = layout.inspector.x + layout.inspector.width;
        y0 = layout.inspector.y;
        y1 = layout.inspector.y + layout.inspector.height;
    } else {
        for (const Viewport& n : layout.numbers) {
            if (n.width <= 0.0 || n.height <= 0.0) continue;
            x0 = std::min(x0, n.x);
            x1 = std::max(x1, n.x + n.width);
            y0 = std::min(y0, n.y);
            y1 = std::max(y1, n.y + n.height);
        }
    }
    if (x1 <= x0 || y1 <= y0) x0 = x1 = y0 = y1 = 0.0;
    // The text's width: the room less the card's padding and its scrollbar (Dear ImGui's
    // style, scaled with the font and floored, is at most this).
    const double inset = 0.25 * f;
    const double chrome = kCardChromePerFont * f;
    const double width = std::max(std::min(x1 - x0 - 2.0 * inset - chrome, 44.0 * f), 0.0);
    layout.card = {std::min(x0 + inset, x1), std::min(y0 + inset, y1), width,
                   std::max(y1 - y0 - 2.0 * inset, 0.0)};
    layout.cardAnchoredBottom = inColumn;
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

}  // namespace rotlab::sandbox
