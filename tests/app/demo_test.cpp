// The demos (app/demo.h): every built-in demo loads with its card, and each card's claim of
// the notes holds in the demo's own state, computed with the functions the panes draw from.
#include "app/demo.h"
#include "app/cli_args.h"
#include "math/interpolation.h"
#include "math/rbt.h"
#include "ui/pane_view.h"

#include "error_message.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>

namespace {

using namespace rotlab;
using rotlab::testing::usageErrorOf;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

ui::AppState demo(const std::string& name) {
    return app::loadDemo(name).state;
}

// The angle a pane turns through as α runs 0 → 1: its angular-speed curve's integral (the
// plot's own numbers), sampled finely.
double turned(const ui::AppState& state, ui::PaneKind pane) {
    const ui::SpeedCurve curve = ui::angularSpeedCurve(state, pane, 512);
    double total = 0.0;
    for (const std::optional<double>& w : curve.omega) {
        EXPECT_TRUE(w.has_value()) << "a rotation all along";
        total += w.value_or(0.0) / static_cast<double>(curve.omega.size());
    }
    return total;
}

// θ = 2φ of the recorded drag, cos φ = v0·v1.
double dragAngle(const ui::LastDrag& drag) {
    return 2.0 * std::acos(std::clamp(glm::dot(drag.v0, drag.v1), -1.0, 1.0));
}

double maxAbs(const Mat4& m) {
    double worst = 0.0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) worst = std::max(worst, std::abs(m[c][r]));
    return worst;
}

TEST(Demos, EveryBuiltInDemoLoadsWithItsCardInMenuOrder) {
    const std::vector<app::DemoInfo> list = app::listDemos();
    ASSERT_GE(list.size(), 8u);
    std::set<std::string> names;
    for (const app::DemoInfo& info : list) {
        SCOPED_TRACE(info.name);
        EXPECT_TRUE(names.insert(info.name).second) << "listed twice";
        EXPECT_FALSE(app::isDemoPath(info.name));
        const app::Demo d = app::loadDemo(info.name);
        EXPECT_EQ(d.name, info.name);
        EXPECT_EQ(d.state.demo, info.name);
        ASSERT_TRUE(d.state.card.has_value());
        EXPECT_EQ(d.state.card->title, info.title);
        EXPECT_FALSE(d.state.card->text.empty());
        EXPECT_FALSE(d.state.card->claim.empty());
        EXPECT_FALSE(d.state.drag.has_value()) << "a replayed drag is released";
        EXPECT_FALSE(d.state.playback.playing);
    }
    const ui::DemoLibrary library = app::demoLibrary();
    ASSERT_EQ(library.entries.size(), list.size());
    for (std::size_t i = 0; i < list.size(); ++i) EXPECT_EQ(library.entries[i].name, list[i].name);
}

TEST(Demos, MenuLoaderKeepsThePresentersFontAndInspector) {
    ui::AppState current;
    current.fontSize = 30.0f;
    current.inspector = ui::InspectorVisibility::Hidden;
    const ui::AppState s = app::demoLibrary().load("long-way", current);
    EXPECT_EQ(s.fontSize, 30.0f);
    EXPECT_EQ(s.inspector, ui::InspectorVisibility::Hidden);
    EXPECT_EQ(s.path, PowerPath::Long);
    EXPECT_EQ(s.demo, "long-way");
}

TEST(Demos, MatrixSquashHasZeroDeterminantAtAlphaHalf) {
    const ui::AppState s = demo("matrix-squash");
    EXPECT_EQ(s.time, 0.5);
    EXPECT_NEAR(angleBetween(s.keys[0].r, s.keys[1].r), kPi, 1e-12) << "a half-turn pair";
    const MatrixLerp m = lerpMatrix(s.keys[0].r, s.keys[1].r, s.time);
    EXPECT_LT(std::abs(m.det), 1e-12);
    EXPECT_FALSE(m.isRotation());
    EXPECT_GT(lerpMatrix(s.keys[0].r, s.keys[1].r, 0.25).det, 0.2) << "only ½ collapses it";
}

