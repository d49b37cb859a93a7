#include "app/keys_csv.h"

#include "app/bounded_read.h"
#include "app/cli_args.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace rotlab::app {
namespace {

std::string numberText(double value, const char* format = "%.6g") {
    char buf[40];
    std::snprintf(buf, sizeof buf, format, value);
    return buf;
}

// The line's text without a trailing '\r' and without surrounding blanks.
std::string_view cleaned(std::string_view line) {
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    while (!line.empty() && (line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
    return line;
}

// "T, W,x,Y,z" → "t,w,x,y,z": lower case, blanks removed.
std::string normalizedHeader(std::string_view line) {
    std::string out;
    for (char c : line)
        if (c != ' ' && c != '\t') out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

// The number of columns a header row declares, or 0 when the line is not a header.
std::size_t headerColumns(std::string_view line) {
    const std::string h = normalizedHeader(line);
    if (h == "w,x,y,z") return 4;
    if (h == "t,w,x,y,z" || h == "time,w,x,y,z") return 5;
    return 0;
}

}  // namespace

KeysCsv parseKeysCsv(std::string_view text, std::string_view source, const KeysCsvOptions& options) {
    text = withoutUtf8Bom(text);
    KeysCsv out;
    const std::string src(source);
    std::size_t columns = 0;  // 4 or 5 once known
    const double radiansToDegrees = 180.0 / std::numbers::pi;
    int lineNumber = 0;
    for (std::size_t start = 0; start <= text.size();) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        const std::string_view line = cleaned(text.substr(start, end - start));
        start = end + 1;
        ++lineNumber;
        if (line.empty() || line.front() == '#') continue;
        const std::string where = src + ":" + std::to_string(lineNumber);
        if (columns != 0 && out.samples.size() == options.maxRows) {
            // A file past the limit can never be accepted: stop at its first row too many.
            throw UsageError(where + ": more than " + std::to_string(options.maxRows) +
                             " samples (a spline or a state takes at most " +
                             std::to_string(options.maxRows) + " keys)");
        }
        if (columns == 0) {
            // The first row: a header, or data whose column count decides.
            if (const std::size_t declared = headerColumns(line)) {
                columns = declared;
                out.hasTime = declared == 5;
                continue;
            }
            if (std::isalpha(static_cast<unsigned char>(line.front()))) {
                throw UsageError(where + ": unknown header " + quotedForMessage(line) +
                                 " (expected w,x,y,z or t,w,x,y,z)");
            }
            const std::size_t count = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
            if (count != 4 && count != 5) {
                throw UsageError(where + ": expected 4 columns (w,x,y,z) or 5 (t,w,x,y,z), got " +
                                 std::to_string(count));
            }
            columns = count;
            out.hasTime = count == 5;
        }
        const std::vector<double> v = parseNumbers(where, line, columns);  // throws "FILE:LINE: ..."
        const std::size_t first = columns == 5 ? 1 : 0;
        const Quat raw{v[first], v[first + 1], v[first + 2], v[first + 3]};
        if (raw == Quat{0.0, 0.0, 0.0, 0.0})
            throw UsageError(where + ": the zero quaternion is not a rotation");
        KeySample sample;
        sample.line = lineNumber;
        sample.t = columns == 5 ? v[0] : static_cast<double>(out.samples.size());
        Quat q;
        try {
            q = normalize(raw);
        } catch (const MathError& e) {
            throw UsageError(where + ": " + e.what());
        }
        const double n = norm(raw);
        if (!(std::abs(n - 1.0) <= kNonUnitTolerance))
            out.warnings.push_back(where + ": not a unit quaternion (|q| = " + numberText(n, "%.9g") +
                                   "), normalized");
        if (!out.samples.empty()) {
            const KeySample& before = out.samples.back();
            const std::string previous = "line " + std::to_string(before.line);
            if (columns == 5 && !(sample.t > before.t)) {
                throw UsageError(where + ": t = " + numberText(sample.t, "%.17g") +
                                 " is not after the t of " + previous + " (" +
                                 numberText(before.t, "%.17g") + ")");
            }
            const double d = dot(before.q, q);
            if (d < 0.0) {
                if (options.fixSignFlips) {
                    q = -q;
                    out.warnings.push_back(where + ": sign flip from " + previous + " (dot " +
                                           numberText(d) + "): fixed, row negated");
                } else {
                    out.warnings.push_back(where + ": sign flip from " + previous + " (dot " +
                                           numberText(d) +
                                           " < 0: q -> -q, the same rotation; --fix-flips negates it)");
                }
            }
            const double jump = angleBetween(before.q, q);
            if (jump > options.maxJumpRadians) {
                out.warnings.push_back(where + ": jump of " + numberText(jump * radiansToDegrees) +
                                       " deg from " + previous + " (more than " +
                                       numberText(options.maxJumpRadians * radiansToDegrees) + " deg)");
            }
        }
        sample.q = q;
        out.samples.push_back(sample);
    }
    if (out.samples.empty()) throw UsageError(src + ": no samples (expected rows w,x,y,z or t,w,x,y,z)");
    return out;
}

void loadKeysIntoState(const std::string& path, const KeysCsvOptions& options, ui::AppState& state) {
    const KeysCsv csv = readKeysCsv(path, options);
    if (csv.samples.size() < ui::kMinKeys || csv.samples.size() > ui::kMaxKeys) {
        throw UsageError(quotedForMessage(path) + ": " + std::to_string(csv.samples.size()) +
                         (csv.samples.size() == 1 ? " sample" : " samples") + "; a state holds " +
                         std::to_string(ui::kMinKeys) + " to " + std::to_string(ui::kMaxKeys) + " keys");
    }
    for (const std::string& warning : csv.warnings) {
        std::fprintf(stderr, "rotlab: warning: %s\n", escapedForTerminal(warning).c_str());
    }
    state.keys.clear();
    for (const KeySample& sample : csv.samples) state.keys.push_back(Rbt::fromRotation(sample.q));
    state.drag.reset();
    state.time = std::clamp(state.time, 0.0, static_cast<double>(state.keys.size() - 1));
    state.selectedKey = std::min(state.selectedKey, state.keys.size() - 1);
    state.snippet.key = std::min(state.snippet.key, state.keys.size() - 1);
}

KeysCsv readKeysCsv(const std::string& path, const KeysCsvOptions& options) {
    const std::string name = quotedForMessage(path);
    const std::string text = readFileBounded(path, kMaxKeyFileBytes, "key file " + name, "a key file");
    return parseKeysCsv(text, name.substr(1, name.size() - 2), options);  // control characters escaped
}

}  // namespace rotlab::app
