// The state file (app/files/state_file.h): parse, serialize, load and the atomic save.
#include "app/cli/cli_args.h"
#include "app/files/output_files.h"
#include "app/files/state_file.h"

#include "support/error_message.h"

#include "support/temp_folder.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using rotlab::Quat;
using rotlab::Rbt;
using rotlab::Vec3;
using rotlab::app::UsageError;
using rotlab::sandbox::AppState;

using rotlab::testing::usageErrorOf;

// Bitwise comparison of every field the state file holds (not playback or a live drag).
void expectSameSavedFields(const AppState& a, const AppState& b) {
    const auto sameRbt = [](const Rbt& x, const Rbt& y) { return x.t == y.t && x.r == y.r; };
    ASSERT_EQ(a.keys.size(), b.keys.size());
    for (std::size_t i = 0; i < a.keys.size(); ++i) EXPECT_TRUE(sameRbt(a.keys[i], b.keys[i])) << i;
    EXPECT_TRUE(sameRbt(a.eye, b.eye));
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.target, b.target);
    EXPECT_EQ(a.selectedKey, b.selectedKey);
    EXPECT_EQ(a.scheme, b.scheme);
    EXPECT_EQ(a.frame, b.frame);
    EXPECT_EQ(a.path, b.path);
    EXPECT_EQ(a.euler, b.euler);
    ASSERT_EQ(a.lastDrag.has_value(), b.lastDrag.has_value());
    if (a.lastDrag) {
        EXPECT_EQ(a.lastDrag->v0, b.lastDrag->v0);
        EXPECT_EQ(a.lastDrag->v1, b.lastDrag->v1);
        EXPECT_EQ(a.lastDrag->quat, b.lastDrag->quat);
    }
    EXPECT_EQ(a.fontSize, b.fontSize);
}

// A seeded random state with unit quaternions (as the app keeps them) and awkward numbers.
AppState randomState(std::mt19937_64& rng) {
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> uniform(-1e3, 1e3);
    const auto unitQuat = [&] {
        return rotlab::normalize(Quat{normal(rng), normal(rng), normal(rng), normal(rng)});
    };
    // Awkward magnitudes within the state's ranges (|t| ≤ 1e6 per coordinate).
    const auto vec = [&] { return Vec3{uniform(rng), uniform(rng) * 1e-9, uniform(rng) * 1e3}; };
    const auto direction = [&] { return rotlab::unitVector(Vec3{normal(rng), normal(rng), normal(rng)}); };
    AppState s;
    s.keys.resize(2 + rng() % 63);  // 2 … 64 keys
    for (Rbt& key : s.keys) key = {vec(), unitQuat()};
    s.eye = {vec(), unitQuat()};
    const double end = static_cast<double>(s.keys.size() - 1);
    s.time = std::uniform_real_distribution<double>(0, end)(rng);
    s.selectedKey = rng() % s.keys.size();
    s.target = static_cast<rotlab::sandbox::DragTarget>(rng() % 2);
    s.scheme = static_cast<rotlab::SplineScheme>(rng() % 3);
    s.frame = static_cast<rotlab::sandbox::ArcballFrame>(rng() % 2);
    s.path = static_cast<rotlab::PowerPath>(rng() % 3);
    s.euler = {rotlab::kAllEulerOrders[rng() % 12],
               rng() % 2 ? rotlab::EulerFrame::Extrinsic : rotlab::EulerFrame::Intrinsic};
    if (rng() % 2) {
        rotlab::sandbox::LastDrag d;
        d.v0 = direction();
        d.v1 = direction();
        d.quat = unitQuat();
        s.lastDrag = d;
    }
    s.fontSize = static_cast<float>(10.0 + 38.0 * std::uniform_real_distribution<double>(0, 1)(rng));
    return s;
}

TEST(StateFile, SerializeThenParseIsExactOverARandomSweep) {
    std::mt19937_64 rng(20261214);
    for (int i = 0; i < 2000; ++i) {
        const AppState s = randomState(rng);
        const std::string text = rotlab::app::serializeState(s);
        const AppState back = rotlab::app::parseState(text);
        expectSameSavedFields(s, back);
        EXPECT_EQ(rotlab::app::serializeState(back), text);
        if (::testing::Test::HasFailure()) break;
    }
}

TEST(StateFile, SerializedTextHasEveryDocumentedMemberOnOneLine) {
    const std::string text = rotlab::app::serializeState(AppState{});
    EXPECT_EQ(text.find('\n'), std::string::npos);
    for (const char* key : {"\"version\":3", "\"keys\":[{\"t\":", "\"eye\"", "\"time\":0.5",
                            "\"target\":\"key\"", "\"selected\":1", "\"frame\":\"object-eye\"", "\"path\":\"short\"",
                            "\"euler_order\":\"XYZ\"", "\"euler_extrinsic\":false",
                            "\"last_drag\":null", "\"font_size\""})
        EXPECT_NE(text.find(key), std::string::npos) << key << " in " << text;
}

