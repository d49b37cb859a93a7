#include "app/calc/calc_cli.h"

#include "app/cli/cli_args.h"
#include "app/files/keys_csv.h"
#include "app/cli/options.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace rotlab::app::calc {
namespace {

// How a value of each kind is written, for usage lines and --help.
std::string_view metavar(ValueKind kind) {
    switch (kind) {
        case ValueKind::Switch: return "";
        case ValueKind::Number: return "NUMBER";
        case ValueKind::PositiveNumber: return "NUMBER";
        case ValueKind::Quat:
        case ValueKind::UnitQuat: return "W,X,Y,Z";
        case ValueKind::Vec3:
        case ValueKind::NonZeroVec3: return "X,Y,Z";
        case ValueKind::Pixel: return "X,Y";
        case ValueKind::RotationMatrix: return "M00,M01,...,M22";
        case ValueKind::AxisAngle: return "AX,AY,AZ,ANGLE";
        case ValueKind::EulerAngles: return "A1,A2,A3";
        case ValueKind::PowerPath: return "direct|short|long";
        case ValueKind::EulerOrder: return "XYZ|XZY|YXZ|YZX|ZXY|ZYX|XYX|XZX|YXY|YZY|ZXZ|ZYZ";
        case ValueKind::SnippetLanguage: return "glm|eigen|scipy|threejs";
        case ValueKind::PixelList: return "X0,Y0 X1,Y1 ...";
        case ValueKind::DragStyle: return "arcball|trackball";
        case ValueKind::AxisConstraint: return "x|y|z|AX,AY,AZ";
        case ValueKind::SplineScheme: return "slerp|catmull-rom|squad";
        case ValueKind::SampleCount: return "K";
        case ValueKind::Angle: return "ANGLE";
        case ValueKind::File: return "FILE";
        case ValueKind::KeysFormat: return "auto|csv|tum|euroc|kitti";
        case ValueKind::Every: return "N";
        case ValueKind::TimeList: return "T1,T2,...|@FILE";
    }
    return "?";
}

// The one parser per kind. `name` is the argument's name for errors; angles are read in `unit`.
Value parseTypedValue(ValueKind kind, const std::string& name, std::string_view text,
                      AngleUnit unit) {
    const double radiansPerUnit = unit == AngleUnit::Degrees ? std::numbers::pi / 180.0 : 1.0;
    switch (kind) {
        case ValueKind::Switch: return true;
        case ValueKind::Number: return parseNumber(name, text);
        case ValueKind::PositiveNumber: {
            const double value = parseNumber(name, text);
            if (!(value > 0.0))
                throw UsageError(name + ": " + quotedForMessage(text) + " is not positive");
            return value;
        }
        case ValueKind::Quat: return parseQuat(name, text);
        case ValueKind::UnitQuat: return normalize(parseQuat(name, text));
        case ValueKind::Vec3: return parseVec3(name, text);
        case ValueKind::NonZeroVec3: {
            const Vec3 v = parseVec3(name, text);
            if (v == Vec3{0.0}) throw UsageError(name + ": the zero vector has no direction");
            return v;
        }
        case ValueKind::Pixel: {
            const std::vector<double> n = parseNumbers(name, text, 2);
            return Vec2{n[0], n[1]};
        }
        case ValueKind::RotationMatrix: {
            const std::vector<double> n = parseNumbers(name, text, 9);
            Mat3 m;  // m[column][row], from row-major text
            for (int row = 0; row < 3; ++row)
                for (int col = 0; col < 3; ++col) m[col][row] = n[static_cast<std::size_t>(3 * row + col)];
            return fromMat3(m);
        }
        case ValueKind::AxisAngle: {
            const std::vector<double> n = parseNumbers(name, text, 4);
            const Vec3 axis{n[0], n[1], n[2]};
            if (axis == Vec3{0.0}) throw UsageError(name + ": the axis is the zero vector");
            return fromAxisAngle(axis, n[3] * radiansPerUnit);
        }
        case ValueKind::EulerAngles: return parseVec3(name, text) * radiansPerUnit;
        case ValueKind::PowerPath:
            if (const auto path = parsePowerPath(text)) return *path;
            throw UsageError(name + ": unknown path " + quotedForMessage(text) +
                             " (expected direct, short or long)");
        case ValueKind::EulerOrder:
            if (const auto convention = parseEulerOrderName(name, text)) return *convention;
            throw UsageError(name + ": unknown order " + quotedForMessage(text) +
                             " (expected one of XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ)");
        case ValueKind::SnippetLanguage:
            if (const auto language = parseSnippetLanguage(text)) return *language;
            throw UsageError(name + ": unknown language " + quotedForMessage(text) +
                             " (expected glm, eigen, scipy or threejs)");
        case ValueKind::PixelList: {
            // The pixels arrive joined by single spaces (parseRequest collects the tokens).
            std::vector<Vec2> pixels;
            std::size_t start = 0;
            while (start <= text.size()) {
                std::size_t end = text.find(' ', start);
                if (end == std::string_view::npos) end = text.size();
                const std::string point = name + " point " + std::to_string(pixels.size());
                const std::vector<double> n = parseNumbers(point, text.substr(start, end - start), 2);
                pixels.push_back({n[0], n[1]});
                start = end + 1;
            }
            return pixels;
        }
        case ValueKind::DragStyle:
            if (text == "arcball") return rotlab::DragStyle::Arcball;
            if (text == "trackball") return rotlab::DragStyle::Trackball;
            throw UsageError(name + ": unknown style " + quotedForMessage(text) +
                             " (expected arcball or trackball)");
        case ValueKind::AxisConstraint:
            if (text == "none") return rotlab::AxisConstraint::free();
            if (text == "x") return rotlab::AxisConstraint::fixed({1.0, 0.0, 0.0});
            if (text == "y") return rotlab::AxisConstraint::fixed({0.0, 1.0, 0.0});
            if (text == "z") return rotlab::AxisConstraint::fixed({0.0, 0.0, 1.0});
            if (text.find(',') == std::string_view::npos)
                throw UsageError(name + ": unknown axis " + quotedForMessage(text) +
                                 " (expected x, y, z or AX,AY,AZ)");
            return rotlab::AxisConstraint::fixed(parseVec3(name, text));  // zero: MathError
        case ValueKind::SplineScheme:
            if (const auto scheme = parseSplineScheme(text)) return *scheme;
            throw UsageError(name + ": unknown scheme " + quotedForMessage(text) +
                             " (expected slerp, catmull-rom or squad)");
        case ValueKind::SampleCount: {
            const double value = parseNumber(name, text);
            if (value != std::floor(value) || value < static_cast<double>(kMinSampleCount) ||
                value > static_cast<double>(kMaxSampleCount)) {
                throw UsageError(name + ": " + quotedForMessage(text) + " is not a whole number from " +
                                 std::to_string(kMinSampleCount) + " to " +
                                 std::to_string(kMaxSampleCount));
            }
            return static_cast<std::size_t>(value);
        }
        case ValueKind::Angle: return parseNumber(name, text) * radiansPerUnit;
        case ValueKind::File:
            if (text.empty()) throw UsageError(name + ": empty file name");
            return std::string(text);
        case ValueKind::KeysFormat: return std::string(toString(parseKeysFormatOption(name, text)));
        case ValueKind::Every: return parseEveryOption(name, text);
        case ValueKind::TimeList:
            if (text.empty() || text == "@") throw UsageError(name + ": expected times T1,T2,... or @FILE");
            return std::string(text);
    }
    throw UsageError(name + ": unsupported value kind");
}

// parseTypedValue, with the math core's refusals (not a rotation, zero axis, ...) reported
// under the argument's name.
Value parseValue(ValueKind kind, std::string_view name, std::string_view text, AngleUnit unit) {
    const std::string nameText(name);
    try {
        return parseTypedValue(kind, nameText, text, unit);
    } catch (const MathError& e) {
        throw UsageError(nameText + ": " + e.what());
    }
}

struct GlobalSwitch {
    std::string_view flag;
    std::string_view alias;  // another spelling ("-h"), or empty
    void (*apply)(Request&);
    std::string_view help;
};
const GlobalSwitch kGlobalSwitches[] = {
    {"--json", "", [](Request& r) { r.format = OutputFormat::Json; },
     "print one JSON object on stdout (numbers with 17 significant digits)"},
    {"--rad", "", [](Request& r) { r.unit = AngleUnit::Radians; },
     "angles in radians, for input and output alike (default: degrees)"},
    {"--help", "-h", [](Request& r) { r.help = true; }, "this help"},
};

const Option* findOption(const Subcommand& sub, std::string_view flag) {
    for (const Option& o : sub.options)
        if (o.flag == flag) return &o;
    return nullptr;
}

std::string optionUsage(const Option& o) {
    std::string text(o.flag);
    if (o.kind != ValueKind::Switch) text += " " + std::string(metavar(o.kind));
    const bool required = o.kind != ValueKind::Switch && o.defaultValue.empty() && !o.optional;
    return required ? text : "[" + text + "]";
}

// "Q" repeated → "Q0 Q1 ...".
std::string positionalUsage(const Positional& p) {
    const std::string name(p.name);
    return p.repeated ? name + "0 " + name + "1 ..." : name;
}

// "  NAME   text" rows with the first column padded to `width`.
std::string row(std::string_view first, std::string_view second, std::size_t width) {
    std::string out = "  " + std::string(first);
    out += std::string(width > first.size() ? width - first.size() : 0, ' ') + "  ";
    return out + std::string(second) + "\n";
}

}  // namespace

