// The demos (app/files/demo.h): every built-in demo loads with its card, and each card's claim of
// the notes holds in the demo's own state, computed with the functions the panes draw from.
#include "app/files/demo.h"
#include "app/cli/cli_args.h"
#include "math/interpolation.h"
#include "math/rbt.h"
#include "math/stereographic.h"
#include "sandbox/euler_view.h"
#include "sandbox/pane_view.h"
#include "sandbox/s3_view.h"

#include "support/error_message.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

namespace {

using namespace rotlab;
using rotlab::testing::usageErrorOf;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

sandbox::AppState demo(const std::string& name) {
    return app::loadDemo(name).state;
}

// The angle a pane turns through as α runs 0 → 1: its angular-speed curve's integral (the
// plot's own numbers), sampled finely.
double turned(const sandbox::AppState& state, sandbox::PaneKind pane) {
    const sandbox::SpeedCurve curve = sandbox::angularSpeedCurve(state, pane, 512);
    double total = 0.0;
    for (const std::optional<double>& w : curve.omega) {
        EXPECT_TRUE(w.has_value()) << "a rotation all along";
        total += w.value_or(0.0) / static_cast<double>(curve.omega.size());
    }
    return total;
}

// θ = 2φ of the recorded drag, cos φ = v0·v1.
double dragAngle(const sandbox::LastDrag& drag) {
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
    const sandbox::DemoLibrary library = app::demoLibrary();
    ASSERT_EQ(library.entries.size(), list.size());
    for (std::size_t i = 0; i < list.size(); ++i) EXPECT_EQ(library.entries[i].name, list[i].name);
}

TEST(Demos, MenuLoaderKeepsThePresentersFontAndInspector) {
    sandbox::AppState current;
    current.fontSize = 30.0f;
    current.inspector = sandbox::InspectorVisibility::Hidden;
    const sandbox::AppState s = app::demoLibrary().load("long-way", current);
    EXPECT_EQ(s.fontSize, 30.0f);
    EXPECT_EQ(s.inspector, sandbox::InspectorVisibility::Hidden);
    EXPECT_EQ(s.path, PowerPath::Long);
    EXPECT_EQ(s.demo, "long-way");
}

TEST(Demos, MatrixSquashHasZeroDeterminantAtAlphaHalf) {
    const sandbox::AppState s = demo("matrix-squash");
    EXPECT_EQ(s.time, 0.5);
    EXPECT_NEAR(angleBetween(s.keys[0].r, s.keys[1].r), kPi, 1e-12) << "a half-turn pair";
    const MatrixLerp m = lerpMatrix(s.keys[0].r, s.keys[1].r, s.time);
    EXPECT_LT(std::abs(m.det), 1e-12);
    EXPECT_FALSE(m.isRotation());
    EXPECT_GT(lerpMatrix(s.keys[0].r, s.keys[1].r, 0.25).det, 0.2) << "only ½ collapses it";
}

TEST(Demos, EulerLerpTurnsFarMoreThanTheArcBetweenTheKeys) {
    const sandbox::AppState s = demo("euler-odd-path");
    const double arc = angleBetween(s.keys[0].r, s.keys[1].r);
    EXPECT_LT(arc, 60.0 * kDeg);
    EXPECT_NEAR(turned(s, sandbox::PaneKind::QuatPower), arc, 1e-9) << "slerp takes the arc";
    EXPECT_GT(turned(s, sandbox::PaneKind::EulerLerp), 4.0 * arc);
    // Its midpoint is nowhere near the arc's.
    const EulerLerp e = lerpEuler(s.keys[0].r, s.keys[1].r, 0.5, s.euler);
    EXPECT_GT(angleBetween(e.q, slerp(s.keys[0].r, s.keys[1].r, 0.5)), 150.0 * kDeg);
}

TEST(Demos, ShortWayTurnsLessThanHalfATurnAndLongWayMoreWithTheSameKeys) {
    const sandbox::AppState shortWay = demo("short-way");
    const sandbox::AppState longWay = demo("long-way");
    EXPECT_EQ(shortWay.keys[0].r, longWay.keys[0].r);
    EXPECT_EQ(shortWay.keys[1].r, longWay.keys[1].r);
    EXPECT_EQ(shortWay.path, PowerPath::Short);
    EXPECT_EQ(longWay.path, PowerPath::Long);
    const double shortTurn = turned(shortWay, sandbox::PaneKind::QuatPower);
    const double longTurn = turned(longWay, sandbox::PaneKind::QuatPower);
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
    sandbox::AppState s = demo("exact-flip");
    const Quat transition = s.keys[1].r * inverse(s.keys[0].r);
    EXPECT_EQ(transition.w, 0.0);
    s.path = PowerPath::Short;
    EXPECT_NEAR(turned(s, sandbox::PaneKind::QuatPower), kPi, 1e-9);
    s.path = PowerPath::Long;
    EXPECT_NEAR(turned(s, sandbox::PaneKind::QuatPower), kPi, 1e-9);
    // The pane names the two ways' axes as the card does, +â and −â.
    const sandbox::QuatPowerReadout r = sandbox::quatPowerReadout(s);
    EXPECT_TRUE(r.flip);
    EXPECT_EQ(r.longWay, "long 180.0° −â (P)");
    EXPECT_EQ(r.poweredLine, "powers −T (flip: about −â), long:");
}

TEST(Demos, NearGimbalLockASmallTurnSwingsTheAnglesHugely) {
    const sandbox::AppState s = demo("gimbal-lock");
    EXPECT_LT(angleBetween(s.keys[0].r, s.keys[1].r), 10.0 * kDeg);
    const EulerAngles a = toEuler(s.keys[0].r, s.euler);
    const EulerAngles b = toEuler(s.keys[1].r, s.euler);
    EXPECT_GT(std::abs(a.angles.y), 80.0 * kDeg) << "near the middle angle's lock";
    EXPECT_GT(std::abs(b.angles.y), 80.0 * kDeg);
    EXPECT_GT(std::abs(b.angles.x - a.angles.x), 150.0 * kDeg);
    EXPECT_GT(std::abs(b.angles.z - a.angles.z), 150.0 * kDeg);
}

TEST(Demos, HemisphereCrossingReplayRequestsANearlyFullTurn) {
    const sandbox::AppState s = demo("hemisphere-crossing");
    ASSERT_TRUE(s.lastDrag.has_value()) << "the replayed drag is recorded";
    EXPECT_GE(dragAngle(*s.lastDrag), 350.0 * kDeg);
    EXPECT_LT(s.lastDrag->quat.w, 0.0) << "θ/2 past 90°";
    // Key B is the drag's rotation; the pane powers it the long way, the whole request.
    EXPECT_LT(angleBetween(s.keys[0].r, s.keys[1].r), 10.0 * kDeg);
    EXPECT_NEAR(turned(s, sandbox::PaneKind::QuatPower), dragAngle(*s.lastDrag), 1e-9);
}

TEST(Demos, ObjectEyeTurnsTheCubeAboutItsOwnCentre) {
    const sandbox::AppState s = demo("object-eye");
    ASSERT_TRUE(s.lastDrag.has_value());
    EXPECT_GT(glm::length(s.keys[0].t), 0.5) << "the key is off the world origin";
    EXPECT_LT(glm::length(s.keys[1].t - s.keys[0].t), 1e-12) << "the centre stays";
    EXPECT_GT(angleBetween(s.keys[0].r, s.keys[1].r), 60.0 * kDeg) << "the cube turned";
    // B = R(E) Q R(E)⁻¹ A, the rotation part of A Q A⁻¹ O with A = T(O) R(E).
    const Quat conjugated = s.eye.r * s.lastDrag->quat * inverse(s.eye.r);
    EXPECT_NEAR(angleBetween(s.keys[1].r, conjugated * s.keys[0].r), 0.0, 1e-7);
}

TEST(Demos, WorldEyeCarriesTheCubesCentreRoundTheOrigin) {
    const sandbox::AppState s = demo("world-eye");
    ASSERT_TRUE(s.lastDrag.has_value());
    EXPECT_NEAR(glm::length(s.keys[1].t), glm::length(s.keys[0].t), 1e-12) << "the same distance";
    EXPECT_GT(glm::length(s.keys[1].t - s.keys[0].t), 0.5) << "the centre moved";
    // O' = A Q A⁻¹ O with A = R(E): t' = R(E) Q R(E)⁻¹ t.
    const Quat conjugated = s.eye.r * s.lastDrag->quat * inverse(s.eye.r);
    EXPECT_LT(glm::length(s.keys[1].t - rotate(conjugated, s.keys[0].t)), 1e-12);
    EXPECT_NEAR(angleBetween(s.keys[1].r, conjugated * s.keys[0].r), 0.0, 1e-7);
}

TEST(Demos, EyeOrderMovesTheEyeSoTheViewIsTheWorldEyeDragsView) {
    const sandbox::AppState eye = demo("eye-order");
    const sandbox::AppState world = demo("world-eye");
    ASSERT_TRUE(eye.lastDrag.has_value());
    EXPECT_EQ(eye.lastDrag->quat,
              arcballRotation(eye.lastDrag->v0, eye.lastDrag->v1, ArcballMode::Eye));
    EXPECT_GT(dragAngle(*eye.lastDrag), 60.0 * kDeg);
    EXPECT_EQ(eye.keys[1].t, world.keys[0].t) << "the keys did not move";
    EXPECT_NEAR(glm::length(eye.eye.t), glm::length(sandbox::defaultEye().t), 1e-12) << "the eye orbits";
    // E'⁻¹ O = E⁻¹ O': moving the eye (swapped order) shows what moving the object showed.
    const Mat4 viewedByMovedEye = inverse(eye.eye).matrix() * eye.keys[1].matrix();
    const Mat4 movedObjectViewed = inverse(world.eye).matrix() * world.keys[1].matrix();
    EXPECT_LT(maxAbs(viewedByMovedEye - movedObjectViewed), 1e-12);
}

double maxAbs(const Mat3& m) {
    double worst = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(m[c][r]));
    return worst;
}