TEST(StateFile, ReadsTheEulerConventionWithItsOptionalFrame) {
    const AppState s = rotlab::app::parseState(
        R"({"version": 1, "euler_order": "ZXZ", "euler_extrinsic": true})");
    EXPECT_EQ(s.euler, rotlab::extrinsic(rotlab::EulerOrder::ZXZ));
    AppState back = rotlab::app::parseState(rotlab::app::serializeState(s));
    EXPECT_EQ(back.euler, s.euler);
}

TEST(StateFile, MissingMembersKeepTheDefaults) {
    AppState defaults;
    defaults.time = 0.25;
    defaults.target = rotlab::sandbox::DragTarget::Eye;
    const AppState s = rotlab::app::parseState(R"({"version": 1, "keys": {"a": {"t": [1, 2, 3]}}})", defaults);
    EXPECT_EQ(s.keys[0].t, (Vec3{1, 2, 3}));
    EXPECT_EQ(s.keys[0].r, defaults.keys[0].r);
    EXPECT_EQ(s.keys[1].r, defaults.keys[1].r);
    EXPECT_EQ(s.time, 0.25);
    EXPECT_EQ(s.target, rotlab::sandbox::DragTarget::Eye);
}

TEST(StateFile, ReadsEveryMember) {
    const AppState s = rotlab::app::parseState(R"({"version": 1,
        "keys": {"a": {"t": [1, 0, 0], "q": [0, 0, 0, 1]}, "b": {"t": [0, 1, 0], "q": [0, 1, 0, 0]}},
        "eye": {"t": [0, 0, 5], "q": [1, 0, 0, 0]}, "alpha": 0.75, "target": "eye",
        "frame": "world-eye", "path": "long", "euler_order": "zyx",
        "last_drag": {"v0": [0, 0, 1], "v1": [1, 0, 0], "quat": [0, 0, 1, 0]}, "font_size": 32})");
    EXPECT_EQ(s.keys[0].r, (Quat{0, 0, 0, 1}));
    EXPECT_EQ(s.keys[1].t, (Vec3{0, 1, 0}));
    EXPECT_EQ(s.eye.t, (Vec3{0, 0, 5}));
    EXPECT_EQ(s.time, 0.75);
    EXPECT_EQ(s.target, rotlab::sandbox::DragTarget::Eye);
    EXPECT_EQ(s.frame, rotlab::sandbox::ArcballFrame::WorldEye);
    EXPECT_EQ(s.path, rotlab::PowerPath::Long);
    EXPECT_EQ(s.euler.order, rotlab::EulerOrder::ZYX);
    EXPECT_EQ(s.euler.frame, rotlab::EulerFrame::Intrinsic);  // no euler_extrinsic: as before
    ASSERT_TRUE(s.lastDrag.has_value());
    EXPECT_EQ(s.lastDrag->v1, (Vec3{1, 0, 0}));
    EXPECT_EQ(s.lastDrag->quat, (Quat{0, 0, 1, 0}));
    EXPECT_EQ(s.fontSize, 32.0f);
}

TEST(StateFile, ReadsADemosCardButNeverWritesIt) {
    const AppState s = rotlab::app::parseState(R"({"version": 1,
        "card": {"title": "Titre — α", "text": "Two sentences.", "claim": "θ = 2φ"}})");
    ASSERT_TRUE(s.card.has_value());
    EXPECT_EQ(s.card->title, "Titre — α");
    EXPECT_EQ(s.card->text, "Two sentences.");
    EXPECT_EQ(s.card->claim, "θ = 2φ");
    EXPECT_EQ(rotlab::app::serializeState(s).find("card"), std::string::npos);
    const AppState titleOnly = rotlab::app::parseState(R"({"version": 1, "card": {"title": "T"}})");
    ASSERT_TRUE(titleOnly.card.has_value());
    EXPECT_TRUE(titleOnly.card->text.empty());
    EXPECT_FALSE(rotlab::app::parseState(R"({"version": 1})").card.has_value());
}

TEST(StateFile, NullLastDragMeansNoDragEvenIfTheDefaultHasOne) {
    AppState defaults;
    defaults.lastDrag = rotlab::sandbox::LastDrag{};
    EXPECT_FALSE(rotlab::app::parseState(R"({"version": 1, "last_drag": null})", defaults).lastDrag);
}

TEST(StateFile, NonUnitQuaternionsAreNormalized) {
    const AppState s = rotlab::app::parseState(R"({"version": 1, "keys": {"b": {"q": [0, 0, 3, 4]}}})");
    EXPECT_EQ(s.keys[1].r.w, 0.0);
    EXPECT_EQ(s.keys[1].r.x, 0.0);
    EXPECT_DOUBLE_EQ(s.keys[1].r.y, 0.6);
    EXPECT_DOUBLE_EQ(s.keys[1].r.z, 0.8);
}

