#include "app/files/keys_csv.h"

#include "app/files/bounded_read.h"
#include "app/cli/cli_args.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace rotlab::app {

std::optional<KeysFormat> parseKeysFormat(std::string_view name) {
    if (name == "auto") return KeysFormat::Auto;
    if (name == "csv") return KeysFormat::Csv;
    if (name == "tum") return KeysFormat::Tum;
    if (name == "euroc") return KeysFormat::Euroc;
    if (name == "kitti") return KeysFormat::Kitti;
    return std::nullopt;
}

std::string_view toString(KeysFormat format) {
    switch (format) {
        case KeysFormat::Auto: return "auto";
        case KeysFormat::Csv: return "csv";
        case KeysFormat::Tum: return "tum";
        case KeysFormat::Euroc: return "euroc";
        case KeysFormat::Kitti: return "kitti";
    }
    return "?";
}

KeysFormat parseKeysFormatOption(std::string_view flag, std::string_view text) {
    if (const auto format = parseKeysFormat(text)) return *format;
    throw UsageError(std::string(flag) + ": expected auto, csv, tum, euroc or kitti, got " + quotedForMessage(text));
}

std::size_t parseEveryOption(std::string_view flag, std::string_view text) {
    std::size_t n = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), n);
    if (error != std::errc{} || end != text.data() + text.size() || n < 1 || n > kMaxKeyFileRows) {
        throw UsageError(std::string(flag) + ": expected a whole number in 1.." + std::to_string(kMaxKeyFileRows) +
                         " (keep every N-th row), got " + quotedForMessage(text));
    }
    return n;
}

namespace {

std::string numberText(double value, const char* format = "%.6g") {
    char buf[40];
    std::snprintf(buf, sizeof buf, format, value);
    return buf;
}

bool isBlank(char c) { return c == ' ' || c == '\t'; }

std::string_view trimmedView(std::string_view s) {
    while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
    while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
    return s;
}

// The line's text without a trailing '\r' and without surrounding blanks.
std::string_view cleaned(std::string_view line) {
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return trimmedView(line);
}

void splitCommas(std::string_view line, std::vector<std::string_view>& out) {
    out.clear();
    for (std::size_t start = 0;;) {
        const std::size_t comma = line.find(',', start);
        out.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
        if (comma == std::string_view::npos) return;
        start = comma + 1;
    }
}

void splitBlanks(std::string_view line, std::vector<std::string_view>& out) {
    out.clear();
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isBlank(line[i])) ++i;
        const std::size_t start = i;
        while (i < line.size() && !isBlank(line[i])) ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
}

