// simplifiedPolyline: the points a drawn path keeps (sandbox/polyline.h).
#include "sandbox/polyline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace rotlab::sandbox {
namespace {

// The distance from p to the polyline `line` (its nearest segment).
double distanceToPolyline(const Vec2& p, const std::vector<Vec2>& line) {
    double best = INFINITY;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const Vec2 ab = line[i + 1] - line[i], ap = p - line[i];
        const double l2 = glm::dot(ab, ab);
        const double t = l2 > 0.0 ? std::clamp(glm::dot(ap, ab) / l2, 0.0, 1.0) : 0.0;
        best = std::min(best, glm::length(ap - t * ab));
    }
    return best;
}

// A pointer circling twice round a 90 px circle, 4.5 px a step (as ui_frame_bench drags),
// with sub-pixel jitter.
std::vector<Vec2> circlingPath() {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> jitter(-0.05, 0.05);
    std::vector<Vec2> path;
    for (int i = 0; i <= 250; ++i) {
        const double phase = 0.05 * i;
        path.push_back(Vec2{800.0, 400.0} + 90.0 * Vec2{std::cos(phase), std::sin(phase)} +
                       Vec2{jitter(random), jitter(random)});
    }
    return path;
}

TEST(SimplifiedPolyline, EveryDroppedPointIsWithinTheToleranceOfWhatIsKept) {
    const std::vector<Vec2> path = circlingPath();
    const std::vector<Vec2> kept = simplifiedPolyline(path, 0.25);
    for (const Vec2& p : path) EXPECT_LE(distanceToPolyline(p, kept), 0.25 + 1e-12);
    // A subsequence, in order.
    std::size_t next = 0;
    for (const Vec2& k : kept) {
        while (next < path.size() && path[next] != k) ++next;
        ASSERT_LT(next, path.size()) << "a kept point that is not in the path, or out of order";
        ++next;
    }
}

TEST(SimplifiedPolyline, KeepsTheEndsAndDropsMostPointsOfASmoothCurve) {
    const std::vector<Vec2> path = circlingPath();
    const std::vector<Vec2> kept = simplifiedPolyline(path, 0.25);
    EXPECT_EQ(kept.front(), path.front());
    EXPECT_EQ(kept.back(), path.back());
    // Chords of 0.05 rad on a 90 px circle bow 0.03 px: about three fit in a quarter pixel.
    EXPECT_LT(kept.size(), path.size() / 2) << kept.size() << " of " << path.size();
}

TEST(SimplifiedPolyline, KeepsACornerAndAClosedLoopsFarPoint) {
    const std::vector<Vec2> corner{{0, 0}, {5, 0}, {10, 0}, {10, 5}, {10, 10}};
    EXPECT_EQ(simplifiedPolyline(corner, 0.25), (std::vector<Vec2>{{0, 0}, {10, 0}, {10, 10}}));
    // A loop back to its start: the chord is a point, the far side is kept.
    const std::vector<Vec2> loop{{0, 0}, {4, 1}, {8, 0}, {4, -1}, {0, 0}};
    const std::vector<Vec2> kept = simplifiedPolyline(loop, 0.25);
    EXPECT_GE(kept.size(), 3u);
    for (const Vec2& p : loop) EXPECT_LE(distanceToPolyline(p, kept), 0.25);
}

TEST(SimplifiedPolyline, FewerThanThreePointsAndRepeatsComeBackDrawable) {
    EXPECT_TRUE(simplifiedPolyline({}, 0.25).empty());
    EXPECT_EQ(simplifiedPolyline({{1, 2}}, 0.25).size(), 1u);
    EXPECT_EQ(simplifiedPolyline({{1, 2}, {1, 2}}, 0.25).size(), 2u);
    const std::vector<Vec2> still(10, Vec2{3, 3});  // a pointer that did not move
    EXPECT_EQ(simplifiedPolyline(still, 0.25).size(), 2u);
}

}  // namespace
}  // namespace rotlab::sandbox