TEST(StateFile, DragStyleConstraintAndS3AreOptionalMembersWrittenOnlyWhenSet) {
    // The defaults write exactly what version 1 always wrote.
    const std::string plain = rotlab::app::serializeState(AppState{});
    for (const char* key : {"drag_style", "constraint_axes", "constraint_pick", "s3_view"})
        EXPECT_EQ(plain.find(key), std::string::npos) << key;
    AppState s;
    s.dragStyle = rotlab::DragStyle::Trackball;
    s.constraintAxes = rotlab::sandbox::ConstraintAxes::Object;
    s.constraintPick = rotlab::sandbox::ConstraintPick::Z;
    s.showS3 = true;
    const std::string text = rotlab::app::serializeState(s);
    for (const char* key : {"\"drag_style\":\"trackball\"", "\"constraint_axes\":\"object\"",
                            "\"constraint_pick\":\"z\"", "\"s3_view\":true"})
        EXPECT_NE(text.find(key), std::string::npos) << key << " in " << text;
    const AppState back = rotlab::app::parseState(text);
    EXPECT_EQ(back.dragStyle, rotlab::DragStyle::Trackball);
    EXPECT_EQ(back.constraintAxes, rotlab::sandbox::ConstraintAxes::Object);
    EXPECT_EQ(back.constraintPick, rotlab::sandbox::ConstraintPick::Z);
    EXPECT_TRUE(back.showS3);
    EXPECT_NE(usageErrorOf([] { rotlab::app::parseState(R"({"version": 1, "drag_style": "spin"})"); })
                  .find("drag_style"),
              std::string::npos);
    EXPECT_NE(usageErrorOf([] { rotlab::app::parseState(R"({"version": 1, "s3_view": 1})"); }).find("s3_view"),
              std::string::npos);
}

TEST(StateFile, EulerTurnsIsAnOptionalMemberShowingTheOneByOneTurnsAtItsStep) {
    // Absent (older files) or null: the lerp, as before; the default writes nothing new.
    EXPECT_FALSE(rotlab::app::parseState(R"({"version": 1})").turns.shown);
    EXPECT_FALSE(rotlab::app::parseState(R"({"version": 1, "euler_turns": null})").turns.shown);
    EXPECT_EQ(rotlab::app::serializeState(AppState{}).find("euler_turns"), std::string::npos);
    const AppState s = rotlab::app::parseState(R"({"version": 1, "euler_turns": 1.5})");
    EXPECT_TRUE(s.turns.shown);
    EXPECT_EQ(s.turns.step, 1.5);
    const AppState back = rotlab::app::parseState(rotlab::app::serializeState(s));
    EXPECT_TRUE(back.turns.shown);
    EXPECT_EQ(back.turns.step, 1.5);
}

TEST(StateFile, TheSameMemberNameInDifferentObjectsIsNoDuplicate) {
    const AppState s = rotlab::app::parseState(
        R"({"version": 2, "keys": [{"t": [1, 0, 0], "q": [1, 0, 0, 0]}, {"t": [2, 0, 0], "q": [0, 1, 0, 0]}],
            "eye": {"t": [0, 0, 9], "q": [1, 0, 0, 0]}})");
    ASSERT_EQ(s.keys.size(), 2u);
    EXPECT_EQ(s.keys[1].t, (Vec3{2, 0, 0}));
    EXPECT_EQ(s.eye.t, (Vec3{0, 0, 9}));
}

// The duplicate check keeps one step per open level, not each level's whole path: a text
// nested 400,000 deep (within the 1 MiB limit) is read, not a quadratic heap of paths.
TEST(StateFile, ADeeplyNestedMemberIsReadAndADuplicateInsideItNamedByItsPath) {
    constexpr std::size_t kDepth = 400'000;
    const std::string deep = R"({"version": 1, "x": )" + std::string(kDepth, '[') + std::string(kDepth, ']') + "}";
    EXPECT_EQ(rotlab::app::parseState(deep).time, AppState{}.time);
    EXPECT_EQ(usageErrorOf([] { rotlab::app::parseState(R"({"version": 1, "x": [[0, [{"a": 1, "a": 2}]]]})"); }),
              "state: x[0][1][0].a: given twice (each member may appear once)");
}

// The card's strings are drawn as one text item each: each has a limit in bytes, named.
TEST(StateFile, ACardStringPastItsLimitIsRefusedNamingTheMember) {
    const auto card = [](const std::string& member, std::size_t bytes) {
        std::string title = member == "title" ? std::string(bytes, 'x') : "t";
        std::string text = R"({"version": 2, "card": {"title": ")" + title + "\"";
        if (member != "title") text += ", \"" + member + "\": \"" + std::string(bytes, 'y') + "\"";
        return text + "}}";
    };
    using rotlab::app::kMaxCardClaimBytes;
    using rotlab::app::kMaxCardTextBytes;
    using rotlab::app::kMaxCardTitleBytes;
    EXPECT_EQ(rotlab::app::parseState(card("title", kMaxCardTitleBytes)).card->title.size(), kMaxCardTitleBytes);
    EXPECT_EQ(rotlab::app::parseState(card("text", kMaxCardTextBytes)).card->text.size(), kMaxCardTextBytes);
    EXPECT_EQ(rotlab::app::parseState(card("claim", kMaxCardClaimBytes)).card->claim.size(), kMaxCardClaimBytes);
    EXPECT_EQ(usageErrorOf([&] { rotlab::app::parseState(card("title", 30000)); }),
              "state: card.title: too long: 30000 bytes (at most 256)");
    EXPECT_EQ(usageErrorOf([&] { rotlab::app::parseState(card("text", 25000)); }),
              "state: card.text: too long: 25000 bytes (at most 4096)");
    EXPECT_EQ(usageErrorOf([&] { rotlab::app::parseState(card("claim", kMaxCardClaimBytes + 1)); }),
              "state: card.claim: too long: 1025 bytes (at most 1024)");
}