TEST(Demos, EulerLerpTurnsFarMoreThanTheArcBetweenTheKeys) {
    const ui::AppState s = demo("euler-odd-path");
    const double arc = angleBetween(s.keys[0].r, s.keys[1].r);
    EXPECT_LT(arc, 60.0 * kDeg);
    EXPECT_NEAR(turned(s, ui::PaneKind::QuatPower), arc, 1e-9) << "slerp takes the arc";
    EXPECT_GT(turned(s, ui::PaneKind::EulerLerp), 4.0 * arc);
    // Its midpoint is nowhere near the arc's.
    const EulerLerp e = lerpEuler(s.keys[0].r, s.keys[1].r, 0.5, s.euler);
    EXPECT_GT(angleBetween(e.q, slerp(s.keys[0].r, s.keys[1].r, 0.5)), 150.0 * kDeg);
}

TEST(Demos, ShortWayTurnsLessThanHalfATurnAndLongWayMoreWithTheSameKeys) {
    const ui::AppState shortWay = demo("short-way");
    const ui::AppState longWay = demo("long-way");
    EXPECT_EQ(shortWay.keys[0].r, longWay.keys[0].r);
    EXPECT_EQ(shortWay.keys[1].r, longWay.keys[1].r);
    EXPECT_EQ(shortWay.path, PowerPath::Short);
    EXPECT_EQ(longWay.path, PowerPath::Long);
    const double shortTurn = turned(shortWay, ui::PaneKind::QuatPower);
    const double longTurn = turned(longWay, ui::PaneKind::QuatPower);
    EXPECT_LT(shortTurn, kPi);
    EXPECT_GT(longTurn, kPi);
    EXPECT_NEAR(shortTurn + longTurn, 2.0 * kPi, 1e-9);
    // Both end at the same rotation: Q and −Q.
    const Quat endShort = slerp(shortWay.keys[0].r, shortWay.keys[1].r, 1.0, shortWay.path);
    const Quat endLong = slerp(longWay.keys[0].r, longWay.keys[1].r, 1.0, longWay.path);
    EXPECT_NEAR(angleBetween(endShort, endLong), 0.0, 1e-7);
    EXPECT_LT(dot(endShort, endLong), 0.0) << "the long way arrives at −Q";
}

TEST(Demos, ExactFlipHasWZeroAndBothWaysTurnHalfATurn) {
    ui::AppState s = demo("exact-flip");
    const Quat transition = s.keys[1].r * inverse(s.keys[0].r);
    EXPECT_EQ(transition.w, 0.0);
    s.path = PowerPath::Short;
    EXPECT_NEAR(turned(s, ui::PaneKind::QuatPower), kPi, 1e-9);
    s.path = PowerPath::Long;
    EXPECT_NEAR(turned(s, ui::PaneKind::QuatPower), kPi, 1e-9);
}

TEST(Demos, NearGimbalLockASmallTurnSwingsTheAnglesHugely) {
    const ui::AppState s = demo("gimbal-lock");
    EXPECT_LT(angleBetween(s.keys[0].r, s.keys[1].r), 10.0 * kDeg);
    const EulerAngles a = toEuler(s.keys[0].r, s.euler);
    const EulerAngles b = toEuler(s.keys[1].r, s.euler);
    EXPECT_GT(std::abs(a.angles.y), 80.0 * kDeg) << "near the middle angle's lock";
    EXPECT_GT(std::abs(b.angles.y), 80.0 * kDeg);
    EXPECT_GT(std::abs(b.angles.x - a.angles.x), 150.0 * kDeg);
    EXPECT_GT(std::abs(b.angles.z - a.angles.z), 150.0 * kDeg);
}

TEST(Demos, HemisphereCrossingReplayRequestsANearlyFullTurn) {
    const ui::AppState s = demo("hemisphere-crossing");
    ASSERT_TRUE(s.lastDrag.has_value()) << "the replayed drag is recorded";
    EXPECT_GE(dragAngle(*s.lastDrag), 350.0 * kDeg);
    EXPECT_LT(s.lastDrag->quat.w, 0.0) << "θ/2 past 90°";
    // Key B is the drag's rotation; the pane powers it the long way, the whole request.
    EXPECT_LT(angleBetween(s.keys[0].r, s.keys[1].r), 10.0 * kDeg);
    EXPECT_NEAR(turned(s, ui::PaneKind::QuatPower), dragAngle(*s.lastDrag), 1e-9);
}

