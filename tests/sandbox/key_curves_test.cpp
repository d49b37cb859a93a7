// The keys' curves and their cache (sandbox/key_curves.h): what the cache hands out is what
// buildKeyCurves makes of the same state, whether it rebuilt or updated one key.
#include "sandbox/key_curves.h"

#include <gtest/gtest.h>

#include <cstring>
#include <glm/geometric.hpp>

namespace rotlab::sandbox {
namespace {

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool sameCurves(const KeyCurves& a, const KeyCurves& b) {
    return a.scheme == b.scheme && a.times == b.times && sameBits(a.quat.keys, b.quat.keys) &&
           sameBits(a.quat.outer, b.quat.outer) && sameBits(a.quat.inner, b.quat.inner) &&
           sameBits(a.matrices, b.matrices) && sameBits(a.eulerAngles, b.eulerAngles) &&
           sameBits(a.translations, b.translations);
}

// Forty keys at a recording's uneven times.
AppState recording(SplineScheme scheme) {
    AppState s;
    s.keys.clear();
    for (int k = 0; k < 40; ++k) {
        s.keys.push_back(Rbt{{0.1 * k, 0.0, 0.02 * k * k},
                             fromAxisAngle(glm::normalize(Vec3{0.2, 1.0, 0.01 * k}), 0.15 * k)});
        s.keyTimes.push_back(k == 0 ? 0.0 : s.keyTimes.back() + 0.03 + 0.01 * (k % 4));
    }
    s.scheme = scheme;
    return s;
}

TEST(KeyCurveCache, AKeyDraggedFrameByFrameGivesTheCurvesBuiltAnewBitForBit) {
    for (const SplineScheme scheme : {SplineScheme::CatmullRom, SplineScheme::Squad}) {
        AppState s = recording(scheme);
        KeyCurveCache cache;
        ASSERT_TRUE(sameCurves(cache.curves(s), buildKeyCurves(s)));
        for (int frame = 1; frame <= 20; ++frame) {  // key 7 turned a little each frame, and moved
            s.keys[7].r = normalize(fromAxisAngle({1.0, 0.0, 0.0}, 0.01) * s.keys[7].r);
            s.keys[7].t.y += 0.01;
            EXPECT_TRUE(sameCurves(cache.curves(s), buildKeyCurves(s))) << toString(scheme) << " frame " << frame;
        }
        s.keys[0].r = fromAxisAngle({0.0, 0.0, 1.0}, 0.3);  // the first key, and two keys at once
        EXPECT_TRUE(sameCurves(cache.curves(s), buildKeyCurves(s))) << toString(scheme);
        s.keys[39].t.x += 1.0;
        s.keys[20].t.x += 1.0;
        EXPECT_TRUE(sameCurves(cache.curves(s), buildKeyCurves(s))) << toString(scheme);
    }
}

TEST(KeyCurveCache, ASquadKeyMovedAcrossItsSuccessorsHemisphereIsRebuiltNotPatched) {
    AppState s = recording(SplineScheme::Squad);
    KeyCurveCache cache;
    (void)cache.curves(s);
    s.keys[5].r = -fromAxisAngle(glm::normalize(Vec3{0.2, 1.0, 0.05}), 0.75 + 3.0);  // far from key 6
    EXPECT_TRUE(sameCurves(cache.curves(s), buildKeyCurves(s)));
}

}  // namespace
}  // namespace rotlab::sandbox
