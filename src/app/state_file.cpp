#include "app/state_file.h"

#include "app/cli_args.h"

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <span>
#include <string_view>

#include <fcntl.h>
#include <unistd.h>

namespace rotlab::app {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr int kStateVersion = 1;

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
    if (const json* t = member(j, "t")) m.t = readVec3(*t, field + ".t");
    if (const json* q = member(j, "q")) m.r = readQuat(*q, field + ".q");
    return m;
}

// One enum's JSON names, in the order its help lists them.
template <class Enum>
struct EnumName {
    const char* name;
    Enum value;
};
constexpr EnumName<ui::DragTarget> kTargets[] = {
    {"a", ui::DragTarget::KeyA}, {"b", ui::DragTarget::KeyB}, {"eye", ui::DragTarget::Eye}};
constexpr EnumName<ui::ArcballFrame> kFrames[] = {
    {"object-eye", ui::ArcballFrame::ObjectEye}, {"world-eye", ui::ArcballFrame::WorldEye}};
constexpr EnumName<ArcballMode> kDragModes[] = {
    {"object", ArcballMode::Object}, {"eye", ArcballMode::Eye}};
constexpr EnumName<PowerPath> kPaths[] = {
    {"short", PowerPath::Short}, {"long", PowerPath::Long}, {"direct", PowerPath::Direct}};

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
    const char* expected = "expected one of \"XYZ\", \"XZY\", \"YXZ\", \"YZX\", \"ZXY\", \"ZYX\"";
    if (!j.is_string()) fail(field, std::string(expected) + ", got " + kindOf(j));
    if (const auto order = parseEulerOrder(j.get<std::string>())) return *order;
    fail(field, "unknown order " + quotedForMessage(j.get<std::string>()) + " (" + expected + ")");
}

ui::LastDrag readLastDrag(const json& j) {
    requireObject(j, "last_drag");
    ui::LastDrag drag;
    const auto required = [&](const char* key) -> const json& {
        const json* m = member(j, key);
        if (m == nullptr) fail(std::string("last_drag.") + key, "missing");
        return *m;
    };
    drag.v0 = readVec3(required("v0"), "last_drag.v0");
    drag.v1 = readVec3(required("v1"), "last_drag.v1");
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
// default to empty; plain UTF-8 strings (nlohmann rejects invalid UTF-8 as not valid JSON).
ui::DemoCard readCard(const json& j) {
    requireObject(j, "card");
    ui::DemoCard card;
    const auto text = [&](const char* key, bool required) -> std::string {
        const json* m = member(j, key);
        if (m == nullptr) {
            if (required) fail(std::string("card.") + key, "missing");
            return {};
        }
        if (!m->is_string()) {
            fail(std::string("card.") + key, "expected a string, got " + kindOf(*m));
        }
        return m->get<std::string>();
    };
    card.title = text("title", true);
    if (card.title.empty()) fail("card.title", "empty (a card needs a title)");
    card.text = text("text", false);
    card.claim = text("claim", false);
    return card;
}

void readVersion(const json& root) {
    const json* version = member(root, "version");
    if (version == nullptr) fail("version", "missing (this rotlab reads version 1)");
    if (!version->is_number())
        fail("version", "expected the number 1, got " + kindOf(*version));
    if (version->get<double>() != kStateVersion)
        fail("version", "unsupported version " + version->dump() + " (this rotlab reads version 1)");
}

// Every member but "version" is optional: a missing one keeps `defaults`' value; a present
// one must be well formed. Unknown members are ignored.
ui::AppState readState(const std::string& jsonText, const ui::AppState& defaults) {
    json root;
    try {
        root = json::parse(jsonText);
    } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
        fail("(text)", std::string("not valid JSON: ") + e.what());
    }
    requireObject(root, "(top level)");
    readVersion(root);
    ui::AppState s = defaults;
    if (const json* keys = member(root, "keys")) {
        requireObject(*keys, "keys");
        if (const json* a = member(*keys, "a")) s.keyA = readRbt(*a, "keys.a", s.keyA);
        if (const json* b = member(*keys, "b")) s.keyB = readRbt(*b, "keys.b", s.keyB);
    }
    if (const json* eye = member(root, "eye")) s.eye = readRbt(*eye, "eye", s.eye);
    if (const json* alpha = member(root, "alpha")) s.alpha = readNumber(*alpha, "alpha");
    if (const json* target = member(root, "target"))
        s.target = readEnum<ui::DragTarget>(*target, "target", kTargets);
    if (const json* frame = member(root, "frame"))
        s.frame = readEnum<ui::ArcballFrame>(*frame, "frame", kFrames);
    if (const json* path = member(root, "path")) s.path = readEnum<PowerPath>(*path, "path", kPaths);
    if (const json* order = member(root, "euler_order"))
        s.eulerOrder = readEulerOrder(*order, "euler_order");
    if (const json* drag = member(root, "last_drag")) {
        if (drag->is_null()) s.lastDrag.reset();
        else s.lastDrag = readLastDrag(*drag);
    }
    if (const json* formulas = member(root, "show_formulas")) {
        if (!formulas->is_boolean())
            fail("show_formulas", "expected true or false, got " + kindOf(*formulas));
        s.showFormulas = formulas->get<bool>();
    }
    if (const json* font = member(root, "font_size")) {
        const double size = readNumber(*font, "font_size");
        if (!(size > 0.0 && size <= 1000.0))
            fail("font_size", "expected a size in pixels in (0, 1000], got " + font->dump());
        s.fontSize = static_cast<float>(size);
    }
    if (const json* card = member(root, "card")) s.card = readCard(*card);
    return s;
}