TEST(Demos, GimbalRingsAtTheLockPutTheFirstAndThirdRingInOnePlane) {
    const sandbox::AppState s = demo("gimbal-rings");
    EXPECT_EQ(s.euler, intrinsic(EulerOrder::XYZ));
    EXPECT_TRUE(s.showGimbalRings);
    const sandbox::EulerReadout readout = sandbox::eulerReadout(s);
    EXPECT_TRUE(readout.nearLock);
    EXPECT_LT(readout.distance, 1e-6) << "the middle angle at its singular 90°";
    EXPECT_NEAR(readout.singular, kPi / 2.0, 1e-15);
    const Vec3 angles = readout.lerp.angles;
    const std::array<sandbox::GimbalRing, 3> rings = sandbox::gimbalRings(s.euler, angles, readout.nearLock);
    // The outer (x) and inner (z) rings turn about one line: their planes coincide.
    const Vec3 outer = sandbox::ringAxis(rings[0]), middle = sandbox::ringAxis(rings[1]), inner = sandbox::ringAxis(rings[2]);
    EXPECT_LT(glm::length(glm::cross(outer, inner)), 1e-6);
    EXPECT_GT(glm::length(glm::cross(outer, middle)), 0.999) << "the middle ring stays apart";
    EXPECT_TRUE(rings[0].highlighted);
    EXPECT_FALSE(rings[1].highlighted);
    EXPECT_TRUE(rings[2].highlighted);
    // The lost axis is ⟂ both remaining axes, x and the turned y: R_x(a1) e_z.
    const Vec3 lost = sandbox::lostAxis(s.euler, angles);
    EXPECT_LT(std::abs(glm::dot(lost, outer)), 1e-6);
    EXPECT_LT(std::abs(glm::dot(lost, middle)), 1e-6);
    EXPECT_NEAR(std::abs(glm::dot(lost, rotate(fromAxisAngle({1, 0, 0}, angles.x), Vec3{0, 0, 1}))), 1.0, 1e-6);
    // At the lock only a1 + a3 matters: moving a1 up and a3 down by 30° is the same rotation.
    const Quat moved = fromEuler(angles + Vec3{30.0 * kDeg, 0.0, -30.0 * kDeg}, s.euler);
    EXPECT_LT(angleBetween(moved, fromEuler(angles, s.euler)), 1e-6);
    // Key A (α = 0) is far from the lock.
    sandbox::AppState atA = s;
    atA.time = 0.0;
    EXPECT_FALSE(sandbox::eulerReadout(atA).nearLock);
}

