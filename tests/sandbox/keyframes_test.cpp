// The keys as a timeline (sandbox/keyframes.h): the edits the timeline and the K / Delete shortcuts
// make, the track's mapping, and the layout's timeline strip (only with more than two keys).
#include "sandbox/keyframes.h"
#include "sandbox/input.h"
#include "sandbox/layout.h"
#include "sandbox/pane_view.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rotlab::sandbox {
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
}  // namespace rotlab::sandbox

namespace rotlab::sandbox {
namespace {

AppState fiveTurningKeys(SplineScheme scheme) {
    AppState s;
    s.keys = {Rbt{{0.0, 0.0, 0.0}, Quat::identity()},
              Rbt{{1.0, 0.0, 0.0}, fromAxisAngle({0.0, 1.0, 0.0}, 1.2)},
              Rbt{{1.0, 1.0, 0.0}, fromAxisAngle({1.0, 0.0, 0.0}, 1.0) * fromAxisAngle({0.0, 1.0, 0.0}, 1.2)},
              Rbt{{0.0, 1.0, 0.5}, fromAxisAngle({0.0, 0.0, 1.0}, 0.9)},
              Rbt{{0.0, 0.0, 0.0}, fromAxisAngle({0.3, 0.4, 1.0}, 2.0)}};
    s.scheme = scheme;
    return s;
}

TEST(KeyCurves, WithTwoKeysAndSlerpThePanesAreTheTwoKeyLerpsBitForBit) {
    AppState s;  // the default two keys
    s.path = PowerPath::Long;
    for (const double t : {0.0, 0.3, 0.5, 1.0}) {
        EXPECT_EQ(paneQuatAt(s, t), slerp(s.keys[0].r, s.keys[1].r, t, PowerPath::Long));
        EXPECT_EQ(paneMatrixAt(s, t).m, lerpMatrix(s.keys[0].r, s.keys[1].r, t).m);
        EXPECT_EQ(paneEulerAt(s, t).q, lerpEuler(s.keys[0].r, s.keys[1].r, t, s.euler).q);
    }
}

TEST(KeyCurves, CatmullRomAndSquadPanesAgreeWithTheMathSplines) {
    for (const SplineScheme scheme : {SplineScheme::CatmullRom, SplineScheme::Squad}) {
        const AppState s = fiveTurningKeys(scheme);
        std::vector<Quat> rotations;
        for (const Rbt& k : s.keys) rotations.push_back(k.r);
        for (const double t : {0.0, 0.7, 1.0, 2.4, 3.9, 4.0}) {
            const Rbt expected = rbtSpline(s.keys, scheme, t);
            EXPECT_NEAR(std::abs(dot(paneQuatAt(s, t), expected.r)), 1.0, 1e-14) << t;
            EXPECT_NEAR(glm::length(paneTranslationAt(s, t) - expected.t), 0.0, 1e-14) << t;
            const Mat3 m = matrixSpline(rotations, ChannelScheme::CatmullRom, t).m;
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(glm::length(paneMatrixAt(s, t).m[c] - m[c]), 0.0, 1e-14);
            const EulerLerp e = eulerSpline(rotations, ChannelScheme::CatmullRom, t, s.euler.order);
            EXPECT_NEAR(glm::length(paneEulerAt(s, t).angles - e.angles), 0.0, 1e-14) << t;
        }
    }
}

TEST(KeyCurves, BuiltOnceAndRebuiltWhenAKeyOrTheSchemeChanges) {
    AppState s = fiveTurningKeys(SplineScheme::CatmullRom);
    KeyCurveCache cache;
    const KeyCurves& first = cache.curves(s);
    ASSERT_EQ(first.quat.outer.size(), s.keys.size());
    const Quat d0 = first.quat.outer[1];
    EXPECT_EQ(&cache.curves(s), &first);
    EXPECT_EQ(cache.curves(s).quat.outer[1], d0) << "the same curves while nothing changed";
    s.keys[2].r = fromAxisAngle({0.0, 0.0, 1.0}, 0.4);  // an edit, as the inspector makes
    EXPECT_NE(cache.curves(s).quat.outer[1], d0) << "rebuilt from the edited key";
    EXPECT_NEAR(std::abs(dot(paneQuatAt(s, cache.curves(s), 2.0), s.keys[2].r)), 1.0, 1e-12) << "passes through it";
    s.scheme = SplineScheme::Squad;
    EXPECT_EQ(cache.curves(s).scheme, SplineScheme::Squad);
    EXPECT_EQ(cache.curves(s).quat.scheme, SplineScheme::Squad);
}

TEST(KeyCurves, PiecewiseSlerpNeedsNoCurvesAndItsPanesStillFollowTheKeys) {
    AppState s = fiveTurningKeys(SplineScheme::Slerp);
    KeyCurveCache cache;
    EXPECT_TRUE(buildKeyCurves(s).quat.outer.empty());
    EXPECT_TRUE(cache.curves(s).matrices.empty()) << "nothing built for slerp";
    s.keys[2].r = fromAxisAngle({0.0, 0.0, 1.0}, 0.4);
    EXPECT_EQ(paneQuatAt(s, cache.curves(s), 2.0), s.keys[2].r) << "the keys themselves";
    s.scheme = SplineScheme::Squad;
    EXPECT_EQ(cache.curves(s).matrices.size(), s.keys.size()) << "built once a spline is chosen";
}

TEST(KeyCurves, TheCachedAccelerationPlotIsKeptUntilTheKeysTheSchemeOrTheWayChange) {
    AppState s = fiveTurningKeys(SplineScheme::Slerp);
    KeyCurveCache cache;
    const AccelerationPlot& first = cache.accelerationPlot(s);
    const double jump = first.jumps.at(0).jump;
    EXPECT_EQ(&cache.accelerationPlot(s), &first);
    EXPECT_EQ(cache.accelerationPlot(s).jumps.at(0).jump, jump) << "kept while nothing changed";
    s.path = PowerPath::Long;
    EXPECT_EQ(cache.accelerationPlot(s).jumps.at(0).jump, accelerationPlot(s).jumps.at(0).jump);
    EXPECT_NE(cache.accelerationPlot(s).jumps.at(0).jump, jump) << "recomputed the long way";
    s.keys[1].r = fromAxisAngle({0.0, 1.0, 0.0}, 0.3);
    EXPECT_EQ(cache.accelerationPlot(s).jumps.at(0).jump, accelerationPlot(s).jumps.at(0).jump) << "and for a key's edit";
    s.scheme = SplineScheme::CatmullRom;
    EXPECT_TRUE(cache.accelerationPlot(s).jumps.empty()) << "and for another scheme";
    EXPECT_EQ(cache.accelerationPlot(s).peak, accelerationPlot(s).peak);
    s.drag = ActiveDrag{};
    EXPECT_TRUE(cache.accelerationPlot(s).pending) << "nothing while a key is dragged";
}

TEST(KeyCurves, PiecewiseSlerpsAngularVelocityJumpsAtTheKeysCatmullRomsDoesNot) {
    // The speed plot's second trace is |Δω⃗|/ΔT between its intervals (16 per segment here).
    const auto jumpsAtKeysAndWithin = [](SplineScheme scheme) {
        const AppState s = fiveTurningKeys(scheme);
        const SpeedCurve c = angularSpeedCurve(s, PaneKind::QuatPower);
        EXPECT_EQ(c.velocity.size(), 64u);
        double atKeys = 0.0, within = 0.0;
        for (std::size_t j = 1; j < c.velocity.size(); ++j) {
            const double jump = glm::length(*c.velocity[j] - *c.velocity[j - 1]);
            (j % 16 == 0 ? atKeys : within) = std::max(j % 16 == 0 ? atKeys : within, jump);
        }
        return std::pair{atKeys, within};
    };
    const auto [slerpAtKeys, slerpWithin] = jumpsAtKeysAndWithin(SplineScheme::Slerp);
    EXPECT_GT(slerpAtKeys, 0.5) << "ω⃗ jumps at a key";
    EXPECT_LT(slerpWithin, 1e-9) << "constant within a segment";
    const auto [crAtKeys, crWithin] = jumpsAtKeysAndWithin(SplineScheme::CatmullRom);
    EXPECT_LT(crAtKeys, 3.0 * crWithin + 1e-9) << "no jump at the keys, only the curve's own change";
    EXPECT_LT(crAtKeys, 0.25 * slerpAtKeys);
}

TEST(KeyTimes, InteriorKeyTimesAreEveryInteriorKeyOrOneForEachRunCloserThanTheGap) {
    AppState s;
    s.keys.assign(6, Rbt::identity());
    s.keyTimes = {0.0, 0.1, 0.15, 0.2, 1.0, 2.0};
    EXPECT_EQ(interiorKeyTimes(s, 0.0), (std::vector<double>{0.1, 0.15, 0.2, 1.0}));
    EXPECT_EQ(interiorKeyTimes(s, 0.08), (std::vector<double>{0.1, 0.2, 1.0}));
    EXPECT_EQ(interiorKeyTimes(s, 5.0), (std::vector<double>{0.1}));
    s.keyTimes.clear();  // uniform: every m-th key
    EXPECT_EQ(interiorKeyTimes(s, 1.0), (std::vector<double>{1, 2, 3, 4}));
    EXPECT_EQ(interiorKeyTimes(s, 1.5), (std::vector<double>{1, 3}));
    EXPECT_EQ(interiorKeyTimes(s, 1e300), (std::vector<double>{1}));
    EXPECT_EQ(rateUnit(s), "rad per unit T");
    s.keys.resize(2);
    EXPECT_TRUE(interiorKeyTimes(s, 0.0).empty());
    EXPECT_EQ(rateUnit(s), "rad per unit α");
}

TEST(KeyTimes, ThinnedTicksOfAHundredThousandKeysAreBoundedByTheGap) {
    AppState s;
    s.keys.assign(100000, Rbt::identity());
    s.keyTimes.resize(s.keys.size());
    for (std::size_t k = 0; k < s.keyTimes.size(); ++k) s.keyTimes[k] = 0.01 * static_cast<double>(k);
    const std::vector<double> ticks = interiorKeyTimes(s, endTime(s) / 500.0);
    EXPECT_LE(ticks.size(), 501u);
    EXPECT_GE(ticks.size(), 400u);
    for (std::size_t i = 1; i < ticks.size(); ++i) EXPECT_GE(ticks[i] - ticks[i - 1], endTime(s) / 500.0 - 1e-9);
}

}  // namespace
}  // namespace rotlab::sandbox

