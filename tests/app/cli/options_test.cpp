// The option tables of capture and the window (app/cli/options.h, capture_options.h,
// window_options.h): one repeat rule, declared conflicts, and the checks of single values.
#include "app/capture/capture_options.h"
#include "app/cli/options.h"
#include "app/window/window_options.h"

#include "support/error_message.h"
#include "support/temp_folder.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <string>
#include <utility>
#include <vector>

namespace rotlab::app {
namespace {

using rotlab::testing::usageErrorOf;

std::vector<std::string> withOutput(std::vector<std::string> args) {
    args.insert(args.begin(), {"-o", "/tmp/rotlab-options-test.png"});
    return args;
}

// Every capture option with a value it accepts (alone, beside -o x.png).
const std::vector<std::pair<std::string, std::string>> kCaptureValues = {
    {"--size", "10x10"},      {"--scale", "2"},       {"--state", "s.json"},   {"--demo", "d"},
    {"--alpha", "0.5"},       {"--time", "0.5"},      {"--keys", "k.csv"},     {"--scheme", "squad"},
    {"--from", "1,0,0,0"},    {"--to", "1,0,0,0"},    {"--pane", "quat"},      {"--font-size", "12"},
    {"--frames", "2"},        {"--sheet", "2x2"},     {"--input", "in.txt"},   {"--state-out", "o.json"},
    {"--caption", "text"},    {"--euler", "ZYX"},     {"--turns", "1"},
};
const std::vector<std::string> kCaptureSwitches = {"--fix-flips", "--no-inspector", "--ping-pong",
                                                   "--no-rings"};

TEST(CaptureOptions, EveryOptionGivenTwiceIsRefusedNamingIt) {
    for (const auto& [flag, value] : kCaptureValues) {
        EXPECT_EQ(usageErrorOf([&] { parseCaptureOptions(withOutput({flag, value, flag, value})); }),
                  "capture " + flag + ": given more than once");
    }
    for (const std::string& flag : kCaptureSwitches) {
        EXPECT_EQ(usageErrorOf([&] { parseCaptureOptions(withOutput({flag, flag})); }),
                  "capture " + flag + ": given more than once");
    }
    // -o and --output are one option; the message names the second as spelled.
    EXPECT_EQ(usageErrorOf([] { parseCaptureOptions({"-o", "a.png", "-o", "b.png"}); }),
              "capture -o: given more than once");
    EXPECT_EQ(usageErrorOf([] { parseCaptureOptions({"-o", "a.png", "--output", "b.png"}); }),
              "capture --output: given more than once");
    // --fps and --loop need an animation.
    EXPECT_EQ(usageErrorOf([] {
                  parseCaptureOptions({"-o", "a.webp", "--frames", "2", "--fps", "2", "--fps", "3"});
              }),
              "capture --fps: given more than once");
    EXPECT_EQ(usageErrorOf([] {
                  parseCaptureOptions({"-o", "a.gif", "--frames", "2", "--loop", "2", "--loop", "3"});
              }),
              "capture --loop: given more than once");
}

TEST(CaptureOptions, EachOptionOnceIsAccepted) {
    for (const auto& [flag, value] : kCaptureValues) {
        EXPECT_EQ(usageErrorOf([&] { parseCaptureOptions(withOutput({flag, value})); }), "") << flag;
    }
}

TEST(CaptureOptions, KeysFromAFileExcludeFromAndTo) {
    EXPECT_EQ(usageErrorOf([] { parseCaptureOptions(withOutput({"--keys", "k.csv", "--to", "1,0,0,0"})); }),
              "capture: --keys and --to exclude each other (the file's last row is the last key)");
    EXPECT_EQ(usageErrorOf([] { parseCaptureOptions(withOutput({"--from", "1,0,0,0", "--keys", "k.csv"})); }),
              "capture: --keys and --from exclude each other (the file's first row is key A)");
    // The pairs declared before keep their messages.
    EXPECT_EQ(usageErrorOf([] { parseCaptureOptions(withOutput({"--state", "s", "--demo", "d"})); }),
              "capture: --state and --demo exclude each other (a demo is a whole state)");
    EXPECT_EQ(usageErrorOf([] { parseCaptureOptions(withOutput({"--alpha", "0", "--time", "0"})); }),
              "capture --alpha and --time exclude each other (give --time)");
    // --help wins: nothing else is checked.
    EXPECT_TRUE(parseCaptureOptions({"--keys", "k.csv", "--to", "1,0,0,0", "--help"}).help);
}

TEST(CaptureOptions, ScaleIsANumberFromOneToFourDefaultOne) {
    EXPECT_EQ(parseCaptureOptions(withOutput({})).scale, 1.0);
    EXPECT_EQ(parseCaptureOptions(withOutput({"--scale", "3"})).scale, 3.0);
    EXPECT_EQ(parseCaptureOptions(withOutput({"--scale", "1"})).scale, 1.0);
    EXPECT_EQ(parseCaptureOptions(withOutput({"--scale", "4"})).scale, 4.0);
    EXPECT_EQ(parseCaptureOptions(withOutput({"--scale", "1.5"})).scale, 1.5);
    for (const char* bad : {"0.99", "4.01", "0", "-2", "1e400", "two", ""}) {
        EXPECT_EQ(usageErrorOf([&] { parseCaptureOptions(withOutput({"--scale", bad})); }).rfind("capture --scale", 0), 0u)
            << bad;
    }
    EXPECT_NE(std::string(kCaptureUsage).find("--scale S              device pixels per logical pixel (1..4, default 1)"),
              std::string::npos);
}

TEST(CaptureOptions, EulerOrderCaseFollowsSciPy) {
    EXPECT_EQ(parseCaptureOptions(withOutput({"--euler", "ZYX"})).euler, intrinsic(EulerOrder::ZYX));
    EXPECT_EQ(parseCaptureOptions(withOutput({"--euler", "zyx"})).euler, extrinsic(EulerOrder::ZYX));
    EXPECT_EQ(parseCaptureOptions(withOutput({"--euler", "ext:ZYX"})).euler, extrinsic(EulerOrder::ZYX));
    EXPECT_EQ(parseCaptureOptions(withOutput({"--euler", "ext:zyx"})).euler, extrinsic(EulerOrder::ZYX));
    EXPECT_NE(usageErrorOf([] { parseCaptureOptions(withOutput({"--euler", "zYx"})); })
                  .find("capture --euler: 'zYx' mixes upper and lower case"),
              std::string::npos);
    EXPECT_NE(usageErrorOf([] { parseCaptureOptions(withOutput({"--euler", "XXY"})); })
                  .find("capture --euler: unknown order 'XXY'"),
              std::string::npos);
}

class SequenceOutput : public rotlab::testing::TempFolderTest {};

// A --frames sequence is OUT_000.png ... beside OUT: a device or FIFO cannot hold those, so it
// is refused before anything renders; one PNG or an animation still goes in place.
TEST_F(SequenceOutput, OntoADeviceOrFifoIsRefusedBeforeRendering) {
    const std::string fifo = at("ff");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    for (const std::string& target : {std::string("/dev/null"), fifo}) {
        EXPECT_NE(usageErrorOf([&] { parseCaptureOptions({"-o", target, "--frames", "2"}); })
                      .find("capture -o: '" + target + "' is a device or FIFO; --frames N writes numbered files"),
                  std::string::npos)
            << target;
        EXPECT_EQ(usageErrorOf([&] { parseCaptureOptions({"-o", target}); }), "") << target;
    }
    // An animation through a link named for its format: one stream, in place.
    const std::string link = at("null.webp");
    std::filesystem::create_symlink("/dev/null", link);
    EXPECT_EQ(usageErrorOf([&] { parseCaptureOptions({"-o", link, "--frames", "2"}); }), "");
    const std::string pngLink = at("null.png");
    std::filesystem::create_symlink("/dev/null", pngLink);
    EXPECT_NE(usageErrorOf([&] { parseCaptureOptions({"-o", pngLink, "--frames", "2"}); }).find("device or FIFO"),
              std::string::npos);
    EXPECT_EQ(filesInDir(), (std::vector<std::string>{"ff", "null.png", "null.webp"}));
}

TEST(CaptureOptions, MessagesOfTheTableKeepTheirWording) {
    EXPECT_EQ(usageErrorOf([] { parseCaptureOptions(withOutput({"--bogus"})); }),
              "capture: unknown option '--bogus' (see rotlab capture --help)");
    EXPECT_EQ(usageErrorOf([] { parseCaptureOptions(withOutput({"--size"})); }), "capture --size: expected a value");
    EXPECT_EQ(usageErrorOf([] { parseCaptureOptions({"--output", ""}); }), "capture --output: empty file name");
    EXPECT_EQ(usageErrorOf([] { parseCaptureOptions({"--size", "3x3"}); }), "capture: -o OUT.png is required");
    EXPECT_EQ(usageErrorOf([] { parseCaptureOptions(withOutput({"--frames", "0"})); }),
              "capture --frames: expected a whole number in 1..10000, got '0'");
    EXPECT_EQ(usageErrorOf([] { parseCaptureOptions({"-o", "a.gif", "--frames", "2", "--loop", "-1"}); }),
              "capture --loop: expected a whole number in 0..65535 (0 = forever), got '-1'");
    EXPECT_EQ(usageErrorOf([] { parseCaptureOptions(withOutput({"--fix-flips"})); }),
              "capture --fix-flips: only with --keys FILE.csv");
}

TEST(WindowOptions, ARepeatedOptionOrStateWithDemoIsRefused) {
    const std::vector<std::pair<std::string, std::string>> values = {
        {"--state", "s.json"}, {"--demo", "d"},          {"--state-out", "o.json"},
        {"--keys", "k.csv"},   {"--screenshot", "a.png"}, {"--frames", "3"}};
    for (const auto& [flag, value] : values) {
        EXPECT_EQ(usageErrorOf([&] { parseWindowOptions({flag, value, flag, value}); }),
                  flag + ": given more than once");
    }
    EXPECT_EQ(usageErrorOf([] { parseWindowOptions({"--keys", "k", "--fix-flips", "--fix-flips"}); }),
              "--fix-flips: given more than once");
    EXPECT_EQ(usageErrorOf([] { parseWindowOptions({"--state", "s", "--demo", "d"}); }),
              "--state and --demo exclude each other (a demo is a whole state)");
    EXPECT_EQ(usageErrorOf([] { parseWindowOptions({"--bogus"}); }), "unknown option --bogus (see rotlab --help)");
    EXPECT_EQ(usageErrorOf([] { parseWindowOptions({"--frames"}); }), "--frames: expected a value");
    EXPECT_EQ(usageErrorOf([] { parseWindowOptions({"--fix-flips"}); }), "--fix-flips: only with --keys FILE.csv");
}

// The window writes PNG: another extension is refused before the window opens, instead of
// PNG bytes in a file named .webp.
TEST(WindowOptions, AScreenshotMustBeAPng) {
    for (const char* bad : {"w.webp", "w.gif", "w.mp4", "w.jpg", "w"}) {
        EXPECT_NE(usageErrorOf([&] { parseWindowOptions({"--screenshot", bad}); })
                      .find(std::string("--screenshot: '") + bad + "' is not a .png; the window writes PNG only"),
                  std::string::npos)
            << bad;
    }
    EXPECT_EQ(parseWindowOptions({"--screenshot", "w.png"}).screenshotPath, "w.png");
    EXPECT_EQ(parseWindowOptions({"--screenshot", "W.PNG"}).screenshotPath, "W.PNG");
    EXPECT_EQ(parseWindowOptions({"--screenshot", "/dev/null"}).screenshotPath, "/dev/null");
}

TEST(GivenOptions, RefusesTheSecondOfOneOptionUnderAnySpelling) {
    GivenOptions given("calc");
    given.add("--path", "--path");
    given.add("--order", "--order");
    EXPECT_TRUE(given.contains("--path"));
    EXPECT_FALSE(given.contains("--json"));
    EXPECT_EQ(usageErrorOf([&] { given.add("--path", "--path"); }), "calc --path: given more than once");
    GivenOptions window("");
    window.add("--output", "-o");
    EXPECT_EQ(usageErrorOf([&] { window.add("--output", "--output"); }), "--output: given more than once");
}

// A table with positionals, as calc's: values (negative numbers too) go to the positional
// handler, "--" ends the options, "--flag=value" gives a value, a switch takes none.
struct Recorded {
    std::vector<std::string> positionals;
    std::vector<std::string> options;  // "flag=value"
    bool help = false;
};

OptionTable positionalTable(Recorded& r) {
    using V = const std::string&;
    OptionTable table;
    table.positional = [&r](V value) { r.positionals.push_back(value); };
    table.valueAfterEquals = true;
    table.dashedValues = false;
    table.helpAnywhere = true;
    table.unknownOption = [](V flag) { return "unknown flag " + flag; };
    table.missingValue = [](V flag) { return flag + ": missing value X"; };
    const auto record = [&r](V flag, V value) { r.options.push_back(flag + "=" + value); };
    table.rows = {{"--path", {}, true, record}, {"--eye", {}, false, record},
                  {"--json", {}, false, record},
                  {"--points", {}, true, record},
                  {"--help", {"-h"}, false, [&r](V, V) { r.help = true; }, true}};
    table.rows[2].repeatable = true;
    table.rows[3].takesList = true;
    return table;
}

TEST(OptionTable, PositionalsAreEveryArgumentThatIsNoOption) {
    Recorded r;
    parseOptions(positionalTable(r), {"-1,0,0,0", "--path", "short", "0.5", "-o", "--", "--eye", "-h=1"});
    EXPECT_EQ(r.positionals, (std::vector<std::string>{"-1,0,0,0", "0.5", "-o", "--eye", "-h=1"}));
    EXPECT_EQ(r.options, (std::vector<std::string>{"--path=short"}));
    OptionTable optionsOnly;  // without a positional handler every argument is an option
    optionsOnly.unknownOption = [](const std::string& flag) { return "no option " + flag; };
    EXPECT_EQ(usageErrorOf([&] { parseOptions(optionsOnly, {"value"}); }), "no option value");
    EXPECT_EQ(usageErrorOf([&] { parseOptions(optionsOnly, {"--"}); }), "no option --");
}

TEST(OptionTable, AValueAfterEqualsOrNextUnlessItIsAnOption) {
    Recorded r;
    parseOptions(positionalTable(r), {"--path=long", "--points", "1,2", "3,4", "--eye"});
    EXPECT_EQ(r.options, (std::vector<std::string>{"--path=long", "--points=1,2 3,4", "--eye="}));
    Recorded list;  // a list runs to the next option, or to "--"
    parseOptions(positionalTable(list), {"--points=5,6", "7,8", "--", "9,9"});
    EXPECT_EQ(list.options, (std::vector<std::string>{"--points=5,6 7,8"}));
    EXPECT_EQ(list.positionals, (std::vector<std::string>{"9,9"}));
    EXPECT_EQ(usageErrorOf([&] { parseOptions(positionalTable(r), {"--eye=1"}); }), "--eye: takes no value");
    EXPECT_EQ(usageErrorOf([&] { parseOptions(positionalTable(r), {"--path", "--eye"}); }), "--path: missing value X");
    EXPECT_EQ(usageErrorOf([&] { parseOptions(positionalTable(r), {"--path"}); }), "--path: missing value X");
    EXPECT_EQ(usageErrorOf([&] { parseOptions(positionalTable(r), {"--bogus=1"}); }), "unknown flag --bogus");
}

TEST(OptionTable, ARepeatableRowMayComeAgainOthersMayNot) {
    Recorded r;
    parseOptions(positionalTable(r), {"--json", "--json"});
    EXPECT_EQ(r.options.size(), 2u);
    EXPECT_EQ(usageErrorOf([&] { parseOptions(positionalTable(r), {"--eye", "--eye"}); }),
              "--eye: given more than once");
}

TEST(OptionTable, HelpAnywhereWinsOverEveryOtherArgument) {
    Recorded r;
    parseOptions(positionalTable(r), {"--bogus", "--eye=1", "--", "-h"});
    EXPECT_TRUE(r.help);
    EXPECT_TRUE(r.options.empty());
    EXPECT_TRUE(r.positionals.empty());
}

// The run options are one set of rows: the window's and capture's messages differ only by
// capture's "capture" in front.
TEST(RunOptions, TheWindowAndCaptureShareEachRowAndItsMessage) {
    const std::vector<std::vector<std::string>> bad = {
        {"--keys", "k", "--keys-format", "xml"}, {"--keys", "k", "--every", "0"}, {"--every", "2"},
        {"--keys-format", "tum"},                 {"--fix-flips"},                 {"--state"},
        {"--demo", "d", "--demo", "d"}};
    for (const std::vector<std::string>& args : bad) {
        const std::string window = usageErrorOf([&] { parseWindowOptions(args); });
        ASSERT_FALSE(window.empty()) << args[0];
        EXPECT_EQ(usageErrorOf([&] { parseCaptureOptions(withOutput(args)); }), "capture " + window);
    }
    EXPECT_EQ(usageErrorOf([] { parseCaptureOptions(withOutput({"--demo", "d", "--state", "s"})); }),
              "capture: " + usageErrorOf([] { parseWindowOptions({"--demo", "d", "--state", "s"}); }));
    const std::vector<std::string> good = {"--keys", "k.csv", "--keys-format", "euroc", "--every", "3",
                                           "--fix-flips", "--state-out", "o.json", "--demo", "d"};
    const WindowOptions w = parseWindowOptions(good);
    const CaptureOptions c = parseCaptureOptions(withOutput(good));
    for (const RunOptions* run : {static_cast<const RunOptions*>(&w), static_cast<const RunOptions*>(&c)}) {
        EXPECT_EQ(run->keysPath, "k.csv");
        EXPECT_EQ(run->keysFormat, KeysFormat::Euroc);
        EXPECT_EQ(run->every, 3u);
        EXPECT_TRUE(run->fixFlips);
        EXPECT_EQ(run->stateOutPath, "o.json");
        EXPECT_EQ(run->demo, "d");
        EXPECT_FALSE(run->statePath);
    }
}

}  // namespace
}  // namespace rotlab::app
