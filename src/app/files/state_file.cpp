#include "app/files/state_file.h"

#include "app/files/bounded_read.h"
#include "app/cli/cli_args.h"
#include "app/files/output_files.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <span>
#include <string_view>

namespace rotlab::app {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

// Written: 3 (a list of keys, "time" and the keys' optional "key_times"); read: 1 (two keys
// "a", "b" and "alpha"), 2 (a list of keys at times 0 … N−1) and 3.
constexpr int kStateVersion = 3;

// Thrown inside the parser; parseState and loadStateFile turn it into one UsageError line.
struct FieldError {
    std::string field;  // "keys.a.q"
    std::string why;    // "expected 4 numbers, got a string"
};

[[noreturn]] void fail(const std::string& field, const std::string& why) {
    throw FieldError{field, why};
}

// "a string", "an array", ...: what a JSON value is, for "expected X, got Y".
std::string kindOf(const json& j) {
    const std::string name = j.type_name();
    const bool vowel = name.find_first_of("aeiou") == 0;
    return (j.is_null() ? "" : vowel ? "an " : "a ") + name;
}

double readNumber(const json& j, const std::string& field) {
    if (!j.is_number()) fail(field, "expected a number, got " + kindOf(j));
    const double value = j.get<double>();
    if (!std::isfinite(value)) fail(field, "expected a finite number");
    return value;
}

std::vector<double> readNumbers(const json& j, const std::string& field, std::size_t count) {
    const std::string expected = "expected " + std::to_string(count) + " numbers";
    if (!j.is_array()) fail(field, expected + ", got " + kindOf(j));
    if (j.size() != count) fail(field, expected + ", got " + std::to_string(j.size()));
    std::vector<double> values;
    for (std::size_t i = 0; i < count; ++i) {
        if (!j[i].is_number())
            fail(field, expected + ", item " + std::to_string(i + 1) + " is " + kindOf(j[i]));
        values.push_back(readNumber(j[i], field));
    }
    return values;
}

Vec3 readVec3(const json& j, const std::string& field) {
    const std::vector<double> v = readNumbers(j, field, 3);
    return {v[0], v[1], v[2]};
}

// A bound for a message: "0", "48", "1000000" (whole numbers as such), else shortest form.
std::string boundText(double v) {
    if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
    return json(v).dump();
}

// A number in [low, high]; the message names the range.
double readNumberIn(const json& j, const std::string& field, double low, double high,
                    const std::string& what) {
    const double value = readNumber(j, field);
    if (!(value >= low && value <= high)) {
        fail(field, "expected " + what + " in [" + boundText(low) + ", " + boundText(high) +
                        "], got " + j.dump());
    }
    return value;
}

// A translation: 3 numbers, each within ±kMaxStateTranslation (far beyond what the eye can
// see; a larger one overflows the view's matrices into inf and NaN).
Vec3 readTranslation(const json& j, const std::string& field) {
    const Vec3 t = readVec3(j, field);
    for (int i = 0; i < 3; ++i) {
        if (!(std::abs(t[i]) <= kMaxStateTranslation)) {
            fail(field, "expected each coordinate in [-" + boundText(kMaxStateTranslation) + ", " +
                            boundText(kMaxStateTranslation) + "], got " + j.dump());
        }
    }
    return t;
}

// A direction (the arcball's v0, v1): non-zero, returned unit. One already unit to rounding
// (| |v|² − 1 | ≤ 4 ε) is kept bit for bit, so saving and loading round-trips exactly.
Vec3 readDirection(const json& j, const std::string& field) {
    const Vec3 v = readVec3(j, field);
    if (v == Vec3{0.0}) fail(field, "expected a non-zero vector (a direction), got " + j.dump());
    const double n2 = v.x * v.x + v.y * v.y + v.z * v.z;
    if (std::abs(n2 - 1.0) <= 4.0 * std::numeric_limits<double>::epsilon()) return v;
    return unitVector(v);
}

// [w, x, y, z], normalized. A quaternion already unit to rounding (| |Q|² − 1 | ≤ 4 ε) is
// kept bit for bit, so saving and loading round-trips exactly.
Quat readQuat(const json& j, const std::string& field) {
    const std::vector<double> v = readNumbers(j, field, 4);
    const Quat q{v[0], v[1], v[2], v[3]};
    if (q == Quat{0.0, 0.0, 0.0, 0.0}) fail(field, "the zero quaternion is not a rotation");
    if (std::abs(norm2(q) - 1.0) <= 4.0 * std::numeric_limits<double>::epsilon()) return q;
    try {
        return normalize(q);
    } catch (const MathError& e) {
        fail(field, e.what());
    }
}

// The member `key` of object `j`, or nullptr when it is absent.
const json* member(const json& j, const char* key) {
    const auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
}

void requireObject(const json& j, const std::string& field) {
    if (!j.is_object()) fail(field, "expected an object, got " + kindOf(j));
}

// {"t": [x,y,z], "q": [w,x,y,z]}; a missing member keeps `fallback`'s.
Rbt readRbt(const json& j, const std::string& field, const Rbt& fallback) {
    requireObject(j, field);
    Rbt m = fallback;
    if (const json* t = member(j, "t")) m.t = readTranslation(*t, field + ".t");
    if (const json* q = member(j, "q")) m.r = readQuat(*q, field + ".q");
    return m;
}

// One enum's JSON names, in the order its help lists them.
template <class Enum>
struct EnumName {
    const char* name;
    Enum value;
};
// Version 2: a key (the selected one, "selected") or the eye. Version 1 named the key: "a" is
// key 0 and "b" key 1 (readTargetV1).
constexpr EnumName<sandbox::DragTarget> kTargets[] = {{"key", sandbox::DragTarget::Key}, {"eye", sandbox::DragTarget::Eye}};
enum class TargetV1 { A, B, Eye };
constexpr EnumName<TargetV1> kTargetsV1[] = {{"a", TargetV1::A}, {"b", TargetV1::B}, {"eye", TargetV1::Eye}};
constexpr EnumName<SplineScheme> kSchemes[] = {{"slerp", SplineScheme::Slerp},
                                               {"catmull-rom", SplineScheme::CatmullRom},
                                               {"squad", SplineScheme::Squad}};
constexpr EnumName<sandbox::ArcballFrame> kFrames[] = {
    {"object-eye", sandbox::ArcballFrame::ObjectEye}, {"world-eye", sandbox::ArcballFrame::WorldEye}};
constexpr EnumName<ArcballMode> kDragModes[] = {
    {"object", ArcballMode::Object}, {"eye", ArcballMode::Eye}};
constexpr EnumName<PowerPath> kPaths[] = {
    {"short", PowerPath::Short}, {"long", PowerPath::Long}, {"direct", PowerPath::Direct}};
// Optional members (the version is unchanged: a reader without them ignores them,
// and they are written only when not the default, so older files and outputs are unchanged).
constexpr EnumName<DragStyle> kDragStyles[] = {{"arcball", DragStyle::Arcball}, {"trackball", DragStyle::Trackball}};
constexpr EnumName<sandbox::ConstraintAxes> kConstraintAxes[] = {
    {"free", sandbox::ConstraintAxes::Free}, {"eye", sandbox::ConstraintAxes::Eye}, {"object", sandbox::ConstraintAxes::Object}};
constexpr EnumName<sandbox::ConstraintPick> kConstraintPicks[] = {{"nearest", sandbox::ConstraintPick::Nearest},
                                                             {"x", sandbox::ConstraintPick::X},
                                                             {"y", sandbox::ConstraintPick::Y},
                                                             {"z", sandbox::ConstraintPick::Z}};

template <class Enum>
Enum readEnum(const json& j, const std::string& field, std::span<const EnumName<Enum>> names) {
    std::string expected;
    for (const EnumName<Enum>& n : names)
        expected += (expected.empty() ? "\"" : ", \"") + std::string(n.name) + "\"";
    if (!j.is_string()) fail(field, "expected one of " + expected + ", got " + kindOf(j));
    for (const EnumName<Enum>& n : names)
        if (j.get<std::string>() == n.name) return n.value;
    fail(field, "unknown value " + quotedForMessage(j.get<std::string>()) + " (expected one of " +
                    expected + ")");
}

template <class Enum>
const char* nameOf(Enum value, std::span<const EnumName<Enum>> names) {
    for (const EnumName<Enum>& n : names)
        if (n.value == value) return n.name;
    return "?";
}

EulerOrder readEulerOrder(const json& j, const std::string& field) {
    const char* expected = "expected one of \"XYZ\", \"XZY\", \"YXZ\", \"YZX\", \"ZXY\", \"ZYX\", "
                           "\"XYX\", \"XZX\", \"YXY\", \"YZY\", \"ZXZ\", \"ZYZ\"";
    if (!j.is_string()) fail(field, std::string(expected) + ", got " + kindOf(j));
    if (const auto order = parseEulerOrder(j.get<std::string>())) return *order;
    fail(field, "unknown order " + quotedForMessage(j.get<std::string>()) + " (" + expected + ")");
}

sandbox::LastDrag readLastDrag(const json& j) {
    requireObject(j, "last_drag");
    sandbox::LastDrag drag;
    const auto required = [&](const char* key) -> const json& {
        const json* m = member(j, key);
        if (m == nullptr) fail(std::string("last_drag.") + key, "missing");
        return *m;
    };
    drag.v0 = readDirection(required("v0"), "last_drag.v0");
    drag.v1 = readDirection(required("v1"), "last_drag.v1");
    drag.quat = readQuat(required("quat"), "last_drag.quat");
    if (const json* mode = member(j, "mode")) {
        drag.mode = readEnum<ArcballMode>(*mode, "last_drag.mode", kDragModes);
    } else {
        // Files written before "mode": the eye's order is the one quat matches (the two agree
        // only when v0 ∥ v1, and then the order does not matter).
        drag.mode = drag.quat == arcballRotation(drag.v0, drag.v1, ArcballMode::Eye) &&
                            drag.quat != arcballRotation(drag.v0, drag.v1, ArcballMode::Object)
                        ? ArcballMode::Eye
                        : ArcballMode::Object;
    }
    return drag;
}

// "card": {"title": "...", "text": "...", "claim": "..."}: a title is required, the rest
// default to empty; plain UTF-8 strings (nlohmann rejects invalid UTF-8 as not valid JSON),
// each at most its kMaxCard*Bytes.
sandbox::DemoCard readCard(const json& j) {
    requireObject(j, "card");
    sandbox::DemoCard card;
    const auto text = [&](const char* key, bool required, std::size_t maxBytes) -> std::string {
        const std::string field = std::string("card.") + key;
        const json* m = member(j, key);
        if (m == nullptr) {
            if (required) fail(field, "missing");
            return {};
        }
        if (!m->is_string()) fail(field, "expected a string, got " + kindOf(*m));
        std::string value = m->get<std::string>();
        if (value.size() > maxBytes) {
            fail(field, "too long: " + std::to_string(value.size()) + " bytes (at most " +
                            std::to_string(maxBytes) + ")");
        }
        return value;
    };
    card.title = text("title", true, kMaxCardTitleBytes);
    if (card.title.empty()) fail("card.title", "empty (a card needs a title)");
    card.text = text("text", false, kMaxCardTextBytes);
    card.claim = text("claim", false, kMaxCardClaimBytes);
    return card;
}

// A SAX pass over the text that stops at the first member an object holds twice (nlohmann's
// DOM keeps the last silently) and names it as the fields do: "version", "keys[1].q",
// "card.title". Anything else (a syntax error included) passes: the DOM parse reports it.
// Each open object or array keeps only its own step (a member name or an element count), so
// a deeply nested text costs memory in proportion to its length; the path is built only for
// the duplicate.
class DuplicateMemberCheck : public nlohmann::json_sax<json> {
public:
    // The first duplicate's field, if any.
    const std::optional<std::string>& duplicate() const { return duplicate_; }
    // Whether the text nests deeper than kMaxStateDepth (the check stopped there).
    bool tooDeep() const { return tooDeep_; }

