// The S³ view's model: where its points are drawn (the view it opens with, their depth and w
// tags) and what its legend lists.
#include "sandbox/s3_view.h"

#include "math/interpolation.h"
#include "sandbox/pane_view.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <string>

namespace rotlab::sandbox {
namespace {

constexpr double kPi = std::numbers::pi;
const Viewport kPane{0.0, 0.0, 960.0, 540.0};

// The s3-double-cover demo's keys: A the identity, B 120° about (0.3, 1, 0.6), the long way
// at α = 0.9 (Q(α) has w < 0).
AppState doubleCover() {
    AppState s;
    s.keys[1].r = fromAxisAngle(glm::normalize(Vec3{0.3, 1.0, 0.6}), 2.0 * kPi / 3.0);
    s.path = PowerPath::Long;
    s.time = 0.9;
    s.showS3 = true;
    return s;
}

double fromCentre(const AppState& s, const Vec3& p) {
    const ScreenCircle c = s3Circle(kPane, s.fontSize);
    return glm::length(s3Pixel(c, s.s3View, p) - c.center) / c.radius;
}

TEST(S3View, QWithNegativeWIsDrawnOutsideTheOutlineInTheViewItOpensWith) {
    AppState s = doubleCover();
    const S3View scene = buildS3View(s);
    ASSERT_TRUE(scene.current);
    EXPECT_LT(s3W(*scene.current), -0.3);
    EXPECT_EQ(s3WTag(*scene.current), " w<0");
    // The default turn of the ball looks nearly along B's axis: Q(α), outside the ball, lands
    // well inside the outline (the orthographic picture of a point near the line of sight).
    EXPECT_LT(fromCentre(s, *scene.current), 0.9);
    s.s3View = s3ViewFacing(scene, s.s3View);
    // The facing view lays the path (a line through 0 along B's axis) across the screen: every
    // point is drawn at its |p|, so w < 0 is outside the outline and B inside it.
    EXPECT_NEAR(fromCentre(s, *scene.current), glm::length(*scene.current), 1e-9);
    EXPECT_GT(fromCentre(s, *scene.current), 1.3);
    EXPECT_LT(fromCentre(s, *scene.keyB), 1.0);
    // A left of B.
    const ScreenCircle c = s3Circle(kPane, s.fontSize);
    EXPECT_LT(s3Pixel(c, s.s3View, *scene.keyA).x, s3Pixel(c, s.s3View, *scene.keyB).x);
}

TEST(S3View, AnExactFlipsKeysAreTaggedOnTheSphereAndDrawnOnItsOutline) {
    AppState s;
    const Vec3 axis = glm::normalize(Vec3{0.3, 1.0, 0.6});
    s.keys[1].r = Quat::fromScalarVector(0.0, axis);  // a half turn: w = 0
    s.keys[0].r = normalize(fromAxisAngle({1.0, 0.0, 0.0}, 0.7));
    s.time = 0.5;
    const S3View scene = buildS3View(s);
    EXPECT_EQ(s3WTag(*scene.keyB), " w=0");
    EXPECT_EQ(s3WTag(*scene.minusB), " w=0");
    EXPECT_EQ(s3WTag(*scene.keyA), "");
    s.s3View = s3ViewFacing(scene, s.s3View);
    // The arc A → B → −A lies in a plane that now faces the viewer: B and −B, on the sphere,
    // are on the outline.
    EXPECT_NEAR(fromCentre(s, *scene.keyB), 1.0, 1e-6);
    EXPECT_NEAR(fromCentre(s, *scene.minusB), 1.0, 1e-6);
    for (const auto& p : scene.shortArc) EXPECT_NEAR(s3Depth(s.s3View, *p), s3Depth(s.s3View, *scene.keyA), 1e-6);
}

TEST(S3View, MarkersOnTheSpheresFrontAreDrawnLargerThanOnItsBack) {
    const Quat view = Quat::identity();
    const float front = s3MarkerRadius(6.0f, s3Depth(view, Vec3{0.0, 0.0, 1.0}));
    const float middle = s3MarkerRadius(6.0f, s3Depth(view, Vec3{1.0, 0.0, 0.0}));
    const float back = s3MarkerRadius(6.0f, s3Depth(view, Vec3{0.0, 0.0, -1.0}));
    EXPECT_GT(front, middle);
    EXPECT_GT(middle, back);
    EXPECT_FLOAT_EQ(middle, 6.0f);
    EXPECT_NEAR(s3MarkerRadius(6.0f, -40.0), 0.55f * 6.0f, 1e-5f) << "clamped";
}

bool listed(const std::vector<S3LegendEntry>& legend, const std::string& text) {
    return std::any_of(legend.begin(), legend.end(),
                       [&](const S3LegendEntry& e) { return e.text.find(text) != std::string::npos; });
}

TEST(S3View, TheLegendListsOnlyTheMarkersThatAreDrawn) {
    const AppState s = doubleCover();
    const S3View scene = buildS3View(s);
    // −A, the image of −1, is at infinity: not drawn, not listed; −B and −Q(α) are.
    EXPECT_FALSE(scene.minusA && glm::length(*scene.minusA) <= kS3DrawRadius);
    const std::vector<S3LegendEntry> legend = s3Legend(scene, s);
    EXPECT_FALSE(listed(legend, "−A")) << "−A is not drawn";
    EXPECT_TRUE(listed(legend, "rings −B, −Q(α)"));
    EXPECT_TRUE(listed(legend, "dots A, B, Q(α)"));
    EXPECT_TRUE(listed(legend, "outside the ball"));
    EXPECT_FALSE(listed(legend, "the dragged key")) << "no drag in progress";
    EXPECT_TRUE(listed(legend, "long arc (the pane's way)"));
}

TEST(S3View, TheLegendListsAMarkerAgainOnceItIsOnScreen) {
    AppState s = doubleCover();
    s.keys[0].r = normalize(fromAxisAngle({1.0, 0.0, 0.0}, 0.4));  // −A is then finite
    const S3View scene = buildS3View(s);
    EXPECT_TRUE(listed(s3Legend(scene, s), "rings −A, −B, −Q(α)"));
}

TEST(S3View, WithTheKeysTimesThePanesPathsRunOverTheSegmentsSeconds) {
    // Segment 1 runs from 0.25 s to 3 s: the Euler pane's path ends at key C itself (or its
    // antipode, the signs being aligned from B), not at whatever the pane shows at T = 2.
    AppState s;
    s.keys = {Rbt::identity(), Rbt::fromRotation(fromAxisAngle({1.0, 0.0, 0.0}, 0.8)),
              Rbt::fromRotation(fromAxisAngle(glm::normalize(Vec3{0.3, 1.0, 0.2}), 1.6))};
    s.keyTimes = {0.0, 0.25, 3.0};
    s.time = 1.0;
    const S3View view = buildS3View(s, buildKeyCurves(s), 33);
    ASSERT_FALSE(view.eulerPath.empty());
    ASSERT_TRUE(view.eulerPath.back().has_value());
    const Vec3 end = *view.eulerPath.back();
    const double toC = std::min(glm::length(end - stereographic(s.keys[2].r).value_or(Vec3{1e9})),
                                glm::length(end - stereographic(-s.keys[2].r).value_or(Vec3{1e9})));
    EXPECT_LT(toC, 1e-9);
}

}  // namespace
}  // namespace rotlab::sandbox
