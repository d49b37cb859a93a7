// ui::Frame under OSMesa, in process: at every font size from 10 to 48 px, at 1600x900 and
// 1920x1080, with and without the inspector, no panel clips its content (what does not fit
// wraps, shrinks or scrolls), and the pane titles fit their panes.
#include "app/files/demo.h"
#include "app/hosts/host_osmesa.h"
#include "render/scene.h"
#include "app/files/state_file.h"
#include "ui/frame.h"
#include "sandbox/layout.h"
#include "ui/panel_style.h"
#include "ui/panels.h"
#include "sandbox/pane_view.h"
#include "sandbox/s3_view.h"

#include <imgui_internal.h>

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <string>
#include <vector>

namespace rotlab::ui {
namespace {

struct Window {
    int width, height;
};

// One OSMesa context, one Dear ImGui context and one Frame for the whole sweep.
class FrameFit : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        host_ = new app::OsMesaHost(1920, 1080);
        demos_ = app::demoLibrary();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;
        frame_ = new Frame();
    }
    static void TearDownTestSuite() {
        delete frame_;
        ImGui::DestroyContext();
        delete host_;
    }

    // Runs the frame until it settles (as capture does: four frames size a window and its
    // scrollbars, app/capture/capture.cpp) and returns what clipped.
    // `w` in logical pixels, drawn at `ratio` device pixels each (a phone at 3x, a 4K laptop
    // at 2x): the framebuffer is w × ratio, the layout and Dear ImGui's coordinates w.
    static std::vector<std::string> clippedAt(const Window& w, sandbox::AppState state, int ratio = 1,
                                              bool drawCard = false) {
        host_->resize(w.width * ratio, w.height * ratio);
        sandbox::FrameInput input;
        input.windowSize = {static_cast<double>(w.width), static_cast<double>(w.height)};
        input.framebufferWidth = w.width * ratio;
        input.framebufferHeight = w.height * ratio;
        input.drawCard = drawCard;
        ImGuiIO& io = ImGui::GetIO();
        io.DeltaTime = 1.0f / 60.0f;
        for (int i = 0; i < 5; ++i) frame_->run(state, input);
        return frame_->clippedPanels();
    }

    static app::OsMesaHost* host_;
    static Frame* frame_;
    static sandbox::DemoLibrary demos_;
};
sandbox::DemoLibrary FrameFit::demos_;
app::OsMesaHost* FrameFit::host_ = nullptr;
Frame* FrameFit::frame_ = nullptr;

std::string joined(const std::vector<std::string>& lines) {
    std::string all;
    for (const std::string& line : lines) all += "\n  " + line;
    return all;
}

TEST_F(FrameFit, NoPanelClipsFromFont10To48AtBothSizesWithAndWithoutTheInspector) {
    for (const Window w : {Window{1600, 900}, Window{1920, 1080}}) {
        for (const sandbox::InspectorVisibility inspector :
             {sandbox::InspectorVisibility::Shown, sandbox::InspectorVisibility::Hidden}) {
            for (float font = 10.0f; font <= 48.0f; font += 2.0f) {
                sandbox::AppState state;
                state.fontSize = font;
                state.inspector = inspector;
                state.showFormulas = true;
                const std::vector<std::string> clipped = clippedAt(w, state);
                EXPECT_TRUE(clipped.empty())
                    << w.width << "x" << w.height << " font " << font
                    << (inspector == sandbox::InspectorVisibility::Shown ? " inspector" : " no inspector")
                    << joined(clipped);
            }
        }
    }
}

TEST_F(FrameFit, WithFiveKeysTheTimelineAndEveryPanelFitFromFont10To48) {
    for (float font = 10.0f; font <= 48.0f; font += 6.0f) {
        sandbox::AppState state;
        state.keys.resize(5);  // the timeline strip appears under the toolbar
        state.time = 2.5;
        state.selectedKey = 4;
        state.fontSize = font;
        const std::vector<std::string> clipped = clippedAt(Window{1600, 900}, state);
        EXPECT_TRUE(clipped.empty()) << "font " << font << joined(clipped);
    }
}

// The screens of tests/sandbox/layout_test.cpp, in logical pixels with their pixel ratios.
struct Screen {
    Window logical;
    int ratio;
};
constexpr Screen kScreens[] = {{{390, 844}, 3}, {{844, 390}, 3}, {{1180, 820}, 2}, {{1280, 720}, 1},
                               {{1600, 900}, 1}, {{1920, 1080}, 1}, {{1920, 1080}, 2}};