    bool null() override { return scalar(); }
    bool boolean(bool) override { return scalar(); }
    bool number_integer(number_integer_t) override { return scalar(); }
    bool number_unsigned(number_unsigned_t) override { return scalar(); }
    bool number_float(number_float_t, const string_t&) override { return scalar(); }
    bool string(string_t&) override { return scalar(); }
    bool binary(binary_t&) override { return scalar(); }
    bool start_object(std::size_t) override { return open(true); }
    bool key(string_t& name) override {
        Level& level = levels_.back();
        level.key = name;
        if (!level.keys.insert(name).second) {
            duplicate_ = path();
            return false;
        }
        return true;
    }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(false); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
        return false;
    }

private:
    struct Level {
        bool object;
        std::set<std::string> keys;  // an object's members so far
        std::string key;             // an object's member being read
        std::size_t items = 0;       // an array's elements so far
    };
    bool open(bool object) {
        scalar();  // an element of the enclosing array
        if (levels_.size() >= kMaxStateDepth) {
            tooDeep_ = true;
            return false;
        }
        levels_.push_back({object, {}, {}, 0});
        return true;
    }
    bool close() {
        levels_.pop_back();
        return true;
    }
    bool scalar() {
        if (!levels_.empty() && !levels_.back().object) ++levels_.back().items;
        return true;
    }
    // The field of the member being read at the innermost level: "keys[1].q".
    std::string path() const {
        std::string out;
        for (const Level& level : levels_) {
            if (level.object) out += (out.empty() ? "" : ".") + level.key;
            else out += "[" + std::to_string(level.items - 1) + "]";
        }
        return out;
    }

