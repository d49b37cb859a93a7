#include "sandbox/layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace rotlab::sandbox {
namespace {

TEST(Layout, ThreeEqualPanesSideBySide) {
    const Layout l = computeLayout({1600.0, 900.0}, 18.0f);
    for (int i = 0; i < kPaneCount; ++i) {
        EXPECT_NEAR(l.panes[i].width, l.panes[0].width, 1.0) << i;
        EXPECT_EQ(l.panes[i].y, l.panes[0].y);
        EXPECT_EQ(l.panes[i].height, l.panes[0].height);
        EXPECT_GT(l.panes[i].height, 300.0);
        if (i > 0) {
            EXPECT_EQ(l.panes[i].x, l.panes[i - 1].x + l.panes[i - 1].width);
        }
    }
    EXPECT_EQ(l.panes[0].x, 0.0);
    EXPECT_EQ(l.panes[2].x + l.panes[2].width, l.inspector.x);
    EXPECT_EQ(l.inspector.x + l.inspector.width, 1600.0);
    EXPECT_EQ(l.toolbar.width, 1600.0);
    EXPECT_EQ(l.inspector.y, l.toolbar.height);
    EXPECT_EQ(l.inspector.y + l.inspector.height, 900.0);
}

TEST(Layout, NumbersSitUnderEachPaneAndReachTheBottom) {
    const Layout l = computeLayout({1600.0, 900.0}, 18.0f);
    for (int i = 0; i < kPaneCount; ++i) {
        EXPECT_EQ(l.numbers[i].x, l.panes[i].x);
        EXPECT_EQ(l.numbers[i].width, l.panes[i].width);
        EXPECT_EQ(l.numbers[i].y, l.panes[i].y + l.panes[i].height);
        EXPECT_EQ(l.numbers[i].y + l.numbers[i].height, 900.0);
    }
    EXPECT_EQ(l.toolbar.y + l.toolbar.height, l.panes[0].y);
}

TEST(Layout, HiddenInspectorGivesThePanesTheWholeWidth) {
    const Layout shown = computeLayout({1600.0, 900.0}, 28.0f);
    const Layout hidden = computeLayout({1600.0, 900.0}, 28.0f, InspectorVisibility::Hidden);
    EXPECT_EQ(hidden.inspector.width, 0.0);
    EXPECT_EQ(hidden.panes[2].x + hidden.panes[2].width, 1600.0);
    EXPECT_GT(hidden.panes[0].width, shown.panes[0].width);
}

TEST(Layout, LargerFontGrowsThePanelsAndShrinksThePanes) {
    // (From font 18 on, 1600x900's numbers already take all but the 3D views' half.)
    const Layout small = computeLayout({1600.0, 900.0}, 14.0f);
    const Layout large = computeLayout({1600.0, 900.0}, 18.0f);
    EXPECT_GT(large.numbers[0].height, small.numbers[0].height);
    EXPECT_GT(large.toolbar.height, small.toolbar.height);
    EXPECT_GT(large.inspector.width, small.inspector.width);
    EXPECT_LT(large.panes[0].height, small.panes[0].height);
    EXPECT_GT(large.panes[0].height, 0.0);
}

TEST(Layout, AToolbarThatWouldWrapPastTwoLinesFoldsIntoOneRow) {
    // At 28 px, 1600 px wraps the first row's groups: the toolbar folds into Play, α and a menu.
    const Layout folded = computeLayout({1600.0, 900.0}, 28.0f);
    const Layout unfolded = computeLayout({1600.0, 900.0}, 22.0f);
    EXPECT_TRUE(folded.toolbarFolded);
    EXPECT_FALSE(unfolded.toolbarFolded);
    const double row = (1.0 + 6.0 / 13.0 + 16.0 / 13.0) * 28.0;  // a widget row, padded
    EXPECT_NEAR(folded.toolbar.height, row, 1.0);
}

TEST(Layout, ToolbarWrapsAGroupOnlyWhenItDoesNotFit) {
    // Room for everything: two lines, one per row.
    const auto wide = toolbarLineStarts(1000.0);
    EXPECT_EQ(std::count(wide.begin(), wide.end(), true), 2);
    // Room for no two groups side by side: every group starts a line.
    const auto narrow = toolbarLineStarts(1.0);
    EXPECT_EQ(std::count(narrow.begin(), narrow.end(), true),
              static_cast<long>(kToolbarGroups.size()));
    // Exactly the first row's widths and spacings: it still fits on one line.
    double row = 0.0;
    std::size_t firstRowGroups = 0;
    for (std::size_t i = 0; i < kToolbarGroups.size() && (i == 0 || !kToolbarGroups[i].startsRow); ++i) {
        row += kToolbarGroups[i].widthFonts + (i > 0 ? 8.0 / 13.0 : 0.0);
        ++firstRowGroups;
    }
    const auto exact = toolbarLineStarts(row);
    EXPECT_EQ(std::count(exact.begin(), exact.begin() + static_cast<long>(firstRowGroups), true), 1);
}

TEST(Layout, TinyWindowHasNoNegativeRectangles) {
    const Layout l = computeLayout({50.0, 30.0}, 40.0f);
    for (int i = 0; i < kPaneCount; ++i) {
        EXPECT_GE(l.panes[i].width, 0.0);
        EXPECT_GE(l.panes[i].height, 0.0);
        EXPECT_GE(l.numbers[i].height, 0.0);
    }
    EXPECT_GE(l.inspector.width, 0.0);
}

TEST(Layout, PaneAtFindsEachPaneAndNothingElse) {
    const Layout l = computeLayout({1600.0, 900.0}, 18.0f);
    for (const PaneKind pane : kAllPanes) {
        const Viewport& vp = l.panes[paneIndex(pane)];
        EXPECT_EQ(paneAt(l, {vp.x + 0.5 * vp.width, vp.y + 0.5 * vp.height}), pane);
        EXPECT_EQ(paneAt(l, {vp.x, vp.y}), pane);  // half-open: the top-left corner is in
    }
    EXPECT_FALSE(paneAt(l, {10.0, 5.0}));                       // toolbar
    EXPECT_FALSE(paneAt(l, {10.0, l.numbers[0].y + 5.0}));      // numbers
    EXPECT_FALSE(paneAt(l, {l.inspector.x + 5.0, 400.0}));      // inspector
    EXPECT_FALSE(paneAt(l, {-1.0, 400.0}));
}

TEST(Layout, FramebufferRectFlipsYAndScalesForHiDpi) {
    const Viewport rect{100.0, 50.0, 200.0, 300.0};
    const render::PixelRect same = toFramebufferRect(rect, {1600.0, 900.0}, 1600, 900);
    EXPECT_EQ(same.x, 100);
    EXPECT_EQ(same.y, 900 - 350);
    EXPECT_EQ(same.width, 200);
    EXPECT_EQ(same.height, 300);
    const render::PixelRect doubled = toFramebufferRect(rect, {1600.0, 900.0}, 3200, 1800);
    EXPECT_EQ(doubled.x, 200);
    EXPECT_EQ(doubled.y, 1800 - 700);
    EXPECT_EQ(doubled.width, 400);
    EXPECT_EQ(doubled.height, 600);
}

// The screens a lecture is seen on, in logical pixels: a phone (390x844 @3) upright and on
// its side, a tablet (1180x820 @2), a projector, two laptops, and a 4K laptop at 200 %.
struct Screen {
    double width, height;
};
constexpr Screen kScreens[] = {{390, 844}, {844, 390}, {1180, 820}, {1280, 720},
                               {1600, 900}, {1920, 1080}, {3840 / 2, 2160 / 2}};
constexpr float kFonts[] = {10.0f, 18.0f, 28.0f, 36.0f, 48.0f};

bool overlaps(const Viewport& a, const Viewport& b) {
    return a.width > 0.0 && a.height > 0.0 && b.width > 0.0 && b.height > 0.0 &&
           a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

bool inside(const Viewport& r, const Screen& s) {
    return r.x >= 0.0 && r.y >= 0.0 && r.width >= 0.0 && r.height >= 0.0 &&
           r.x + r.width <= s.width + 0.5 && r.y + r.height <= s.height + 0.5;
}

TEST(Layout, OnEveryScreenEachShownViewKeepsItsWidthAndHalfTheHeight) {
    for (const Screen& screen : kScreens) {
        for (const float font : kFonts) {
            for (const auto inspector : {InspectorVisibility::Shown, InspectorVisibility::Hidden}) {
                for (const std::size_t keys : {std::size_t{2}, std::size_t{5}}) {
                    LayoutRequest request;
                    request.windowSize = {screen.width, screen.height};
                    request.fontSize = font;
                    request.inspector = inspector;
                    request.keyCount = keys;
                    const Layout l = computeLayout(request);
                    const std::string at = std::to_string(static_cast<int>(screen.width)) + "x" +
                                           std::to_string(static_cast<int>(screen.height)) + " font " +
                                           std::to_string(static_cast<int>(font)) +
                                           (inspector == InspectorVisibility::Shown ? " inspector " : " ") +
                                           std::to_string(keys) + " keys";
                    const double strips = l.toolbar.height + l.timeline.height;
                    int shown = 0;
                    for (const PaneKind pane : kAllPanes) {
                        const Viewport& view = l.panes[paneIndex(pane)];
                        EXPECT_TRUE(inside(view, screen) && inside(l.numbers[paneIndex(pane)], screen)) << at;
                        if (!isShown(l, pane)) continue;
                        ++shown;
                        // A usable width: side by side, 11 font sizes at least (its numbers
                        // fit); alone, at least half the window's (its numbers beside it).
                        const bool alone = l.mode == LayoutMode::Narrow || l.mode == LayoutMode::Solo;
                        EXPECT_GE(view.width + 1.0, alone ? 0.5 * screen.width : 11.0 * font) << at;
                        // Half the window's height, or all under the toolbar and timeline where
                        // those alone take more (a phone on its side at font 48, five keys).
                        EXPECT_GE(view.height + 1.0, std::min(0.5 * screen.height, screen.height - strips)) << at;
                        EXPECT_FALSE(overlaps(view, l.numbers[paneIndex(pane)])) << at;
                        EXPECT_FALSE(overlaps(view, l.toolbar) || overlaps(view, l.timeline) ||
                                     overlaps(view, l.tabs)) << at;
                        if (!l.inspectorDrawer) {
                            EXPECT_FALSE(overlaps(view, l.inspector)) << at;
                        }
                    }
                    const bool three = l.mode == LayoutMode::Wide || l.mode == LayoutMode::Projector;
                    EXPECT_EQ(shown, three ? kPaneCount : 1) << at;
                    EXPECT_EQ(l.tabs.height > 0.0, l.mode == LayoutMode::Narrow) << at;
                    // A card never covers the toolbar, the timeline, the tabs or a 3D view (the
                    // class compares the trails there): the inspector's column in the Wide
                    // layout, else over the numbers.
                    EXPECT_TRUE(inside(l.card, screen)) << at;
                    EXPECT_FALSE(overlaps(l.card, l.toolbar) || overlaps(l.card, l.timeline) ||
                                 overlaps(l.card, l.tabs)) << at;
                    for (const Viewport& view : l.panes) {
                        EXPECT_FALSE(overlaps(l.card, view)) << at;
                    }
                }
            }
        }
    }
}

TEST(Layout, APhoneShowsOnePaneChosenByTabsWithTheToolbarFoldedAndTheInspectorADrawer) {
    LayoutRequest request;
    request.windowSize = {390.0, 844.0};
    request.shownPane = PaneKind::EulerLerp;
    const Layout l = computeLayout(request);
    EXPECT_EQ(l.mode, LayoutMode::Narrow);
    EXPECT_TRUE(l.toolbarFolded);
    EXPECT_TRUE(l.inspectorDrawer);
    EXPECT_GT(l.tabs.height, 0.0);
    EXPECT_TRUE(isShown(l, PaneKind::EulerLerp));
    EXPECT_FALSE(isShown(l, PaneKind::MatrixLerp));
    EXPECT_FALSE(isShown(l, PaneKind::QuatPower));
    EXPECT_EQ(l.panes[paneIndex(PaneKind::EulerLerp)].width, 390.0);
    EXPECT_EQ(l.numbers[paneIndex(PaneKind::EulerLerp)].y + l.numbers[paneIndex(PaneKind::EulerLerp)].height, 844.0);
}

TEST(Layout, AProjectorFontKeepsThreePanesWithHalfTheHeightAndTheInspectorAsADrawer) {
    const Layout l = computeLayout({1280.0, 720.0}, 36.0f);
    EXPECT_EQ(l.mode, LayoutMode::Projector);
    EXPECT_TRUE(l.inspectorDrawer);
    for (const Viewport& view : l.panes) {
        EXPECT_GE(view.height, 360.0);
        EXPECT_NEAR(view.width, 1280.0 / 3.0, 1.0);
    }
    EXPECT_FALSE(l.cardAnchoredBottom);
}

TEST(Layout, TheDefaultWindowKeepsItsWideLayout) {
    const Layout l = computeLayout({1600.0, 900.0}, 18.0f);
    EXPECT_EQ(l.mode, LayoutMode::Wide);
    EXPECT_FALSE(l.toolbarFolded);
    EXPECT_FALSE(l.inspectorDrawer);
    EXPECT_EQ(l.tabs.height, 0.0);
    // The card in the inspector's column, at its foot.
    EXPECT_TRUE(l.cardAnchoredBottom);
    EXPECT_GE(l.card.x, l.inspector.x);
    EXPECT_LE(l.card.x + l.card.width, l.inspector.x + l.inspector.width);
    EXPECT_LE(l.card.y + l.card.height, l.inspector.y + l.inspector.height);
}

TEST(Layout, SoloShowsTheOnePaneAtEveryWidthWithoutTabs) {
    LayoutRequest request;
    request.windowSize = {1600.0, 900.0};
    request.soloPane = true;
    request.shownPane = PaneKind::MatrixLerp;
    const Layout l = computeLayout(request);
    EXPECT_EQ(l.mode, LayoutMode::Solo);
    EXPECT_EQ(l.tabs.height, 0.0);
    EXPECT_TRUE(isShown(l, PaneKind::MatrixLerp));
    EXPECT_FALSE(isShown(l, PaneKind::QuatPower));
    EXPECT_EQ(paneAt(l, {800.0, 300.0}), PaneKind::MatrixLerp);
}

}  // namespace
}  // namespace rotlab::sandbox
