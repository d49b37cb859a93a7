// The calculator's motion commands, each one row of calc.cpp's table (calc_cli.h): spline
// (keys c_0 ... c_{N-1} listed or from a key file, at one time, K even samples or given
// times), arcball (one drag from pixel v0 to v1) and arcball-path (a whole pointer path,
// composed as the window does).
#pragma once

#include "app/calc/calc_cli.h"

namespace rotlab::app::calc {

// `rotlab calc spline`: q(T) (--t) or samples {t, quat, omega, omega_dot, |w'|} of the spline.
Subcommand splineSubcommand();
// `rotlab calc arcball`: the drag's quaternion [v0.v1, v0 x v1] (or its swap with --eye).
Subcommand arcballSubcommand();
// `rotlab calc arcball-path`: a pointer path composed as arcball or trackball, optionally constrained.
Subcommand arcballPathSubcommand();

}  // namespace rotlab::app::calc