    std::vector<Level> levels_;
    std::optional<std::string> duplicate_;
    bool tooDeep_ = false;
};

// The JSON text parsed; a member given twice is refused, naming it.
json parseJsonOnce(const std::string& jsonText) {
    DuplicateMemberCheck check;
    json::sax_parse(jsonText, &check);
    if (check.duplicate()) fail(*check.duplicate(), "given twice (each member may appear once)");
    if (check.tooDeep()) fail("(text)", "nested deeper than " + std::to_string(kMaxStateDepth) + " levels");
    try {
        return json::parse(jsonText);
    } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
        // nlohmann quotes the token it stopped at, which can be megabytes of digits: the
        // message keeps its first 160 bytes (cut at a UTF-8 character's start).
        std::string what = e.what();
        if (what.size() > 160) {
            std::size_t cut = 160;
            while (cut > 0 && (static_cast<unsigned char>(what[cut]) & 0xC0) == 0x80) --cut;
            what = what.substr(0, cut) + "…";
        }
        fail("(text)", "not valid JSON: " + what);
    }
}

// 1, 2 or 3.
int readVersion(const json& root) {
    const json* version = member(root, "version");
    if (version == nullptr) fail("version", "missing (this rotlab reads versions 1 to 3)");
    if (!version->is_number())
        fail("version", "expected the number 1, 2 or 3, got " + kindOf(*version));
    const double v = version->get<double>();
    if (v != 1.0 && v != 2.0 && v != 3.0)
        fail("version", "unsupported version " + version->dump() + " (this rotlab reads versions 1 to 3)");
    return static_cast<int>(v);
}

