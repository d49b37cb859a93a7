#include "app/cli_args.h"

#include "math/euler.h"

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cmath>
#include <numbers>
#include <string>
#include <system_error>

namespace rotlab::app {
namespace {

std::string_view trimmed(std::string_view text) {
    const auto isSpace = [](char c) { return c == ' ' || c == '\t'; };
    while (!text.empty() && isSpace(text.front())) text.remove_prefix(1);
    while (!text.empty() && isSpace(text.back())) text.remove_suffix(1);
    return text;
}

// One number: the whole of `item` must be a decimal floating-point literal (a leading '+' is
// allowed), and finite. `what` says where it sits, e.g. "Q1 (item 2 of 4)".
double parseFinite(const std::string& what, std::string_view item) {
    std::string_view digits = trimmed(item);
    if (digits.empty()) throw UsageError(what + ": empty, expected a number");
    // from_chars takes a '-' but not a '+'; allow one '+' and no second sign after it.
    if (digits.starts_with('+') && digits.size() > 1 && digits[1] != '-') digits.remove_prefix(1);
    double value = 0.0;
    const char* end = digits.data() + digits.size();
#if defined(__cpp_lib_to_chars)
    const auto [stop, error] = std::from_chars(digits.data(), end, value);
#else
    // libc++ 14 (emscripten's, the web build) has no floating-point from_chars: strtod in the
    // C locale, with from_chars's rules kept (no hex, no inf/nan words, no leading space).
    const std::string copy(digits);
    const bool plainDecimal =
        copy.find_first_not_of("0123456789+-.eE") == std::string::npos && !copy.empty();
    errno = 0;
    char* parsedEnd = nullptr;
    value = plainDecimal ? std::strtod(copy.c_str(), &parsedEnd) : 0.0;
    const char* stop = plainDecimal ? digits.data() + (parsedEnd - copy.c_str()) : digits.data();
    const std::errc error = !plainDecimal || stop == digits.data() ? std::errc::invalid_argument
                            : errno == ERANGE && std::isinf(value) ? std::errc::result_out_of_range
                                                                   : std::errc{};
#endif
    if (error == std::errc::result_out_of_range)
        throw UsageError(what + ": " + quotedForMessage(item) + " is out of the range of a double");
    if (error != std::errc{} || stop != end)
        throw UsageError(what + ": " + quotedForMessage(item) + " is not a number");
    if (!std::isfinite(value))
        throw UsageError(what + ": " + quotedForMessage(item) + " is not finite, expected a finite number");
    return value;
}

}  // namespace

std::string quotedForMessage(std::string_view text) {
    std::string out = "'";
    for (char c : text) out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
    return out + "'";
}

std::vector<double> parseNumbers(std::string_view name, std::string_view text, std::size_t count) {
    std::vector<std::string_view> items;
    for (std::size_t start = 0;;) {
        const std::size_t comma = text.find(',', start);
        items.push_back(text.substr(start, comma == std::string_view::npos ? comma : comma - start));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    if (trimmed(text).empty()) items.clear();
    if (items.size() != count) {
        throw UsageError(std::string(name) + ": expected " + std::to_string(count) +
                         " comma-separated number" + (count == 1 ? "" : "s") + ", got " +
                         std::to_string(items.size()) + " in " + quotedForMessage(text));
    }
    std::vector<double> values;
    values.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        const std::string what =
            count == 1 ? std::string(name)
                       : std::string(name) + " (item " + std::to_string(i + 1) + " of " +
                             std::to_string(count) + ")";
        values.push_back(parseFinite(what, items[i]));
    }
    return values;
}

double parseNumber(std::string_view name, std::string_view text) {
    return parseNumbers(name, text, 1)[0];
}

Quat parseQuat(std::string_view name, std::string_view text) {
    const std::vector<double> v = parseNumbers(name, text, 4);
    const Quat q{v[0], v[1], v[2], v[3]};
    if (q == Quat{0.0, 0.0, 0.0, 0.0})
        throw UsageError(std::string(name) + ": the zero quaternion is not a rotation");
    return q;
}

Vec3 parseVec3(std::string_view name, std::string_view text) {
    const std::vector<double> v = parseNumbers(name, text, 3);
    return {v[0], v[1], v[2]};
}

Quat parseRotation(std::string_view name, std::string_view text) {
    constexpr std::string_view kAxisAngle = "aa:";
    constexpr std::string_view kEuler = "euler:";
    constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
    if (text.starts_with(kAxisAngle)) {
        const std::vector<double> v = parseNumbers(name, text.substr(kAxisAngle.size()), 4);
        const Vec3 axis{v[0], v[1], v[2]};
        if (axis == Vec3{0.0})
            throw UsageError(std::string(name) + ": the axis is the zero vector");
        return normalize(fromAxisAngle(axis, v[3] * kRadiansPerDegree));
    }
    if (text.starts_with(kEuler)) {
        const Vec3 angles = parseVec3(name, text.substr(kEuler.size()));
        return normalize(fromEuler(angles * kRadiansPerDegree, EulerOrder::XYZ));
    }
    try {
        return normalize(parseQuat(name, text));
    } catch (const MathError& e) {
        throw UsageError(std::string(name) + ": " + e.what());
    }
}

}  // namespace rotlab::app