TEST(Demos, IntrinsicXyzEqualsExtrinsicZyxWithTheAnglesReversed) {
    const sandbox::AppState s = demo("intrinsic-extrinsic");
    EXPECT_EQ(s.euler, extrinsic(EulerOrder::ZYX));
    EXPECT_TRUE(s.turns.shown) << "the 1-by-1 turns";
    EXPECT_EQ(s.turns.step, 2.5);
    const Vec3 abc{50.0 * kDeg, 40.0 * kDeg, 30.0 * kDeg};
    const Vec3 cba{abc.z, abc.y, abc.x};
    const Quat intrinsicXyz = fromEuler(abc, intrinsic(EulerOrder::XYZ));
    EXPECT_LT(angleBetween(s.keys[1].r, intrinsicXyz), 1e-12) << "key B is intrinsic XYZ (50°, 40°, 30°)";
    // One matrix: Rx(a) Ry(b) Rz(c), both ways.
    const Mat3 both = toMat3(fromAxisAngle({1, 0, 0}, abc.x)) * toMat3(fromAxisAngle({0, 1, 0}, abc.y)) *
                      toMat3(fromAxisAngle({0, 0, 1}, abc.z));
    EXPECT_LT(maxAbs(toMat3(intrinsicXyz) - both), 1e-15);
    EXPECT_LT(maxAbs(toMat3(fromEuler(cba, extrinsic(EulerOrder::ZYX))) - both), 1e-15);
    // The pane reads key B in its convention as (30°, 40°, 50°).
    const EulerAngles read = toEuler(s.keys[1].r, s.euler);
    EXPECT_LT(glm::length(read.angles - cba), 1e-12);
    // The turns one by one end at key B, each about a fixed axis (z, y, x in turn).
    const sandbox::TurnStep done = sandbox::turnsOneByOne(s.euler, read.angles, 3.0);
    EXPECT_LT(angleBetween(done.rotation, s.keys[1].r), 1e-12);
    const Vec3 fixedAxes[3] = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
    for (int turn = 0; turn < 3; ++turn) {
        const sandbox::TurnStep t = sandbox::turnsOneByOne(s.euler, read.angles, turn + 0.5);
        EXPECT_EQ(t.current, turn);
        EXPECT_LT(glm::length(t.axis - fixedAxes[turn]), 1e-12) << "turn " << turn;
    }
}