// Version 3's "key_times": null (keys at 0 … N−1) or one finite time per key in seconds,
// the first 0, strictly increasing.
std::vector<double> readKeyTimes(const json& j, std::size_t keyCount) {
    if (j.is_null()) return {};
    const std::string expected = "expected null or " + std::to_string(keyCount) +
                                 " increasing numbers from 0 (one per key)";
    if (!j.is_array()) fail("key_times", expected + ", got " + kindOf(j));
    if (j.size() != keyCount) fail("key_times", expected + ", got " + std::to_string(j.size()));
    std::vector<double> times;
    times.reserve(keyCount);
    for (std::size_t i = 0; i < j.size(); ++i) {
        const std::string field = "key_times[" + std::to_string(i) + "]";
        if (!j[i].is_number()) fail(field, "expected a number, got " + kindOf(j[i]));
        const double t = j[i].get<double>();
        if (!std::isfinite(t)) fail(field, "expected a finite number, got " + j[i].dump());
        if (i == 0 && t != 0.0) fail(field, "the first key's time must be 0, got " + j[i].dump());
        if (i > 0 && !(t > times.back()))
            fail(field, "expected a time after key_times[" + std::to_string(i - 1) + "], got " + j[i].dump());
        times.push_back(t);
    }
    return times;
}

