#include "app/files/keys_layout.h"

#include "app/cli/cli_args.h"
#include "math/enum_names.h"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace rotlab::app {

namespace {
constexpr EnumNames<KeysFormat, 5> kFormatNames{{{KeysFormat::Auto, "auto"}, {KeysFormat::Csv, "csv"},
                                                 {KeysFormat::Tum, "tum"}, {KeysFormat::Euroc, "euroc"},
                                                 {KeysFormat::Kitti, "kitti"}}};
}  // namespace

std::optional<KeysFormat> parseKeysFormat(std::string_view name) { return valueNamed(kFormatNames, name); }

std::string_view toString(KeysFormat format) { return nameOf(kFormatNames, format); }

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

namespace keyfile {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t'; }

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

// The format of a CSV layout: EuRoC when asked for or when its time is in nanoseconds.
Layout csvLayout(Layout layout, KeysFormat requested) {
    layout.format = requested == KeysFormat::Euroc || layout.timeScale == 1e-9 ? KeysFormat::Euroc : KeysFormat::Csv;
    return layout;
}

bool startsLikeANumber(std::string_view text) {
    const char c = text.front();
    return std::isdigit(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.';
}

}  // namespace

std::string_view trimmedView(std::string_view s) {
    while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
    while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
    return s;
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

std::optional<Layout> commentHeaderLayout(std::string_view text, KeysFormat requested,
                                          std::string_view source, int line) {
    if (text.find(',') == std::string_view::npos) return std::nullopt;
    if (requested != KeysFormat::Auto && requested != KeysFormat::Csv && requested != KeysFormat::Euroc)
        return std::nullopt;
    std::vector<std::string_view> fields;
    splitCommas(text, fields);
    std::string why;
    auto layout = headerLayout(fields, std::string(source) + ":" + std::to_string(line), text,
                               requested == KeysFormat::Euroc, why);
    if (!layout) return std::nullopt;
    layout->headerLine = line;
    return csvLayout(*layout, requested);
}

Layout firstLineLayout(std::string_view text, KeysFormat requested, std::string_view source, int line) {
    const std::string where = std::string(source) + ":" + std::to_string(line);
    const bool commas = text.find(',') != std::string_view::npos;
    KeysFormat format = requested;
    if (format == KeysFormat::Auto) {
        if (commas || !startsLikeANumber(text)) {
            format = KeysFormat::Csv;
        } else {
            const std::size_t n = blankFields(text);
            if (n == 8) format = KeysFormat::Tum;
            else if (n == 12) format = KeysFormat::Kitti;
            else if (n == 1) format = KeysFormat::Csv;  // its count's message below
            else
                throw UsageError(where + ": " + std::to_string(n) +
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
            layout.format = KeysFormat::Tum;
            return layout;
        case KeysFormat::Kitti:
            layout.blankSeparated = true;
            layout.fields = 12;
            layout.kitti = true;
            layout.t = {3, 7, 11};
            layout.describe = "12 blank-separated numbers (KITTI: the 3x4 [R | t], row-major)";
            layout.format = KeysFormat::Kitti;
            return layout;
        default: break;
    }
    // CSV (or EuRoC): a header, or rotlab's 4 or 5 columns.
    std::vector<std::string_view> fields;
    splitCommas(text, fields);
    if (!startsLikeANumber(text)) {
        std::string why;
        auto named = headerLayout(fields, where, text, format == KeysFormat::Euroc, why);
        if (!named) throw UsageError(where + ": " + why);
        named->headerLine = line;
        return csvLayout(*named, requested);
    }
    const std::size_t count = fields.size();
    if (count != 4 && count != 5) {
        std::string message = where + ": expected 4 columns (w,x,y,z) or 5 (t,w,x,y,z), got " + std::to_string(count);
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
    return csvLayout(layout, requested);
}

}  // namespace keyfile
}  // namespace rotlab::app
