// The long drag: 10⁶ arcball moves over 10⁴ separate drags, composed into a key the
// way ui::applyInput does (key = normalize(A Q A⁻¹ key_at_press), Q = the drag's rotation()),
// keep | |q| − 1 | ≤ 1e-15 after every move, and a drag whose path comes back to its press
// pixel gives Q = I and A Q A⁻¹ key_at_press = key_at_press, bit for bit.
#include "math/arcball.h"
#include "math/rbt.h"
#include "test_support.h"

#include <gtest/gtest.h>

namespace rotlab {
namespace {

using namespace rotlab::testing;

TEST(LongDrag, AMillionMovesOverTenThousandDragsKeepTheKeyUnitAndReturnsRestoreItExactly) {
    constexpr int kDrags = 10000, kMovesPerDrag = 100;  // 10⁶ moves
    constexpr double kUnitBound = 1e-15;
    const ScreenCircle circle{{400, 300}, 250};
    Random rnd;
    Rbt key = Rbt::fromRotation(fromAxisAngle({0.2, 1, 0.4}, 2.5));
    const Rbt eye{{0, 2, 6}, fromAxisAngle({1, 0, 0}, -0.3)};
    double worstKey = 0.0, worstRotation = 0.0;
    int restored = 0;
    for (int d = 0; d < kDrags; ++d) {
        const ArcballMode mode = d % 3 == 2 ? ArcballMode::Eye : ArcballMode::Object;
        const Rbt aux = d % 2 == 0 ? makeMixedFrame(key, eye) : Rbt::fromRotation(eye.r);
        const Vec2 press{rnd.uniform(0, 800), rnd.uniform(0, 600)};  // inside and outside
        ArcballDrag drag(circle, mode);
        drag.begin(press);
        const Rbt atPress = key;
        const bool comesBack = d % 4 == 0;
        Vec2 p = press;
        for (int m = 0; m < kMovesPerDrag; ++m) {
            p += Vec2{rnd.uniform(-40, 40), rnd.uniform(-40, 40)};
            if (comesBack && m == kMovesPerDrag - 1) p = press;
            drag.drag(p);
            const Quat q = drag.rotation();
            worstRotation = std::max(worstRotation, std::abs(norm(q) - 1.0));
            key = doQtoOwrtA(Rbt::fromRotation(q), atPress, aux);
            key.r = normalize(key.r);
            worstKey = std::max(worstKey, std::abs(norm(key.r) - 1.0));
        }
        if (comesBack) {
            // The math half of "a drag back at its press pixel leaves the key bit-identical":
            // Q is exactly I and A I A⁻¹ O is exactly O (the UI's renormalization of an
            // unchanged key is sandbox/input.cpp's to skip).
            ASSERT_EQ(drag.rotation(), Quat::identity()) << "drag " << d;
            const Rbt back = doQtoOwrtA(Rbt::fromRotation(drag.rotation()), atPress, aux);
            ASSERT_EQ(back.r, atPress.r) << "drag " << d;
            ASSERT_EQ(back.t, atPress.t) << "drag " << d;
            ++restored;
        }
        drag.end();
    }
    EXPECT_LE(worstRotation, kUnitBound);
    EXPECT_LE(worstKey, kUnitBound);
    EXPECT_EQ(restored, kDrags / 4);
}

// The same pixel lifts to the same bits, and the same point is no rotation: exactly.
TEST(LongDrag, BackAtThePressPixelTheRotationIsExactlyTheIdentity) {
    for (const Vec2& press : {Vec2{400, 300}, Vec2{1e300, -3}, Vec2{401.123456789, 299.1}, Vec2{650, 300}}) {
        for (ArcballMode mode : {ArcballMode::Object, ArcballMode::Eye}) {
            ArcballDrag drag({{400, 300}, 250}, mode);
            drag.begin(press);
            drag.drag(press + Vec2{123, -45});
            drag.drag(press);
            EXPECT_EQ(drag.rotation(), Quat::identity());
        }
    }
    const Rbt o{{1, 2, 3}, normalize(Quat{0.1, 0.2, 0.3, 0.9})};
    const Rbt a{{-4, 5, 0.5}, normalize(Quat{0.7, -0.1, 0.2, 0.3})};
    const Rbt moved = doQtoOwrtA(Rbt::identity(), o, a);
    EXPECT_EQ(moved.r, o.r);
    EXPECT_EQ(moved.t, o.t);
}

}  // namespace
}  // namespace rotlab