TEST(StateFile, UnknownMembersAreIgnored) {
    EXPECT_NO_THROW(rotlab::app::parseState(R"({"version": 1, "comment": "hi", "keys": {"c": 3}})"));
}

struct BadState {
    const char* property;
    std::string_view json;  // a string_view, so a NUL inside it is kept
    const char* message;  // the whole expected message
};

void PrintTo(const BadState& c, std::ostream* os) { *os << c.property; }

class StateFileBadInput : public ::testing::TestWithParam<BadState> {};

TEST_P(StateFileBadInput, ThrowsOneLineNamingTheField) {
    const std::string message = usageErrorOf([] { rotlab::app::parseState(std::string(GetParam().json)); });
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(message.rfind(GetParam().message, 0), 0u) << message;
}

const BadState kBadStates[] = {
    {"NotJson", "{version: 1", "state: (text): not valid JSON"},
    {"NanLiteralIsNotJson", R"({"version": 1, "alpha": NaN})", "state: (text): not valid JSON"},
    {"OverflowingNumber", R"({"version": 1, "alpha": 1e999})", "state: (text): not valid JSON"},
    {"TopLevelArray", "[1]", "state: (top level): expected an object, got an array"},
    {"MissingVersion", R"({"alpha": 0.5})", "state: version: missing (this rotlab reads versions 1 to 3)"},
    {"UnknownVersion", R"({"version": 4})", "state: version: unsupported version 4 (this rotlab reads versions 1 to 3)"},
    {"VersionAsString", R"({"version": "1"})", "state: version: expected the number 1, 2 or 3, got a string"},
    // Version 2: the list of keys, the time and the selected key, each named with its range.
    {"V2KeysNotAList", R"({"version": 2, "keys": {"a": {}}})", "state: keys: expected a list of 2 to 100000 keys, got an object"},
    {"V2OneKey", R"({"version": 2, "keys": [{"q": [1, 0, 0, 0]}]})", "state: keys: expected a list of 2 to 100000 keys, got 1"},
    {"V2KeyZeroQuaternion", R"({"version": 2, "keys": [{}, {}, {"q": [0, 0, 0, 0]}]})", "state: keys[2].q: the zero quaternion is not a rotation"},
    {"V2KeyNotAnObject", R"({"version": 2, "keys": [{}, 3]})", "state: keys[1]: expected an object, got a number"},
    {"V2TimePastTheLastKey", R"({"version": 2, "keys": [{}, {}, {}], "time": 2.5})", "state: time: expected a number (0 to N−1) in [0, 2], got 2.5"},
    {"V2TimeNegative", R"({"version": 2, "time": -0.5})", "state: time: expected a number (0 to N−1) in [0, 1], got -0.5"},
    {"V2SelectedPastTheLastKey", R"({"version": 2, "keys": [{}, {}, {}], "selected": 3})", "state: selected: expected a whole number in [0, 2], got 3"},
    {"V2SelectedNotWhole", R"({"version": 2, "selected": 0.5})", "state: selected: expected a whole number in [0, 1], got 0.5"},
    {"UnknownScheme", R"({"version": 2, "scheme": "bezier"})", "state: scheme: unknown value 'bezier' (expected one of \"slerp\", \"catmull-rom\", \"squad\")"},
    {"V2TargetIsKeyOrEye", R"({"version": 2, "target": "a"})", "state: target: unknown value 'a' (expected one of \"key\", \"eye\")"},
    {"QuatWithThreeNumbers", R"({"version": 1, "keys": {"a": {"q": [1, 0, 0]}}})", "state: keys.a.q: expected 4 numbers, got 3"},
    {"QuatAsString", R"({"version": 1, "keys": {"a": {"q": "1,0,0,0"}}})", "state: keys.a.q: expected 4 numbers, got a string"},
    {"NanAsStringInQuat", R"({"version": 1, "keys": {"b": {"q": [1, "NaN", 0, 0]}}})", "state: keys.b.q: expected 4 numbers, item 2 is a string"},
    {"NullInTranslation", R"({"version": 1, "keys": {"b": {"t": [0, null, 0]}}})", "state: keys.b.t: expected 3 numbers, item 2 is null"},
    {"ZeroQuaternion", R"({"version": 1, "eye": {"q": [0, 0, 0, 0]}})", "state: eye.q: the zero quaternion is not a rotation"},
    {"KeysNotAnObject", R"({"version": 1, "keys": []})", "state: keys: expected an object, got an array"},
    {"KeyNotAnObject", R"({"version": 1, "keys": {"a": 5}})", "state: keys.a: expected an object, got a number"},
    {"AlphaNull", R"({"version": 1, "alpha": null})", "state: alpha: expected a number, got null"},
    {"AlphaString", R"({"version": 1, "alpha": "0.5"})", "state: alpha: expected a number, got a string"},
    {"UnknownTarget", R"({"version": 1, "target": "c"})", "state: target: unknown value 'c' (expected one of \"a\", \"b\", \"eye\")"},
    {"FrameNotString", R"({"version": 1, "frame": 3})", "state: frame: expected one of \"object-eye\", \"world-eye\", got a number"},
    {"UnknownPath", R"({"version": 1, "path": "sideways"})", "state: path: unknown value 'sideways'"},
    {"UnknownEulerOrder", R"({"version": 1, "euler_order": "XXY"})", "state: euler_order: unknown order 'XXY'"},
    {"EulerExtrinsicNotABool", R"({"version": 1, "euler_extrinsic": 1})", "state: euler_extrinsic: expected true or false"},
    {"EulerTurnsPastThree", R"({"version": 1, "euler_turns": 4})", "state: euler_turns: expected a step in [0, 3], got 4"},
    {"EulerTurnsNotANumber", R"({"version": 1, "euler_turns": true})", "state: euler_turns: expected a number, got a boolean"},
    {"LastDragMissingV1", R"({"version": 1, "last_drag": {"v0": [0, 0, 1], "quat": [1, 0, 0, 0]}})", "state: last_drag.v1: missing"},
    {"LastDragZeroQuat", R"({"version": 1, "last_drag": {"v0": [0, 0, 1], "v1": [0, 0, 1], "quat": [0, 0, 0, 0]}})", "state: last_drag.quat: the zero quaternion"},
    {"LastDragNotObject", R"({"version": 1, "last_drag": true})", "state: last_drag: expected an object, got a boolean"},
    {"NegativeFontSize", R"({"version": 1, "font_size": -1})", "state: font_size: expected pixels in [10, 48], got -1"},
    // The state is validated whole, with the ranges its flags have.
    {"FontSizeAboveTheWindowsRange", R"({"version": 1, "font_size": 1000})", "state: font_size: expected pixels in [10, 48], got 1000"},
    {"FontSizeBelowTheWindowsRange", R"({"version": 1, "font_size": 9.5})", "state: font_size: expected pixels in [10, 48], got 9.5"},
    {"AlphaHuge", R"({"version": 1, "alpha": 1e308})", "state: alpha: expected a number in [0, 1], got 1e+308"},
    {"AlphaBelowZero", R"({"version": 1, "alpha": -5})", "state: alpha: expected a number in [0, 1], got -5"},
    {"AlphaAboveOne", R"({"version": 1, "alpha": 2})", "state: alpha: expected a number in [0, 1], got 2"},
    {"LastDragZeroV0", R"({"version": 1, "last_drag": {"v0": [0, 0, 0], "v1": [0, 0, 1], "quat": [1, 0, 0, 0]}})", "state: last_drag.v0: expected a non-zero vector (a direction), got [0,0,0]"},
    {"LastDragZeroV1", R"({"version": 1, "last_drag": {"v0": [0, 0, 1], "v1": [0, -0.0, 0], "quat": [1, 0, 0, 0]}})", "state: last_drag.v1: expected a non-zero vector (a direction)"},
    {"EyeFarBeyondTheView", R"({"version": 1, "eye": {"t": [0, 0, 1e300]}})", "state: eye.t: expected each coordinate in [-1000000, 1000000], got [0,0,1e+300]"},
    {"KeyTranslationHuge", R"({"version": 1, "keys": {"a": {"t": [-2e6, 0, 0]}}})", "state: keys.a.t: expected each coordinate in [-1000000, 1000000]"},
    {"BytesAfterANul", std::string_view("{\"version\": 1}\0garbage", 22), "state: (text): a NUL byte at offset 14 (a state is text)"},
    {"ControlBytesAreEscaped", "{\"version\": 1, \"target\": \"\\u001b[2J\\u000c\"}", "state: target: unknown value '\\x1b[2J\\x0c'"},
    {"CardNotObject", R"({"version": 1, "card": "hello"})", "state: card: expected an object, got a string"},
    {"CardWithoutTitle", R"({"version": 1, "card": {"text": "t"}})", "state: card.title: missing"},
    {"CardEmptyTitle", R"({"version": 1, "card": {"title": ""}})", "state: card.title: empty (a card needs a title)"},
    {"CardTextNotString", R"({"version": 1, "card": {"title": "t", "text": ["a"]}})", "state: card.text: expected a string, got an array"},
    {"CardInvalidUtf8", "{\"version\": 1, \"card\": {\"title\": \"\xff\"}}", "state: (text): not valid JSON"},
    // A member given twice is refused by name, wherever it is (nlohmann's DOM keeps the last).
    {"DuplicateVersion", R"({"version": 2, "version": 1})", "state: version: given twice (each member may appear once)"},
    {"DuplicateNestedMember", R"({"version": 2, "keys": [{}, {"q": [1, 0, 0, 0], "q": [0, 1, 0, 0]}]})", "state: keys[1].q: given twice"},
    {"DuplicateCardMember", R"({"version": 1, "card": {"title": "a", "title": "b"}})", "state: card.title: given twice"},
    {"DuplicateUnknownMember", R"({"version": 1, "x": {"y": [[1], {"z": 1, "z": 2}]}})", "state: x.y[1].z: given twice"},
    {"DuplicateAfterANestedObject", R"({"version": 1, "eye": {"t": [0, 0, 5]}, "eye": {}})", "state: eye: given twice"},
};