// Version 1's keys: {"a": Rbt, "b": Rbt}, always two (a missing one keeps the defaults' first
// or second key).
void readKeysV1(const json* keys, sandbox::AppState& s, const sandbox::AppState& defaults) {
    const std::vector<Rbt> fallback = defaults.keys.size() >= 2 ? defaults.keys : sandbox::defaultKeys();
    s.keys = {fallback[0], fallback[1]};
    if (keys == nullptr) return;
    requireObject(*keys, "keys");
    if (const json* a = member(*keys, "a")) s.keys[0] = readRbt(*a, "keys.a", s.keys[0]);
    if (const json* b = member(*keys, "b")) s.keys[1] = readRbt(*b, "keys.b", s.keys[1]);
}

// Version 2's keys: [Rbt, …], 2 … 64 of them at times 0 … N−1 (a key's missing "t" or "q" is
// the identity's).
void readKeysV2(const json& keys, sandbox::AppState& s) {
    const std::string expected = "expected a list of " + std::to_string(sandbox::kMinKeys) + " to " +
                                 std::to_string(sandbox::kMaxKeys) + " keys";
    if (!keys.is_array()) fail("keys", expected + ", got " + kindOf(keys));
    if (keys.size() < sandbox::kMinKeys || keys.size() > sandbox::kMaxKeys)
        fail("keys", expected + ", got " + std::to_string(keys.size()));
    s.keys.clear();
    for (std::size_t i = 0; i < keys.size(); ++i) {
        s.keys.push_back(readRbt(keys[i], "keys[" + std::to_string(i) + "]", Rbt::identity()));
    }
}

// A whole number in [low, high].
std::size_t readIndexIn(const json& j, const std::string& field, std::size_t low, std::size_t high) {
    const std::string what = "expected a whole number in [" + std::to_string(low) + ", " +
                             std::to_string(high) + "]";
    if (!j.is_number()) fail(field, what + ", got " + kindOf(j));
    const double v = j.get<double>();
    if (!(v >= static_cast<double>(low) && v <= static_cast<double>(high)) || v != std::floor(v))
        fail(field, what + ", got " + j.dump());
    return static_cast<std::size_t>(v);
}

