// The keys' curves as the panes evaluate them, built once from the keys (per change of the keys,
// their times, the scheme or the Euler convention; never per sample): the quaternion spline with
// its control points (math/spline.h), and each key's matrix, Euler angles and translation for the
// per-channel schemes. A KeyCurveCache, owned by whoever draws frames (ui::Frame), keeps the last
// curves, the panes' speed curves and the quaternion pane's |ω⃗′| plot between frames; AppState
// holds none of them.
#pragma once

#include "math/euler.h"
#include "math/rbt.h"
#include "math/power.h"
#include "math/spline.h"
#include "sandbox/app_state.h"

#include <optional>
#include <vector>

namespace rotlab::sandbox {

// The quaternion pane's |ω⃗′| plot (sandbox/pane_view.h accelerationPlot says what it holds).
struct AccelerationPlot {
    std::vector<double> times;      // T_j
    std::vector<double> magnitude;  // |ω⃗′(T_j)|, rad per unit T² (rad/s² with the keys' times)
    double peak = 0.0;              // the largest of `magnitude`
    double axis = 1.0;              // the shared top of the y-axis, rad per unit T²
    struct Jump {
        std::size_t key = 0;  // the interior key k
        double jump = 0.0;    // |ω⃗_k − ω⃗_{k−1}|, rad per unit T
    };
    std::vector<Jump> jumps;  // slerp only: every interior key's
    std::size_t largestJump = 0;  // the index in `jumps` of the largest
    double shortestSegment = 1.0;  // the least t_{k+1} − t_k (where the markers crowd)
    bool pending = false;     // a key is being dragged: nothing computed
};

// A pane's angular-speed curve (sandbox/pane_view.h angularSpeedCurve says what it holds).
struct SpeedCurve {
    std::vector<std::optional<double>> omega;  // one per interval
    // ω⃗ per interval: â θ / ΔT from R(T_i+1) R(T_i)⁻¹ = [cos θ/2, sin θ/2 â] (short way), world
    // coordinates; |ω⃗| = ω. Its change between intervals is the angular acceleration.
    std::vector<std::optional<Vec3>> velocity;
    // The sample α where M is most singular among those without a rotation, and its det M.
    std::optional<double> undefinedAlpha;
    double undefinedDet = 0.0;
};

// What the pane evaluators (sandbox/pane_view.h paneMatrixAt …) read under Catmull-Rom and
// squad. Piecewise slerp reads the keys themselves, so its curves are empty.
struct KeyCurves {
    SplineScheme scheme = SplineScheme::Slerp;
    std::vector<double> times;        // the keys' times (AppState::keyTimes), empty: 0 … N−1
    QuatSpline quat;                  // the rotation spline by `scheme`
    std::vector<Mat3> matrices;       // R(c_i)
    std::vector<EulerAngles> angles;  // euler(c_i) in the state's convention
    std::vector<Vec3> eulerAngles;    // their angles, the Euler pane's channels
    std::vector<Vec3> translations;   // t_i
};

// The curves of `state`'s keys by its scheme and Euler convention: O(N) powers and logs under
// Catmull-Rom and squad; empty (no work) under piecewise slerp.
KeyCurves buildKeyCurves(const AppState& state);

// The last state's curves and |ω⃗′| plot, kept between calls and frames: each is rebuilt only
// when what it was built from differs from the state asked about (a comparison of N keys).
class KeyCurveCache {
public:
    // buildKeyCurves(state), rebuilt when the keys, their times, the scheme or the Euler
    // convention differ from the last build, or where only one key differs (a drag) updated in
    // O(1) to the same values; under piecewise slerp empty, with no comparison.
    const KeyCurves& curves(const AppState& state);
    // accelerationPlot(state) (sandbox/pane_view.h), recomputed when the keys, their times, the
    // scheme or the quaternion pane's way differ from the last computed plot.
    const AccelerationPlot& accelerationPlot(const AppState& state);
    // angularSpeedCurve(state, curves(state), pane) (sandbox/pane_view.h), recomputed when the
    // keys, their times, the scheme, the Euler convention or the way differ from the last
    // computed curve of that pane (the speed curves do not depend on T or the eye).
    const SpeedCurve& speedCurve(const AppState& state, PaneKind pane);

private:
    // What a cached value was built from: the state's keys, their times (empty when it has
    // none), its scheme, Euler convention and way.
    struct Source {
        bool built = false;
        std::vector<Rbt> keys;
        std::vector<double> times;
        SplineScheme scheme = SplineScheme::Slerp;
        EulerConvention euler;
        PowerPath path = PowerPath::Short;
    };
    static Source sourceOf(const AppState& state);
    // True when `source` holds `state`'s times and scheme; ... and its keys too.
    static bool sameTimesAndScheme(const Source& source, const AppState& state);
    static bool sameKeysAndScheme(const Source& source, const AppState& state);
    // The one key that differs, when `source` holds `state`'s times and scheme and every other
    // key; nullopt when none or more differ.
    static std::optional<std::size_t> onlyChangedKey(const Source& source, const AppState& state);

    Source curvesSource_;
    KeyCurves curves_;
    Source plotSource_;
    AccelerationPlot plot_;
    Source speedSources_[3];  // by PaneKind
    SpeedCurve speeds_[3];
};

}  // namespace rotlab::sandbox