INSTANTIATE_TEST_SUITE_P(AllFields, StateFileBadInput, ::testing::ValuesIn(kBadStates),
                         [](const ::testing::TestParamInfo<BadState>& param) {
                             return std::string(param.param.property);
                         });

// A fresh folder under the system's temporary directory, removed afterwards.
class StateFileOnDisk : public rotlab::testing::TempFolderTest {};

TEST_F(StateFileOnDisk, SaveThenLoadRoundTripsAndLeavesOnlyTheFile) {
    std::mt19937_64 rng(7);
    const AppState s = randomState(rng);
    const std::string path = (dir_ / "state.json").string();
    rotlab::app::saveStateFile(path, s);
    expectSameSavedFields(s, rotlab::app::loadStateFile(path));
    EXPECT_EQ(filesInDir(), std::vector<std::string>{"state.json"});
}

TEST_F(StateFileOnDisk, WriteReplacesAnExistingFileWhole) {
    const fs::path path = dir_ / "out.txt";
    rotlab::app::writeFileAtomically(path.string(), std::string(10000, 'x'));
    rotlab::app::writeFileAtomically(path.string(), "short");
    EXPECT_EQ(read(path), "short");
    EXPECT_EQ(filesInDir(), std::vector<std::string>{"out.txt"});
}

