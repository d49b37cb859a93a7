// What the Euler pane shows besides its object, as pure functions of the state (no GL, no
// ImGui, so tests check them): the lock flag and the near-lock warning about the angles
// shown now, the gimbal rings of the chosen convention, and the three turns one by one.
#pragma once

#include "math/euler.h"
#include "math/interpolation.h"
#include "sandbox/app_state.h"
#include "sandbox/key_curves.h"

#include <array>
#include <optional>
#include <string>

namespace rotlab::sandbox {

// "near gimbal lock" below this distance of the middle angle from its singular value.
inline constexpr double kNearLockDegrees = 10.0;

struct EulerReadout {
    EulerLerp lerp;          // e_A, e_B and e(α) = (1−α) e_A + α e_B in the state's convention
    bool locked = false;     // e(α)'s middle angle is singular (within toEuler's 1e-9 rad)
    bool nearLock = false;   // ... within kNearLockDegrees of it (locked or not)
    double singular = 0.0;   // the nearest singular value of the middle angle (rad)
    double distance = 0.0;   // |a2(α) − singular| (rad)
    // ‖de/dT‖ = ‖e_{i+1} − e_i‖ / (t_{i+1} − t_i) (e is linear in u; two keys: ‖e_B − e_A‖ per
    // unit α); under a spline scheme by the same difference as ω. Rad per unit T (per second
    // with the keys' own times).
    double angleRate = 0.0;
    double omega = 0.0;      // ω(T): how fast the object turns, in the same unit
    std::optional<double> ratio;  // ‖de/dT‖ / ω, when ω > 1e-9
};

// The readout at the state's α: only e(α) decides the flags (not keys A and B). ω by the
// central difference angle(R(T − h), R(T + h)) / 2h within T's segment, h = 1e-4 of the
// segment's length (one-sided at its ends).
// `curves` are the state's (sandbox/pane_view.h); the form without them builds them.
EulerReadout eulerReadout(const AppState& state, const KeyCurves& curves);
inline EulerReadout eulerReadout(const AppState& state) { return eulerReadout(state, buildKeyCurves(state)); }

// One gimbal ring: a circle about its turn's axis, drawn in `frame` (the turns outside it
// and its own applied), `turn` 0, 1, 2 for a1, a2, a3; `axis` 0 x, 1 y, 2 z.
struct GimbalRing {
    Mat3 frame{1.0};
    int turn = 0;
    int axis = 0;
    bool highlighted = false;  // near lock: one of the two rings that fall into one plane
};
// The three rings of `convention` at `angles`, outermost first. Intrinsic: the outer ring
// turns a1 about the fixed first axis and carries the middle (a2), which carries the inner
// (a3), which carries the object: frames R1(a1), R1 R2, R1 R2 R3 = R. Extrinsic: the same
// gimbal built the other way, outer a3 about the fixed third axis: R3(a3), R3 R2, R3 R2 R1.
// Near lock the first and third turn's rings (their axes nearly parallel) are highlighted.
std::array<GimbalRing, 3> gimbalRings(EulerConvention convention, const Vec3& angles, bool nearLock);
// The world axis a ring turns about: frame · e_axis.
Vec3 ringAxis(const GimbalRing& ring);
// The direction no ring can turn about near the lock: the unit normal of the first and
// second turn's world axes (which the third's falls onto), or nullopt away from a plane.
Vec3 lostAxis(EulerConvention convention, const Vec3& angles);
// "lost axis (0.00, 0.00, 1.00)".
std::string lostAxisText(EulerConvention convention, const Vec3& angles);

// The three turns one by one: at step s ∈ [0, 3] the first ⌊s⌋ turns are applied in full
// and the next by its fraction, in the convention's order from the identity (a1 first).
struct TurnStep {
    Quat rotation{1, 0, 0, 0};  // the object after the turns applied so far
    int current = 0;            // the turn in progress (0, 1, 2; 3 when done)
    Vec3 axis{1, 0, 0};         // the world axis of the current turn: moving (intrinsic) or fixed (extrinsic)
    std::array<Quat, 3> after;  // the frames after turn 1, 2, 3 (the ghosts)
};
TurnStep turnsOneByOne(EulerConvention convention, const Vec3& angles, double step);

}  // namespace rotlab::sandbox