bool isGlobalSwitch(std::string_view token) {
    return std::ranges::any_of(kGlobalSwitches, [&](const GlobalSwitch& s) {
        return s.flag == token || (!s.alias.empty() && s.alias == token);
    });
}

Request parseRequest(const Subcommand& sub, std::span<const std::string> args) {
    Request request;
    const auto usage = [&] { return " (usage: " + usageLine(sub) + ")"; };
    std::vector<std::string> positionalTexts;
    std::map<std::string_view, std::string> optionTexts;  // flag → its text as given
    OptionTable table;
    table.valueAfterEquals = true;
    table.dashedValues = false;
    table.helpAnywhere = true;  // help wins over everything else on the line
    table.positional = [&](const std::string& value) { positionalTexts.push_back(value); };
    table.unknownOption = [&](const std::string& flag) {
        return "unknown flag " + quotedForMessage(flag) + " for 'calc " + std::string(sub.name) + "'" + usage();
    };
    table.missingValue = [&](const std::string& flag) {
        return flag + ": missing value " + std::string(metavar(findOption(sub, flag)->kind));
    };
    // The switches every subcommand takes may be given again (rotlab calc --json mul ... --json).
    for (const GlobalSwitch& global : kGlobalSwitches) {
        OptionRow& row = table.rows.emplace_back();
        row.flag = global.flag;
        if (!global.alias.empty()) row.aliases = {global.alias};
        row.apply = [&request, &global](const std::string&, const std::string&) { global.apply(request); };
        row.help = global.flag == "--help";
        row.repeatable = true;
    }
    for (const Option& o : sub.options) {  // each stores its text; it is parsed once --rad is known
        OptionRow& row = table.rows.emplace_back();
        row.flag = o.flag;
        row.takesValue = o.kind != ValueKind::Switch;
        row.takesList = o.kind == ValueKind::PixelList;
        row.apply = [&optionTexts, &o](const std::string&, const std::string& text) { optionTexts[o.flag] = text; };
    }
    parseOptions(table, std::vector<std::string>(args.begin(), args.end()));
    if (request.help) return request;
    // A repeated last positional takes zero or more values (the row's run checks how many).
    const bool repeatedLast = !sub.positionals.empty() && sub.positionals.back().repeated;
    const std::size_t fixed = sub.positionals.size() - (repeatedLast ? 1 : 0);
    if (positionalTexts.size() < fixed) {
        const Positional& missing = sub.positionals[positionalTexts.size()];
        throw UsageError("missing argument " + std::string(missing.name) + usage());
    }
    if (!repeatedLast && positionalTexts.size() > fixed) {
        throw UsageError("unexpected extra argument " +
                         quotedForMessage(positionalTexts[fixed]) + usage());
    }
    for (std::size_t i = 0; i < fixed; ++i) {
        const Positional& p = sub.positionals[i];
        request.inputs.set(p.name, parseValue(p.kind, p.name, positionalTexts[i], request.unit));
    }
    if (repeatedLast) {
        const Positional& p = sub.positionals.back();
        std::vector<Quat> values;
        for (std::size_t i = fixed; i < positionalTexts.size(); ++i) {
            const std::string name = std::string(p.name) + std::to_string(i - fixed);
            values.push_back(std::get<Quat>(parseValue(p.kind, name, positionalTexts[i], request.unit)));
        }
        request.inputs.set(p.name, std::move(values));
    }
    for (const Option& o : sub.options) {
        const auto given = optionTexts.find(o.flag);
        if (o.kind == ValueKind::Switch) {
            request.inputs.set(o.flag, given != optionTexts.end());
        } else if (given != optionTexts.end()) {
            request.inputs.set(o.flag, parseValue(o.kind, o.flag, given->second, request.unit));
        } else if (!o.defaultValue.empty()) {
            request.inputs.set(o.flag, parseValue(o.kind, o.flag, o.defaultValue, request.unit));
        } else if (!o.optional) {
            throw UsageError(std::string(o.flag) + ": missing (required)" + usage());
        }
    }
    return request;
}

