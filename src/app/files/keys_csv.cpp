// The key files' row reader: every row through the layout keys_layout.h decided (its
// numbers, its checks, the sign-flip fix, thinning), the warnings summarized a line per kind,
// and the rows brought into a state.
#include "app/files/keys_csv.h"

#include "app/cli/cli_args.h"
#include "app/files/bounded_read.h"
#include "app/files/keys_layout.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace rotlab::app {
namespace {

using keyfile::blankFields;
using keyfile::splitBlanks;
using keyfile::splitCommas;
using keyfile::trimmedView;

std::string numberText(double value, const char* format = "%.6g") {
    char buf[40];
    std::snprintf(buf, sizeof buf, format, value);
    return buf;
}

// The line's text without a trailing '\r' and without surrounding blanks.
std::string_view cleaned(std::string_view line) {
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return trimmedView(line);
}

// A number; `what` is built only for the message of a bad one.
template <class What>
double number(std::string_view item, const What& what) {
#if defined(__cpp_lib_to_chars)
    const std::string_view digits = trimmedView(item);
    double value = 0.0;
    const auto [stop, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error == std::errc{} && stop == digits.data() + digits.size() && !digits.empty() && std::isfinite(value))
        return value;
#endif
    return parseFinite(what(), item);  // the message (or, without from_chars, the value)
}

// Half a unit of the last printed decimal of a number's text ("0.6583" → 5e-5, "1.5e-3" →
// 5e-5); 0 for a number without a decimal point ("1", "1e200"), which is taken as exact.
double halfPrintedUnit(std::string_view item) {
    item = trimmedView(item);
    const std::size_t dot = item.find('.');
    if (dot == std::string_view::npos) return 0.0;
    std::size_t e = item.find_first_of("eE", dot);
    const std::size_t fractionEnd = e == std::string_view::npos ? item.size() : e;
    int exponent = 0;
    if (e != std::string_view::npos) {
        std::string_view x = item.substr(e + 1);
        if (x.starts_with('+')) x.remove_prefix(1);
        std::from_chars(x.data(), x.data() + x.size(), exponent);
    }
    const int decimals = static_cast<int>(fractionEnd - dot - 1) - exponent;
    return 0.5 * std::pow(10.0, -decimals);
}

struct WarningGroup {
    std::string first;
    std::size_t count = 0;
    std::vector<int> moreLines;  // the first few lines after the first
};
constexpr std::size_t kLinesListed = 5;

class KeysParser {
public:
    KeysParser(std::string_view source, const KeysCsvOptions& options) : src_(source), options_(options) {
        out_.format = options.format == KeysFormat::Auto ? KeysFormat::Csv : options.format;
    }

    void line(std::string_view raw) {
        ++lineNumber_;
        const std::string_view text = cleaned(raw);
        if (text.empty()) return;
        if (!layout_) {
            if (text.front() == '#') {
                if (auto header = keyfile::commentHeaderLayout(text, options_.format, src_, lineNumber_))
                    setLayout(std::move(*header));
                return;
            }
            setLayout(keyfile::firstLineLayout(text, options_.format, src_, lineNumber_));
            if (layout_->headerLine == lineNumber_) return;
        } else if (text.front() == '#') {
            return;
        }
        row(text);
    }

    KeysCsv finish() {
        if (pending_) keep(*pending_, pending_->line);
        // Without a time column the rows' indices are the times; thinned, they are uneven.
        if (layout_ && layout_->time < 0) out_.hasTime = options_.every > 1;
        if (out_.samples.empty())
            throw UsageError(src_ + ": no samples (expected rows w,x,y,z or t,w,x,y,z, TUM or KITTI rows)");
        for (std::size_t k = 0; k < kKinds; ++k) {
            const WarningGroup& g = groups_[order_[k]];
            if (k >= kinds_) break;
            std::string w = g.first;
            if (g.count > 1) {
                w += "; " + std::to_string(g.count - 1) + " more like it (line" + (g.count > 2 ? "s " : " ");
                for (std::size_t i = 0; i < g.moreLines.size(); ++i)
                    w += (i ? ", " : "") + std::to_string(g.moreLines[i]);
                if (g.count - 1 > g.moreLines.size()) w += ", ...";
                w += ")";
            }
            out_.warnings.push_back(std::move(w));
        }
        return std::move(out_);
    }

private:
    enum Kind { NonUnit, SignFlip, Jump, RepeatedTime, kKinds };

    std::string where() const { return src_ + ":" + std::to_string(lineNumber_); }

    void setLayout(keyfile::Layout layout) {
        out_.format = layout.format;
        out_.hasTime = layout.time >= 0;
        out_.hasTranslation = layout.t[0] >= 0;
        layout_ = std::move(layout);
    }