TEST(Demos, ObjectEyeTurnsTheCubeAboutItsOwnCentre) {
    const ui::AppState s = demo("object-eye");
    ASSERT_TRUE(s.lastDrag.has_value());
    EXPECT_GT(glm::length(s.keys[0].t), 0.5) << "the key is off the world origin";
    EXPECT_LT(glm::length(s.keys[1].t - s.keys[0].t), 1e-12) << "the centre stays";
    EXPECT_GT(angleBetween(s.keys[0].r, s.keys[1].r), 60.0 * kDeg) << "the cube turned";
    // B = R(E) Q R(E)⁻¹ A, the rotation part of A Q A⁻¹ O with A = T(O) R(E).
    const Quat conjugated = s.eye.r * s.lastDrag->quat * inverse(s.eye.r);
    EXPECT_NEAR(angleBetween(s.keys[1].r, conjugated * s.keys[0].r), 0.0, 1e-7);
}

TEST(Demos, WorldEyeCarriesTheCubesCentreRoundTheOrigin) {
    const ui::AppState s = demo("world-eye");
    ASSERT_TRUE(s.lastDrag.has_value());
    EXPECT_NEAR(glm::length(s.keys[1].t), glm::length(s.keys[0].t), 1e-12) << "the same distance";
    EXPECT_GT(glm::length(s.keys[1].t - s.keys[0].t), 0.5) << "the centre moved";
    // O' = A Q A⁻¹ O with A = R(E): t' = R(E) Q R(E)⁻¹ t.
    const Quat conjugated = s.eye.r * s.lastDrag->quat * inverse(s.eye.r);
    EXPECT_LT(glm::length(s.keys[1].t - rotate(conjugated, s.keys[0].t)), 1e-12);
    EXPECT_NEAR(angleBetween(s.keys[1].r, conjugated * s.keys[0].r), 0.0, 1e-7);
}

TEST(Demos, EyeOrderMovesTheEyeSoTheViewIsTheWorldEyeDragsView) {
    const ui::AppState eye = demo("eye-order");
    const ui::AppState world = demo("world-eye");
    ASSERT_TRUE(eye.lastDrag.has_value());
    EXPECT_EQ(eye.lastDrag->quat,
              arcballRotation(eye.lastDrag->v0, eye.lastDrag->v1, ArcballMode::Eye));
    EXPECT_GT(dragAngle(*eye.lastDrag), 60.0 * kDeg);
    EXPECT_EQ(eye.keys[1].t, world.keys[0].t) << "the keys did not move";
    EXPECT_NEAR(glm::length(eye.eye.t), glm::length(ui::defaultEye().t), 1e-12) << "the eye orbits";
    // E'⁻¹ O = E⁻¹ O': moving the eye (swapped order) shows what moving the object showed.
    const Mat4 viewedByMovedEye = inverse(eye.eye).matrix() * eye.keys[1].matrix();
    const Mat4 movedObjectViewed = inverse(world.eye).matrix() * world.keys[1].matrix();
    EXPECT_LT(maxAbs(viewedByMovedEye - movedObjectViewed), 1e-12);
}

// --- a lecturer's own file ---------------------------------------------------------------

class DemoFile : public ::testing::Test {
  protected:
    void SetUp() override {
        char name[] = "/tmp/rotlab-demo-test-XXXXXX";
        ASSERT_NE(::mkdtemp(name), nullptr);
        dir_ = name;
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::string write(const std::string& name, const std::string& text) {
        const std::string path = dir_ + "/" + name;
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }
    std::string dir_;
};

TEST_F(DemoFile, LoadsByPathWithItsCardAndReplay) {
    const std::string path = write("mine.json", R"({"version": 1,
        "card": {"title": "Mine", "text": "Look here.", "claim": "θ = 2φ"},
        "alpha": 0.25, "path": "long",
        "input": ["0 left press 1000 355", "1 left move 1060 355"]})");
    ASSERT_TRUE(app::isDemoPath(path));
    const app::Demo d = app::loadDemo(path);
    EXPECT_EQ(d.state.demo, path);
    ASSERT_TRUE(d.state.card.has_value());
    EXPECT_EQ(d.state.card->title, "Mine");
    EXPECT_EQ(d.state.time, 0.25);
    ASSERT_TRUE(d.state.lastDrag.has_value()) << "the input was replayed";
    EXPECT_FALSE(d.state.drag.has_value()) << "and its button released";
    EXPECT_GT(dragAngle(*d.state.lastDrag), 10.0 * kDeg);
}