std::string screenName(const Screen& s, float font) {
    return std::to_string(s.logical.width) + "x" + std::to_string(s.logical.height) + "@" +
           std::to_string(s.ratio) + " font " + std::to_string(static_cast<int>(font));
}

// On every screen at every font, with and without the inspector, for the default state, five
// keys and the S³ view: no panel's text runs past its edge outside a scroll region (numbers
// wrap between numbers; what is too tall scrolls).
TEST_F(FrameFit, OnEveryScreenNoPanelCutsItsTextOutsideAScrollRegion) {
    for (const Screen& screen : kScreens) {
        for (const float font : {10.0f, 18.0f, 28.0f, 36.0f, 48.0f}) {
            for (const auto inspector : {sandbox::InspectorVisibility::Shown, sandbox::InspectorVisibility::Hidden}) {
                for (int variant = 0; variant < 3; ++variant) {
                    sandbox::AppState state;
                    state.fontSize = font;
                    state.inspector = inspector;
                    state.drawerOpen = true;  // where the inspector is a drawer, open
                    if (variant == 1) {
                        state.keys.resize(5);
                        state.time = 2.5;
                        state.selectedKey = 4;
                    }
                    if (variant == 2) state.showS3 = true;
                    const std::vector<std::string> clipped = clippedAt(screen.logical, state, screen.ratio);
                    EXPECT_TRUE(clipped.empty())
                        << screenName(screen, font)
                        << (inspector == sandbox::InspectorVisibility::Shown ? " inspector" : "")
                        << (variant == 1 ? " five keys" : variant == 2 ? " S³" : "") << joined(clipped);
                }
            }
        }
    }
}

// The card's limits (app/files/state_file.h) keep its window's draw list within 16-bit indices
// whatever the font: Dear ImGui writes each text item as one run of vertices, so no vertex
// offset could split a longer one (a 25 KB text aborted the frame).
TEST_F(FrameFit, ACardAtEveryLimitKeepsItsDrawListWithin16BitIndices) {
    const auto words = [](std::size_t count) {
        std::string text;
        while (text.size() < count) text += "the quaternion power turns at constant speed ";
        return text.substr(0, count);
    };
    // Each string at its limit, and the text alone as the card's last item: the item at the
    // card's foot stays visible, and a visible wrapped item is drawn whole, however tall.
    const sandbox::DemoCard cards[] = {
        {words(app::kMaxCardTitleBytes), words(app::kMaxCardTextBytes), words(app::kMaxCardClaimBytes)},
        {"t", words(app::kMaxCardTextBytes), ""},
        {"t", "", words(app::kMaxCardClaimBytes)},
    };
    for (const sandbox::DemoCard& card : cards) {
        for (const Window w : {Window{1600, 900}, Window{1920, 1080}}) {
            for (const float font : {10.0f, 48.0f}) {
                sandbox::AppState state;
                state.card = card;
                state.fontSize = font;
                clippedAt(w, state, 1, /*drawCard=*/true);
                const ImDrawData* data = ImGui::GetDrawData();
                ASSERT_NE(data, nullptr);
                int largest = 0;
                for (int i = 0; i < data->CmdListsCount; ++i) {
                    largest = std::max(largest, data->CmdLists[i]->VtxBuffer.Size);
                    EXPECT_LT(data->CmdLists[i]->VtxBuffer.Size, 1 << 16)
                        << w.width << "x" << w.height << " font " << font;
                }
                if (card.title == "t" && !card.text.empty()) {
                    // 4 vertices a visible glyph (spaces have none): the text was drawn.
                    EXPECT_GT(largest, 4 * 3000) << w.width << "x" << w.height << " font " << font;
                }
            }
        }
    }
}

// Every demo's card, on every screen at a projector font: the card and the
// panels under it cut nothing outside a scroll region.
TEST_F(FrameFit, EveryDemosCardFitsOnEveryScreen) {
    for (const sandbox::DemoMenuEntry& entry : demos_.entries) {
        for (const Screen& screen : kScreens) {
            for (const float font : {36.0f}) {  // font 18 at 1600x900: DemoCapture, the window sweep
                sandbox::AppState state = app::loadDemo(entry.name).state;
                state.fontSize = font;
                ASSERT_TRUE(state.card) << entry.name;
                const std::vector<std::string> clipped = clippedAt(screen.logical, state, screen.ratio);
                EXPECT_TRUE(clipped.empty()) << entry.name << " " << screenName(screen, font) << joined(clipped);
            }
        }
    }
}

