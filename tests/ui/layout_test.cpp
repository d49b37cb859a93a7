#include "ui/layout.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace rotlab::ui {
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
    const Layout small = computeLayout({1600.0, 900.0}, 18.0f);
    const Layout large = computeLayout({1600.0, 900.0}, 32.0f);
    EXPECT_GT(large.numbers[0].height, small.numbers[0].height);
    EXPECT_GT(large.toolbar.height, small.toolbar.height);
    EXPECT_GT(large.inspector.width, small.inspector.width);
    EXPECT_LT(large.panes[0].height, small.panes[0].height);
    EXPECT_GT(large.panes[0].height, 0.0);
}

TEST(Layout, NarrowWindowWrapsTheToolbarIntoMoreLines) {
    // At 28 px, 1600 px holds each toolbar row on one line; 900 px wraps each into two.
    const Layout wide = computeLayout({1600.0, 900.0}, 28.0f);
    const Layout narrow = computeLayout({900.0, 900.0}, 28.0f);
    const double line = (1.0 + 10.0 / 13.0) * 28.0;  // a widget row and the item spacing
    EXPECT_NEAR(narrow.toolbar.height - wide.toolbar.height, 2.0 * line, 1.0);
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

}  // namespace
}  // namespace rotlab::ui
