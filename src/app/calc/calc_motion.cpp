// The calculator's motion commands: spline (keys listed or read from a key file, sampled at
// --t, --samples K or --at times) and the arcball's drags (one drag; a whole pointer path as
// the window composes it).
#include "app/calc/calc_motion.h"

#include "app/calc/calc_output.h"
#include "app/cli/cli_args.h"
#include "app/files/bounded_read.h"
#include "app/files/keys_csv.h"
#include "math/arcball.h"
#include "math/spline.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <glm/geometric.hpp>

namespace rotlab::app::calc {
namespace {

// The shortest decimal that reads back as `value` (for messages: -0.1, not -0.10000000000000001).
std::string shortNumber(double value) {
    char buf[40];
    const auto end = std::to_chars(buf, buf + sizeof buf, value).ptr;
    return std::string(buf, end);
}

// spline: the keys come as Q0 Q1 ... or from --keys FILE; --t T, --samples K or --at T1,T2,...
struct SplineKeys {
    std::vector<Quat> keys;
    std::vector<double> times;  // seconds from the first key; empty: 0 ... N-1
};

SplineKeys splineKeys(const Inputs& in, CalcResult& result) {
    const std::vector<Quat>& listed = in.get<std::vector<Quat>>("Q");
    const bool fromFile = in.has("--keys");
    if (!fromFile && (in.get<bool>("--fix-flips") || in.has("--max-jump") || in.has("--keys-format") ||
                      in.has("--every")))
        throw UsageError("--fix-flips, --max-jump, --keys-format and --every apply to --keys FILE only");
    if (fromFile && !listed.empty())
        throw UsageError("give the keys either as Q0 Q1 ... or with --keys FILE, not both");
    SplineKeys out;
    out.keys = listed;
    if (fromFile) {
        KeysCsvOptions options;
        options.fixSignFlips = in.get<bool>("--fix-flips");
        if (in.has("--max-jump")) {
            options.maxJumpRadians = in.get<double>("--max-jump");
            if (!(options.maxJumpRadians >= 0.0)) throw UsageError("--max-jump: must not be negative");
        }
        if (in.has("--keys-format")) options.format = *parseKeysFormat(in.get<std::string>("--keys-format"));
        if (in.has("--every")) options.every = in.get<std::size_t>("--every");
        const KeysCsv csv = readKeysCsv(in.get<std::string>("--keys"), options);
        result.warnings = csv.warnings;
        out.keys.reserve(csv.samples.size());
        for (const KeySample& k : csv.samples) out.keys.push_back(k.q);
        if (csv.hasTime && csv.samples.size() >= 2) {
            out.times.reserve(csv.samples.size());
            for (const KeySample& k : csv.samples) out.times.push_back(k.t - csv.samples.front().t);
        }
    }
    if (out.keys.size() < kMinSplineKeys) {
        throw UsageError(out.keys.empty() ? "missing keys: Q0 Q1 ... (at least 2) or --keys FILE"
                                          : "a spline needs at least 2 keys, got " + std::to_string(out.keys.size()));
    }
    if (out.keys.size() > kMaxSplineKeys)
        throw UsageError("a spline takes at most " + std::to_string(kMaxSplineKeys) + " keys, got " +
                         std::to_string(out.keys.size()));
    return out;
}

// "[0, N-1] = [0, 3] for 4 keys", or "[0, 12.5] (seconds from the first key's time)".
std::string timeRangeText(const SplineKeys& k) {
    if (k.times.empty())
        return "[0, N-1] = [0, " + shortNumber(static_cast<double>(k.keys.size() - 1)) + "] for " +
               std::to_string(k.keys.size()) + " keys";
    return "[0, " + shortNumber(k.times.back()) + "] (the keys' times in seconds from the first)";
}

// --at T1,T2,... or @FILE (one time a line; blank lines and # comments skipped).
std::vector<double> atTimes(const std::string& text, const SplineKeys& k) {
    std::vector<std::pair<std::string, std::string>> items;  // (where, text)
    std::string fileText;
    if (text.starts_with('@')) {
        const std::string path = text.substr(1);
        const std::string name = quotedForMessage(path);
        fileText = readFileBounded(path, kMaxKeyFileBytes, "times file " + name, "a times file");
        std::size_t lineNumber = 0;
        for (std::size_t start = 0; start <= fileText.size();) {
            const std::size_t end = std::min(fileText.find('\n', start), fileText.size());
            std::string line = fileText.substr(start, end - start);
            start = end + 1;
            ++lineNumber;
            if (!line.empty() && line.back() == '\r') line.pop_back();
            const std::size_t first = line.find_first_not_of(" \t");
            if (first == std::string::npos || line[first] == '#') continue;
            items.emplace_back("--at " + name.substr(1, name.size() - 2) + ":" + std::to_string(lineNumber), line);
        }
    } else {
        std::size_t start = 0, index = 0;
        for (;;) {
            const std::size_t comma = text.find(',', start);
            ++index;
            items.emplace_back("--at (item " + std::to_string(index) + ")",
                               text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
            if (comma == std::string::npos) break;
            start = comma + 1;
        }
    }
    if (items.empty()) throw UsageError("--at: no times");
    if (items.size() > kMaxSampleCount)
        throw UsageError("--at: " + std::to_string(items.size()) + " times, at most " + std::to_string(kMaxSampleCount));
    const double last = k.times.empty() ? static_cast<double>(k.keys.size() - 1) : k.times.back();
    std::vector<double> times;
    times.reserve(items.size());
    for (const auto& [where, item] : items) {
        const double t = parseFinite(where, item);
        if (!(t >= 0.0 && t <= last))
            throw UsageError(where + ": " + shortNumber(t) + " is outside " + timeRangeText(k));
        times.push_back(t);
    }
    return times;
}

CalcResult runSpline(const Inputs& in) {
    CalcResult result;
    const int modes = (in.has("--t") ? 1 : 0) + (in.has("--samples") ? 1 : 0) + (in.has("--at") ? 1 : 0);
    if (modes != 1)
        throw UsageError(modes == 0 ? "missing --t T, --samples K or --at T1,T2,..."
                                    : "give one of --t T, --samples K and --at T1,T2,...");
    const SplineKeys keys = splineKeys(in, result);
    const QuatSpline spline = makeQuatSpline(keys.keys, in.get<SplineScheme>("--scheme"), keys.times);
    const double last = endTime(spline);
    if (in.has("--t")) {
        const double t = in.get<double>("--t");
        if (!(t >= 0.0 && t <= last)) throw UsageError("--t: " + shortNumber(t) + " is outside " + timeRangeText(keys));
        result.quat = evaluate(spline, t);
        const SplineTime s = splineTime(spline.times, keys.keys.size(), t);
        result.notes.push_back("segment " + std::to_string(s.segment) + " (keys " + std::to_string(s.segment) +
                               " to " + std::to_string(s.segment + 1) + "), u = " + formatNumber(s.u));
        return result;
    }
    std::vector<MotionSample> samples;
    if (in.has("--at")) {
        for (double t : atTimes(in.get<std::string>("--at"), keys)) {
            const SplineSample s = sampleAt(spline, t);
            samples.push_back({s.t, s.q, s.omega, s.omegaDot, glm::length(s.angularAcceleration)});
        }
    } else {
        for (const SplineSample& s : sampleEvenly(spline, in.get<std::size_t>("--samples")))
            samples.push_back({s.t, s.q, s.omega, s.omegaDot, glm::length(s.angularAcceleration)});
    }
    result.samples = std::move(samples);
    result.samplesInSeconds = !keys.times.empty();
    return result;
}

// One drag from --from to --to, as the window's arcball.
CalcResult runArcball(const Inputs& in) {
    const bool eye = in.get<bool>("--eye");
    ArcballDrag drag({in.get<Vec2>("--center"), in.get<double>("--radius")},
                     eye ? ArcballMode::Eye : ArcballMode::Object);
    drag.begin(in.get<Vec2>("--from"));
    drag.drag(in.get<Vec2>("--to"));
    const Vec3 &v0 = drag.v0(), &v1 = drag.v1();
    const double phi = std::atan2(glm::length(glm::cross(v0, v1)), glm::dot(v0, v1));
    CalcResult r;
    r.quat = drag.rotation();
    r.angle = 2.0 * phi;  // θ = 2φ: the arc asks for twice its own angle
    r.v0 = v0;
    r.v1 = v1;
    // The notes write the quaternion as a product of pure quaternions; literally that
    // product is the antipode (the same rotation), and we say so.
    const Quat literal = eye ? Quat::pure(v0) * Quat::pure(v1) : Quat::pure(v1) * Quat::pure(v0);
    r.notes.push_back(std::string(eye ? "[0,v0][0,v1]" : "[0,v1][0,v0]") + " = " +
                      formatList({literal.w, literal.x, literal.y, literal.z}) +
                      " is the antipode -quat: the same rotation (the notes' \"=\" holds up to sign)");
    r.notes.push_back("angle: theta = 2 phi, phi the arc from v0 to v1 (cos phi = v0.v1)");
    return r;
}

// The whole --points path, composed as the window composes a drag.
CalcResult runArcballPath(const Inputs& in) {
    const bool eye = in.get<bool>("--eye");
    const DragStyle style = in.get<DragStyle>("--style");
    const AxisConstraint& constraint = in.get<AxisConstraint>("--constrain");
    const std::vector<Vec2>& points = in.get<std::vector<Vec2>>("--points");
    const DragPathResult path =
        composeDragPath({in.get<Vec2>("--center"), in.get<double>("--radius")}, points,
                        eye ? ArcballMode::Eye : ArcballMode::Object, style, constraint);
    CalcResult r;
    r.quat = path.rotation;
    r.angle = path.angle;
    r.v0 = path.v0;
    r.v1 = path.v1;
    if (path.closed) r.residualAngle = path.residualAngle;
    r.notes.push_back(std::to_string(points.size() - 1) + " moves, " +
                      (style == DragStyle::Arcball ? "arcball: only the first and last point count"
                                                   : "trackball: every move counts"));
    if (path.axis) {
        r.notes.push_back("constrained to the eye axis " +
                          formatList({path.axis->x, path.axis->y, path.axis->z}));
    } else if (!constraint.isFree()) {
        r.notes.push_back("constrained, but the pointer never left the axis: no turn");
    }
    if (path.closed) {
        r.notes.push_back("closed path: enclosed spherical area " +
                          formatNumber(path.enclosedArea) + " sr = " +
                          formatNumber(path.enclosedArea * 180.0 / 3.14159265358979323846) +
                          " deg");
    }
    return r;
}

}  // namespace

Subcommand splineSubcommand() {
    return {"spline", "keys c_0 ... c_{N-1} at T = 0 ... N-1 or their own times: piecewise slerp, Catmull-Rom (CS175) or squad",
         {{"Q", ValueKind::UnitQuat, "the keys c_0, c_1, ... (2 or more, each normalized first; not zero)",
           /*repeated=*/true}},
         {{"--scheme", ValueKind::SplineScheme, "", "the interpolation (formulas below)"},
          {"--t", ValueKind::Number, "", "the time T: print quat", /*optional=*/true},
          {"--samples", ValueKind::SampleCount, "",
           "K evenly spaced samples, K from 2 to 10000: print samples", true},
          {"--at", ValueKind::TimeList, "",
           "samples at these times (at most 10000; @FILE: one a line): print samples", true},
          {"--keys", ValueKind::File, "",
           "read the keys from a file instead: rotlab's CSV (w,x,y,z or t,w,x,y,z),\n"
           "                            a CSV with a header naming its columns (qw qx qy qz,\n"
           "                            t|time|timestamp, tx ty tz; EuRoC's), TUM or KITTI\n"
           "                            poses; times are seconds (EuRoC's ns converted),\n"
           "                            counted from the first row's. Warns on stderr (one\n"
           "                            line per kind) of sign flips, jumps, non-unit rows\n"
           "                            and repeated times (the later row dropped); a bad\n"
           "                            row or a time going back is an error (up to 100000\n"
           "                            rows)",
           true},
          {"--keys-format", ValueKind::KeysFormat, "", "with --keys: the file's layout (default auto)", true},
          {"--every", ValueKind::Every, "", "with --keys: keep rows 0, N, 2N, ... and the last", true},
          {"--fix-flips", ValueKind::Switch, "", "with --keys: negate the rows from a sign flip to the next one"},
          {"--max-jump", ValueKind::Angle, "",
           "with --keys: warn of a step between rows larger than this (default 45 deg)", true}},
         {"quat", "samples"},
         "  Keys at times t_0 < ... < t_{N-1}: 0 ... N-1, or a key file's times (seconds from\n"
         "  the first). quat (with --t): q(T) on segment i, t_i <= T < t_{i+1} (binary search;\n"
         "  the last key belongs to the last segment, i <= N-2), u = (T - t_i)/h_i with\n"
         "  h_i = t_{i+1} - t_i (uniform: i = floor(T), u = T - i):\n"
         "    slerp:       slerp(c_i, c_{i+1}, u), short way\n"
         "    catmull-rom: the Bezier curve c_i, d_i, e_{i+1}, c_{i+1} by de Casteljau with\n"
         "                 short-way slerp in place of lerp; d_i = (c_{i+1} c_{i-1}^-1)^(1/6) c_i,\n"
         "                 e_i = (c_{i+1} c_{i-1}^-1)^(-1/6) c_i, powers the short way, phantom\n"
         "                 keys c_{-1} = c_0, c_N = c_{N-1}; with uneven times the powers are\n"
         "                 a_i = h_i/(3(h_{i-1} + h_i)) and -b_i = -h_{i-1}/(3(h_{i-1} + h_i))\n"
         "                 (h_{-1} = h_0, h_{N-1} = h_{N-2}): both sides of key i then leave it\n"
         "                 at w = 2 log(c_{i+1} c_{i-1}^-1)/(h_{i-1} + h_i) rad/s\n"
         "    squad:       signs aligned first (c_{i+1} -> -c_{i+1} when c_i.c_{i+1} < 0), then\n"
         "                 slerp(slerp(c_i, c_{i+1}, u), slerp(s_i, s_{i+1}, u), 2u(1-u)), each\n"
         "                 slerp (b a^-1)^alpha a exactly as given (no sign flips), s_0 = c_0,\n"
         "                 s_{N-1} = c_{N-1}, s_i = c_i exp(-(log(c_i^-1 c_{i+1}) + log(c_i^-1 c_{i-1}))/4),\n"
         "                 log [cos(theta/2), a sin(theta/2)] = [0, a theta/2], exp the inverse;\n"
         "                 with uneven times, L+ = log(c_i^-1 c_{i+1}), L- = log(c_i^-1 c_{i-1}),\n"
         "                 V = (L+ - L-)/(h_{i-1} + h_i): segment i starts from\n"
         "                 s+_i = c_i exp((h_i V - L+)/2), segment i-1 ends at\n"
         "                 s-_i = c_i exp(-(h_{i-1} V + L-)/2), both sides then at velocity V\n"
         "  samples (with --samples K): [{t, quat, omega, omega_dot, angular_acceleration}] at\n"
         "    T_j = t_0 + j (t_{N-1} - t_0)/(K-1) (with --at: at the times given):\n"
         "    omega = |w|, w = 2 vec(q' q^-1) the angular velocity (world frame), per unit T\n"
         "    (per second with a file's times); omega_dot = d omega/dT = w.w'/|w|, per unit T^2\n"
         "    (angles in degrees, or radians with --rad); angular_acceleration = |dw/dT|, the\n"
         "    length of w' (what the window's |w'| trace plots), per unit T^2; derivatives within\n"
         "    T's segment (at an interior key: the segment it starts), by five-point differences:\n"
         "    omega to ~1e-11, omega_dot to ~1e-8 rad per unit u",
         runSpline};
}

Subcommand arcballSubcommand() {
    return {"arcball", "a drag from pixel v0 to v1 on the sphere's screen circle: [v0.v1, v0 x v1]",
         {},
         {{"--center", ValueKind::Pixel, "", "the circle's centre in window pixels (y down)"},
          {"--radius", ValueKind::PositiveNumber, "", "the circle's radius in pixels"},
          {"--from", ValueKind::Pixel, "", "the press pixel"},
          {"--to", ValueKind::Pixel, "", "the release pixel"},
          {"--eye", ValueKind::Switch, "", "moving the eye: the swapped order [v0.v1, v1 x v0]"}},
         {"quat", "angle", "v0", "v1"},
         "  v0, v1: the pixels lifted onto the hemisphere, eye coordinates (x right, y up, z to\n"
         "  the viewer; outside the circle: the rim); quat: [v0.v1, v0 x v1] (object) or\n"
         "  [v0.v1, v1 x v0] (--eye); angle: theta = 2 phi, cos phi = v0.v1",
         runArcball};
}

Subcommand arcballPathSubcommand() {
    return {"arcball-path",
         "a whole pointer path composed as the window does: arcball [v0.v1, v0 x v1] or trackball Q_{n-1}...Q_0",
         {},
         {{"--center", ValueKind::Pixel, "", "the circle's centre in window pixels (y down)"},
          {"--radius", ValueKind::PositiveNumber, "", "the circle's radius in pixels"},
          {"--points", ValueKind::PixelList, "", "the press pixel, then one pixel per mouse move"},
          {"--style", ValueKind::DragStyle, "arcball",
           "arcball: from the press point, theta = 2 phi; trackball: each move's p_k to p_k+1, theta = phi"},
          {"--constrain", ValueKind::AxisConstraint, "none",
           "Shoemake's constraint to an axis in eye coordinates (x right, y up, z to the viewer)"},
          {"--eye", ValueKind::Switch, "", "moving the eye: the swapped order (the conjugate)"}},
         {"quat", "angle", "v0", "v1", "residual_angle"},
         "  quat: the composed rotation; angle: its theta; v0, v1: the first and last pixel lifted\n"
         "  (eye coordinates). residual_angle, only for a closed path (last point within 1 px of\n"
         "  the first): the signed turn about v0 left behind: 0 for the arcball, the loop's\n"
         "  enclosed spherical area (positive counter-clockwise on screen) for the trackball.\n"
         "  Constrained, v0 and v1 are projected onto the plane perpendicular to the axis first.",
         runArcballPath};
}

}  // namespace rotlab::app::calc