TEST_F(StateFileOnDisk, WriteIntoAMissingFolderNamesThePathAndLeavesNothing) {
    const std::string path = (dir_ / "no-such-folder" / "state.json").string();
    const std::string message = usageErrorOf([&] { rotlab::app::writeFileAtomically(path, "{}"); });
    EXPECT_NE(message.find("cannot write '" + path + "'"), std::string::npos) << message;
    EXPECT_NE(message.find(std::strerror(ENOENT)), std::string::npos) << message;
    EXPECT_TRUE(filesInDir().empty());
}

TEST_F(StateFileOnDisk, WriteBelowAFileNamesThePathAndLeavesNothing) {
    rotlab::app::writeFileAtomically((dir_ / "plain").string(), "x");
    const std::string path = (dir_ / "plain" / "state.json").string();
    EXPECT_NE(usageErrorOf([&] { rotlab::app::saveStateFile(path, AppState{}); }).find(path), std::string::npos);
    EXPECT_EQ(filesInDir(), std::vector<std::string>{"plain"});
}

TEST_F(StateFileOnDisk, WriteOntoADirectoryFailsAndRemovesItsTemporaryFile) {
    fs::create_directory(dir_ / "taken");
    const std::string path = (dir_ / "taken").string();
    EXPECT_NE(usageErrorOf([&] { rotlab::app::writeFileAtomically(path, "data"); }).find(path), std::string::npos);
    EXPECT_EQ(filesInDir(), std::vector<std::string>{"taken"});
}

TEST_F(StateFileOnDisk, WriteToAPathEndingInASlashIsRefused) {
    const std::string path = dir_.string() + "/";
    EXPECT_NE(usageErrorOf([&] { rotlab::app::writeFileAtomically(path, "data"); }).find("not a file name"),
              std::string::npos);
    EXPECT_TRUE(filesInDir().empty());
}

TEST_F(StateFileOnDisk, LoadingAMissingFileNamesIt) {
    const std::string path = (dir_ / "absent.json").string();
    const std::string message = usageErrorOf([&] { rotlab::app::loadStateFile(path); });
    EXPECT_NE(message.find("cannot read state file '" + path + "'"), std::string::npos) << message;
}

TEST_F(StateFileOnDisk, LoadingAMalformedFileNamesTheFileAndTheField) {
    const std::string path = (dir_ / "bad.json").string();
    rotlab::app::writeFileAtomically(path, R"({"version": 1, "keys": {"a": {"q": [1, 0]}}})");
    EXPECT_EQ(usageErrorOf([&] { rotlab::app::loadStateFile(path); }),
              "state file '" + path + "': keys.a.q: expected 4 numbers, got 2");
}

// The limit is on the file's own bytes: whitespace counts, though the state re-serialized
// would be small.
TEST_F(StateFileOnDisk, TheSizeLimitIsOnTheRawBytesAndNamesTheLimit) {
    const std::string path = (dir_ / "padded.json").string();
    {
        std::ofstream out(path, std::ios::binary);
        out << "{\"version\": 1" << std::string(rotlab::app::kMaxStateBytes, ' ') << "}";
    }
    EXPECT_EQ(usageErrorOf([&] { rotlab::app::loadStateFile(path); }),
              "state file '" + path + "': too large (a state file is at most 33554432 bytes)");
}

// A recording's keys at 17 digits, each number as long as a double prints: `count` keys with
// their times.
AppState longestKeys(std::size_t count) {
    AppState s;
    s.keys.clear();
    for (std::size_t k = 0; k < count; ++k) {
        const double tiny = -1.2345678901234567e-200;
        s.keys.push_back(Rbt{{tiny, tiny, tiny}, Quat{1.0, tiny, tiny, tiny}});
        s.keyTimes.push_back(k == 0 ? 0.0 : 1234.5678901234567 + 0.1234567890123457 * static_cast<double>(k));
    }
    s.time = 0.0;
    return s;
}