ordered_json toJson(const Vec3& v) { return ordered_json::array({v.x, v.y, v.z}); }
ordered_json toJson(const Quat& q) { return ordered_json::array({q.w, q.x, q.y, q.z}); }
ordered_json toJson(const Rbt& m) { return ordered_json{{"t", toJson(m.t)}, {"q", toJson(m.r)}}; }

std::string errnoText(int error) { return std::strerror(error); }

// A temporary name beside `path` that no other writer (thread or process) picks.
std::string temporaryPathBeside(const std::filesystem::path& path) {
    static std::atomic<unsigned> counter{0};
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
    return (folder / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                      std::to_string(counter++)))
        .string();
}

}  // namespace

ui::AppState parseState(const std::string& jsonText, const ui::AppState& defaults) {
    try {
        return readState(jsonText, defaults);
    } catch (const FieldError& e) {
        throw UsageError("state: " + e.field + ": " + e.why);
    }
}

ui::AppState loadStateFile(const std::string& path, const ui::AppState& defaults) {
    const std::string name = "state file " + quotedForMessage(path);
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw UsageError(name + ": is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw UsageError("cannot read " + name + ": " + errnoText(errno));
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw UsageError("cannot read " + name + ": " + errnoText(errno));
    try {
        return readState(text, defaults);
    } catch (const FieldError& e) {
        throw UsageError(name + ": " + e.field + ": " + e.why);
    }
}

std::string serializeState(const ui::AppState& state) {
    // nlohmann writes each double in the shortest form that reads back as the same double
    // (at most 17 significant digits), so serialize → parse is exact.
    ordered_json j;
    j["version"] = kStateVersion;
    j["keys"] = ordered_json{{"a", toJson(state.keyA)}, {"b", toJson(state.keyB)}};
    j["eye"] = toJson(state.eye);
    j["alpha"] = state.alpha;
    j["target"] = nameOf<ui::DragTarget>(state.target, kTargets);
    j["frame"] = nameOf<ui::ArcballFrame>(state.frame, kFrames);
    j["path"] = nameOf<PowerPath>(state.path, kPaths);
    j["euler_order"] = std::string(toString(state.eulerOrder));
    if (state.lastDrag) {
        j["last_drag"] = ordered_json{{"v0", toJson(state.lastDrag->v0)},
                                      {"v1", toJson(state.lastDrag->v1)},
                                      {"quat", toJson(state.lastDrag->quat)},
                                      {"mode", nameOf<ArcballMode>(state.lastDrag->mode, kDragModes)}};
    } else {
        j["last_drag"] = nullptr;
    }
    j["font_size"] = static_cast<double>(state.fontSize);
    j["show_formulas"] = state.showFormulas;
    return j.dump();
}

void saveStateFile(const std::string& path, const ui::AppState& state) {
    writeFileAtomically(path, serializeState(state) + "\n");
}

void writeFileAtomically(const std::string& path, const std::string& bytes) {
    const std::string name = quotedForMessage(path);
    const std::filesystem::path target(path);
    if (path.empty() || !target.has_filename())
        throw UsageError("cannot write " + name + ": not a file name");
    std::string temporary;
    int fd = -1;
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
        temporary = temporaryPathBeside(target);
        fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST) break;
    }
    if (fd < 0) throw UsageError("cannot write " + name + ": " + errnoText(errno));

    // From here on a failure removes the temporary file, so nothing is left behind.
    const auto abandon = [&](int error) {
        if (fd >= 0) ::close(fd);
        ::unlink(temporary.c_str());
        throw UsageError("cannot write " + name + ": " + errnoText(error));
    };
    for (std::size_t written = 0; written < bytes.size();) {
        const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) abandon(errno);
        written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) abandon(errno);
    const int closed = ::close(fd);
    fd = -1;
    if (closed != 0) abandon(errno);
    if (std::rename(temporary.c_str(), path.c_str()) != 0) abandon(errno);
}

}  // namespace rotlab::app