// The area of the spherical polygon v_0 … v_{n−1} (closed), as a fan of triangles from v_0,
// each by Van Oosterom and Strackee: tan(E/2) = a·(b×c) / (1 + a·b + b·c + c·a).
double sphericalPolygonArea(const std::vector<Vec3>& v) {
    double area = 0.0;
    for (std::size_t k = 1; k + 1 < v.size(); ++k) {
        const Vec3 &a = v[0], &b = v[k], &c = v[k + 1];
        area += 2.0 * std::atan2(glm::dot(a, glm::cross(b, c)),
                                 1.0 + glm::dot(a, b) + glm::dot(b, c) + glm::dot(c, a));
    }
    return area;
}

// The demo file's "input" offsets (X, Y) lifted onto the unit sphere: (X, Y, √(1 − X² − Y²)).
std::vector<Vec3> liftedInput(const std::string& name) {
    std::ifstream in(std::string(ROTLAB_DEMO_DIR) + "/" + name + ".json");
    const nlohmann::json j = nlohmann::json::parse(in);
    std::vector<Vec3> points;
    for (const auto& line : j.at("input")) {
        std::istringstream fields(line.get<std::string>());
        std::string frame, button, action, pane;
        double x = 0.0, y = 0.0;
        fields >> frame >> button >> action >> pane >> x >> y;
        points.push_back({x, y, std::sqrt(1.0 - x * x - y * y)});
    }
    return points;
}