// ---- keys at a recording's times -------------------------------------------------------------
namespace rotlab::sandbox {
namespace {

AppState timedState() {
    AppState s;
    s.keys = {Rbt::identity(), Rbt{{1, 0, 0}, fromAxisAngle({0, 0, 1}, 0.5)}, Rbt{{2, 0, 0}, fromAxisAngle({0, 0, 1}, 1.0)},
              Rbt{{3, 0, 0}, fromAxisAngle({0, 0, 1}, 1.5)}};
    s.keyTimes = {0.0, 0.01, 0.5, 0.6};
    return s;
}

TEST(KeyTimes, TheSegmentAndUComeFromTheTimesAndTheEndIsTheLastTime) {
    const AppState s = timedState();
    EXPECT_DOUBLE_EQ(endTime(s), 0.6);
    EXPECT_EQ(clampTime(s, 2.0), 0.6);
    const KeySegment a = keySegment(s, 0.255);
    EXPECT_EQ(a.index, 1u);
    EXPECT_DOUBLE_EQ(a.u, 0.5);
    EXPECT_EQ(keySegment(s, 0.6).index, 2u);
    EXPECT_DOUBLE_EQ(keySegment(s, 0.6).u, 1.0);
    EXPECT_EQ(keyAtOrBefore(s, 0.55), 2u);
    // The translation follows the times too: halfway through segment 1 is x = 1.5.
    AppState slerp = s;
    EXPECT_NEAR(paneTranslationAt(slerp, 0.255).x, 1.5, 1e-12);
}

TEST(KeyTimes, TheTimelinePlacesKeysAtTheirTimesAndFindsThemByTime) {
    const AppState s = timedState();
    EXPECT_DOUBLE_EQ(timelineX(s, 100.0, 700.0, 0.5), 600.0);
    EXPECT_DOUBLE_EQ(timelineTime(s, 100.0, 700.0, 400.0), 0.3);
    EXPECT_EQ(timelineKeyAt(s, 100.0, 700.0, 598.0, 8.0), std::optional<std::size_t>{2});
    EXPECT_EQ(timelineKeyAt(s, 100.0, 700.0, 400.0, 8.0), std::nullopt);
}

TEST(KeyTimes, AddingAndDeletingKeysKeepsOneTimePerKeyFromZero) {
    AppState s = timedState();
    s.time = 0.3;
    ASSERT_TRUE(addKeyAtCurrentPose(s));
    EXPECT_EQ(s.keys.size(), 5u);
    EXPECT_EQ(s.keyTimes, (std::vector<double>{0.0, 0.01, 0.3, 0.5, 0.6}));
    EXPECT_EQ(s.selectedKey, 2u);
    EXPECT_EQ(s.time, 0.3) << "the picture stays";
    selectKey(s, 0);
    ASSERT_TRUE(deleteSelectedKey(s));
    EXPECT_EQ(s.keyTimes, (std::vector<double>{0.0, 0.29, 0.49, 0.59}));
    EXPECT_NEAR(s.time, 0.29, 1e-15);
}

}  // namespace
}  // namespace rotlab::sandbox