    void warn(Kind kind, int line, const std::function<std::string()>& message) {
        WarningGroup& g = groups_[kind];
        if (g.count == 0) {
            g.first = message();
            order_[kinds_++] = kind;
        } else if (g.moreLines.size() < kLinesListed) {
            g.moreLines.push_back(line);
        }
        ++g.count;
    }

    void row(std::string_view text) {
        const keyfile::Layout& L = *layout_;
        if (L.blankSeparated) splitBlanks(text, fields_);
        else splitCommas(text, fields_);
        if (fields_.size() != L.fields) {
            std::string message = where() + ": expected " + L.describe + ", got " + std::to_string(fields_.size());
            if (L.blankSeparated && text.find(',') != std::string_view::npos)
                message += ": the line is separated by commas (a CSV: --keys-format csv, or auto, reads it)";
            else if (!L.blankSeparated && fields_.size() == 1 && blankFields(text) > 1)
                message += ": the line's numbers are separated by blanks, not commas";
            else
                message += " in " + quotedForMessage(text);
            throw UsageError(message);
        }
        const auto at = [&](int index, std::string_view column) {
            return number(fields_[static_cast<std::size_t>(index)], [&] {
                if (layout_->byColumnName) return where() + " (column " + std::string(column) + ")";
                return where() + " (item " + std::to_string(index + 1) + " of " + std::to_string(L.fields) + ")";
            });
        };
        KeySample sample;
        sample.line = lineNumber_;
        Quat raw;
        double tolerance = kNonUnitTolerance;
        if (L.kitti) {
            Mat3 m;  // m[column][row], from row-major [R | t]
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) m[c][r] = at(4 * r + c, "");
            try {
                raw = fromMat3(m);
            } catch (const MathError& e) {
                throw UsageError(where() + ": R is not a rotation (" + e.what() + ")");
            }
        } else {
            static constexpr std::string_view kNames[4] = {"w", "x", "y", "z"};
            double h2 = 0.0;
            double v[4];
            for (std::size_t k = 0; k < 4; ++k) {
                v[k] = at(L.q[k], kNames[k]);
                const double h = halfPrintedUnit(fields_[static_cast<std::size_t>(L.q[k])]);
                h2 += h * h;
            }
            raw = Quat{v[0], v[1], v[2], v[3]};
            // The rounding of the printed digits moves |q| by at most sqrt(Σ h_i²) (a hair more
            // for the arithmetic).
            tolerance = std::max(kNonUnitTolerance, std::sqrt(h2) * (1.0 + 1e-9));
        }
        if (L.t[0] >= 0) sample.translation = {at(L.t[0], "tx"), at(L.t[1], "ty"), at(L.t[2], "tz")};
        if (raw == Quat{0.0, 0.0, 0.0, 0.0}) throw UsageError(where() + ": the zero quaternion is not a rotation");
        Quat q;
        try {
            q = normalize(raw);
        } catch (const MathError& e) {
            throw UsageError(where() + ": " + e.what());
        }
        // Time: the column (seconds), or the row's index.
        if (L.time >= 0) {
            sample.t = at(L.time, "t") * L.timeScale;
            if (previous_) {
                if (sample.t == previous_->t) {
                    const int before = previous_->line;
                    warn(RepeatedTime, lineNumber_, [&] {
                        return where() + ": t = " + numberText(sample.t, "%.17g") + " repeats the t of line " +
                               std::to_string(before) + ": row dropped";
                    });
                    return;
                }
                if (sample.t < previous_->t) {
                    throw UsageError(where() + ": t = " + numberText(sample.t, "%.17g") + " is before the t of line " +
                                     std::to_string(previous_->line) + " (" + numberText(previous_->t, "%.17g") +
                                     "): times must increase");
                }
            }
        } else {
            sample.t = static_cast<double>(rows_);
        }
        const double n = norm(raw);
        if (!(std::abs(n - 1.0) <= tolerance)) {
            warn(NonUnit, lineNumber_, [&] {
                return where() + ": not a unit quaternion (|q| = " + numberText(n, "%.9g") + "), normalized";
            });
        }
        const Quat given = q;  // as given (normalized), before any sign fix
        if (previous_) {
            const std::string previous = "line " + std::to_string(previous_->line);
            const double d = dot(previousGiven_, given);
            if (d < 0.0) {
                negate_ = !negate_;  // a flip event: from here on the rows are the other sign
                warn(SignFlip, lineNumber_, [&] {
                    return options_.fixSignFlips
                               ? where() + ": sign flip from " + previous + " (dot " + numberText(d) +
                                     "): fixed, rows from here negated"
                               : where() + ": sign flip from " + previous + " (dot " + numberText(d) +
                                     " < 0: q -> -q, the same rotation; --fix-flips negates it)";
                });
            }
            const double jump = angleBetween(previousGiven_, given);
            if (jump > options_.maxJumpRadians) {
                const double toDegrees = 180.0 / std::numbers::pi;
                warn(Jump, lineNumber_, [&] {
                    return where() + ": jump of " + numberText(jump * toDegrees) + " deg from " + previous +
                           " (more than " + numberText(options_.maxJumpRadians * toDegrees) + " deg)";
                });
            }
        }
        previousGiven_ = given;
        sample.q = options_.fixSignFlips && negate_ ? -q : q;
        previous_ = sample;
        // Thinning: rows 0, N, 2N, … kept, the latest other one held back as the last.
        if (rows_ % options_.every == 0) {
            keep(sample, lineNumber_);
            pending_.reset();
        } else {
            pending_ = sample;
        }
        ++rows_;
    }

