#include "app/calc/calc_output.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <type_traits>
#include <variant>

namespace rotlab::app::calc {
namespace {

using Numbers = std::vector<double>;
using MatrixRows = std::array<std::array<double, 3>, 3>;
struct Null {};
// Samples already in output units: per row t, w, x, y, z, omega, omega_dot,
// angular_acceleration.
struct SampleRows {
    std::vector<std::array<double, 8>> rows;
    std::string speedUnit;  // "deg" or "rad", for the text's header
    std::string timeUnit;   // "s" (a recording's times) or "unit t"
};

// One printed member: its JSON key, its text label and its value, already in output units.
struct Field {
    std::string_view key;
    std::string label;
    std::variant<Null, bool, double, std::string, Numbers, MatrixRows, SampleRows> value;
};

Numbers numbers(const Vec3& v) { return {v.x, v.y, v.z}; }

// The fields of `r` in CalcResult's order; the one place that maps members to keys.
std::vector<Field> fieldsOf(const CalcResult& r, AngleUnit unit) {
    const bool degrees = unit == AngleUnit::Degrees;
    const double perRadian = degrees ? 180.0 / std::numbers::pi : 1.0;
    const std::string unitName = degrees ? " (deg)" : " (rad)";
    std::vector<Field> f;
    if (r.quat) f.push_back({"quat", "quat [w, x, y, z]", Numbers{r.quat->w, r.quat->x, r.quat->y, r.quat->z}});
    if (r.vector) f.push_back({"vector", "vector", numbers(*r.vector)});
    if (r.matrix) {
        MatrixRows rows{};
        for (int row = 0; row < 3; ++row)
            for (int col = 0; col < 3; ++col) rows[row][col] = (*r.matrix)[col][row];
        f.push_back({"matrix", "matrix (rows)", rows});
    }
    if (r.det) f.push_back({"det", "det", *r.det});
    if (r.orthogonalityError)
        f.push_back({"orthogonality_error", "|MtM - I|_F", *r.orthogonalityError});
    if (r.axis) {
        if (*r.axis) f.push_back({"axis", "axis", numbers(**r.axis)});
        else f.push_back({"axis", "axis", Null{}});
    }
    if (r.angle) f.push_back({"angle", "angle" + unitName, *r.angle * perRadian});
    if (r.euler) f.push_back({"euler", "euler [a1, a2, a3]" + unitName, numbers(*r.euler * perRadian)});
    if (r.order) f.push_back({"order", "order", std::string(toString(*r.order))});
    if (r.extrinsic) f.push_back({"extrinsic", "extrinsic", *r.extrinsic});
    if (r.gimbalLock) f.push_back({"gimbal_lock", "gimbal lock", *r.gimbalLock});
    if (r.translation) f.push_back({"translation", "translation", numbers(*r.translation)});
    if (r.v0) f.push_back({"v0", "v0 (eye coords)", numbers(*r.v0)});
    if (r.v1) f.push_back({"v1", "v1 (eye coords)", numbers(*r.v1)});
    if (r.residualAngle)
        f.push_back({"residual_angle", "residual angle about v0" + unitName, *r.residualAngle * perRadian});
    if (r.samples) {
        SampleRows rows{{}, degrees ? "deg" : "rad", r.samplesInSeconds ? "s" : "unit t"};
        for (const MotionSample& s : *r.samples)
            rows.rows.push_back({s.t, s.quat.w, s.quat.x, s.quat.y, s.quat.z, s.omega * perRadian,
                                 s.omegaDot * perRadian, s.angularAcceleration * perRadian});
        f.push_back({"samples", "samples", rows});
    }
    if (r.snippet) f.push_back({"snippet", "snippet", *r.snippet});
    return f;
}

std::string joined(const Numbers& values, std::string_view separator) {
    std::string out;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i > 0) out += separator;
        out += formatNumber(values[i]);
    }
    return out;
}

// A number for reading: formatNumber, but a negative zero reads as 0 (JSON keeps -0).
std::string textNumber(double d) { return formatNumber(d == 0.0 ? 0.0 : d); }

// The JSON text of one value: numbers %.17g, arrays flat, the matrix nested.
struct JsonValue {
    std::string operator()(Null) const { return "null"; }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(double d) const { return formatNumber(d); }
    std::string operator()(const std::string& s) const {
        std::string out = "\"";
        for (const char c : s) {
            if (c == '"' || c == '\\') out += std::string("\\") + c;
            else if (c == '\n') out += "\\n";
            else if (static_cast<unsigned char>(c) < 0x20) {
                char u[8];
                std::snprintf(u, sizeof u, "\\u%04x", c);
                out += u;
            } else out += c;
        }
        return out + "\"";
    }
    std::string operator()(const Numbers& n) const { return "[" + joined(n, ",") + "]"; }
    std::string operator()(const MatrixRows& m) const {
        std::string out = "[";
        for (std::size_t row = 0; row < 3; ++row)
            out += (row > 0 ? "," : "") + (*this)(Numbers(m[row].begin(), m[row].end()));
        return out + "]";
    }
    std::string operator()(const SampleRows& samples) const {
        std::string out = "[";
        for (std::size_t i = 0; i < samples.rows.size(); ++i) {
            const auto& s = samples.rows[i];
            out += (i > 0 ? ", " : "") + std::string("{\"t\": ") + formatNumber(s[0]) + ", \"quat\": [" +
                   joined({s[1], s[2], s[3], s[4]}, ",") + "], \"omega\": " + formatNumber(s[5]) +
                   ", \"omega_dot\": " + formatNumber(s[6]) +
                   ", \"angular_acceleration\": " + formatNumber(s[7]) + "}";
        }
        return out + "]";
    }
};