TEST_F(DemoFile, ABadStateMemberIsTheStateFilesOneLineErrorNamingTheFile) {
    const std::string path = write("bad.json", R"({"version": 1, "card": {"title": "x"},
        "keys": {"a": {"q": [1, 0, 0]}}})");
    const std::string message = usageErrorOf([&] { app::loadDemo(path); });
    EXPECT_EQ(message, "demo file '" + path + "': keys.a.q: expected 4 numbers, got 3");
}

TEST_F(DemoFile, ABadCardMemberNamesTheFileAndTheField) {
    const std::string path = write("card.json", R"({"version": 1, "card": {"title": 5}})");
    EXPECT_EQ(usageErrorOf([&] { app::loadDemo(path); }),
              "demo file '" + path + "': card.title: expected a string, got a number");
}

TEST_F(DemoFile, ADemoWithoutACardIsRefused) {
    const std::string path = write("nocard.json", R"({"version": 1})");
    EXPECT_EQ(usageErrorOf([&] { app::loadDemo(path); }),
              "demo file '" + path + "': card: missing (a demo needs a card)");
}

TEST_F(DemoFile, ABadInputLineNamesTheFileAndTheLine) {
    const std::string path = write("input.json", R"({"version": 1, "card": {"title": "x"},
        "input": ["0 left press 10 10", "1 left wiggle 20 20"]})");
    const std::string message = usageErrorOf([&] { app::loadDemo(path); });
    EXPECT_EQ(message.rfind("demo file '" + path + "': input:2: ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
    const std::string notStrings = write("input2.json", R"({"version": 1, "card": {"title": "x"},
        "input": [3]})");
    EXPECT_EQ(usageErrorOf([&] { app::loadDemo(notStrings); }),
              "demo file '" + notStrings + "': input:1: expected a string, got number");
}

TEST_F(DemoFile, AMissingFileAndAnUnknownNameAreOneLineErrors) {
    const std::string missing = dir_ + "/none.json";
    EXPECT_EQ(usageErrorOf([&] { app::loadDemo(missing); }),
              "cannot read demo file '" + missing + "': No such file or directory");
    EXPECT_EQ(
        usageErrorOf([] { app::loadDemo("no-such-demo"); }).rfind("unknown demo 'no-such-demo'", 0),
        0u);
}

}  // namespace

namespace {

// ω⃗ just before and just after key k of the demo's spline in `scheme`: the one-sided limits
// (sampleAt differentiates within T's segment; k − 1e-12 is the segment ending at k).
std::pair<Vec3, Vec3> velocityAroundKey(ui::AppState s, SplineScheme scheme, std::size_t k) {
    s.scheme = scheme;
    const QuatSpline& spline = ui::keyCurves(s).quat;  // the spline the quaternion pane draws
    const double t = static_cast<double>(k);
    return {sampleAt(spline, t - 1e-12).angularVelocity, sampleAt(spline, t).angularVelocity};
}

}  // namespace

TEST(Demos, SplineSchemesSlerpsAngularVelocityJumpsAtEveryInteriorKeyTheSplinesDoNot) {
    const ui::AppState s = demo("spline-schemes");
    ASSERT_EQ(s.keys.size(), 5u);
    for (std::size_t k = 1; k + 1 < s.keys.size(); ++k) {
        const auto [slerpBefore, slerpAfter] = velocityAroundKey(s, SplineScheme::Slerp, k);
        EXPECT_GT(glm::length(slerpAfter - slerpBefore), 0.5) << "slerp jumps at key " << k;
        for (const SplineScheme scheme : {SplineScheme::CatmullRom, SplineScheme::Squad}) {
            const auto [before, after] = velocityAroundKey(s, scheme, k);
            EXPECT_LT(glm::length(after - before), 1e-6) << toString(scheme) << " at key " << k;
        }
        // Every scheme passes through the key.
        for (const SplineScheme scheme : {SplineScheme::Slerp, SplineScheme::CatmullRom, SplineScheme::Squad}) {
            ui::AppState at = s;
            at.scheme = scheme;
            EXPECT_NEAR(std::abs(dot(ui::paneQuatAt(at, static_cast<double>(k)), s.keys[k].r)), 1.0, 1e-12);
        }
    }
}
