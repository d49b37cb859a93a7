#include "math/stereographic.h"

#include <glm/geometric.hpp>

namespace rotlab {

std::optional<Vec3> stereographic(const Quat& q) {
    const double d = 1.0 + q.w;
    // At the pole −1 the image is infinity; near it |p| ~ 2/|v| grows without bound.
    if (!(d > 1e-12)) return std::nullopt;
    const Vec3 p = q.vec() / d;
    if (!(glm::length(p) <= kStereographicFarRadius)) return std::nullopt;
    return p;
}

Quat inverseStereographic(const Vec3& p) {
    const double r2 = glm::dot(p, p);
    const double s = 1.0 / (1.0 + r2);
    return Quat::fromScalarVector((1.0 - r2) * s, 2.0 * s * p);
}

Vec3 antipodeImage(const Vec3& p) { return -p / glm::dot(p, p); }

std::vector<std::optional<Vec3>> projectedSlerpArc(const Quat& a, const Quat& b, PowerPath path,
                                                   int samples) {
    std::vector<std::optional<Vec3>> points;
    const int n = samples < 2 ? 2 : samples;
    points.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / (n - 1);
        points.push_back(stereographic(slerp(a, b, t, path)));
    }
    return points;
}

void alignSigns(std::vector<Quat>& path) {
    for (std::size_t i = 1; i < path.size(); ++i) {
        if (dot(path[i], path[i - 1]) < 0.0) path[i] = -path[i];
    }
}

}  // namespace rotlab
