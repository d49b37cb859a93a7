// Stepping through the Demos menu (ui/demo_library.h): the presenter's ← / → and Page keys.
#include "ui/demo_library.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace {

using rotlab::ui::AppState;
using rotlab::ui::DemoLibrary;
using rotlab::ui::DemoMenuEntry;
using rotlab::ui::steppedDemo;

const std::vector<DemoMenuEntry> kMenu = {{"one", "One"}, {"two", "Two"}, {"three", "Three"}};

TEST(DemoSteps, NextAndPreviousFollowTheMenusOrder) {
    EXPECT_EQ(steppedDemo(kMenu, "one", +1), 1u);
    EXPECT_EQ(steppedDemo(kMenu, "two", +1), 2u);
    EXPECT_EQ(steppedDemo(kMenu, "two", -1), 0u);
    EXPECT_EQ(steppedDemo(kMenu, "three", -1), 1u);
}

TEST(DemoSteps, TheEndsDoNotWrapAround) {
    EXPECT_FALSE(steppedDemo(kMenu, "three", +1).has_value());
    EXPECT_FALSE(steppedDemo(kMenu, "one", -1).has_value());
}

TEST(DemoSteps, FromNoDemoNextIsTheFirstAndPreviousTheLast) {
    EXPECT_EQ(steppedDemo(kMenu, "", +1), 0u);
    EXPECT_EQ(steppedDemo(kMenu, "my/own.json", -1), 2u);
}

TEST(DemoSteps, NothingMovesWithoutAStepOrAMenu) {
    EXPECT_FALSE(steppedDemo(kMenu, "two", 0).has_value());
    EXPECT_FALSE(steppedDemo({}, "", +1).has_value());
}

TEST(DemoSteps, OpenDemoSetsTheWholeStateOrSaysWhyNot) {
    DemoLibrary library;
    library.entries = kMenu;
    library.load = [](const std::string& name, const AppState&) {
        if (name == "two") throw std::runtime_error("demo 'two': card: missing");
        AppState s;
        s.time = 0.125;
        s.demo = name;
        return s;
    };
    AppState state;
    state.time = 0.75;
    rotlab::ui::openDemo(state, library, "one");
    EXPECT_EQ(state.time, 0.125);
    EXPECT_EQ(state.demo, "one");
    rotlab::ui::openDemo(state, library, "two");
    EXPECT_EQ(state.demo, "one") << "a failed load leaves the state";
    EXPECT_EQ(state.statusMessage, "demo: demo 'two': card: missing");
}

}  // namespace
