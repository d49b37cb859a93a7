// Stepping through the Demos menu (sandbox/demo_library.h): the presenter's ← / → and Page keys.
#include "sandbox/demo_library.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace {

using rotlab::sandbox::AppState;
using rotlab::sandbox::DemoLibrary;
using rotlab::sandbox::DemoMenuEntry;
using rotlab::sandbox::steppedDemo;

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
    rotlab::sandbox::openDemo(state, library, "one");
    EXPECT_EQ(state.time, 0.125);
    EXPECT_EQ(state.demo, "one");
    rotlab::sandbox::openDemo(state, library, "two");
    EXPECT_EQ(state.demo, "one") << "a failed load leaves the state";
    EXPECT_EQ(state.statusMessage, "demo: demo 'two': card: missing");
}

TEST(DemoSteps, RestartLoadsTheOpenDemoAgainFromItsStart) {
    DemoLibrary library;
    library.entries = kMenu;
    library.load = [](const std::string& name, const AppState& current) {
        AppState s;
        s.time = 0.9;
        s.keys[1].r = rotlab::Quat::identity();
        s.demo = name;
        s.fontSize = current.fontSize;  // the presenter's settings kept
        return s;
    };
    AppState state;
    EXPECT_FALSE(rotlab::sandbox::restartDemo(state, library)) << "no demo open";
    EXPECT_EQ(state.time, AppState{}.time);
    rotlab::sandbox::openDemo(state, library, "two");
    state.time = 0.1;
    state.keys[1].r = rotlab::Quat{0.0, 1.0, 0.0, 0.0};
    state.fontSize = 30.0f;
    EXPECT_TRUE(rotlab::sandbox::restartDemo(state, library));
    EXPECT_EQ(state.demo, "two");
    EXPECT_EQ(state.time, 0.9);
    EXPECT_EQ(state.keys[1].r, rotlab::Quat::identity());
    EXPECT_EQ(state.fontSize, 30.0f);
}

TEST(DemoSteps, TheMenuMarksTheOpenDemoOnly) {
    AppState state;
    state.demo = "two";
    EXPECT_EQ(rotlab::sandbox::demoMenuLabel(kMenu[1], state), "● Two");
    EXPECT_EQ(rotlab::sandbox::demoMenuLabel(kMenu[0], state).find("●"), std::string::npos);
    EXPECT_NE(rotlab::sandbox::demoMenuLabel(kMenu[0], state).find("One"), std::string::npos);
}

TEST(DemoCardText, ADecimalPointBetweenDigitsIsADotImGuiDoesNotWrapAfter) {
    EXPECT_EQ(rotlab::sandbox::cardTextKeepingNumbersWhole("area, 0.840 sr = 48.12°. Then"),
              "area, 0\u2024840 sr = 48\u202412°. Then");
    // A full stop after a number, or before one, stays a full stop.
    EXPECT_EQ(rotlab::sandbox::cardTextKeepingNumbersWhole("at 90. .5 end."), "at 90. .5 end.");
}

}  // namespace