std::string usageLine(const Subcommand& sub) {
    std::string line = "rotlab calc " + std::string(sub.name);
    for (const Positional& p : sub.positionals) line += " " + positionalUsage(p);
    for (const Option& o : sub.options) line += " " + optionUsage(o);
    return line + " [--json] [--rad]";
}

std::string helpText(const Subcommand& sub) {
    std::string out = "usage: " + usageLine(sub) + "\n  " + std::string(sub.summary) + "\n";
    std::size_t width = 0;
    for (const Positional& p : sub.positionals)
        width = std::max(width, positionalUsage(p).size() + 1 + metavar(p.kind).size());
    for (const Option& o : sub.options)
        width = std::max(width, o.flag.size() + 1 + metavar(o.kind).size());
    if (!sub.positionals.empty()) out += "\narguments:\n";
    for (const Positional& p : sub.positionals) {
        const std::string name = positionalUsage(p) + " " + std::string(metavar(p.kind));
        out += row(name, p.help, width);
    }
    out += "\noptions:\n";
    for (const Option& o : sub.options) {
        std::string help(o.help);
        if (!o.defaultValue.empty()) help += " (default " + std::string(o.defaultValue) + ")";
        if (o.kind != ValueKind::Switch && o.defaultValue.empty() && !o.optional) help += " (required)";
        out += row(std::string(o.flag) + " " + std::string(metavar(o.kind)), help, width);
    }
    for (const GlobalSwitch& s : kGlobalSwitches) out += row(s.flag, s.help, width);
    out += "\noutput (--json keys:";
    for (std::string_view key : sub.outputKeys) out += " " + std::string(key);
    out += ")\n" + std::string(sub.outputHelp) + "\n";
    return out;
}

