#include "sandbox/polyline.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstddef>
#include <utility>

namespace rotlab::sandbox {

namespace {

// The squared distance from p to the segment from a to b (to a, when a = b).
double squaredDistanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
    const Vec2 ab = b - a, ap = p - a;
    const double length2 = glm::dot(ab, ab);
    const double t = length2 > 0.0 ? std::clamp(glm::dot(ap, ab) / length2, 0.0, 1.0) : 0.0;
    const Vec2 d = ap - t * ab;
    return glm::dot(d, d);
}

}  // namespace

std::vector<Vec2> simplifiedPolyline(const std::vector<Vec2>& points, double tolerancePixels) {
    const std::size_t n = points.size();
    if (n < 3) return points;
    const double tolerance2 = tolerancePixels * tolerancePixels;
    std::vector<char> keep(n, 0);
    keep.front() = keep.back() = 1;
    // Each span (first, last) keeps its farthest point from the chord when that is beyond the
    // tolerance, and splits there; a stack instead of recursion (a path has ≤ 512 points, but
    // its depth is the caller's business).
    std::vector<std::pair<std::size_t, std::size_t>> spans{{0, n - 1}};
    while (!spans.empty()) {
        const auto [first, last] = spans.back();
        spans.pop_back();
        double farthest2 = -1.0;
        std::size_t farthest = first;
        for (std::size_t i = first + 1; i < last; ++i) {
            const double d2 = squaredDistanceToSegment(points[i], points[first], points[last]);
            if (d2 > farthest2) {
                farthest2 = d2;
                farthest = i;
            }
        }
        if (farthest2 > tolerance2) {
            keep[farthest] = 1;
            spans.emplace_back(first, farthest);
            spans.emplace_back(farthest, last);
        }
    }
    std::vector<Vec2> kept;
    for (std::size_t i = 0; i < n; ++i) {
        if (keep[i]) kept.push_back(points[i]);
    }
    return kept;
}

}  // namespace rotlab::sandbox