TEST(StateFile, AStateOfAsManyKeysAsTheWindowHoldsFitsTheFileLimit) {
    // The bytes a key adds, at its longest, measured on 1,000 and 2,000 keys.
    const std::size_t thousand = rotlab::app::stateFileText(longestKeys(1000)).size();
    const std::size_t perKey = (rotlab::app::stateFileText(longestKeys(2000)).size() - thousand) / 1000;
    EXPECT_GE(perKey, 150u);
    EXPECT_LE(thousand + perKey * (rotlab::sandbox::kMaxKeys - 1000), rotlab::app::kMaxStateBytes);
}

TEST_F(StateFileOnDisk, AStateOfTenThousandRecordedKeysRoundTripsExactly) {
    // Past what a 1 MiB limit held (about 5,000 keys): --state-out's file loads again.
    const AppState saved = longestKeys(10000);
    const std::string path = (dir_ / "recording.json").string();
    rotlab::app::saveStateFile(path, saved);
    ASSERT_GT(std::filesystem::file_size(path), std::size_t{1} << 20);
    const AppState loaded = rotlab::app::loadStateFile(path);
    ASSERT_EQ(loaded.keys.size(), saved.keys.size());
    EXPECT_EQ(loaded.keyTimes, saved.keyTimes);
    for (std::size_t k = 0; k < saved.keys.size(); ++k) {
        ASSERT_EQ(loaded.keys[k].t, saved.keys[k].t) << k;
        ASSERT_TRUE(loaded.keys[k].r == saved.keys[k].r) << k;
    }
}

TEST(StateFile, AMegabyteLongNumberIsRefusedInAShortLine) {
    const std::string text = R"({"version": 1, "x": [)" + std::string(1 << 20, '1') + "]}";
    const std::string message = usageErrorOf([&] { rotlab::app::parseState(text); });
    EXPECT_NE(message.find("not valid JSON: "), std::string::npos) << message.substr(0, 200);
    EXPECT_LT(message.size(), 300u);
}

TEST(StateFile, NestingDeeperThanTheDepthLimitIsRefusedNamingTheLimit) {
    const std::size_t depth = rotlab::app::kMaxStateDepth + 1;
    const std::string deep = R"({"version": 1, "x": )" + std::string(depth, '[') + std::string(depth, ']') + "}";
    EXPECT_EQ(usageErrorOf([&] { rotlab::app::parseState(deep); }), "state: (text): nested deeper than 524288 levels");
}

TEST_F(StateFileOnDisk, AFileStartingWithAUtf8ByteOrderMarkLoads) {
    const std::string path = (dir_ / "bom.json").string();
    {
        std::ofstream out(path, std::ios::binary);
        out << "\xEF\xBB\xBF{\"version\": 1, \"alpha\": 0.25}";
    }
    EXPECT_EQ(rotlab::app::loadStateFile(path).time, 0.25);
}

TEST_F(StateFileOnDisk, LoadingADirectoryIsAnError) {
    EXPECT_NE(usageErrorOf([&] { rotlab::app::loadStateFile(dir_.string()); }).find("is a directory"),
              std::string::npos);
}

}  // namespace

// ---- version 2: a list of keys ---------------------------------------------------------

TEST(StateFileV2, AVersion1FileLoadsAsTwoKeysWithAlphaAsTheTime) {
    AppState fiveKeys;
    fiveKeys.keys.resize(5);
    fiveKeys.selectedKey = 4;
    fiveKeys.time = 3.5;
    const AppState s = rotlab::app::parseState(R"({"version": 1,
        "keys": {"a": {"t": [1, 0, 0], "q": [0, 0, 0, 1]}, "b": {"t": [0, 1, 0], "q": [0, 1, 0, 0]}},
        "alpha": 0.75, "target": "a"})", fiveKeys);
    ASSERT_EQ(s.keys.size(), 2u);
    EXPECT_EQ(s.keys[0].r, (Quat{0, 0, 0, 1}));
    EXPECT_EQ(s.keys[1].t, (Vec3{0, 1, 0}));
    EXPECT_EQ(s.time, 0.75);
    EXPECT_EQ(s.target, rotlab::sandbox::DragTarget::Key);
    EXPECT_EQ(s.selectedKey, 0u);
    // "b" selects key 1; a v1 file without alpha keeps the default time, brought into [0, 1].
    const AppState b = rotlab::app::parseState(R"({"version": 1, "target": "b"})", fiveKeys);
    ASSERT_EQ(b.keys.size(), 2u);
    EXPECT_EQ(b.selectedKey, 1u);
    EXPECT_EQ(b.time, 1.0);
}