// Every member but "version" is optional: a missing one keeps `defaults`' value; a present
// one must be well formed and in its range. Unknown members are ignored (`extra`, when given,
// gets the top-level member `extraName`'s JSON, or "" when it is absent). This is the one
// validation every way a state comes in goes through (--state, the window's paste, a link, a
// demo).
sandbox::AppState readState(const std::string& jsonText, const sandbox::AppState& defaults,
                       const char* extraName = nullptr, std::string* extra = nullptr) {
    if (jsonText.size() > kMaxStateBytes) {
        fail("(text)", "too large: " + std::to_string(jsonText.size()) + " bytes (a state is at most " +
                           std::to_string(kMaxStateBytes) + ")");
    }
    // nlohmann would stop at a NUL and ignore what follows; a state is text, so refuse it as
    // any other trailing garbage.
    if (const std::size_t nul = jsonText.find('\0'); nul != std::string::npos)
        fail("(text)", "a NUL byte at offset " + std::to_string(nul) + " (a state is text)");
    const json root = parseJsonOnce(jsonText);
    requireObject(root, "(top level)");
    const int version = readVersion(root);
    sandbox::AppState s = defaults;
    if (version == 1) {
        // Two keys, "alpha" their α = T, "target" naming the key.
        readKeysV1(member(root, "keys"), s, defaults);
        if (const json* alpha = member(root, "alpha"))
            s.time = readNumberIn(*alpha, "alpha", 0.0, 1.0, "a number");
        if (const json* target = member(root, "target")) {
            const TargetV1 t = readEnum<TargetV1>(*target, "target", kTargetsV1);
            s.target = t == TargetV1::Eye ? sandbox::DragTarget::Eye : sandbox::DragTarget::Key;
            if (t != TargetV1::Eye) s.selectedKey = t == TargetV1::A ? 0 : 1;
        }
    } else {
        if (const json* keys = member(root, "keys")) {
            readKeysV2(*keys, s);
            s.keyTimes.clear();  // new keys: at 0 … N−1 unless their times follow
        }
        if (s.keyTimes.size() != s.keys.size()) s.keyTimes.clear();
        if (const json* times = member(root, "key_times"); times && version >= 3)
            s.keyTimes = readKeyTimes(*times, s.keys.size());
        const std::size_t last = s.keys.size() - 1;
        if (const json* time = member(root, "time")) {
            s.time = s.keyTimes.empty()
                         ? readNumberIn(*time, "time", 0.0, static_cast<double>(last), "a number (0 to N−1)")
                         : readNumberIn(*time, "time", 0.0, s.keyTimes.back(), "a number (0 to the last key's time)");
        }
        if (const json* target = member(root, "target"))
            s.target = readEnum<sandbox::DragTarget>(*target, "target", kTargets);
        if (const json* selected = member(root, "selected"))
            s.selectedKey = readIndexIn(*selected, "selected", 0, last);
    }
    // A member left out keeps the defaults' value, brought into the (possibly shorter) list's
    // range.
    if (version == 1) s.keyTimes.clear();
    s.time = std::clamp(s.time, 0.0, s.keyTimes.empty() ? static_cast<double>(s.keys.size() - 1) : s.keyTimes.back());
    s.selectedKey = std::min(s.selectedKey, s.keys.size() - 1);
    s.snippet.key = std::min(s.snippet.key, s.keys.size() - 1);
    if (const json* eye = member(root, "eye")) s.eye = readRbt(*eye, "eye", s.eye);
    if (const json* scheme = member(root, "scheme"))
        s.scheme = readEnum<SplineScheme>(*scheme, "scheme", kSchemes);
    if (const json* frame = member(root, "frame"))
        s.frame = readEnum<sandbox::ArcballFrame>(*frame, "frame", kFrames);
    if (const json* path = member(root, "path")) s.path = readEnum<PowerPath>(*path, "path", kPaths);
    if (const json* order = member(root, "euler_order"))
        s.euler.order = readEulerOrder(*order, "euler_order");
    // Optional (older files lack it: intrinsic).
    if (const json* extrinsic = member(root, "euler_extrinsic")) {
        if (!extrinsic->is_boolean())
            fail("euler_extrinsic", "expected true or false, got " + kindOf(*extrinsic));
        s.euler.frame = extrinsic->get<bool>() ? EulerFrame::Extrinsic : EulerFrame::Intrinsic;
    }
    // Optional (older files lack it: the lerp, not the turns): the Euler pane's
    // three turns one by one, shown at this step in [0, 3]; null hides them.
    if (const json* turns = member(root, "euler_turns")) {
        s.turns.shown = !turns->is_null();
        if (s.turns.shown) s.turns.step = readNumberIn(*turns, "euler_turns", 0.0, 3.0, "a step");
    }
    if (const json* drag = member(root, "last_drag")) {
        if (drag->is_null()) s.lastDrag.reset();
        else s.lastDrag = readLastDrag(*drag);
    }
    if (const json* style = member(root, "drag_style"))
        s.dragStyle = readEnum<DragStyle>(*style, "drag_style", kDragStyles);
    if (const json* axes = member(root, "constraint_axes"))
        s.constraintAxes = readEnum<sandbox::ConstraintAxes>(*axes, "constraint_axes", kConstraintAxes);
    if (const json* pick = member(root, "constraint_pick"))
        s.constraintPick = readEnum<sandbox::ConstraintPick>(*pick, "constraint_pick", kConstraintPicks);
    if (const json* s3 = member(root, "s3_view")) {
        if (!s3->is_boolean()) fail("s3_view", "expected true or false, got " + kindOf(*s3));
        s.showS3 = s3->get<bool>();
    }
    if (const json* formulas = member(root, "show_formulas")) {
        if (!formulas->is_boolean())
            fail("show_formulas", "expected true or false, got " + kindOf(*formulas));
        s.showFormulas = formulas->get<bool>();
    }
    if (const json* font = member(root, "font_size")) {
        s.fontSize = static_cast<float>(
            readNumberIn(*font, "font_size", kMinStateFontSize, kMaxStateFontSize, "pixels"));
    }
    if (const json* card = member(root, "card")) s.card = readCard(*card);
    if (extra != nullptr) {
        const json* m = member(root, extraName);
        *extra = m == nullptr ? std::string() : m->dump();
    }
    return s;
}

