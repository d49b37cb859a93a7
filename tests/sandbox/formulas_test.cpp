// The inspector's Formulas (sandbox::formulaTerms), the key editor's unit quaternion and the drag's
// lift against `rotlab calc` on the same inputs: every number shown is the one the calculator
// prints for it.
#include "support/run_process.h"
#include "sandbox/formulas.h"
#include "sandbox/input.h"
#include "sandbox/layout.h"
#include "sandbox/pane_view.h"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace rotlab::sandbox {
namespace {

using nlohmann::json;

// |calc − ours| allowed: calc prints 17 significant digits and renormalizes a composed Rbt's
// rotation; the terms are the same products, so they agree to a few ulps.
constexpr double kAgree = 2e-15;

std::string arg(const Quat& q) {
    char text[128];
    std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g,%.17g", q.w, q.x, q.y, q.z);
    return text;
}
std::string arg(const Vec3& v) {
    char text[96];
    std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g", v.x, v.y, v.z);
    return text;
}

json calc(std::vector<std::string> args) {
    args.insert(args.begin(), "calc");
    args.push_back("--json");
    const rotlab::testing::ProcessResult r = rotlab::testing::runProcess(ROTLAB_BINARY, args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return json::parse(r.out);
}

void expectQuat(const json& j, const Quat& q, const char* what) {
    ASSERT_TRUE(j.is_array()) << what;
    // calc may print the antipode of a composed rotation only if its inputs did; compare as is.
    EXPECT_NEAR(j[0].get<double>(), q.w, kAgree) << what;
    EXPECT_NEAR(j[1].get<double>(), q.x, kAgree) << what;
    EXPECT_NEAR(j[2].get<double>(), q.y, kAgree) << what;
    EXPECT_NEAR(j[3].get<double>(), q.z, kAgree) << what;
}
void expectVec(const json& j, const Vec3& v, const char* what) {
    ASSERT_TRUE(j.is_array()) << what;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(j[i].get<double>(), v[i], kAgree) << what << " [" << i << "]";
}
void expectRbt(const json& j, const Rbt& m, const char* what) {
    expectQuat(j["quat"], m.r, what);
    expectVec(j["translation"], m.t, what);
}

// A state with translated keys and a drag of key B in progress (object-eye frame).
AppState dragging() {
    AppState s;
    s.keys[0] = Rbt{{0.4, -0.1, 0.2}, normalize(Quat{0.9, 0.2, -0.3, 0.1})};
    s.keys[1] = Rbt{{-0.3, 0.2, 0.5}, normalize(Quat{0.3, -0.5, 0.7, 0.4})};
    s.time = 0.3;
    selectKeyTarget(s, 1);
    s.frame = ArcballFrame::ObjectEye;
    const Vec2 window{1600.0, 900.0};
    const Layout layout = computeLayout(window, s.fontSize, s.inspector);
    const auto circle = arcballCircle(s, layout.panes[paneIndex(PaneKind::QuatPower)]);
    EXPECT_TRUE(circle);
    FrameInput input;
    input.dtSeconds = 0.0;
    input.windowSize = window;
    MouseEvent press, move;
    press.kind = MouseEvent::Kind::Press;
    press.position = circle->center + Vec2{-0.2, 0.1} * circle->radius;
    move.kind = MouseEvent::Kind::Move;
    move.position = circle->center + Vec2{0.3, -0.25} * circle->radius;
    input.mouse = {press, move};
    applyInput(s, input);
    EXPECT_TRUE(s.drag);
    return s;
}

TEST(Formulas, InverseSandwichAndMatrixProductAgreeWithCalc) {
    const AppState s = dragging();
    const FormulaTerms f = formulaTerms(s);
    expectQuat(calc({"inv", arg(f.q)})["quat"], f.qInverse, "q⁻¹");
    expectVec(calc({"rotate", arg(f.q), arg(f.c)})["vector"], f.cBySandwich, "q[0,c]q⁻¹");
    const json m = calc({"to-matrix", arg(f.q)})["matrix"];
    Vec3 byMatrix{0.0};
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) byMatrix[row] += m[row][col].get<double>() * f.c[col];
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(byMatrix[i], f.cByMatrix[i], kAgree);
    // The two ways agree with each other too (the notes: either gives c').
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(f.cBySandwich[i], f.cByMatrix[i], 1e-15);
}

TEST(Formulas, KeyRbtAndItsMatrixAreTTimesR) {
    const AppState s = dragging();
    const FormulaTerms f = formulaTerms(s);
    EXPECT_EQ(f.keyShown, DragTarget::Key);
    EXPECT_EQ(f.keyIndex, 1u);
    const json m = calc({"to-matrix", arg(f.key.r)})["matrix"];
    for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col) {
            EXPECT_NEAR(f.keyMatrix[col][row], m[row][col].get<double>(), kAgree);
        }
        EXPECT_NEAR(f.keyMatrix[3][row], f.key.t[row], 0.0);  // the translation column is t
        EXPECT_EQ(f.keyMatrix[row][3], 0.0);
    }
    EXPECT_EQ(f.keyMatrix[3][3], 1.0);
}