TEST(Demos, AClosedLoopLeavesTheArcballNothingAndTheTrackballItsEnclosedArea) {
    const sandbox::AppState trackball = demo("arcball-trackball-loop");
    EXPECT_EQ(trackball.dragStyle, DragStyle::Trackball);
    ASSERT_TRUE(trackball.lastDrag.has_value());
    const std::vector<Vec3> loop = liftedInput("arcball-trackball-loop");
    ASSERT_GE(loop.size(), 40u);
    EXPECT_EQ(loop.front(), loop.back()) << "the loop comes back onto the pixel pressed";
    EXPECT_EQ(trackball.lastDrag->v0, trackball.lastDrag->v1);
    // The area enclosed: a 48-gon inscribed in the cap of angular radius asin ½ = 30°.
    const double area = sphericalPolygonArea(loop);
    const double cap = 2.0 * kPi * (1.0 - std::cos(30.0 * kDeg));
    EXPECT_LT(area, cap);
    EXPECT_GT(area, 0.99 * cap);
    // The trackball leaves key B turned by that area about the press point (in world
    // coordinates R(E) v0); key A is where B started.
    const Quat residual = trackball.keys[1].r * inverse(trackball.keys[0].r);
    EXPECT_NEAR(angleBetween(trackball.keys[0].r, trackball.keys[1].r), area, 1e-9);
    const Vec3 pressWorld = rotate(trackball.eye.r, trackball.lastDrag->v0);
    EXPECT_NEAR(std::abs(signedAngleAbout(residual, pressWorld)), area, 1e-9);
    // The same demo in the arcball style: the loop leaves key B as it was, bit for bit.
    std::ifstream in(std::string(ROTLAB_DEMO_DIR) + "/arcball-trackball-loop.json");
    nlohmann::json j = nlohmann::json::parse(in);
    j["drag_style"] = "arcball";
    const sandbox::AppState arcball = app::parseDemo(j.dump(), "loop", "demo 'loop'").state;
    EXPECT_EQ(arcball.dragStyle, DragStyle::Arcball);
    EXPECT_EQ(arcball.keys[1].r, arcball.keys[0].r) << "residual 0°";
    EXPECT_EQ(arcball.keys[1].r, Quat::identity());
}

