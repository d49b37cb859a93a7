// The keys as a timeline (ui/keyframes.h): the edits the timeline and the K / Delete shortcuts
// make, the track's mapping, and the layout's timeline strip (only with more than two keys).
#include "ui/keyframes.h"
#include "ui/input.h"
#include "ui/layout.h"
#include "ui/pane_view.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rotlab::ui {
namespace {

// Five keys about y at 0°, 30°, 60°, 90°, 120°, each translated by its index along x.
AppState fiveKeys() {
    AppState s;
    s.keys.clear();
    for (int i = 0; i < 5; ++i) {
        s.keys.push_back(Rbt{{static_cast<double>(i), 0.0, 0.0},
                             fromAxisAngle({0.0, 1.0, 0.0}, i * 30.0 * 3.14159265358979323846 / 180.0)});
    }
    s.time = 1.25;
    s.selectedKey = 1;
    return s;
}

double angleAboutY(const Quat& q) { return 2.0 * std::atan2(q.y, q.w) * 180.0 / 3.14159265358979323846; }

TEST(Keyframes, KeysAreNamedByLetterThenNumber) {
    EXPECT_EQ(keyName(0), "A");
    EXPECT_EQ(keyName(1), "B");
    EXPECT_EQ(keyName(25), "Z");
    EXPECT_EQ(keyName(26), "27");
    EXPECT_EQ(keyName(63), "64");
}

TEST(Keyframes, TheSegmentAtTimeTIsFloorTAndTheLastKeyBelongsToTheLastSegment) {
    const AppState s = fiveKeys();
    EXPECT_EQ(keySegment(s, 1.25).index, 1u);
    EXPECT_DOUBLE_EQ(keySegment(s, 1.25).u, 0.25);
    EXPECT_EQ(keySegment(s, 4.0).index, 3u);
    EXPECT_DOUBLE_EQ(keySegment(s, 4.0).u, 1.0);
    EXPECT_EQ(keySegment(s, 9.0).index, 3u) << "clamped to N−1";
    EXPECT_EQ(keySegment(s, std::nan("")).index, 0u);
}

TEST(Keyframes, AddingAKeyInsertsTheCurrentPoseAfterTheSegmentsFirstKeyAndSelectsIt) {
    AppState s = fiveKeys();
    const Quat poseBefore = paneQuatAt(s, s.time);
    const Vec3 translationBefore = paneTranslationAt(s, s.time);
    ASSERT_TRUE(addKeyAtCurrentPose(s));
    ASSERT_EQ(s.keys.size(), 6u);
    EXPECT_EQ(s.time, 2.0) << "the new key's time";
    EXPECT_EQ(s.selectedKey, 2u);
    EXPECT_EQ(s.target, DragTarget::Key);
    EXPECT_NEAR(angleAboutY(s.keys[2].r), 37.5, 1e-9);  // slerp(30°, 60°, ¼)
    EXPECT_NEAR(std::abs(dot(s.keys[2].r, poseBefore)), 1.0, 1e-15);
    EXPECT_NEAR(s.keys[2].t.x, translationBefore.x, 1e-15);
    EXPECT_NEAR(angleAboutY(s.keys[3].r), 60.0, 1e-9) << "the later keys moved one later";
    // The picture did not change: the pose shown at the new T is the one shown before.
    EXPECT_NEAR(std::abs(dot(paneQuatAt(s, s.time), poseBefore)), 1.0, 1e-15);
}

TEST(Keyframes, AddingAtTheLastKeyAppendsAndSixtyFourIsTheMost) {
    AppState s = fiveKeys();
    s.time = 4.0;
    ASSERT_TRUE(addKeyAtCurrentPose(s));
    EXPECT_EQ(s.keys.size(), 6u);
    EXPECT_EQ(s.selectedKey, 5u);
    EXPECT_EQ(s.time, 5.0);
    s.keys.resize(kMaxKeys);
    EXPECT_FALSE(addKeyAtCurrentPose(s));
    EXPECT_EQ(s.keys.size(), kMaxKeys);
}

TEST(Keyframes, DeletingRemovesTheSelectedKeyAndKeepsTimeAndSelectionInRange) {
    AppState s = fiveKeys();
    s.selectedKey = 4;
    s.time = 4.0;
    ASSERT_TRUE(deleteSelectedKey(s));
    ASSERT_EQ(s.keys.size(), 4u);
    EXPECT_EQ(s.selectedKey, 3u);
    EXPECT_EQ(s.time, 3.0);
    selectKey(s, 1);
    ASSERT_TRUE(deleteSelectedKey(s));
    EXPECT_NEAR(angleAboutY(s.keys[1].r), 60.0, 1e-9) << "key B (30°) is gone";
    EXPECT_EQ(s.selectedKey, 1u) << "the next key is selected";
    ASSERT_TRUE(deleteSelectedKey(s));
    EXPECT_EQ(s.keys.size(), 2u);
    EXPECT_FALSE(deleteSelectedKey(s)) << "two keys are the least";
    EXPECT_EQ(s.keys.size(), 2u);
}

TEST(Keyframes, SelectingAKeyMakesItTheArcballTargetAndClamps) {
    AppState s = fiveKeys();
    s.target = DragTarget::Eye;
    selectKey(s, 3);
    EXPECT_EQ(s.target, DragTarget::Key);
    EXPECT_EQ(s.selectedKey, 3u);
    EXPECT_EQ(&currentTargetRbt(s), &s.keys[3]);
    selectKey(s, 99);
    EXPECT_EQ(s.selectedKey, 4u);
}

TEST(Keyframes, MovingAKeyReordersTheListAndKeepsItSelected) {
    AppState s = fiveKeys();
    moveKey(s, 0, 3);  // A to D's place: B C D A E
    const double expected[] = {30, 60, 90, 0, 120};
    for (int i = 0; i < 5; ++i) EXPECT_NEAR(angleAboutY(s.keys[static_cast<std::size_t>(i)].r), expected[i], 1e-9) << i;
    EXPECT_EQ(s.selectedKey, 3u);
    moveKey(s, 3, 0);
    for (int i = 0; i < 5; ++i) EXPECT_NEAR(angleAboutY(s.keys[static_cast<std::size_t>(i)].r), 30.0 * i, 1e-9) << i;
}

TEST(Keyframes, TheTrackMapsKeyKToItsMarkerAndBack) {
    EXPECT_DOUBLE_EQ(timelineX(100.0, 500.0, 5, 0.0), 100.0);
    EXPECT_DOUBLE_EQ(timelineX(100.0, 500.0, 5, 2.0), 300.0);
    EXPECT_DOUBLE_EQ(timelineTime(100.0, 500.0, 5, 350.0), 2.5);
    EXPECT_DOUBLE_EQ(timelineTime(100.0, 500.0, 5, 10.0), 0.0);
    EXPECT_DOUBLE_EQ(timelineTime(100.0, 500.0, 5, 900.0), 4.0);
    EXPECT_EQ(timelineKeyAt(100.0, 500.0, 5, 305.0, 8.0), std::optional<std::size_t>{2});
    EXPECT_EQ(timelineKeyAt(100.0, 500.0, 5, 250.0, 8.0), std::nullopt) << "between markers";
}

TEST(Keyframes, TheTimelineStripAppearsOnlyWithMoreThanTwoKeys) {
    const Layout two = computeLayout({1600.0, 900.0}, 18.0f, InspectorVisibility::Shown, 2);
    const Layout three = computeLayout({1600.0, 900.0}, 18.0f, InspectorVisibility::Shown, 3);
    EXPECT_EQ(two.timeline.height, 0.0);
    EXPECT_GT(three.timeline.height, 18.0);
    EXPECT_EQ(three.timeline.y, three.toolbar.y + three.toolbar.height);
    EXPECT_EQ(three.panes[0].y, two.panes[0].y + three.timeline.height);
    EXPECT_EQ(three.inspector.y, three.panes[0].y);
    const Layout byDefault = computeLayout({1600.0, 900.0}, 18.0f);
    EXPECT_EQ(byDefault.panes[0].y, two.panes[0].y);
}

TEST(Keyframes, PlaybackRunsTheWholeTimelineAndLoopsAtTheLastKey) {
    AppState s = fiveKeys();
    s.time = 3.5;
    s.playback.playing = true;
    s.playback.speed = 1.0;
    advancePlayback(s, 0.25);
    EXPECT_DOUBLE_EQ(s.time, 3.75);
    advancePlayback(s, 0.5);
    EXPECT_NEAR(s.time, 0.25, 1e-12) << "4.25 loops to 0.25";
}

}  // namespace
}  // namespace rotlab::ui