TEST(Formulas, DoQToOWrtAAgreesWithCalcTermByTerm) {
    const AppState s = dragging();
    const FormulaTerms f = formulaTerms(s);
    ASSERT_TRUE(f.drag);
    const DragProductTerms& d = *f.drag;
    EXPECT_EQ(d.rule, "T(O) R(E)");
    // A = T(O) R(E): O's origin, the eye's axes.
    EXPECT_EQ(d.a.t, d.o.t);
    EXPECT_EQ(d.a.r, s.eye.r);
    expectRbt(calc({"rbt-inv", arg(d.a.t), arg(d.a.r)}), d.aInverse, "A⁻¹");
    expectRbt(calc({"rbt-compose", arg(d.a.t), arg(d.a.r), arg(d.q.t), arg(d.q.r)}), d.aq, "A Q");
    expectRbt(calc({"rbt-compose", arg(d.aq.t), arg(d.aq.r), arg(d.aInverse.t), arg(d.aInverse.r)}),
              d.aqaInverse, "A Q A⁻¹");
    expectRbt(calc({"rbt-compose", arg(d.aqaInverse.t), arg(d.aqaInverse.r), arg(d.o.t), arg(d.o.r)}),
              d.result, "A Q A⁻¹ O");
    // And the result is the key the drag set (which renormalizes r).
    EXPECT_NEAR(d.result.t.x, s.keys[1].t.x, 1e-15);
    EXPECT_NEAR(std::abs(dot(d.result.r, s.keys[1].r)), 1.0, 1e-15);
}

TEST(Formulas, NoDragYetOrALastDragFromAFileHasNoProductTerms) {
    AppState s;
    EXPECT_FALSE(formulaTerms(s).drag);
    s.lastDrag = LastDrag{};  // as a state file's "last_drag": v0, v1 and Q, no frames
    EXPECT_FALSE(formulaTerms(s).drag);
}


TEST(Formulas, QuaternionToMatrixAndTheKeysProductAgreeWithCalcTermByTerm) {
    const AppState s = dragging();
    const FormulaTerms f = formulaTerms(s);
    const json m = calc({"to-matrix", arg(f.q)})["matrix"];
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) EXPECT_NEAR(f.qMatrix[col][row], m[row][col].get<double>(), kAgree);
    const ProductTerms& p = f.keyProduct;
    EXPECT_EQ(p.q1, s.keys[0].r);
    EXPECT_EQ(p.q2, s.keys[1].r);
    expectQuat(calc({"mul", arg(p.q1), arg(p.q2)})["quat"], p.product, "q_a q_b");
    // The terms add up to the product as the notes write it.
    EXPECT_NEAR(p.w1w2 - p.v1DotV2, p.product.w, 1e-15);
    const Vec3 v = p.w1v2 + p.w2v1 + p.v1CrossV2;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(v[i], p.product.vec()[i], 1e-15);
}

TEST(Formulas, TheKeysInverseAndCompositionAgreeWithCalcWithoutADrag) {
    AppState s = dragging();
    s.drag.reset();
    const FormulaTerms f = formulaTerms(s);
    expectRbt(calc({"rbt-inv", arg(f.key.t), arg(f.key.r)}), f.keyInverse, "(t, r)⁻¹");
    expectRbt(calc({"rbt-compose", arg(s.keys[0].t), arg(s.keys[0].r), arg(s.keys[1].t), arg(s.keys[1].r)}),
              f.keysComposed, "(t_a, r_a)(t_b, r_b)");
}

TEST(Formulas, AfterTheDragEndsTheLastDragsAQAInverseOTermsStay) {
    AppState s = dragging();
    const FormulaTerms during = formulaTerms(s);
    ASSERT_TRUE(during.drag);
    EXPECT_TRUE(during.dragInProgress);
    FrameInput input;
    input.dtSeconds = 0.0;
    input.windowSize = {1600.0, 900.0};
    MouseEvent release;
    release.kind = MouseEvent::Kind::Release;
    input.mouse = {release};
    applyInput(s, input);
    ASSERT_FALSE(s.drag);
    const FormulaTerms after = formulaTerms(s);
    ASSERT_TRUE(after.drag);
    EXPECT_FALSE(after.dragInProgress);
    const DragProductTerms &a = *after.drag, &d = *during.drag;
    EXPECT_EQ(a.rule, d.rule);
    EXPECT_EQ(a.a.t, d.a.t);
    EXPECT_EQ(a.a.r, d.a.r);
    EXPECT_EQ(a.q.r, d.q.r);
    EXPECT_EQ(a.o.r, d.o.r);
    EXPECT_EQ(a.result.t, d.result.t);
    EXPECT_EQ(a.result.r, d.result.r);
}

