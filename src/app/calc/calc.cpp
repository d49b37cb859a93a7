// rotlab calc: one table row per subcommand (calc_cli.h reads the arguments, calc_output.h
// prints the answer); each row's function is a few calls into the math core. The rows of
// the motion commands (spline, arcball, arcball-path) are in calc_motion.cpp.
#include "app/calc/calc.h"

#include "app/calc/calc_cli.h"
#include "app/calc/calc_motion.h"
#include "app/calc/calc_output.h"
#include "app/cli/cli_args.h"
#include "math/code_snippet.h"
#include "math/euler.h"
#include "math/interpolation.h"
#include "math/power.h"
#include "math/quat.h"
#include "math/rbt.h"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace rotlab::app {
namespace {

using calc::CalcResult;
using calc::Inputs;
using calc::Option;
using calc::Positional;
using calc::Subcommand;
using calc::ValueKind;

// A result with one member set: resultWith(&CalcResult::angle, theta).
template <class Member, class Value>
CalcResult resultWith(Member CalcResult::*member, Value&& value) {
    CalcResult r;
    r.*member = std::forward<Value>(value);
    return r;
}

CalcResult quatResult(const Quat& q) { return resultWith(&CalcResult::quat, q); }

CalcResult rbtResult(const Rbt& m) {
    CalcResult r;
    r.translation = m.t;
    // r1 r2 (or r⁻¹ = conj(r)/|r|²) of unit inputs is unit only to a few ε; renormalized, as
    // the UI renormalizes every key, so every quaternion calc prints is unit to 4e-16.
    r.quat = normalize(m.r);
    return r;
}

// The subcommands of one rotation share Q.
const std::vector<Positional> kRotation = {{"Q", ValueKind::UnitQuat, "the rotation (normalized first)"}};
// The interpolation subcommands share QA QB ALPHA.
const std::vector<Positional> kTwoKeysAndAlpha = {
    {"QA", ValueKind::UnitQuat, "key A (normalized first)"},
    {"QB", ValueKind::UnitQuat, "key B (normalized first)"},
    {"ALPHA", ValueKind::Number, "the fraction of the way from A to B (any real number)"},
};
const Option kPathDirect = {"--path", ValueKind::PowerPath, "direct",
                            "direct: power Q as given; short: the antipode with w >= 0; long: w <= 0"};
const Option kPathShort = {"--path", ValueKind::PowerPath, "short",
                           "which way round: the transition b a^-1 as given (direct), its antipode with\n"
                           "                            w >= 0 (short) or with w <= 0 (long)"};
const Option kOrder = {"--order", ValueKind::EulerOrder, "XYZ",
                       "the axis sequence, a1 about its first letter (any of the 12 below; as in SciPy, "
                       "XYZ is intrinsic, xyz extrinsic)"};
const Option kExtrinsic = {"--extrinsic", ValueKind::Switch, "",
                           "fixed axes, XYZ: R = Rz(a3) Ry(a2) Rx(a1) (default: moving, Rx(a1) Ry(a2) Rz(a3))"};

// --order's case (lower: extrinsic) or --extrinsic makes the convention extrinsic.
EulerConvention conventionOf(const Inputs& in) {
    const EulerConvention named = in.get<EulerConvention>("--order");
    const bool fixedAxes = named.frame == EulerFrame::Extrinsic || in.get<bool>("--extrinsic");
    return {named.order, fixedAxes ? EulerFrame::Extrinsic : EulerFrame::Intrinsic};
}

// The 24 conventions' formulas, one order a line, for the three Euler subcommands' --help.
std::string conventionTable() {
    std::string out =
        "  conventions (a1 about the order's first letter; Rx(t) turns t about x):\n"
        "    order  intrinsic (--order O)      extrinsic (--order o, or --order O --extrinsic)\n";
    for (EulerOrder o : kAllEulerOrders) {
        const std::string in = eulerFormula(intrinsic(o)), ex = eulerFormula(extrinsic(o));
        out += "    " + std::string(toString(o)) + "    " + in + std::string(27 - in.size(), ' ') +
               ex + "\n";
    }
    out += "  XYZ ... ZYX are Tait-Bryan (a2 in [-90, 90]); XYX ... ZYZ are proper Euler (a2 in\n"
           "  [0, 180]). Extrinsic O with (a1, a2, a3) is intrinsic reversed(O) with (a3, a2, a1).";
    return out;
}

const std::string kLerpEulerHelp =
    "  quat: the recomposed rotation; euler: the lerped angles [a1, a2, a3]; order: the order;\n"
    "  extrinsic: true for turns about the fixed axes\n" + conventionTable();
const std::string kToEulerHelp =
    "  euler: [a1, a2, a3], a1 and a3 in (-180, 180], a2 in [-90, 90] (Tait-Bryan) or\n"
    "  [0, 180] (proper Euler) degrees; order; extrinsic;\n"
    "  gimbal_lock: true when a2 = +-90 (Tait-Bryan) or 0, 180 (proper), then a3 = 0 and a1\n"
    "  carries the combined turn (intrinsic and extrinsic alike)\n" + conventionTable();
const std::string kFromEulerHelp =
    "  quat: the rotation; order: the order used; extrinsic: true for the fixed axes\n" +
    conventionTable();

const std::vector<Subcommand> kSubcommands = {
    {"mul", "Q1 Q2 = [w1 w2 - v1.v2, w1 v2 + w2 v1 + v1 x v2] (represents R1 R2)",
     {{"Q1", ValueKind::Quat, "the left factor, as given"},
      {"Q2", ValueKind::Quat, "the right factor, as given"}},
     {}, {"quat"}, "  quat: the product Q1 Q2 (unit when both factors are)",
     [](const Inputs& in) { return quatResult(in.get<Quat>("Q1") * in.get<Quat>("Q2")); }},

    {"inv", "Q^-1 = [w, -v] / |Q|^2 (the notes' negation of x, y, z for a unit Q)",
     {{"Q", ValueKind::Quat, "the quaternion, as given"}},
     {}, {"quat"}, "  quat: the inverse Q^-1",
     [](const Inputs& in) { return quatResult(inverse(in.get<Quat>("Q"))); }},

    {"normalize", "Q / |Q|",
     {{"Q", ValueKind::Quat, "the quaternion, not zero"}},
     {}, {"quat"}, "  quat: the unit quaternion Q / |Q|",
     [](const Inputs& in) { return quatResult(normalize(in.get<Quat>("Q"))); }},

    {"pow", "Q^alpha = [cos(alpha theta/2), a sin(alpha theta/2)], theta/2 = atan2(|v|, w)",
     {{"Q", ValueKind::UnitQuat, "the rotation (normalized first)"},
      {"ALPHA", ValueKind::Number, "the power (any real number)"}},
     {kPathDirect}, {"quat"}, "  quat: Q^alpha along the chosen path",
     [](const Inputs& in) {
         return quatResult(pow(in.get<Quat>("Q"), in.get<double>("ALPHA"),
                               in.get<PowerPath>("--path")));
     }},

    {"slerp", "slerp(a, b, alpha) = (b a^-1)^alpha a",
     kTwoKeysAndAlpha, {kPathShort}, {"quat"}, "  quat: the rotation alpha of the way from A to B",
     [](const Inputs& in) {
         return quatResult(slerp(in.get<Quat>("QA"), in.get<Quat>("QB"), in.get<double>("ALPHA"),
                                 in.get<PowerPath>("--path")));
     }},

    {"nlerp", "nlerp(a, b, alpha) = normalize((1 - alpha) a + alpha b'), b' = +-b by the path",
     kTwoKeysAndAlpha, {kPathShort}, {"quat"},
     "  quat: the normalized blend (not constant speed; for comparison with slerp)",
     [](const Inputs& in) {
         return quatResult(nlerp(in.get<Quat>("QA"), in.get<Quat>("QB"), in.get<double>("ALPHA"),
                                 in.get<PowerPath>("--path")));
     }},

    {"lerp-matrix", "M(alpha) = (1 - alpha) R(A) + alpha R(B), entrywise: NOT a rotation in general",
     kTwoKeysAndAlpha, {}, {"matrix", "det", "orthogonality_error"},
     "  matrix: M(alpha), rows; det: det M (1 for a rotation);\n"
     "  orthogonality_error: |MtM - I|_F (0 for a rotation); the text says \"not a rotation\"\n"
     "  when M is not one within 1e-6",
     [](const Inputs& in) {
         const MatrixLerp lerp =
             lerpMatrix(in.get<Quat>("QA"), in.get<Quat>("QB"), in.get<double>("ALPHA"));
         CalcResult r;
         r.matrix = lerp.m;
         r.det = lerp.det;
         r.orthogonalityError = lerp.orthogonalityError;
         r.notes.push_back(lerp.isRotation() ? "a rotation (within 1e-6)"
                                             : "not a rotation (det != 1 or MtM != I beyond 1e-6)");
         return r;
     }},

    {"lerp-euler", "e(alpha) = (1 - alpha) euler(A) + alpha euler(B), recomposed in the convention",
     kTwoKeysAndAlpha, {kOrder, kExtrinsic}, {"quat", "euler", "order", "extrinsic"},
     kLerpEulerHelp,
     [](const Inputs& in) {
         const EulerLerp lerp = lerpEuler(in.get<Quat>("QA"), in.get<Quat>("QB"),
                                          in.get<double>("ALPHA"), conventionOf(in));
         CalcResult r;
         r.quat = lerp.q;
         r.euler = lerp.angles;
         r.order = lerp.a.order;
         r.extrinsic = lerp.a.frame == EulerFrame::Extrinsic;
         return r;
     }},

    {"rotate", "[0, c'] = Q [0, c] Q^-1",
     {{"Q", ValueKind::UnitQuat, "the rotation (normalized first)"},
      {"V", ValueKind::Vec3, "the coordinate vector c"}},
     {}, {"vector"}, "  vector: c', the rotated vector (the text also shows R(Q) c, which agrees)",
     [](const Inputs& in) {
         const Quat& q = in.get<Quat>("Q");
         const Vec3& c = in.get<Vec3>("V");
         CalcResult r;
         r.vector = rotate(q, c);
         const Vec3 byMatrix = rotateByMatrix(q, c);
         r.notes.push_back("by the matrix, R(Q) c = " +
                           calc::formatList({byMatrix.x, byMatrix.y, byMatrix.z}));
         return r;
     }},

    {"to-matrix", "R(Q), the notes' matrix of [w, x, y, z]",
     kRotation, {}, {"matrix"}, "  matrix: the 3x3 rotation matrix, rows",
     [](const Inputs& in) { return resultWith(&CalcResult::matrix, toMat3(in.get<Quat>("Q"))); }},

    {"from-matrix", "the unit quaternion (w >= 0) of a rotation matrix (Shepperd's method)",
     {{"M", ValueKind::RotationMatrix, "9 numbers, row-major; a rotation within 1e-6"}},
     {}, {"quat"}, "  quat: the rotation's quaternion, the antipode with w >= 0",
     [](const Inputs& in) { return quatResult(in.get<Quat>("M")); }},

    {"to-axis-angle", "theta in [0, 180 deg] and axis a of Q (the antipode with w >= 0)",
     kRotation, {}, {"axis", "angle"},
     "  axis: the unit axis, or null for the identity (theta = 0 has no axis);\n"
     "  angle: theta",
     [](const Inputs& in) {
         const AxisAngle aa = toAxisAngle(in.get<Quat>("Q"));
         CalcResult r;
         r.axis = aa.hasAxis ? std::optional<Vec3>(aa.axis) : std::nullopt;
         r.angle = aa.angle;
         return r;
     }},

    {"from-axis-angle", "[cos(theta/2), a sin(theta/2)], a = axis / |axis|",
     {{"AX,AY,AZ,ANGLE", ValueKind::AxisAngle, "the axis (not zero, need not be unit) and theta"}},
     {}, {"quat"}, "  quat: the rotation",
     [](const Inputs& in) { return quatResult(in.get<Quat>("AX,AY,AZ,ANGLE")); }},

    {"to-euler", "the angles: Q = Q_1(a1) Q_2(a2) Q_3(a3) (intrinsic) or Q_3(a3) Q_2(a2) Q_1(a1) (--extrinsic)",
     kRotation, {kOrder, kExtrinsic}, {"euler", "order", "extrinsic", "gimbal_lock"},
     kToEulerHelp,
     [](const Inputs& in) {
         const EulerAngles e = toEuler(in.get<Quat>("Q"), conventionOf(in));
         CalcResult r;
         r.euler = e.angles;
         r.order = e.order;
         r.extrinsic = e.frame == EulerFrame::Extrinsic;
         r.gimbalLock = e.gimbalLock;
         return r;
     }},

    {"from-euler", "Q = Q_1(a1) Q_2(a2) Q_3(a3) (intrinsic) or Q_3(a3) Q_2(a2) Q_1(a1) (--extrinsic)",
     {{"A1,A2,A3", ValueKind::EulerAngles, "the three angles (a1 about the order's first axis)"}},
     {kOrder, kExtrinsic}, {"quat", "order", "extrinsic"}, kFromEulerHelp,
     [](const Inputs& in) {
         CalcResult r;
         const EulerConvention convention = conventionOf(in);
         r.quat = fromEuler(in.get<Vec3>("A1,A2,A3"), convention);
         r.order = convention.order;
         r.extrinsic = convention.frame == EulerFrame::Extrinsic;
         return r;
     }},

    {"snippet", "the rotation as code: GLM, Eigen, SciPy or three.js (quaternion and intrinsic XYZ Euler)",
     kRotation, {{"--lang", ValueKind::SnippetLanguage, "", "the library: glm, eigen, scipy or threejs"}},
     {"snippet"},
     "  snippet: the code (the text output is the code alone). Each states its conventions:\n"
     "  glm::dquat(w, x, y, z); Eigen::Quaterniond(w, x, y, z) (stored x, y, z, w);\n"
     "  Rotation.from_quat([x, y, z, w]) and from_euler('XYZ', ...) (upper case = intrinsic);\n"
     "  new THREE.Quaternion(x, y, z, w) and new THREE.Euler(a1, a2, a3, 'XYZ') (intrinsic).\n"
     "  Euler angles in radians, intrinsic XYZ: R = Rx(a1) Ry(a2) Rz(a3)",
     [](const Inputs& in) {
         return resultWith(&CalcResult::snippet, codeSnippet(in.get<Quat>("Q"), in.get<SnippetLanguage>("--lang")));
     }},

    {"from-two-vectors", "the shortest rotation taking direction U to direction V",
     {{"U", ValueKind::NonZeroVec3, "the start direction (not zero)"},
      {"V", ValueKind::NonZeroVec3, "the end direction (not zero)"}},
     {}, {"quat"}, "  quat: the rotation (opposite vectors: a half turn about an axis perpendicular to U)",
     [](const Inputs& in) { return quatResult(fromTwoVectors(in.get<Vec3>("U"), in.get<Vec3>("V"))); }},

    {"angle-between", "the rotation angle of a^-1 b, in [0, 180 deg]",
     {{"QA", ValueKind::UnitQuat, "rotation A (normalized first)"},
      {"QB", ValueKind::UnitQuat, "rotation B (normalized first)"}},
     {}, {"angle"}, "  angle: 2 atan2(|v(a^-1 b)|, |w(a^-1 b)|)",
     [](const Inputs& in) {
         return resultWith(&CalcResult::angle, angleBetween(in.get<Quat>("QA"), in.get<Quat>("QB")));
     }},

    {"rbt-compose", "(t1, r1)(t2, r2) = (t1 + r1 t2, r1 r2)",
     {{"T1", ValueKind::Vec3, "translation of the left RBT"},
      {"Q1", ValueKind::UnitQuat, "rotation of the left RBT (normalized first)"},
      {"T2", ValueKind::Vec3, "translation of the right RBT"},
      {"Q2", ValueKind::UnitQuat, "rotation of the right RBT (normalized first)"}},
     {}, {"quat", "translation"}, "  quat: r1 r2; translation: t1 + r1 t2",
     [](const Inputs& in) {
         return rbtResult(Rbt{in.get<Vec3>("T1"), in.get<Quat>("Q1")} *
                          Rbt{in.get<Vec3>("T2"), in.get<Quat>("Q2")});
     }},

    {"rbt-inv", "(t, r)^-1 = (-(r^-1 t), r^-1)",
     {{"T", ValueKind::Vec3, "the translation"},
      {"Q", ValueKind::UnitQuat, "the rotation (normalized first)"}},
     {}, {"quat", "translation"}, "  quat: r^-1; translation: -(r^-1 t)",
     [](const Inputs& in) { return rbtResult(inverse(Rbt{in.get<Vec3>("T"), in.get<Quat>("Q")})); }},

    calc::splineSubcommand(),
    calc::arcballSubcommand(),
    calc::arcballPathSubcommand(),
};

const Subcommand* findSubcommand(std::string_view name) {
    for (const Subcommand& s : kSubcommands)
        if (s.name == name) return &s;
    return nullptr;
}

}  // namespace