std::size_t blankFields(std::string_view line) {
    std::vector<std::string_view> fields;
    splitBlanks(line, fields);
    return fields.size();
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

// A header field's name: without quotes, a leading '#', a trailing "[unit]" (given back in
// `unit`), blanks, in lower case.
std::string headerName(std::string_view field, std::string& unit) {
    field = trimmedView(field);
    if (field.size() >= 2 && (field.front() == '"' || field.front() == '\'') && field.back() == field.front())
        field = trimmedView(field.substr(1, field.size() - 2));
    if (field.starts_with('#')) field = trimmedView(field.substr(1));
    unit.clear();
    if (field.ends_with(']')) {
        const std::size_t open = field.rfind('[');
        if (open != std::string_view::npos) {
            for (char c : field.substr(open + 1, field.size() - open - 2))
                unit += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            field = trimmedView(field.substr(0, open));
        }
    }
    std::string out;
    for (char c : field) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

// Which component ('w', 'x', 'y', 'z') a quaternion column name gives, or 0.
char quaternionComponent(const std::string& n) {
    for (char c : std::string_view("wxyz")) {
        const std::string s(1, c);
        if (n == s || n == "q" + s || n == "q_" + s || n == "quat_" + s || n == "qt_" + s ||
            (n.size() > 4 && n.starts_with("q_") && n.ends_with("_" + s)))
            return c;
    }
    return 0;
}

// Which component ('x', 'y', 'z') a translation column name gives, or 0.
char translationComponent(const std::string& n) {
    for (char c : std::string_view("xyz")) {
        const std::string s(1, c);
        if (n == "t" + s || n == "p" + s || n == "t_" + s || n == "p_" + s || n == "pos_" + s ||
            n == "position_" + s || (n.size() > 4 && n.starts_with("p_") && n.ends_with("_" + s)))
            return c;
    }
    return 0;
}

// Where each value of a row sits: field indices (−1: absent), and how the row is split.
struct Layout {
    bool blankSeparated = false;
    std::size_t fields = 0;    // fields a row has
    int time = -1;             // the time field
    double timeScale = 1.0;    // seconds per unit of it
    std::array<int, 4> q{-1, -1, -1, -1};   // w, x, y, z
    std::array<int, 3> t{-1, -1, -1};       // translation x, y, z
    bool kitti = false;        // 12 fields: R row-major with t in fields 3, 7, 11
    int headerLine = 0;        // the header's line, 0 without one
    std::string describe;      // "4 comma-separated numbers", for the count's message
    bool byColumnName = false; // a bad number is named by its column (a header with extra columns)
};

// The layout a named header declares, or nullopt when `fields` name no quaternion (not a
// header: `why` says so). Throws for a header that is one but is inconsistent.
std::optional<Layout> headerLayout(const std::vector<std::string_view>& fields, const std::string& where,
                                   std::string_view line, bool nanoseconds, std::string& why) {
    Layout layout;
    layout.fields = fields.size();
    std::array<std::string, 7> names;  // of the columns found: w x y z tx ty tz
    std::string timeName, unit;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        const std::string name = headerName(fields[i], unit);
        int* slot = nullptr;
        std::size_t nameSlot = 0;
        if (name == "t" || name == "time" || name == "timestamp") {
            slot = &layout.time;
            if (slot && *slot >= 0)
                throw UsageError(where + ": two time columns (" + timeName + ", " + name + ")");
            timeName = name;
            if (unit.empty() || unit == "s") layout.timeScale = 1.0;
            else if (unit == "ms") layout.timeScale = 1e-3;
            else if (unit == "us" || unit == "\xC2\xB5s") layout.timeScale = 1e-6;
            else if (unit == "ns") layout.timeScale = 1e-9;
            else throw UsageError(where + ": unknown time unit " + quotedForMessage(unit) + " (expected s, ms, us or ns)");
            *slot = static_cast<int>(i);
            continue;
        }
        if (const char c = quaternionComponent(name)) {
            nameSlot = static_cast<std::size_t>(std::string_view("wxyz").find(c));
            slot = &layout.q[nameSlot];
        } else if (const char c2 = translationComponent(name)) {
            nameSlot = 4 + static_cast<std::size_t>(std::string_view("xyz").find(c2));
            slot = &layout.t[nameSlot - 4];
        } else {
            continue;  // another column: ignored
        }
        if (*slot >= 0)
            throw UsageError(where + ": columns " + quotedForMessage(names[nameSlot]) + " and " +
                             quotedForMessage(name) + " name the same value");
        names[nameSlot] = name;
        *slot = static_cast<int>(i);
    }
    if (nanoseconds) layout.timeScale = 1e-9;
    const int found = static_cast<int>(std::count_if(layout.q.begin(), layout.q.end(), [](int i) { return i >= 0; }));
    if (found == 0) {
        why = "unknown header " + quotedForMessage(line) +
              " (expected w,x,y,z or t,w,x,y,z, or columns named qw qx qy qz, q_RS_w ... in any order)";
        return std::nullopt;
    }
    if (found < 4) {
        std::string missing;
        for (std::size_t k = 0; k < 4; ++k)
            if (layout.q[k] < 0) missing += std::string(missing.empty() ? "" : ", ") + "wxyz"[k];
        throw UsageError(where + ": the header names only part of the quaternion (no " + missing + " column)");
    }
    const int translations = static_cast<int>(std::count_if(layout.t.begin(), layout.t.end(), [](int i) { return i >= 0; }));
    if (translations != 0 && translations != 3)
        throw UsageError(where + ": the header names only part of the translation (expected tx, ty, tz or p_x ... all three)");
    const std::size_t used = 4 + (layout.time >= 0 ? 1 : 0) + (translations ? 3 : 0);
    layout.byColumnName = used != fields.size();
    layout.describe = used == fields.size() ? std::to_string(fields.size()) + " comma-separated numbers"
                                            : std::to_string(fields.size()) + " comma-separated fields (as the header)";
    return layout;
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
                headerFromComment(text);
                return;
            }
            decideLayout(text);
            if (layout_ && layout_->headerLine == lineNumber_) return;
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

    // A '#' line before any data: EuRoC's header ("#timestamp [ns],p_RS_R_x [m],...") when
    // it names a quaternion, else a comment.
    void headerFromComment(std::string_view text) {
        if (text.find(',') == std::string_view::npos) return;
        if (options_.format != KeysFormat::Auto && options_.format != KeysFormat::Csv &&
            options_.format != KeysFormat::Euroc)
            return;
        splitCommas(text, fields_);
        std::string why;
        if (auto layout = headerLayout(fields_, where(), text, options_.format == KeysFormat::Euroc, why)) {
            layout->headerLine = lineNumber_;
            setCsvLayout(*layout);
        }
    }

    void setCsvLayout(Layout layout) {
        out_.format = options_.format == KeysFormat::Euroc || layout.timeScale == 1e-9 ? KeysFormat::Euroc : KeysFormat::Csv;
        out_.hasTime = layout.time >= 0;
        out_.hasTranslation = layout.t[0] >= 0;
        layout_ = std::move(layout);
    }

    static bool startsLikeANumber(std::string_view text) {
        const char c = text.front();
        return std::isdigit(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.';
    }

    // The first line that is not blank or a comment: a header, or data whose shape decides.
    void decideLayout(std::string_view text) {
        const bool commas = text.find(',') != std::string_view::npos;
        KeysFormat format = options_.format;
        if (format == KeysFormat::Auto) {
            if (commas || !startsLikeANumber(text)) {
                format = KeysFormat::Csv;
            } else {
                const std::size_t n = blankFields(text);
                if (n == 8) format = KeysFormat::Tum;
                else if (n == 12) format = KeysFormat::Kitti;
                else if (n == 1) format = KeysFormat::Csv;  // its count's message below
                else
                    throw UsageError(where() + ": " + std::to_string(n) +
                                     " blank-separated numbers: expected comma-separated w,x,y,z or "
                                     "t,w,x,y,z, or blank-separated TUM (8: timestamp tx ty tz qx qy qz qw) "
                                     "or KITTI (12: a 3x4 [R | t]) rows");
            }
        }
        Layout layout;
        switch (format) {
            case KeysFormat::Tum:
                layout.blankSeparated = true;
                layout.fields = 8;
                layout.time = 0;
                layout.t = {1, 2, 3};
                layout.q = {7, 4, 5, 6};
                layout.describe = "8 blank-separated numbers (TUM: timestamp tx ty tz qx qy qz qw)";
                out_.format = KeysFormat::Tum;
                out_.hasTime = true;
                out_.hasTranslation = true;
                layout_ = layout;
                return;
            case KeysFormat::Kitti:
                layout.blankSeparated = true;
                layout.fields = 12;
                layout.kitti = true;
                layout.t = {3, 7, 11};
                layout.describe = "12 blank-separated numbers (KITTI: the 3x4 [R | t], row-major)";
                out_.format = KeysFormat::Kitti;
                out_.hasTranslation = true;
                layout_ = layout;
                return;
            default: break;
        }
        // CSV (or EuRoC): a header, or rotlab's 4 or 5 columns.
        splitCommas(text, fields_);
        if (!startsLikeANumber(text)) {
            std::string why;
            auto named = headerLayout(fields_, where(), text, format == KeysFormat::Euroc, why);
            if (!named) throw UsageError(where() + ": " + why);
            named->headerLine = lineNumber_;
            setCsvLayout(*named);
            return;
        }
        const std::size_t count = fields_.size();
        if (count != 4 && count != 5) {
            std::string message = where() + ": expected 4 columns (w,x,y,z) or 5 (t,w,x,y,z), got " + std::to_string(count);
            const std::size_t blank = blankFields(text);
            if (count == 1 && blank > 1) {
                message += ": the line's " + std::to_string(blank) +
                           " numbers are separated by blanks, not commas" +
                           (blank == 8    ? " (TUM's layout: --keys-format tum, or auto, reads it)"
                            : blank == 12 ? " (KITTI's layout: --keys-format kitti, or auto, reads it)"
                                          : "");
            }
            throw UsageError(message);
        }
        layout.fields = count;
        layout.time = count == 5 ? 0 : -1;
        const int first = count == 5 ? 1 : 0;
        layout.q = {first, first + 1, first + 2, first + 3};
        layout.timeScale = format == KeysFormat::Euroc ? 1e-9 : 1.0;
        layout.describe = std::to_string(count) + " comma-separated numbers";
        setCsvLayout(layout);
    }

    void row(std::string_view text) {
        const Layout& L = *layout_;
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
    std::optional<Layout> layout_;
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
