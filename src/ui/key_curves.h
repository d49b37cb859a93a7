// The keys' curves as the panes evaluate them, built once from the keys (per change of the keys,
// the scheme or the Euler convention; never per sample): the quaternion spline with its control
// points (math/spline.h), and each key's matrix, Euler angles and translation for the
// per-channel schemes. AppState keeps one (AppState::curves); ui/pane_view.h's keyCurves()
// returns it, rebuilt when what it was built from differs from the state.
#pragma once

#include "math/euler.h"
#include "math/rbt.h"
#include "math/spline.h"

#include <vector>

namespace rotlab::ui {

struct KeyCurves {
    // What the curves were built from: valid while these equal the state's.
    bool built = false;
    std::vector<Rbt> keys;
    std::vector<double> times;  // the keys' times (AppState::keyTimes), empty: 0 … N−1
    SplineScheme scheme = SplineScheme::Slerp;
    EulerConvention euler;

    QuatSpline quat;                  // the rotation spline by `scheme`
    std::vector<Mat3> matrices;       // R(c_i)
    std::vector<EulerAngles> angles;  // euler(c_i) in `euler`
    std::vector<Vec3> eulerAngles;    // their angles, the Euler pane's channels
    std::vector<Vec3> translations;   // t_i
};

}  // namespace rotlab::ui