std::span<const calc::Subcommand> calcSubcommands() { return kSubcommands; }

int runCalc(const std::vector<std::string>& args) {
    // Global switches may come before the subcommand (rotlab calc --json mul ...): move them
    // after it so one parser reads them.
    std::vector<std::string> leading;
    std::size_t first = 0;
    while (first < args.size() && calc::isGlobalSwitch(args[first])) leading.push_back(args[first++]);
    const bool wantsHelp = std::any_of(leading.begin(), leading.end(),
                                       [](const std::string& a) { return a == "--help" || a == "-h"; });
    if (first == args.size()) {
        if (!wantsHelp) throw UsageError("calc: missing subcommand (rotlab calc --help lists them)");
        std::fputs(calc::overviewHelp(kSubcommands).c_str(), stdout);
        return 0;
    }
    const Subcommand* sub = findSubcommand(args[first]);
    if (sub == nullptr) {
        throw UsageError("calc: unknown subcommand " + quotedForMessage(args[first]) +
                         " (rotlab calc --help lists them)");
    }
    std::vector<std::string> rest(args.begin() + static_cast<std::ptrdiff_t>(first) + 1, args.end());
    rest.insert(rest.end(), leading.begin(), leading.end());

    const std::string context = "calc " + std::string(sub->name) + ": ";
    try {
        const calc::Request request = calc::parseRequest(*sub, rest);
        if (request.help) {
            std::fputs(calc::helpText(*sub).c_str(), stdout);
            return 0;
        }
        const CalcResult result = sub->run(request.inputs);
        // A safety net under the math core: never print NaN or inf as an answer.
        if (!calc::isFinite(result))
            throw UsageError("the result is not finite (an input too large or too small to compute with)");
        for (const std::string& warning : result.warnings) std::fprintf(stderr, "rotlab: warning: %s\n", warning.c_str());
        const std::string text = request.format == calc::OutputFormat::Json
                                     ? calc::formatJson(result, request.unit)
                                     : calc::formatText(result, request.unit);
        std::fputs(text.c_str(), stdout);
        return 0;
    } catch (const UsageError& e) {
        throw UsageError(context + e.what());
    } catch (const MathError& e) {
        throw UsageError(context + e.what());
    }
}

}  // namespace rotlab::app
