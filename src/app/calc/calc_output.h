// rotlab calc's answers: one result struct that every subcommand fills, printed either as
// readable text or as one JSON object. Both printers walk the same field list, so a key
// means the same thing in both.
#pragma once

#include "math/euler.h"
#include "math/quat.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::app::calc {

// Angles on the command line and in the output: degrees unless --rad.
enum class AngleUnit { Degrees, Radians };
enum class OutputFormat { Text, Json };

// One sample of a motion: time, rotation, angular speed and its rate (radians inside).
struct MotionSample {
    double t = 0.0;
    Quat quat;
    double omega = 0.0;     // angular speed, per unit t
    double omegaDot = 0.0;  // its rate of change, per unit t²
    double angularAcceleration = 0.0;  // |dω⃗/dt|, the angular acceleration's length, per unit t²
};

// What a subcommand computed. A set member is printed under its JSON key (in this order);
// angles are stored in radians and printed in the chosen unit.
struct CalcResult {
    std::optional<Quat> quat;                   // "quat": [w, x, y, z]
    std::optional<Vec3> vector;                 // "vector": [x, y, z]
    std::optional<Mat3> matrix;                 // "matrix": row-major [[m00,m01,m02],...]
    std::optional<double> det;                  // "det"
    std::optional<double> orthogonalityError;   // "orthogonality_error": ‖MᵀM − I‖_F
    std::optional<std::optional<Vec3>> axis;    // "axis": [x, y, z], or null (no axis)
    std::optional<double> angle;                // "angle" (radians inside)
    std::optional<Vec3> euler;                  // "euler": [a1, a2, a3] (radians inside)
    std::optional<EulerOrder> order;            // "order": "XYZ", ...
    std::optional<bool> extrinsic;              // "extrinsic": turns about the fixed axes
    std::optional<bool> gimbalLock;             // "gimbal_lock"
    std::optional<Vec3> translation;            // "translation": [x, y, z]
    std::optional<Vec3> v0;                     // "v0": lifted start, eye coordinates
    std::optional<Vec3> v1;                     // "v1": lifted end, eye coordinates
    std::optional<double> residualAngle;        // "residual_angle" (radians inside)
    std::optional<std::vector<MotionSample>> samples;  // "samples": [{t, quat, omega, omega_dot}]
    bool samplesInSeconds = false;  // the samples' t is seconds (the text header says /s)
    std::optional<std::string> snippet;         // "snippet": code text (the text output is it, verbatim)
    std::vector<std::string> notes;             // text only: remarks under the numbers
    std::vector<std::string> warnings;          // stderr, one line each, in both formats
};

// True when every number `result` would print is finite (no overflow, no NaN).
bool isFinite(const CalcResult& result);

// The JSON keys `result` sets, in output order.
std::vector<std::string_view> jsonKeys(const CalcResult& result);

// The text: one "label: value" line per set member (a matrix takes three rows), then the
// notes. Numbers with 17 significant digits (%.17g).
std::string formatText(const CalcResult& result, AngleUnit unit);
// One JSON object on one line, keys as in CalcResult, numbers %.17g, then a newline.
std::string formatJson(const CalcResult& result, AngleUnit unit);

// "[a, b, c]" for the text: each number as formatNumber writes it, a negative zero as 0.
std::string formatList(const std::vector<double>& values);

// %.17g: enough digits that the printed decimal reads back as the same double.
std::string formatNumber(double value);

}  // namespace rotlab::app::calc
