// The keys' curves as the panes evaluate them, built once from the keys (per change of the keys,
// the scheme or the Euler convention; never per sample): the quaternion spline with its control
// points (math/spline.h), and each key's matrix, Euler angles and translation for the
// per-channel schemes. AppState keeps one (AppState::curves); sandbox/pane_view.h's keyCurves()
// returns it, rebuilt when what it was built from differs from the state.
#pragma once

#include "math/euler.h"
#include "math/rbt.h"
#include "math/power.h"
#include "math/spline.h"

#include <vector>

namespace rotlab::sandbox {

// The quaternion pane's |ω⃗′| plot (sandbox/pane_view.h accelerationPlot says what it holds).
struct AccelerationPlot {
    std::vector<double> times;      // T_j
    std::vector<double> magnitude;  // |ω⃗′(T_j)|, rad per unit T²
    double peak = 0.0;              // the largest of `magnitude`
    double axis = 1.0;              // the shared top of the y-axis, rad per unit T²
    struct Jump {
        std::size_t key = 0;  // the interior key k
        double jump = 0.0;    // |ω⃗_k − ω⃗_{k−1}|, rad per unit T
    };
    std::vector<Jump> jumps;  // slerp only: every interior key's
    bool pending = false;     // a key is being dragged: nothing computed
};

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

    // The quaternion pane's |ω⃗′| plot (sandbox/pane_view.h accelerationPlot), built on first use
    // from the keys above, for the quaternion pane's way `accelerationPath`.
    bool accelerationBuilt = false;
    PowerPath accelerationPath = PowerPath::Short;
    AccelerationPlot accelerationPlot;
};

}  // namespace rotlab::sandbox