    void keep(const KeySample& sample, int line) {
        if (out_.samples.size() >= options_.maxRows) {
            // A file past the limit can never be accepted: stop at its first row too many.
            throw UsageError(src_ + ":" + std::to_string(line) + ": more than " + std::to_string(options_.maxRows) +
                             " samples (a state holds " + std::to_string(sandbox::kMinKeys) + " to " +
                             std::to_string(sandbox::kMaxKeys) + " keys" +
                             (options_.every == 1 ? "; --every N keeps every N-th row)" : ")"));
        }
        out_.samples.push_back(sample);
    }

    std::string src_;
    KeysCsvOptions options_;
    KeysCsv out_;
    std::optional<keyfile::Layout> layout_;
    std::vector<std::string_view> fields_;
    int lineNumber_ = 0;
    std::size_t rows_ = 0;  // rows accepted (repeats dropped), kept or not
    std::optional<KeySample> previous_;
    Quat previousGiven_;
    bool negate_ = false;
    std::optional<KeySample> pending_;
    std::array<WarningGroup, kKinds> groups_;
    std::array<Kind, kKinds> order_{};
    std::size_t kinds_ = 0;
};

KeysCsvOptions checked(const KeysCsvOptions& options) {
    KeysCsvOptions o = options;
    o.every = std::max<std::size_t>(o.every, 1);
    return o;
}

}  // namespace

KeysCsv parseKeysCsv(std::string_view text, std::string_view source, const KeysCsvOptions& options) {
    text = withoutUtf8Bom(text);
    KeysParser parser(source, checked(options));
    for (std::size_t start = 0; start <= text.size();) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        parser.line(text.substr(start, end - start));
        start = end + 1;
    }
    return parser.finish();
}

KeysCsv readKeysCsv(const std::string& path, const KeysCsvOptions& options) {
    const std::string name = quotedForMessage(path);
    KeysParser parser(name.substr(1, name.size() - 2), checked(options));  // control characters escaped
    forEachLineBounded(path, kMaxKeyFileBytes, kMaxKeyFileLineBytes, "key file " + name, "a key file",
                       [&](std::string_view line) { parser.line(line); });
    return parser.finish();
}

void loadKeysIntoState(const std::string& path, const KeysCsvOptions& options, sandbox::AppState& state) {
    KeysCsv csv = readKeysCsv(path, options);
    if (csv.samples.size() < sandbox::kMinKeys || csv.samples.size() > sandbox::kMaxKeys) {
        throw UsageError(quotedForMessage(path) + ": " + std::to_string(csv.samples.size()) +
                         (csv.samples.size() == 1 ? " sample" : " samples") + "; a state holds " +
                         std::to_string(sandbox::kMinKeys) + " to " + std::to_string(sandbox::kMaxKeys) + " keys");
    }
    for (const std::string& warning : csv.warnings) {
        std::fprintf(stderr, "rotlab: warning: %s\n", escapedForTerminal(warning).c_str());
    }
    state.keys.clear();
    state.keys.reserve(csv.samples.size());
    for (const KeySample& sample : csv.samples) state.keys.push_back(Rbt{sample.translation, sample.q});
    state.keyTimes.clear();
    if (csv.hasTime) {
        state.keyTimes.reserve(csv.samples.size());
        const double t0 = csv.samples.front().t;
        for (const KeySample& sample : csv.samples) state.keyTimes.push_back(sample.t - t0);
        // Distinct times can round to the same difference only past 2^52 of their spacing;
        // such a file would not be a recording. Keep them increasing all the same.
        for (std::size_t i = 1; i < state.keyTimes.size(); ++i)
            if (!(state.keyTimes[i] > state.keyTimes[i - 1]))
                throw UsageError(quotedForMessage(path) + ":" + std::to_string(csv.samples[i].line) +
                                 ": t is not distinct from the row before's once the first time is subtracted");
    }
    state.drag.reset();
    const double end = state.keyTimes.empty() ? static_cast<double>(state.keys.size() - 1) : state.keyTimes.back();
    state.time = std::clamp(state.time, 0.0, end);
    state.selectedKey = std::min(state.selectedKey, state.keys.size() - 1);
    state.snippet.key = std::min(state.snippet.key, state.keys.size() - 1);
}

}  // namespace rotlab::app