TEST(StateFileV2, TheCheckedInVersion1FileLoadsAsTwoKeys) {
    const AppState s = rotlab::app::loadStateFile(ROTLAB_TEST_DATA "/state-v1-before-optional-members.json");
    ASSERT_EQ(s.keys.size(), 2u);
    EXPECT_EQ(s.keys[0].t, (Vec3{0.25, 0, -0.5}));
    EXPECT_EQ(s.keys[1].r, (Quat{0.7071067811865476, 0, 0.7071067811865475, 0}));
    EXPECT_EQ(s.time, 0.25);
    EXPECT_EQ(s.target, rotlab::sandbox::DragTarget::Eye);
}

TEST(StateFileV2, ListOfKeysTimeAndSelectedRoundTrip) {
    AppState s;
    s.keys = {Rbt::identity(), Rbt{{1, 2, 3}, rotlab::fromAxisAngle({0, 1, 0}, 1.0)},
              Rbt{{0, 0, 0}, rotlab::fromAxisAngle({1, 0, 0}, 2.0)},
              Rbt{{-1, 0, 0.5}, rotlab::fromAxisAngle({0.3, 0.4, 1.0}, 2.5)}};
    s.time = 2.25;
    s.selectedKey = 3;
    s.scheme = rotlab::SplineScheme::Squad;
    const std::string text = rotlab::app::serializeState(s);
    EXPECT_NE(text.find("\"version\":3"), std::string::npos) << text;
    EXPECT_NE(text.find("\"time\":2.25"), std::string::npos) << text;
    EXPECT_EQ(text.find("\"alpha\""), std::string::npos) << text;
    const AppState back = rotlab::app::parseState(text);
    expectSameSavedFields(s, back);
    EXPECT_EQ(rotlab::app::serializeState(back), text);
    EXPECT_EQ(back.scheme, rotlab::SplineScheme::Squad);
    EXPECT_NE(text.find("\"scheme\":\"squad\""), std::string::npos) << text;
}

TEST(StateFileV2, AShorterListBringsTheDefaultTimeAndSelectionIntoRange) {
    AppState defaults;
    defaults.keys.resize(6);
    defaults.time = 4.5;
    defaults.selectedKey = 5;
    const AppState s = rotlab::app::parseState(R"({"version": 2, "keys": [{}, {}, {}]})", defaults);
    ASSERT_EQ(s.keys.size(), 3u);
    EXPECT_EQ(s.time, 2.0);
    EXPECT_EQ(s.selectedKey, 2u);
}

// ---- version 3: the keys' own times ---------------------------------------------------------
namespace {

TEST(StateFileV3, KeyTimesRoundTripAndTheTimeRangeIsTheirs) {
    AppState s;
    s.keys = {Rbt::identity(), Rbt{{1, 0, 0}, rotlab::fromAxisAngle({0, 0, 1}, 1.0)},
              Rbt{{2, 0, 0}, rotlab::fromAxisAngle({0, 0, 1}, 2.0)}};
    s.keyTimes = {0.0, 0.0077, 0.1177};
    s.time = 0.1;
    const std::string text = rotlab::app::serializeState(s);
    EXPECT_NE(text.find("\"version\":3"), std::string::npos) << text;
    EXPECT_NE(text.find("\"key_times\":[0.0,0.0077,0.1177]"), std::string::npos) << text;
    const AppState back = rotlab::app::parseState(text);
    EXPECT_EQ(back.keyTimes, s.keyTimes);
    EXPECT_EQ(back.time, 0.1);
    // Without times nothing is written, and the keys are at 0 … N−1.
    EXPECT_EQ(rotlab::app::serializeState(AppState{}).find("key_times"), std::string::npos);
    const std::string past = R"({"version": 3, "keys": [{}, {}], "key_times": [0, 0.5], "time": 0.75})";
    EXPECT_EQ(usageErrorOf([&] { rotlab::app::parseState(past); }),
              "state: time: expected a number (0 to the last key's time) in [0, 0.5], got 0.75");
    for (const char* bad : {R"({"version": 3, "keys": [{}, {}], "key_times": [0, 0]})",
                            R"({"version": 3, "keys": [{}, {}], "key_times": [0.5, 1]})",
                            R"({"version": 3, "keys": [{}, {}], "key_times": [0, 1, 2]})"}) {
        const std::string message = usageErrorOf([&] { rotlab::app::parseState(bad); });
        EXPECT_EQ(message.rfind("state: key_times", 0), 0u) << bad << " → " << message;
    }
}

TEST(StateFileV3, AVersionTwoFileStillLoadsWithItsKeysAtTheirIndices) {
    const AppState s = rotlab::app::loadStateFile(ROTLAB_TEST_DATA "/state-v2-keys-at-their-indices.json");
    ASSERT_EQ(s.keys.size(), 3u);
    EXPECT_TRUE(s.keyTimes.empty());
    EXPECT_EQ(s.time, 1.5);
    EXPECT_EQ(s.selectedKey, 2u);
    EXPECT_EQ(s.scheme, rotlab::SplineScheme::CatmullRom);
    EXPECT_EQ(s.keys[2].t, (Vec3{1, 1, 0}));
    // A version 2 file's "key_times" (no version 2 writer wrote one) is not read.
    const AppState ignored = rotlab::app::parseState(R"({"version": 2, "keys": [{}, {}], "key_times": [0, 0.5]})");
    EXPECT_TRUE(ignored.keyTimes.empty());
}

}  // namespace
