// The inspector's Formulas (ui::formulaTerms) against `rotlab calc` on the same inputs: every
// number the section shows is the one the calculator prints for it.
#include "../app/run_process.h"
#include "ui/formulas.h"
#include "ui/input.h"
#include "ui/layout.h"
#include "ui/pane_view.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace rotlab::ui {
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

TEST(Formulas, NoDragNoProductTerms) {
    AppState s = dragging();
    s.drag.reset();
    EXPECT_FALSE(formulaTerms(s).drag);
}

}  // namespace
}  // namespace rotlab::ui