TEST(Demos, S3ViewDrawsQAndMinusQAtInversePointsAndTheLongWayEndsAtMinusB) {
    const sandbox::AppState s = demo("s3-double-cover");
    EXPECT_TRUE(s.showS3);
    EXPECT_EQ(s.path, PowerPath::Long);
    const Quat b = s.keys[1].r;
    // One rotation, two quaternions.
    EXPECT_LT(maxAbs(toMat3(b) - toMat3(-b)), 1e-15);
    const sandbox::S3View scene = sandbox::buildS3View(s);
    const Vec3 pb = *scene.keyB, pmb = *scene.minusB;
    EXPECT_LT(glm::length(pb), 1.0) << "B (w > 0) inside the ball";
    EXPECT_GT(glm::length(pmb), 1.0) << "−B outside it";
    EXPECT_LT(glm::length(pmb + pb / glm::dot(pb, pb)), 1e-12) << "−B at the inversion −p/|p|²";
    const Vec3 q = *scene.current, mq = *scene.minusCurrent;
    EXPECT_LT(glm::length(mq + q / glm::dot(q, q)), 1e-12) << "−Q(α) at the inversion of Q(α)";
    // The short arc stays in the ball and ends at B; the long one (the pane's) ends at −B,
    // leaving the ball through the sphere w = 0.
    for (const auto& p : scene.shortArc) EXPECT_LE(glm::length(*p), 1.0 + 1e-12);
    EXPECT_LT(glm::length(*scene.shortArc.back() - pb), 1e-12);
    EXPECT_TRUE(scene.longHighlighted);
    EXPECT_LT(glm::length(*scene.longArc.back() - pmb), 1e-9);
    EXPECT_NEAR(dot(slerp(s.keys[0].r, b, 1.0, s.path), -b), 1.0, 1e-12) << "the long way arrives at −B";
    EXPECT_NEAR(turned(s, sandbox::PaneKind::QuatPower), 2.0 * kPi - angleBetween(s.keys[0].r, b), 1e-9);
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

TEST_F(DemoFile, CircleFormInputGivesTheSameDragWhateverTheLayout) {
    // The same events at font 18 and at font 30 (a taller toolbar, other panes): measured from
    // the pane's arcball circle they lift to the same sphere points; in pixels they do not.
    const auto drag = [&](const std::string& font, const std::string& events) {
        const std::string path = write("f" + font + std::to_string(events.size()) + ".json",
                                       R"({"version": 1, "card": {"title": "x"}, "font_size": )" + font +
                                           R"(, "input": [)" + events + "]}");
        return *app::loadDemo(path).state.lastDrag;
    };
    const std::string circle = R"("0 left press quat -0.4 0.1", "1 left move quat 0.3 -0.2", "2 left move quat 0.55 0.25")";
    const sandbox::LastDrag at18 = drag("18", circle), at30 = drag("30", circle);
    EXPECT_LT(glm::length(at18.v0 - Vec3(-0.4, 0.1, std::sqrt(1.0 - 0.17))), 1e-12);
    EXPECT_LT(glm::length(at18.v1 - Vec3(0.55, 0.25, std::sqrt(1.0 - 0.365))), 1e-12);
    EXPECT_LT(glm::length(at30.v0 - at18.v0), 1e-12);
    EXPECT_LT(glm::length(at30.v1 - at18.v1), 1e-12);
    const std::string pixels = R"("0 left press 1000 330", "1 left move 1080 360")";
    EXPECT_GT(glm::length(drag("30", pixels).v1 - drag("18", pixels).v1), 1e-3) << "pixels move with the layout";
}

TEST_F(DemoFile, CircleFormInputWithThreeKeysIsMeasuredInTheLayoutWithTheTimeline) {
    // Three keys put the timeline under the toolbar and move the panes down: the circle the
    // offsets are measured from is the one the press then lands in, so the drag lifts to the
    // offsets' own sphere points.
    const std::string path = write("three.json", R"({"version": 2, "card": {"title": "x"},
        "keys": [{"t": [0, 0, 0], "q": [1, 0, 0, 0]}, {"t": [0, 0, 0], "q": [0.8, 0.6, 0, 0]},
                 {"t": [0, 0, 0], "q": [0.6, 0, 0.8, 0]}],
        "input": ["0 left press quat -0.4 0.1", "1 left move quat 0.55 0.25"]})");
    const app::Demo d = app::loadDemo(path);
    ASSERT_EQ(d.state.keys.size(), 3u);
    ASSERT_TRUE(d.state.lastDrag.has_value());
    EXPECT_LT(glm::length(d.state.lastDrag->v0 - Vec3(-0.4, 0.1, std::sqrt(1.0 - 0.17))), 1e-12);
    EXPECT_LT(glm::length(d.state.lastDrag->v1 - Vec3(0.55, 0.25, std::sqrt(1.0 - 0.365))), 1e-12);
}

TEST_F(DemoFile, ABadCircleFormLineNamesTheFileTheLineAndTheField) {
    const auto message = [&](const std::string& line) {
        const std::string path = write("c.json", R"({"version": 1, "card": {"title": "x"}, "input": ["0 left press quat 0 0", ")" +
                                                     line + R"("]})");
        const std::string text = usageErrorOf([&] { app::loadDemo(path); });
        const std::string prefix = "demo file '" + path + "': ";
        EXPECT_EQ(text.rfind(prefix, 0), 0u) << text;
        EXPECT_EQ(text.find('\n'), std::string::npos);
        return text.substr(prefix.size());
    };
    EXPECT_EQ(message("1 left move quat x 0"), "input:2: X must be a number of radii in [-100, 100], got 'x'");
    EXPECT_EQ(message("1 left move quat 0 1e300"), "input:2: Y must be a number of radii in [-100, 100], got '1e300'");
    EXPECT_EQ(message("1 left move quat 0"), "input:2: expected FRAME BUTTON ACTION PANE X Y (and optional MODS), got '1 left move quat 0'");
    EXPECT_EQ(message("1 left wiggle quat 0 0").rfind("input:2: ACTION must be press, move or release", 0), 0u);
    EXPECT_EQ(message("1 left move quat 0 0 alt").rfind("input:2: MODS must be", 0), 0u);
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