std::string overviewHelp(std::span<const Subcommand> subs) {
    std::string out =
        "usage: rotlab calc SUBCOMMAND ARGS... [--json] [--rad]\n"
        "  The calculator over rotlab's math core. Quaternions are W,X,Y,Z; vectors X,Y,Z;\n"
        "  angles in degrees, or radians for input and output alike with --rad. Negative\n"
        "  numbers are values, not flags: rotlab calc inv -1,0,0,0.\n"
        "  rotlab calc SUBCOMMAND --help describes one subcommand and its output.\n\n"
        "subcommands:\n";
    std::size_t width = 0;
    for (const Subcommand& s : subs) width = std::max(width, s.name.size());
    for (const Subcommand& s : subs) out += row(s.name, s.summary, width);
    out += "\noptions of every subcommand:\n";
    for (const GlobalSwitch& s : kGlobalSwitches) out += row(s.flag, s.help, width);
    out +=
        "\n--json keys (where they apply): quat [w,x,y,z], vector, matrix (row-major 3x3), det,\n"
        "orthogonality_error, axis (null: no axis), angle, euler [a1,a2,a3], order, gimbal_lock,\n"
        "translation, v0, v1, residual_angle, samples [{t, quat, omega, omega_dot,\n"
        "angular_acceleration}].\n";
    return out;
}

}  // namespace rotlab::app::calc