ordered_json toJson(const Vec3& v) { return ordered_json::array({v.x, v.y, v.z}); }
ordered_json toJson(const Quat& q) { return ordered_json::array({q.w, q.x, q.y, q.z}); }
ordered_json toJson(const Rbt& m) { return ordered_json{{"t", toJson(m.t)}, {"q", toJson(m.r)}}; }

}  // namespace

sandbox::AppState parseState(const std::string& jsonText, const sandbox::AppState& defaults) {
    try {
        return readState(jsonText, defaults);
    } catch (const FieldError& e) {
        throw UsageError("state: " + e.field + ": " + e.why);
    }
}

sandbox::AppState parseStateWithMember(const std::string& jsonText, const sandbox::AppState& defaults,
                                  const char* name, std::string& memberJson) {
    try {
        return readState(jsonText, defaults, name, &memberJson);
    } catch (const FieldError& e) {
        throw UsageError("state: " + e.field + ": " + e.why);
    }
}

sandbox::AppState loadStateFile(const std::string& path, const sandbox::AppState& defaults) {
    const std::string name = "state file " + quotedForMessage(path);
    const std::string text = readFileBounded(path, kMaxStateBytes, name, "a state file");
    try {
        return readState(text, defaults);
    } catch (const FieldError& e) {
        throw UsageError(name + ": " + e.field + ": " + e.why);
    }
}

std::string serializeState(const sandbox::AppState& state) {
    // nlohmann writes each double in the shortest form that reads back as the same double
    // (at most 17 significant digits), so serialize → parse is exact.
    ordered_json j;
    j["version"] = kStateVersion;
    ordered_json keys = ordered_json::array();
    for (const Rbt& key : state.keys) keys.push_back(toJson(key));
    j["keys"] = std::move(keys);
    if (!state.keyTimes.empty() && state.keyTimes.size() == state.keys.size()) j["key_times"] = state.keyTimes;
    j["eye"] = toJson(state.eye);
    j["time"] = state.time;
    j["target"] = nameOf<sandbox::DragTarget>(state.target, kTargets);
    j["selected"] = state.selectedKey;
    j["scheme"] = nameOf<SplineScheme>(state.scheme, kSchemes);
    j["frame"] = nameOf<sandbox::ArcballFrame>(state.frame, kFrames);
    j["path"] = nameOf<PowerPath>(state.path, kPaths);
    j["euler_order"] = std::string(toString(state.euler.order));
    j["euler_extrinsic"] = state.euler.frame == EulerFrame::Extrinsic;
    if (state.lastDrag) {
        j["last_drag"] = ordered_json{{"v0", toJson(state.lastDrag->v0)},
                                      {"v1", toJson(state.lastDrag->v1)},
                                      {"quat", toJson(state.lastDrag->quat)},
                                      {"mode", nameOf<ArcballMode>(state.lastDrag->mode, kDragModes)}};
    } else {
        j["last_drag"] = nullptr;
    }
    j["font_size"] = static_cast<double>(state.fontSize);
    if (state.dragStyle != DragStyle::Arcball) j["drag_style"] = nameOf<DragStyle>(state.dragStyle, kDragStyles);
    if (state.constraintAxes != sandbox::ConstraintAxes::Free)
        j["constraint_axes"] = nameOf<sandbox::ConstraintAxes>(state.constraintAxes, kConstraintAxes);
    if (state.constraintPick != sandbox::ConstraintPick::Nearest)
        j["constraint_pick"] = nameOf<sandbox::ConstraintPick>(state.constraintPick, kConstraintPicks);
    if (state.turns.shown) j["euler_turns"] = state.turns.step;
    if (state.showS3) j["s3_view"] = true;
    j["show_formulas"] = state.showFormulas;
    return j.dump();
}

std::string stateFileText(const sandbox::AppState& state) { return serializeState(state) + "\n"; }

void saveStateFile(const std::string& path, const sandbox::AppState& state) {
    writeFileAtomically(path, stateFileText(state));
}

}  // namespace rotlab::app
