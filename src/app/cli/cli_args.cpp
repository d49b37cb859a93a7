#include "app/cli/cli_args.h"

#include "math/euler.h"

#include <cerrno>
#include <charconv>
#include <cstdint>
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

}  // namespace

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


std::string escapedForTerminal(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    const auto escape = [&](unsigned char byte) {
        static constexpr char kHex[] = "0123456789abcdef";
        out += "\\x";
        out += kHex[byte >> 4];
        out += kHex[byte & 0xf];
    };
    const auto byteAt = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    for (std::size_t i = 0; i < text.size();) {
        const unsigned char lead = byteAt(i);
        if (lead < 0x80) {
            if (lead < 0x20 || lead == 0x7f) escape(lead);
            else out += static_cast<char>(lead);
            ++i;
            continue;
        }
        // A well-formed UTF-8 sequence (RFC 3629: no overlongs, no surrogates, ≤ U+10FFFF).
        std::size_t length = lead >= 0xc2 && lead <= 0xdf ? 2 : lead >= 0xe0 && lead <= 0xef ? 3
                             : lead >= 0xf0 && lead <= 0xf4 ? 4 : 0;
        std::uint32_t code = lead & (length == 2 ? 0x1f : length == 3 ? 0x0f : 0x07);
        for (std::size_t k = 1; k < length; ++k) {
            if (i + k >= text.size() || (byteAt(i + k) & 0xc0) != 0x80) {
                length = 0;
                break;
            }
            code = (code << 6) | (byteAt(i + k) & 0x3f);
        }
        const bool wellFormed = length != 0 && !(length == 3 && (code < 0x800 || (code >= 0xd800 && code <= 0xdfff))) &&
                                !(length == 4 && (code < 0x10000 || code > 0x10ffff));
        if (!wellFormed) {
            escape(lead);
            ++i;
            continue;
        }
        const bool c1Control = code >= 0x80 && code <= 0x9f;
        for (std::size_t k = 0; k < length; ++k) {
            if (c1Control) escape(byteAt(i + k));
            else out += text[i + k];
        }
        i += length;
    }
    return out;
}

std::size_t firstMalformedUtf8(std::string_view s) {
    std::size_t i = 0;
    while (i < s.size()) {
        const auto c = static_cast<unsigned char>(s[i]);
        std::size_t extra = 0;
        unsigned long codepoint = 0;
        if (c < 0x80) {
            ++i;
            continue;
        } else if (c >= 0xC2 && c <= 0xDF) {
            extra = 1, codepoint = c & 0x1Fu;
        } else if (c >= 0xE0 && c <= 0xEF) {
            extra = 2, codepoint = c & 0x0Fu;
        } else if (c >= 0xF0 && c <= 0xF4) {
            extra = 3, codepoint = c & 0x07u;
        } else {
            return i;
        }
        if (s.size() - i <= extra) return i;  // the sequence runs past the end
        for (std::size_t k = 1; k <= extra; ++k) {
            const auto next = static_cast<unsigned char>(s[i + k]);
            if ((next & 0xC0u) != 0x80u) return i;
            codepoint = (codepoint << 6) | (next & 0x3Fu);
        }
        const unsigned long minimum = extra == 1 ? 0x80 : extra == 2 ? 0x800 : 0x10000;
        if (codepoint < minimum || codepoint > 0x10FFFF || (codepoint >= 0xD800 && codepoint <= 0xDFFF)) {
            return i;
        }
        i += extra + 1;
    }
    return s.size();
}

bool isWellFormedUtf8(std::string_view text) { return firstMalformedUtf8(text) == text.size(); }

void requireUtf8(std::string_view name, std::string_view text) {
    const std::size_t bad = firstMalformedUtf8(text);
    if (bad == text.size()) return;
    static constexpr char kHex[] = "0123456789abcdef";
    const auto byte = static_cast<unsigned char>(text[bad]);
    throw UsageError(std::string(name) + ": not valid UTF-8 (byte 0x" + kHex[byte >> 4] + kHex[byte & 0xf] +
                     " at offset " + std::to_string(bad) + ")");
}

std::string quotedForMessage(std::string_view text) {
    return "'" + escapedForTerminal(text) + "'";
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

std::optional<EulerConvention> parseEulerOrderName(std::string_view name, std::string_view text) {
    if (const auto convention = parseEulerSequence(text)) return convention;
    if (parseEulerOrder(text))  // an order in mixed case: neither intrinsic nor extrinsic
        throw UsageError(std::string(name) + ": " + quotedForMessage(text) +
                         " mixes upper and lower case (as in SciPy: XYZ intrinsic, xyz extrinsic)");
    return std::nullopt;
}

// "euler:[ORDER:]A1,A2,A3" or "euler-ext:[ORDER:]A1,A2,A3", after the prefix; ORDER defaults
// to XYZ. With "euler:" the order's case picks the frame (lower case extrinsic); "euler-ext:"
// is extrinsic in either case. Degrees.
static Quat parseEulerRotation(std::string_view name, std::string_view text, EulerFrame frame) {
    EulerConvention convention{EulerOrder::XYZ, frame};
    if (const std::size_t colon = text.find(':'); colon != std::string_view::npos) {
        const auto named = parseEulerOrderName(name, text.substr(0, colon));
        if (!named)
            throw UsageError(std::string(name) + ": unknown Euler order " +
                             quotedForMessage(text.substr(0, colon)) +
                             " (expected XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ)");
        convention.order = named->order;
        if (named->frame == EulerFrame::Extrinsic) convention.frame = EulerFrame::Extrinsic;
        text = text.substr(colon + 1);
    }
    const Vec3 angles = parseVec3(name, text);
    return normalize(fromEuler(angles * (std::numbers::pi / 180.0), convention));
}

Quat parseRotation(std::string_view name, std::string_view text) {
    constexpr std::string_view kAxisAngle = "aa:";
    constexpr std::string_view kEuler = "euler:";
    constexpr std::string_view kEulerExtrinsic = "euler-ext:";
    constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
    if (text.starts_with(kAxisAngle)) {
        const std::vector<double> v = parseNumbers(name, text.substr(kAxisAngle.size()), 4);
        const Vec3 axis{v[0], v[1], v[2]};
        if (axis == Vec3{0.0})
            throw UsageError(std::string(name) + ": the axis is the zero vector");
        return normalize(fromAxisAngle(axis, v[3] * kRadiansPerDegree));
    }
    if (text.starts_with(kEuler))
        return parseEulerRotation(name, text.substr(kEuler.size()), EulerFrame::Intrinsic);
    if (text.starts_with(kEulerExtrinsic))
        return parseEulerRotation(name, text.substr(kEulerExtrinsic.size()), EulerFrame::Extrinsic);
    try {
        return normalize(parseQuat(name, text));
    } catch (const MathError& e) {
        throw UsageError(std::string(name) + ": " + e.what());
    }
}

}  // namespace rotlab::app