// Every demo file is read through the one bounded reader: at most kMaxDemoBytes of raw bytes,
// checked before parsing (whitespace and "input" count), so /dev/zero ends at once.
TEST_F(DemoFile, ADemoPastTheSizeLimitIsRefusedBeforeParsingNamingTheLimit) {
    const std::string limit = "too large (a demo file is at most 1048576 bytes)";
    const std::string padded =
        write("padded.json", R"({"version": 1, "card": {"title": "x"})" + std::string(3'000'000, ' ') + "}");
    EXPECT_EQ(usageErrorOf([&] { app::loadDemo(padded); }), "demo file '" + padded + "': " + limit);
    // 10^6 events: far past an --input script's cap of kMaxScriptBytes.
    std::string events = R"({"version": 1, "card": {"title": "x"}, "input": [)";
    for (int i = 0; i < 1'000'000; ++i) events += (i ? ", " : "") + std::string(R"("0 left move quat 0.1 0.2")");
    const std::string many = write("many.json", events + "]}");
    EXPECT_EQ(usageErrorOf([&] { app::loadDemo(many); }), "demo file '" + many + "': " + limit);
    EXPECT_EQ(usageErrorOf([] { app::loadDemo("/dev/zero"); }), "demo file '/dev/zero': " + limit);
}

TEST_F(DemoFile, AMemberGivenTwiceIsRefusedNamingIt) {
    const std::string path = write("twice.json", R"({"version": 2, "version": 1, "card": {"title": "x"}})");
    EXPECT_EQ(usageErrorOf([&] { app::loadDemo(path); }),
              "demo file '" + path + "': version: given twice (each member may appear once)");
    const std::string input = write("input-twice.json", R"({"version": 1, "card": {"title": "x"},
        "input": ["0 left press quat 0 0"], "input": []})");
    EXPECT_EQ(usageErrorOf([&] { app::loadDemo(input); }),
              "demo file '" + input + "': input: given twice (each member may appear once)");
}

TEST_F(DemoFile, ACardPastItsLimitIsTheStateCodecsOwnError) {
    const std::string path = write("long.json", R"({"version": 1, "card": {"title": "x", "text": ")" +
                                                    std::string(25'000, 'y') + R"("}})");
    EXPECT_EQ(usageErrorOf([&] { app::loadDemo(path); }),
              "demo file '" + path + "': card.text: too long: 25000 bytes (at most 4096)");
}

TEST_F(DemoFile, AFileStartingWithAUtf8ByteOrderMarkLoadsWithItsInput) {
    const std::string path = write("bom.json", "\xEF\xBB\xBF" R"({"version": 1, "card": {"title": "B"},
        "input": ["0 left press quat -0.4 0.1", "1 left move quat 0.3 -0.2"]})");
    const app::Demo d = app::loadDemo(path);
    EXPECT_EQ(d.state.card->title, "B");
    EXPECT_TRUE(d.state.lastDrag.has_value());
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
std::pair<Vec3, Vec3> velocityAroundKey(sandbox::AppState s, SplineScheme scheme, std::size_t k) {
    std::vector<Quat> rotations;
    for (const Rbt& key : s.keys) rotations.push_back(key.r);
    const QuatSpline spline = makeQuatSpline(rotations, scheme);  // the quaternion pane's curve by `scheme`
    const double t = static_cast<double>(k);
    return {sampleAt(spline, t - 1e-12).angularVelocity, sampleAt(spline, t).angularVelocity};
}

}  // namespace

TEST(Demos, SplineSchemesSlerpsAngularVelocityJumpsAtEveryInteriorKeyTheSplinesDoNot) {
    const sandbox::AppState s = demo("spline-schemes");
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
            sandbox::AppState at = s;
            at.scheme = scheme;
            EXPECT_NEAR(std::abs(dot(sandbox::paneQuatAt(at, static_cast<double>(k)), s.keys[k].r)), 1.0, 1e-12);
        }
    }
}