// The text of one value; `indent` starts continuation lines (the matrix's second and third
// row), whose numbers are right-aligned in columns.
struct TextValue {
    std::string indent;
    std::string operator()(Null) const { return "none (the identity: theta = 0 has no axis)"; }
    std::string operator()(bool b) const { return b ? "yes" : "no"; }
    std::string operator()(double d) const { return textNumber(d); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const Numbers& n) const { return formatList(n); }
    std::string operator()(const MatrixRows& m) const {
        std::size_t width = 0;
        for (const auto& r : m)
            for (double d : r) width = std::max(width, textNumber(d).size());
        std::string out;
        for (std::size_t row = 0; row < 3; ++row) {
            out += row > 0 ? "\n" + indent + "[" : "[";
            for (std::size_t col = 0; col < 3; ++col) {
                const std::string text = textNumber(m[row][col]);
                out += std::string(width - text.size(), ' ') + text + (col < 2 ? ", " : "]");
            }
        }
        return out;
    }
    // A header line, then one row per sample: t, quat [w, x, y, z], omega, omega_dot,
    // angular_acceleration.
    std::string operator()(const SampleRows& samples) const {
        std::string out = "t, quat [w, x, y, z], omega (" + samples.speedUnit + "/" + samples.timeUnit +
                          "), omega_dot (" + samples.speedUnit + "/" + samples.timeUnit +
                          "^2), angular_acceleration (" + samples.speedUnit + "/" + samples.timeUnit + "^2)";
        for (const auto& s : samples.rows) {
            out += "\n" + indent + textNumber(s[0]) + ", " + formatList({s[1], s[2], s[3], s[4]}) + ", " +
                   textNumber(s[5]) + ", " + textNumber(s[6]) + ", " + textNumber(s[7]);
        }
        return out;
    }
};

}  // namespace

std::string formatNumber(double value) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    return buffer;
}

std::string formatList(const std::vector<double>& values) {
    std::string out = "[";
    for (std::size_t i = 0; i < values.size(); ++i) out += (i > 0 ? ", " : "") + textNumber(values[i]);
    return out + "]";
}

bool isFinite(const CalcResult& result) {
    const auto finite = [](const auto& value) {
        using T = std::decay_t<decltype(value)>;
        if constexpr (std::is_same_v<T, double>) {
            return std::isfinite(value);
        } else if constexpr (std::is_same_v<T, Numbers>) {
            return std::all_of(value.begin(), value.end(), [](double d) { return std::isfinite(d); });
        } else if constexpr (std::is_same_v<T, SampleRows>) {
            return std::all_of(value.rows.begin(), value.rows.end(), [](const std::array<double, 8>& row) {
                return std::all_of(row.begin(), row.end(), [](double d) { return std::isfinite(d); });
            });
        } else if constexpr (std::is_same_v<T, MatrixRows>) {
            return std::all_of(value.begin(), value.end(), [](const std::array<double, 3>& row) {
                return std::all_of(row.begin(), row.end(), [](double d) { return std::isfinite(d); });
            });
        } else {
            return true;  // null, bool, string
        }
    };
    for (const Field& f : fieldsOf(result, AngleUnit::Radians))
        if (!std::visit(finite, f.value)) return false;
    return true;
}

std::vector<std::string_view> jsonKeys(const CalcResult& result) {
    std::vector<std::string_view> keys;
    for (const Field& f : fieldsOf(result, AngleUnit::Radians)) keys.push_back(f.key);
    return keys;
}

std::string formatText(const CalcResult& result, AngleUnit unit) {
    if (result.snippet) return *result.snippet;  // code to paste: nothing around it
    const std::vector<Field> fields = fieldsOf(result, unit);
    std::size_t width = 0;
    for (const Field& f : fields) width = std::max(width, f.label.size());
    std::string out;
    for (const Field& f : fields) {
        const std::string label = f.label + ":" + std::string(width - f.label.size() + 1, ' ');
        out += label + std::visit(TextValue{std::string(label.size(), ' ')}, f.value) + "\n";
    }
    for (const std::string& note : result.notes) out += note + "\n";
    return out;
}

std::string formatJson(const CalcResult& result, AngleUnit unit) {
    std::string out = "{";
    bool first = true;
    for (const Field& f : fieldsOf(result, unit)) {
        out += (first ? "\"" : ", \"") + std::string(f.key) + "\": " + std::visit(JsonValue{}, f.value);
        first = false;
    }
    return out + "}\n";
}

}  // namespace rotlab::app::calc
