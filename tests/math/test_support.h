// Shared helpers for the math tests: a seeded source of random rotations, the GLM oracle
// conversions, and the error measures the tolerances are stated in.
//
// Tolerances. ε = 2.22e-16 (DBL_EPSILON). A component of a product of unit quaternions is a
// sum of four products, so it carries at most ~4ε of rounding; a quantity computed two
// different ways through k such steps may differ by ~k·4ε. The constants below name the
// budget each comparison is allowed, and each test says which one it uses and why.
#pragma once

#include "math/quat.h"

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace rotlab::testing {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kSqrtHalf = 0.70710678118654752440;

inline constexpr double kEps = DBL_EPSILON;  // 2.22e-16
// One or two operations on O(1) values (a product, a matrix entry): 8ε ≈ 1.8e-15.
inline constexpr double kFewUlps = 8 * kEps;
// A chain of a handful of operations (product, power, product; two conversions): 32ε ≈ 7e-15.
inline constexpr double kChain = 32 * kEps;

// The seed of every sweep: fixed, so a failure reproduces.
inline constexpr std::uint64_t kSeed = 0x5eed2026u;
inline constexpr int kSweep = 10000;

class Random {
  public:
    explicit Random(std::uint64_t seed = kSeed) : gen_(seed) {}
    // Uniform in [lo, hi).
    double uniform(double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(gen_);
    }
    // A uniformly distributed unit quaternion (rejection sampling in the 4-ball), either sign.
    Quat unitQuat() {
        for (;;) {
            const Quat q{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
            const double n2 = norm2(q);
            if (n2 > 1e-4 && n2 <= 1.0) return normalize(q);
        }
    }
    // A uniformly distributed unit vector.
    Vec3 unitVec() {
        for (;;) {
            const Vec3 v{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
            const double n2 = v.x * v.x + v.y * v.y + v.z * v.z;
            if (n2 > 1e-4 && n2 <= 1.0) return v / std::sqrt(n2);
        }
    }
    Vec3 vec(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }

  private:
    std::mt19937_64 gen_;
};

// GLM 0.9.9.8: the constructor takes (w, x, y, z) (storage is x, y, z, w unless
// GLM_FORCE_QUAT_DATA_WXYZ; quat_test checks this against the members).
inline glm::dquat toGlm(const Quat& q) {
    return glm::dquat(q.w, q.x, q.y, q.z);
}
inline Quat fromGlm(const glm::dquat& q) {
    return {q.w, q.x, q.y, q.z};
}

// max |a_i − b_i| over the four components (the quaternions themselves, sign included).
inline double maxDiff(const Quat& a, const Quat& b) {
    return std::fmax(std::fmax(std::abs(a.w - b.w), std::abs(a.x - b.x)),
                     std::fmax(std::abs(a.y - b.y), std::abs(a.z - b.z)));
}
// max |a_ij − b_ij|.
inline double maxDiff(const Mat3& a, const Mat3& b) {
    double worst = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) worst = std::fmax(worst, std::abs(a[c][r] - b[c][r]));
    return worst;
}
inline double maxDiff(const Mat4& a, const Mat4& b) {
    double worst = 0.0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) worst = std::fmax(worst, std::abs(a[c][r] - b[c][r]));
    return worst;
}
inline double maxDiff(const Vec3& a, const Vec3& b) {
    return std::fmax(std::fmax(std::abs(a.x - b.x), std::abs(a.y - b.y)), std::abs(a.z - b.z));
}
// The same quaternion up to the antipode: min(|a − b|, |a + b|) componentwise.
// The rotation about coordinate axis 0/1/2 as the textbook matrix, independent of the
// quaternion code.
inline Mat3 axisMatrix(int axis, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    Mat3 m(1.0);  // m[col][row]
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    m[i][i] = c;
    m[j][i] = -s;  // row i, col j
    m[i][j] = s;   // row j, col i
    m[j][j] = c;
    return m;
}

inline double maxDiffUpToSign(const Quat& a, const Quat& b) {
    return std::fmin(maxDiff(a, b), maxDiff(a, -b));
}

}  // namespace rotlab::testing
