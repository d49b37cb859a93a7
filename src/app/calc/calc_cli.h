// The table-driven command line of rotlab calc: each subcommand is one Subcommand row
// (its positional arguments, its options, what it prints and the function that computes
// it); the code here reads any row's arguments, checks them and writes its --help.
#pragma once

#include "app/calc/calc_output.h"
#include "math/arcball.h"
#include "math/code_snippet.h"
#include "math/power.h"
#include "math/spline.h"

#include <cstddef>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace rotlab::app::calc {

// What a command-line value is; each kind has one parser (parseValue in calc_cli.cpp).
enum class ValueKind {
    Switch,          // a flag without a value (--eye)
    Number,          // one finite number (ALPHA)
    PositiveNumber,  // one finite number > 0 (--radius)
    Quat,            // W,X,Y,Z as given, not zero
    UnitQuat,        // W,X,Y,Z, normalized (not zero)
    Vec3,            // X,Y,Z
    NonZeroVec3,     // X,Y,Z, not the zero vector
    Pixel,           // X,Y in window pixels (origin top-left, y down)
    RotationMatrix,  // 9 numbers, row-major, a rotation within 1e-6 → its quaternion (w ≥ 0)
    AxisAngle,       // AX,AY,AZ,ANGLE (axis not zero) → the quaternion
    EulerAngles,     // A1,A2,A3 → the angles, in radians
    PowerPath,       // direct | short | long
    EulerOrder,      // XYZ | ... | ZYZ → intrinsic, xyz | ... | zyz → extrinsic (SciPy's case rule)
    SnippetLanguage, // glm | eigen | scipy | threejs
    PixelList,       // X,Y X,Y ...: one or more pixels, each its own token (an option only)
    DragStyle,       // arcball | trackball
    AxisConstraint,  // none | x | y | z | AX,AY,AZ (an eye axis, not zero)
    SplineScheme,    // slerp | catmull-rom | squad
    SampleCount,     // a whole number in [kMinSampleCount, kMaxSampleCount]
    Angle,           // one finite angle in the chosen unit → radians
    File,            // a file name, not empty
    KeysFormat,      // auto | csv | tum | euroc | kitti (app/files/keys_csv.h), kept as its name
    Every,           // a whole number in [1, kMaxKeyFileRows]: keep every N-th row
    TimeList,        // T1,T2,... or @FILE (one time a line), kept as given; the run reads it
};

// The range of --samples K (spline).
inline constexpr std::size_t kMinSampleCount = 2;
inline constexpr std::size_t kMaxSampleCount = 10000;

using Value = std::variant<bool, double, Vec2, Vec3, Quat, PowerPath, EulerConvention, SplineScheme,
                           std::size_t, std::string, std::vector<Quat>, SnippetLanguage,
                           std::vector<Vec2>, rotlab::DragStyle, rotlab::AxisConstraint>;

struct Positional {
    std::string_view name;     // in usage and errors: "QA"
    ValueKind kind;
    std::string_view help;
    // Takes this and every further value (usage "Q0 Q1 ..."; errors name Q0, Q1, ...), as a
    // std::vector<Quat>; only the last positional, only UnitQuat, and zero values are allowed.
    bool repeated = false;
};

struct Option {
    std::string_view flag;          // "--path"
    ValueKind kind;
    std::string_view defaultValue;  // parsed like a typed value; empty: required (a Switch: off)
    std::string_view help;
    // Without a default, may still be left out: then Inputs::has(flag) is false.
    bool optional = false;
};

// The parsed, checked values of one command line, by positional name or option flag.
class Inputs {
public:
    template <class T>
    const T& get(std::string_view nameOrFlag) const {
        return std::get<T>(values_.find(nameOrFlag)->second);
    }
    bool has(std::string_view nameOrFlag) const { return values_.contains(nameOrFlag); }
    void set(std::string_view nameOrFlag, Value value) { values_[std::string(nameOrFlag)] = std::move(value); }

private:
    std::map<std::string, Value, std::less<>> values_;
};

struct Subcommand {
    std::string_view name;
    std::string_view summary;  // one line, the formula in the notes' notation
    std::vector<Positional> positionals;
    std::vector<Option> options;
    std::vector<std::string_view> outputKeys;  // the --json keys it prints, in order
    std::string_view outputHelp;               // what those keys mean
    CalcResult (*run)(const Inputs&);
};

// What the command line asked for besides the values.
struct Request {
    bool help = false;
    OutputFormat format = OutputFormat::Text;
    AngleUnit unit = AngleUnit::Degrees;
    Inputs inputs;
};

// Reads `args` (everything after the subcommand's name) against `sub`'s row: flags are
// tokens starting with "--" (or -h), everything else is a positional value, so "-1,0,0,0" is
// a value; "--flag=value" and "--flag value" both work. Throws UsageError naming the
// argument for an unknown flag, a missing or extra argument, or a value that does not parse.
// With --help anywhere, returns help = true and parses nothing else.
Request parseRequest(const Subcommand& sub, std::span<const std::string> args);

// The flags every subcommand takes: --json, --rad, --help, -h.
bool isGlobalSwitch(std::string_view token);

// "rotlab calc slerp QA QB ALPHA [--path direct|short|long] [--json] [--rad]"
std::string usageLine(const Subcommand& sub);
// The whole --help of one subcommand.
std::string helpText(const Subcommand& sub);
// `rotlab calc --help`: every subcommand, one line each, and the shared flags.
std::string overviewHelp(std::span<const Subcommand> subs);

}  // namespace rotlab::app::calc
