// The unit quaternions themselves, seen in 3D: the stereographic projection of S³ from −1.
//
//   p = v / (1 + w)   for Q = [w, v]
//
// The hemisphere w ≥ 0 fills the unit ball (Q = 1 at the centre, the flips w = 0 on the unit
// sphere), its antipode lies outside: −Q goes to the inversion −p/|p|² of Q's image. Great
// circles of S³ (slerp's paths) become circles or lines.
#pragma once

#include "math/power.h"
#include "math/quat.h"

#include <optional>
#include <vector>

namespace rotlab {

// Beyond this |p| a projected point is "at infinity" for drawing (1 + w < ~2/kFarRadius²).
inline constexpr double kStereographicFarRadius = 1e3;

// p = v / (1 + w) for unit Q; nullopt at (or within 1e-12 of) the pole Q = −1, whose image is
// the point at infinity.
std::optional<Vec3> stereographic(const Quat& unitQ);
// The inverse: Q = [(1 − |p|²), 2p] / (1 + |p|²), a unit quaternion for any p.
Quat inverseStereographic(const Vec3& p);
// Inversion in the unit sphere, p → −p/|p|²: the image of −Q from the image p of Q (p ≠ 0).
Vec3 antipodeImage(const Vec3& p);

// `samples` (≥ 2) points Q(t_i) = slerp(A, B, t_i, path), t_i = i/(samples−1), projected;
// nullopt where Q(t) is at the pole (the curve passes through infinity there).
std::vector<std::optional<Vec3>> projectedSlerpArc(const Quat& unitA, const Quat& unitB,
                                                   PowerPath path, int samples);

// Quaternions q_i of a path of rotations made sign-continuous: q_i or −q_i, whichever is
// nearer q_{i−1} (q_0 kept). A rotation path lifts to S³ one way per start sign.
void alignSigns(std::vector<Quat>& path);

}  // namespace rotlab