// The demo card's window as Dear ImGui placed it in the last frame (0 × 0 when not drawn).
Viewport drawnCard() {
    const ImGuiWindow* card = ImGui::FindWindowByName("##demo_card");
    if (card == nullptr || !card->Active) return {0.0, 0.0, 0.0, 0.0};
    return {card->Pos.x, card->Pos.y, card->Size.x, card->Size.y};
}

bool overlaps(const Viewport& a, const Viewport& b) {
    return a.width > 0.0 && a.height > 0.0 && b.width > 0.0 && b.height > 0.0 && a.x < b.x + b.width &&
           b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

// The bounding box of `pane`'s trail in window pixels: paneTrail's world points through the
// pane's camera (screenCircle's projected centre of each), within the pane's 3D view.
Viewport trailBox(const sandbox::AppState& state, const sandbox::Layout& layout, sandbox::PaneKind pane) {
    const Viewport& view = layout.panes[sandbox::paneIndex(pane)];
    const sandbox::PaneCamera camera = sandbox::paneCamera(state.eye, view);
    double x0 = view.x + view.width, y0 = view.y + view.height, x1 = view.x, y1 = view.y;
    for (const Vec3& p : sandbox::paneTrail(state, pane)) {
        const std::optional<ScreenCircle> c = screenCircle(p, 0.01, camera.view, camera.projection, view);
        if (!c) continue;
        x0 = std::min(x0, std::max(c->center.x, view.x));
        x1 = std::max(x1, std::min(c->center.x, view.x + view.width));
        y0 = std::min(y0, std::max(c->center.y, view.y));
        y1 = std::max(y1, std::min(c->center.y, view.y + view.height));
    }
    if (x1 < x0 || y1 < y0) return {0.0, 0.0, 0.0, 0.0};
    return {x0, y0, std::max(x1 - x0, 1.0), std::max(y1 - y0, 1.0)};
}

std::string rectText(const Viewport& r) {
    return std::to_string(static_cast<int>(r.x)) + "," + std::to_string(static_cast<int>(r.y)) + " " +
           std::to_string(static_cast<int>(r.width)) + "x" + std::to_string(static_cast<int>(r.height));
}

// Every demo's card, open and unfolded, on every screen of the sweep (in logical pixels, at
// one device pixel each: the layout and the card are in logical pixels) at the window's font
// with the inspector and without, and at a projector's: the card Dear ImGui draws covers no
// pane's 3D view, so neither the trails the cards ask the class to compare ("Compare the
// trails"), nor the ghosts, cubes and S³ curves they point at. The trails' boxes are checked
// by name too.
TEST_F(FrameFit, NoDemosCardCoversAPanesTrailOr3DViewOnAnyScreen) {
    struct Case {
        float font;
        sandbox::InspectorVisibility inspector;
    };
    constexpr Case kCases[] = {{18.0f, sandbox::InspectorVisibility::Shown},
                               {18.0f, sandbox::InspectorVisibility::Hidden},
                               {36.0f, sandbox::InspectorVisibility::Shown}};
    for (const sandbox::DemoMenuEntry& entry : demos_.entries) {
        for (std::size_t s = 0; s < std::size(kScreens); ++s) {
            const Screen& screen = kScreens[s];
            if (s > 0 && screen.logical.width == kScreens[s - 1].logical.width &&
                screen.logical.height == kScreens[s - 1].logical.height)
                continue;  // the same logical screen at another ratio
            for (const auto [font, inspector] : kCases) {
                {
                    sandbox::AppState state = app::loadDemo(entry.name).state;
                    state.fontSize = font;
                    state.inspector = inspector;
                    ASSERT_TRUE(state.card) << entry.name;
                    clippedAt(screen.logical, state, 1, /*drawCard=*/true);
                    const Viewport card = drawnCard();
                    const std::string at = entry.name + " " + screenName({screen.logical, 1}, font) +
                                           (inspector == sandbox::InspectorVisibility::Shown ? " inspector" : "") +
                                           ": card " + rectText(card);
                    ASSERT_GT(card.width * card.height, 0.0) << at;
                    const sandbox::Layout layout = sandbox::computeLayout(
                        {static_cast<double>(screen.logical.width), static_cast<double>(screen.logical.height)}, state);
                    for (const sandbox::PaneKind pane : sandbox::kAllPanes) {
                        if (!sandbox::isShown(layout, pane)) continue;
                        if (!(state.showS3 && pane == sandbox::PaneKind::QuatPower)) {
                            const Viewport trail = trailBox(state, layout, pane);
                            EXPECT_FALSE(overlaps(card, trail))
                                << at << " covers the " << sandbox::paneTitle(pane) << " trail " << rectText(trail);
                        }
                        EXPECT_FALSE(overlaps(card, layout.panes[sandbox::paneIndex(pane)]))
                            << at << " covers the " << sandbox::paneTitle(pane) << " view "
                            << rectText(layout.panes[sandbox::paneIndex(pane)]);
                    }
                }
            }
        }
    }
}

// The card's ▾/▸ box, clicked with Dear ImGui's mouse (down one frame, up the next), folds the
// card to its title, clear of everything but its own place, and a second click unfolds it to
// the height it had.
TEST_F(FrameFit, ACardFoldsToItsTitleAndBackWithItsFoldBox) {
    sandbox::AppState state = app::loadDemo("euler-odd-path").state;
    const Window w{1600, 900};
    const sandbox::Layout layout = sandbox::computeLayout({1600.0, 900.0}, state);
    host_->resize(w.width, w.height);
    sandbox::FrameInput input;
    input.windowSize = {1600.0, 900.0};
    input.framebufferWidth = w.width;
    input.framebufferHeight = w.height;
    ImGuiIO& io = ImGui::GetIO();
    io.DeltaTime = 1.0f / 60.0f;
    io.MousePos = {-1.0f, -1.0f};
    io.MouseDown[0] = false;
    for (int i = 0; i < 5; ++i) frame_->run(state, input);
    const Viewport open = drawnCard();
    ASSERT_GT(open.height, 0.0);
    // The fold box: right of Restart, the two boxes and Restart ending the title's row
    // (ui/demo_card.cpp).
    const ImGuiStyle& style = ImGui::GetStyle();
    const float font = ImGui::GetFontSize();
    const float box = ImGui::GetFrameHeight();
    const float restartWidth = ImGui::CalcTextSize("Restart").x + 2.0f * style.FramePadding.x + style.ItemSpacing.x;
    const float boxes = 2.0f * box + style.ItemSpacing.x + restartWidth;
    const float foldX = static_cast<float>(open.x) + style.WindowPadding.x + static_cast<float>(layout.card.width) -
                        boxes + restartWidth + 0.5f * (ImGui::CalcTextSize("▾").x + 2.0f * style.FramePadding.x);
    const auto click = [&] {
        const float foldY = static_cast<float>(drawnCard().y) + style.WindowPadding.y + 0.5f * font;
        io.MousePos = {foldX, foldY};
        frame_->run(state, input);
        io.MouseDown[0] = true;
        frame_->run(state, input);
        io.MouseDown[0] = false;
        frame_->run(state, input);
        io.MousePos = {-1.0f, -1.0f};
        for (int i = 0; i < 4; ++i) frame_->run(state, input);
    };
    click();
    EXPECT_TRUE(state.cardFolded);
    const Viewport folded = drawnCard();
    // The boxes' row and the title's two lines (at most), nothing of the text.
    EXPECT_LT(folded.height, 6.0 * font) << rectText(folded) << " from " << rectText(open);
    EXPECT_LT(folded.height, 0.5 * open.height);
    // Anchored to the foot of its place: the folded card keeps its bottom edge.
    EXPECT_NEAR(folded.y + folded.height, open.y + open.height, 1.0);
    click();
    EXPECT_FALSE(state.cardFolded);
    EXPECT_EQ(drawnCard().height, open.height);
}

// How many pixels of `rect` differ from the background the frame clears to: a panel that drew
// its widgets and text has hundreds, a panel that drew nothing has none.
int drawnPixels(const render::RgbaView& pixels, const Viewport& rect) {
    const auto channel = [](float v) { return static_cast<int>(std::lround(v * 255.0f)); };
    const int r = channel(render::kSceneBackground.r), g = channel(render::kSceneBackground.g),
              b = channel(render::kSceneBackground.b);
    int drawn = 0;
    for (int y = static_cast<int>(rect.y); y < static_cast<int>(rect.y + rect.height); ++y) {
        for (int x = static_cast<int>(rect.x); x < static_cast<int>(rect.x + rect.width); ++x) {
            const render::Rgba p = pixels.pixel(x, y);
            drawn += std::abs(p.r - r) + std::abs(p.g - g) + std::abs(p.b - b) > 6;
        }
    }
    return drawn;
}

// Font + and − as a lecturer presses them, one state throughout: each change rebuilds the font
// atlas between frames, and after every one of them each panel is drawn again (a rebuild once
// left the backend's buffers without storage, and every panel drew nothing from then on).
TEST_F(FrameFit, EveryPanelIsDrawnAfterEachOfTwelveFontChangesUpAndDown) {
    const Window w{1600, 900};
    sandbox::AppState state;
    const float steps[] = {+2, +2, +2, -2, -2, -2, -2, -2, +2, +2, +2, -2};
    for (std::size_t i = 0; i < std::size(steps); ++i) {
        state.fontSize += steps[i];
        clippedAt(w, state);
        const render::RgbaView pixels = host_->finishedPixels();
        const sandbox::Layout layout = sandbox::computeLayout({1600.0, 900.0}, state);
        const std::string when = "after change " + std::to_string(i + 1) + " (font " +
                                 std::to_string(static_cast<int>(state.fontSize)) + ")";
        EXPECT_GT(drawnPixels(pixels, layout.toolbar), 500) << "toolbar " << when;
        EXPECT_GT(drawnPixels(pixels, layout.inspector), 500) << "inspector " << when;
        for (const Viewport& numbers : layout.numbers) {
            EXPECT_GT(drawnPixels(pixels, numbers), 500) << "numbers panel " << when;
        }
    }
}

// Runs `state` itself (not a copy) for five frames at w, at 1 device pixel per logical pixel:
// `mouse` in the first, and `typed` as a typed character (a shortcut key) in the first.
void runFrames(Frame& frame, app::OsMesaHost& host, sandbox::AppState& state, const Window& w,
               std::vector<sandbox::MouseEvent> mouse = {}, char typed = 0) {
    host.resize(w.width, w.height);
    sandbox::FrameInput input;
    input.windowSize = {static_cast<double>(w.width), static_cast<double>(w.height)};
    input.framebufferWidth = w.width;
    input.framebufferHeight = w.height;
    ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
    for (int i = 0; i < 5; ++i) {
        if (i == 0 && typed != 0) ImGui::GetIO().AddInputCharacter(static_cast<unsigned>(typed));
        input.mouse = i == 0 ? mouse : std::vector<sandbox::MouseEvent>{};
        frame.run(state, input);
    }
}

// The default state at 1600x900 font 18, nothing expanded: the quaternion pane's numbers (T =
// R_b R_a⁻¹, θ = 2·atan2(|v|, w), T^α with αθ, q) fit their panel with no scrolling, and so do
// they at α = 1 of the odd-path demo, where q(1) = −B is said.
TEST_F(FrameFit, TheQuaternionPanesPowerIsOnScreenAt1600x900Font18WithoutScrolling) {
    sandbox::AppState odd = app::loadDemo("euler-odd-path").state;
    odd.time = 1.0;
    odd.card.reset();
    for (sandbox::AppState state : {sandbox::AppState{}, odd}) {
        runFrames(*frame_, *host_, state, Window{1600, 900});
        const ImGuiWindow* numbers = ImGui::FindWindowByName("##numbers2");
        ASSERT_NE(numbers, nullptr);
        EXPECT_FALSE(numbers->ScrollbarY) << "content " << numbers->ContentSize.y << " in " << numbers->InnerRect.GetHeight();
        EXPECT_FALSE(numbers->ScrollbarX);
        EXPECT_TRUE(frame_->clippedPanels().empty()) << joined(frame_->clippedPanels());
    }
}

// Key M opens the inspector's Formulas in one press, scrolled to them, with no sideways scroll:
// at 1600x900 font 18 (the column) and at a projector font (the drawer, closed before).
TEST_F(FrameFit, KeyMOpensTheFormulasScrolledToThemWithoutSidewaysScroll) {
    for (const float font : {18.0f, 36.0f}) {
        sandbox::AppState state;
        state.fontSize = font;
        runFrames(*frame_, *host_, state, Window{1600, 900}, {}, 'm');
        EXPECT_TRUE(state.showFormulas) << font;
        EXPECT_EQ(state.inspector, sandbox::InspectorVisibility::Shown);
        const ImGuiWindow* inspector = ImGui::FindWindowByName("##inspector");
        ASSERT_NE(inspector, nullptr);
        EXPECT_TRUE(inspector->WasActive) << font;
        // Scrolled down to the section (the drag readout and the key editors are above it).
        EXPECT_GT(inspector->Scroll.y, 0.0f) << font;
        EXPECT_FALSE(inspector->ScrollbarX) << font;
        EXPECT_TRUE(frame_->clippedPanels().empty()) << font << joined(frame_->clippedPanels());
        // M again closes it.
        runFrames(*frame_, *host_, state, Window{1600, 900}, {}, 'm');
        EXPECT_FALSE(state.showFormulas) << font;
    }
}

// Key K adds a third key, which puts the timeline into the layout: the frame it is pressed in
// already draws its panels in that layout (the timeline strip, the inspector under it).
TEST_F(FrameFit, AKeyAddedWithKShowsTheTimelineInTheFrameItIsPressedIn) {
    sandbox::AppState state;
    runFrames(*frame_, *host_, state, Window{1600, 900});  // two keys, settled: no timeline
    sandbox::FrameInput input;
    ImGui::GetIO().AddInputCharacter('k');
    frame_->run(state, input);
    ASSERT_EQ(state.keys.size(), 3u);
    const sandbox::Layout layout = sandbox::computeLayout({1600.0, 900.0}, state);
    ASSERT_GT(layout.timeline.height, 0.0);
    const ImGuiWindow* timeline = ImGui::FindWindowByName("##timeline");
    ASSERT_NE(timeline, nullptr);
    EXPECT_TRUE(timeline->Active) << "drawn in the frame K was pressed in";
    const ImGuiWindow* inspector = ImGui::FindWindowByName("##inspector");
    ASSERT_NE(inspector, nullptr);
    EXPECT_EQ(inspector->Pos.y, static_cast<float>(layout.inspector.y)) << "under the timeline";
}

// The speed plot's height as the numbers panel of `pane` drew it last frame.
float speedPlotHeight(sandbox::PaneKind pane) {
    const std::string name = "##numbers" + std::to_string(sandbox::paneIndex(pane));
    ImGuiWindow* window = ImGui::FindWindowByName(name.c_str());
    if (!window) return -1.0f;
    return window->StateStorage.GetFloat(ImHashStr("##speedplotheight", 0, window->ID), -1.0f);
}

TEST_F(FrameFit, TheEulerSpeedPlotKeepsAReadableHeightNearLockWithTheRingsAndTurnsOneByOne) {
    for (const float font : {18.0f, 24.0f, 28.0f}) {
        for (const Window w : {Window{1600, 900}, Window{1280, 720}}) {
            sandbox::AppState state = app::loadDemo("gimbal-lock").state;
            state.fontSize = font;
            state.showGimbalRings = true;
            state.turns.shown = true;
            state.time = 0.5;
            runFrames(*frame_, *host_, state, w);
            EXPECT_GE(speedPlotHeight(sandbox::PaneKind::EulerLerp), 4.0f * font - 0.5f)
                << w.width << "x" << w.height << " font " << font;
        }
    }
}

TEST_F(FrameFit, HelpListsEachShortcutOnce) {
    const std::vector<Shortcut> rows = helpShortcuts();
    const auto count = [&](auto match) { return std::count_if(rows.begin(), rows.end(), match); };
    EXPECT_EQ(count([](const Shortcut& s) { return s.keys == "T"; }), 1);
    EXPECT_EQ(count([](const Shortcut& s) { return s.keys == "S"; }), 1);
    EXPECT_EQ(count([](const Shortcut& s) { return s.keys.find("Shift") != std::string_view::npos; }), 1);
    EXPECT_EQ(count([](const Shortcut& s) { return s.keys.find("drag") != std::string_view::npos &&
                                                     s.keys.find("Ctrl") != std::string_view::npos; }),
              1);
    for (std::size_t i = 0; i < rows.size(); ++i)
        for (std::size_t j = i + 1; j < rows.size(); ++j) EXPECT_NE(rows[i].keys, rows[j].keys) << rows[i].keys;
}

TEST_F(FrameFit, ACardsNumberIsNeverWrappedInsideIt) {
    sandbox::AppState state = app::loadDemo("arcball-trackball-loop").state;
    runFrames(*frame_, *host_, state, Window{1600, 900});
    ImFont* font = ImGui::GetFont();
    const float size = ImGui::GetFontSize();
    const std::string text = state.card->text;
    const std::size_t at = text.find("0.840 sr");
    ASSERT_NE(at, std::string::npos);
    // A width that ends just past "0.": Dear ImGui's word wrap breaks after the '.'.
    const float width = font->CalcTextSizeA(size, FLT_MAX, 0.0f, text.c_str(), text.c_str() + at + 2).x + 1.0f;
    const char* cut = font->CalcWordWrapPositionA(1.0f, text.c_str(), text.c_str() + text.size(), width);
    EXPECT_EQ(cut, text.c_str() + at + 2) << "the card's raw text wraps inside 0.840";
    const std::string drawn = sandbox::cardTextKeepingNumbersWhole(text);
    const std::size_t drawnAt = drawn.find("0\u2024840 sr");
    ASSERT_NE(drawnAt, std::string::npos);
    const char* drawnCut = font->CalcWordWrapPositionA(1.0f, drawn.c_str(), drawn.c_str() + drawn.size(), width);
    EXPECT_LE(drawnCut, drawn.c_str() + drawnAt) << "the drawn text wraps before the number";
}

TEST_F(FrameFit, TheS3ViewOpensWithThePathAcrossTheScreen) {
    sandbox::AppState state = app::loadDemo("s3-double-cover").state;
    ASSERT_TRUE(state.showS3);
    const Quat before = state.s3View;
    runFrames(*frame_, *host_, state, Window{1600, 900});
    const sandbox::S3View scene = sandbox::buildS3View(state);
    EXPECT_NE(state.s3View, before);
    // Q(α), outside the ball (w < 0), is drawn outside the outline: at its own |p|.
    const Vec3 q = rotate(state.s3View, *scene.current);
    EXPECT_NEAR(std::hypot(q.x, q.y), glm::length(*scene.current), 1e-9);
    EXPECT_GT(std::hypot(q.x, q.y), 1.0);
    // A drag of the view then keeps its turn: the frame does not face it again.
    const Quat turned = normalize(fromAxisAngle({0.0, 1.0, 0.0}, 0.3) * state.s3View);
    state.s3View = turned;
    runFrames(*frame_, *host_, state, Window{1600, 900});
    EXPECT_EQ(state.s3View, turned);
}

TEST_F(FrameFit, AConstrainedDragDrawsItsCircleInItsOwnColourNotThePointerPathsGreen) {
    sandbox::AppState state;
    const Window w{1600, 900};
    const sandbox::Layout layout = sandbox::computeLayout({1600.0, 900.0}, state);
    const Viewport pane = layout.panes[sandbox::paneIndex(sandbox::PaneKind::QuatPower)];
    const ScreenCircle c = *sandbox::arcballCircle(state, pane);
    std::vector<sandbox::MouseEvent> mouse;
    const Vec2 path[] = {c.center + Vec2{-20, -50}, c.center + Vec2{10, -52}, c.center + Vec2{70, -40}};
    for (std::size_t i = 0; i < std::size(path); ++i) {
        sandbox::MouseEvent e;
        e.kind = i == 0 ? sandbox::MouseEvent::Kind::Press : sandbox::MouseEvent::Kind::Move;
        e.position = path[i];
        e.shift = i == 0;
        mouse.push_back(e);
    }
    runFrames(*frame_, *host_, state, w, mouse);
    ASSERT_TRUE(state.drag && state.drag->arcball.axis());
    const render::RgbaView pixels = host_->finishedPixels();
    int orange = 0;
    for (int y = static_cast<int>(pane.y); y < static_cast<int>(pane.y + pane.height); ++y) {
        for (int x = static_cast<int>(pane.x); x < static_cast<int>(pane.x + pane.width); ++x) {
            const render::Rgba p = pixels.pixel(x, y);
            orange += std::abs(p.r - 255) + std::abs(p.g - 170) + std::abs(p.b - 60) < 30;
        }
    }
    EXPECT_GT(orange, 200) << "the constraint circle, c0 and c1 in kConstraintColour";
}

}  // namespace
}  // namespace rotlab::ui