TEST(Formulas, AKeysUnitQuaternionIsCosAndSinOfHalfItsAngleWithNormOne) {
    const AppState s;  // key B: 140° about (−0.3, 1, 0.4)
    const UnitQuatReading r = unitQuatReading(s.keys[1].r);
    EXPECT_EQ(r.formula, "q = [cos θ/2, â sin θ/2], |q| = 1");
    EXPECT_EQ(r.values, "θ 140.0°: [cos 70.0°, â sin 70.0°]");
    EXPECT_EQ(r.normText, "|q| = 1.000000");
    ASSERT_TRUE(r.hasAxis);
    EXPECT_NEAR(std::cos(0.5 * r.theta), s.keys[1].r.w, 1e-15);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::sin(0.5 * r.theta) * r.axis[i], s.keys[1].r.vec()[i], 1e-15);
    // calc reads the same angle and axis (w ≥ 0 here).
    const json aa = calc({"to-axis-angle", arg(s.keys[1].r)});
    EXPECT_NEAR(aa["angle"].get<double>() * std::numbers::pi / 180.0, r.theta, 1e-12);
    // A key stored with w < 0 reads θ over 180°: cos θ/2 is its w, as printed.
    const UnitQuatReading negative = unitQuatReading(-s.keys[1].r);
    EXPECT_EQ(negative.values, "θ 220.0°: [cos 110.0°, â sin 110.0°]");
}

TEST(Formulas, TheLiftOfV0AndV1IsCalcArcballsWithItsPixelNumbers) {
    const ScreenCircle circle{{620.0, 400.0}, 180.0};
    const Vec2 press{700.0, 355.0}, now{850.0, 300.0};  // inside, then outside the circle
    const json j = calc({"arcball", "--center", "620,400", "--radius", "180", "--from", "700,355", "--to", "850,300"});
    const LiftReading v0 = liftReading(circle, press), v1 = liftReading(circle, now);
    expectVec(j["v0"], v0.v, "v0");
    expectVec(j["v1"], v1.v, "v1");
    EXPECT_NEAR(v0.x, 80.0 / 180.0, 1e-15);
    EXPECT_NEAR(v0.y, 45.0 / 180.0, 1e-15);
    EXPECT_FALSE(v0.onRim);
    EXPECT_NEAR(v0.z, std::sqrt(1.0 - v0.x * v0.x - v0.y * v0.y), 1e-15);
    EXPECT_NEAR(v0.z, v0.v.z, 1e-15);
    EXPECT_EQ(v0.pixelText, "p (700, 355) px");
    EXPECT_EQ(v0.liftText, "x 0.444 y 0.250 z 0.860");
    EXPECT_TRUE(v1.onRim);
    EXPECT_EQ(v1.v.z, 0.0);
    EXPECT_EQ(v1.pixelText, "p (850, 300) px");
    EXPECT_EQ(v1.liftText, "x 1.278 y 0.556: the rim, z 0");
}

TEST(Formulas, KeyMOpensTheFormulasWhereTheyCanBeReadAndClosesThemThere) {
    AppState s;
    s.inspector = InspectorVisibility::Hidden;
    const Layout wide = computeLayout({1600.0, 900.0}, s);
    toggleFormulas(s, wide);
    EXPECT_TRUE(s.showFormulas);
    EXPECT_TRUE(s.scrollToFormulas);
    EXPECT_EQ(s.inspector, InspectorVisibility::Shown);
    toggleFormulas(s, computeLayout({1600.0, 900.0}, s));
    EXPECT_FALSE(s.showFormulas);
    // A projector font: the inspector is a drawer, closed; M opens it on the Formulas.
    AppState projector;
    projector.fontSize = 36.0f;
    const Layout drawer = computeLayout({1600.0, 900.0}, projector);
    ASSERT_TRUE(drawer.inspectorDrawer);
    projector.showFormulas = true;  // open, but in a closed drawer: not on screen
    toggleFormulas(projector, drawer);
    EXPECT_TRUE(projector.showFormulas);
    EXPECT_TRUE(projector.drawerOpen);
    EXPECT_TRUE(projector.scrollToFormulas);
}

}  // namespace
}  // namespace rotlab::sandbox
