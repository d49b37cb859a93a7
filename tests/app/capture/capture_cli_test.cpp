// `rotlab capture` as a user runs it: outputs, determinism, and every bad input (exit 2, one
// line on stderr naming the argument, no file left behind).
#include "app/cli/cli_args.h"
#include "app/files/input_script.h"
#include "app/files/state_file.h"
#include "sandbox/keyframes.h"
#include "sandbox/layout.h"
#include "sandbox/pane_view.h"
#include "support/pixel_checks.h"
#include "support/run_process.h"
#include "support/temp_folder.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace rotlab::testing {
namespace {

// A small frame keeps each run around a quarter of a second.
const std::vector<std::string> kSmall = {"--size", "480x270", "--font-size", "10"};
// Big enough for 3D panes a drag can land in: at font 10 the quaternion pane starts at
// x = 499, y = 40 and is over 250 pixels tall (sandbox::computeLayout).
const std::vector<std::string> kMedium = {"--size", "960x540", "--font-size", "10"};

std::vector<std::string> with(std::vector<std::string> args,
                              const std::vector<std::string>& size = kSmall) {
    args.insert(args.end(), size.begin(), size.end());
    return args;
}

// exit 2, exactly one line on stderr containing `phrase`, and the folder holds only `kept`.
void expectBadInput(const ProcessResult& run, const std::string& phrase, const TempFolder& folder,
                    const std::vector<std::string>& kept = {}) {
    EXPECT_EQ(run.exitCode, 2) << run.err;
    EXPECT_NE(run.err.find(phrase), std::string::npos) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1)
        << run.err;
    EXPECT_EQ(folder.files(), kept);
}

TEST(CaptureCli, WritesAPngOfTheRequestedSizeWithoutADisplay) {
    TempFolder folder;
    const ProcessResult run = runRotlab(with({"capture", "-o", folder / "out.png"}));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const render::RgbaImage image = readPng(folder / "out.png");
    EXPECT_EQ(image.width, 480);
    EXPECT_EQ(image.height, 270);
    EXPECT_EQ(folder.files(), std::vector<std::string>{"out.png"});  // no temporary left
}

TEST(CaptureCli, SameInputsGiveByteIdenticalPngs) {
    TempFolder folder;
    writeFile(folder / "drag.txt", "0 left press 600 190\n2 left move 630 170\n4 left move 650 150\n");
    for (const char* name : {"a.png", "b.png"}) {
        const ProcessResult run = runRotlab(with({"capture", "-o", folder / name, "--alpha", "0.3",
                                              "--input", folder / "drag.txt"},
                                             kMedium));
        ASSERT_EQ(run.exitCode, 0) << run.err;
    }
    EXPECT_TRUE(readFile(folder / "a.png") == readFile(folder / "b.png"));
}

// --caption sits in the pane the crop shows, --pane s3 (the quaternion pane's place) included,
// not in the matrix pane outside the picture.
TEST(CaptureCli, ACaptionIsInsideEveryOnePaneCropS3Included) {
    TempFolder folder;
    for (const char* pane : {"matrix", "euler", "quat", "s3"}) {
        const std::string plain = folder / (std::string(pane) + ".png");
        const std::string captioned = folder / (std::string(pane) + "-caption.png");
        ProcessResult run = runRotlab(with({"capture", "-o", plain, "--pane", pane}, kMedium));
        ASSERT_EQ(run.exitCode, 0) << run.err;
        run = runRotlab(with({"capture", "-o", captioned, "--pane", pane, "--caption", "a caption"}, kMedium));
        ASSERT_EQ(run.exitCode, 0) << run.err;
        EXPECT_FALSE(readFile(plain) == readFile(captioned)) << pane << ": the caption is not in the crop";
    }
}

// The picture is taken once the frames have settled: six more frames change nothing. (The
// script only moves the pointer off the window in frame 6: no button, no hover.)
TEST(CaptureCli, SettledFramesAreSteady) {
    TempFolder folder;
    writeFile(folder / "later.txt", "6 right release -100 -100\n");
    ASSERT_EQ(runRotlab(with({"capture", "-o", folder / "now.png"})).exitCode, 0);
    ASSERT_EQ(runRotlab(with({"capture", "-o", folder / "later.png", "--input",
                              folder / "later.txt"}))
                  .exitCode,
              0);
    EXPECT_TRUE(readFile(folder / "now.png") == readFile(folder / "later.png"));
}

TEST(CaptureCli, FramesWriteNumberedFilesFromAlphaZeroToOne) {
    TempFolder folder;
    const ProcessResult run = runRotlab(with({"capture", "-o", folder / "seq.png", "--frames", "3"}));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(folder.files(),
              (std::vector<std::string>{"seq_000.png", "seq_001.png", "seq_002.png"}));
    // Each sequence frame is the single capture at its α: no frame lags behind its α.
    for (const auto& [index, alpha] : {std::pair{0, "0"}, std::pair{1, "0.5"}, std::pair{2, "1"}}) {
        const ProcessResult single =
            runRotlab(with({"capture", "-o", folder / "single.png", "--alpha", alpha}));
        ASSERT_EQ(single.exitCode, 0) << single.err;
        EXPECT_TRUE(readFile(folder / ("seq_00" + std::to_string(index) + ".png")) == readFile(folder / "single.png"))
            << "frame " << index;
    }
}

TEST(CaptureCli, SheetTilesPaneCropsInOneImage) {
    TempFolder folder;
    const ProcessResult pane =
        runRotlab(with({"capture", "-o", folder / "pane.png", "--pane", "quat"}));
    ASSERT_EQ(pane.exitCode, 0) << pane.err;
    const render::RgbaImage cell = readPng(folder / "pane.png");
    EXPECT_LT(cell.width, 480 / 3 + 1);
    const ProcessResult sheet = runRotlab(
        with({"capture", "-o", folder / "sheet.png", "--pane", "quat", "--sheet", "3x2"}));
    ASSERT_EQ(sheet.exitCode, 0) << sheet.err;
    const render::RgbaImage image = readPng(folder / "sheet.png");
    EXPECT_EQ(image.width, 3 * cell.width);
    EXPECT_EQ(image.height, 2 * cell.height);
    // The last cell is α = 1 and the pane crop at α = 1 is its pixels (but for the label).
    const ProcessResult last = runRotlab(
        with({"capture", "-o", folder / "last.png", "--pane", "quat", "--alpha", "1"}));
    ASSERT_EQ(last.exitCode, 0) << last.err;
    const render::RgbaImage lastCell = readPng(folder / "last.png");
    const render::RgbaImage fromSheet =
        render::crop(image, {2 * cell.width, cell.height, cell.width, cell.height});
    int differing = 0;
    for (int y = 0; y < cell.height; ++y) {
        for (int x = 0; x < cell.width; ++x) differing += fromSheet.pixel(x, y) != lastCell.pixel(x, y);
    }
    EXPECT_GT(differing, 0);                                // the label is there
    EXPECT_LT(differing, cell.width * cell.height / 20);  // and only the label
}

TEST(CaptureCli, StateOutRecordsTheReplayedDrag) {
    TempFolder folder;
    writeFile(folder / "drag.txt", "# a short drag in the quaternion pane\n0 left press 600 190\n"
                                   "1 left move 640 170\n2 left release 640 170\n");
    const ProcessResult run = runRotlab(with({"capture", "-o", folder / "out.png", "--input",
                                          folder / "drag.txt", "--state-out",
                                          folder / "state.json"},
                                         kMedium));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const sandbox::AppState state = app::loadStateFile(folder / "state.json");
    ASSERT_TRUE(state.lastDrag.has_value());
    EXPECT_NE(state.lastDrag->v0, state.lastDrag->v1);
    // It is the window's state format: it loads back as a state.
    const ProcessResult again = runRotlab(
        with({"capture", "-o", folder / "again.png", "--state", folder / "state.json"}));
    EXPECT_EQ(again.exitCode, 0) << again.err;
}

// Pixels where `a` and `b` differ by more than 40 in some channel.
int differingPixels(const render::RgbaImage& a, const render::RgbaImage& b) {
    int n = 0;
    for (std::size_t i = 0; i + 3 < a.rgba.size() && i + 3 < b.rgba.size(); i += 4) {
        int d = 0;
        for (std::size_t c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])));
        if (d > 40) ++n;
    }
    return n;
}

TEST(CaptureCli, GimbalRingsAreDrawnInTheEulerPaneAndNoRingsHidesThem) {
    TempFolder folder;
    const std::vector<std::string> pose = {"--pane", "euler", "--from", "1,0,0,0", "--alpha", "1"};
    auto capture = [&](const std::string& name, std::vector<std::string> extra,
                       const std::string& to = "euler:40,30,60") {
        std::vector<std::string> args = {"capture", "-o", folder / name, "--to", to};
        args.insert(args.end(), pose.begin(), pose.end());
        args.insert(args.end(), extra.begin(), extra.end());
        const ProcessResult run = runRotlab(with(args, kMedium));
        EXPECT_EQ(run.exitCode, 0) << run.err;
        return readPng(folder / name);
    };
    const render::RgbaImage rings = capture("rings.png", {});
    const render::RgbaImage none = capture("none.png", {"--no-rings"});
    // Three rings of radius ≥ 1 around the cube: hundreds of pixels, at this size.
    EXPECT_GT(differingPixels(rings, none), 300);
    // Near the lock (a2 = 87°) the two rings that share a plane are highlighted: the picture
    // differs from the one at a generic pose with the same rings off... and from its own
    // rings-off picture.
    const render::RgbaImage lock = capture("lock.png", {}, "euler:40,87,60");
    const render::RgbaImage lockNone = capture("locknone.png", {"--no-rings"}, "euler:40,87,60");
    EXPECT_GT(differingPixels(lock, lockNone), 300);
}

TEST(CaptureCli, TurnsOneByOneEndsAtTheRotationAndStartsAtTheIdentity) {
    TempFolder folder;
    auto capture = [&](const std::string& name, std::vector<std::string> extra) {
        std::vector<std::string> args = {"capture", "-o", folder / name, "--pane", "euler",
                                         "--no-rings", "--from", "1,0,0,0", "--alpha", "1"};
        args.insert(args.end(), extra.begin(), extra.end());
        const ProcessResult run = runRotlab(with(args, kMedium));
        EXPECT_EQ(run.exitCode, 0) << run.err;
        return readPng(folder / name);
    };
    // Intrinsic XYZ (50, 40, 30) and extrinsic ZYX (30, 40, 50): the same rotation, so after
    // all three turns the cube is the same; only the title, the intermediate ghosts' thin
    // lines and the numbers differ (the numbers are cropped off).
    const render::RgbaImage in = capture("in.png", {"--to", "euler:50,40,30", "--turns", "3"});
    const render::RgbaImage ex = capture("ex.png", {"--to", "euler:50,40,30", "--euler", "ext:ZYX", "--turns", "3"});
    const render::RgbaImage start = capture("start.png", {"--to", "euler:50,40,30", "--turns", "0"});
    const int rows = in.height / 2;  // the 3D view is the top half of the crop, at least
    auto top = [&](const render::RgbaImage& image) {
        render::RgbaImage t = image;
        t.rgba.resize(static_cast<std::size_t>(4 * image.width * rows));
        return t;
    };
    const int sameRotation = differingPixels(top(in), top(ex));
    const int fromIdentity = differingPixels(top(in), top(start));
    EXPECT_GT(fromIdentity, 2000);
    EXPECT_LT(3 * sameRotation, fromIdentity) << sameRotation << " vs " << fromIdentity;
}

TEST(CaptureCli, HelpPrintsUsageAndExitsZero) {
    const ProcessResult run = runRotlab({"capture", "--help"});
    EXPECT_EQ(run.exitCode, 0);
}

// --- bad input -----------------------------------------------------------------------

TEST(CaptureBadInput, MissingOutput) {
    TempFolder folder;
    expectBadInput(runRotlab({"capture"}), "-o OUT.png is required", folder);
}

TEST(CaptureBadInput, SizeZeroNegativeMalformedOrBeyondTheViewportLimit) {
    TempFolder folder;
    for (const char* size : {"0x900", "1600x0", "-5x900", "1600", "axb", "16x9x2"}) {
        expectBadInput(runRotlab({"capture", "-o", folder / "x.png", "--size", size}), "--size",
                       folder);
    }
    expectBadInput(runRotlab({"capture", "-o", folder / "x.png", "--size", "16385x100"}),
                   "GL_MAX_VIEWPORT_DIMS", folder);
    expectBadInput(runRotlab({"capture", "-o", folder / "x.png", "--size", "99999999999x100"}),
                   "--size", folder);
}

TEST(CaptureBadInput, UnwritableOutputPath) {
    TempFolder folder;
    expectBadInput(runRotlab({"capture", "-o", folder / "missing/x.png"}), "no folder", folder);
    std::filesystem::create_directory(folder.path() / "dir");
    expectBadInput(runRotlab({"capture", "-o", folder / "dir"}), "is a folder", folder, {"dir"});
    writeFile(folder / "file", "");
    expectBadInput(runRotlab({"capture", "-o", folder / "file/x.png"}), "-o", folder,
                   {"dir", "file"});
    expectBadInput(runRotlab({"capture", "-o", folder / "x.png", "--state-out",
                              folder / "missing/s.json"}),
                   "--state-out", folder, {"dir", "file"});
}

TEST(CaptureBadInput, MalformedStateFileNamesTheField) {
    TempFolder folder;
    writeFile(folder / "state.json", R"({"version": 1, "keys": {"a": {"q": [1, 2]}}})");
    expectBadInput(runRotlab({"capture", "-o", folder / "x.png", "--state", folder / "state.json"}),
                   "keys.a.q", folder, {"state.json"});
    expectBadInput(runRotlab({"capture", "-o", folder / "x.png", "--state", folder / "none.json"}),
                   "none.json", folder, {"state.json"});
}

TEST(CaptureBadInput, MalformedInputFileNamesTheLine) {
    TempFolder folder;
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"0 left press 10 10\n# fine\n0 lefty press 10 10\n", ":3: BUTTON"},
        {"0 left press 10 10\n0 left jump 10 10\n", ":2: ACTION"},
        {"0 left press 10\n", ":1: expected 5 fields"},
        {"x left press 10 10\n", ":1: FRAME"},
        {"-1 left press 10 10\n", ":1: FRAME"},
        {"3 left press 10 10\n2 left move 10 10\n", ":2: FRAME must not decrease"},
        {"0 left press 10 nan\n", ":1: Y"},
        {"0 left press 1e400 10\n", ":1: X"},
    };
    for (const auto& [text, phrase] : cases) {
        writeFile(folder / "in.txt", text);
        expectBadInput(runRotlab({"capture", "-o", folder / "x.png", "--input", folder / "in.txt"}),
                       phrase, folder, {"in.txt"});
    }
    expectBadInput(runRotlab({"capture", "-o", folder / "x.png", "--input", folder / "none.txt"}),
                   "none.txt", folder, {"in.txt"});
}

TEST(CaptureBadInput, OsMesaUnavailable) {
    TempFolder folder;
    expectBadInput(runRotlab({"capture", "-o", folder / "x.png"},
                             {.environment = {"ROTLAB_OSMESA_LIBRARY=/nonexistent/libOSMesa.so.8"}}),
                   "OSMesa unavailable", folder);
}

TEST(CaptureBadInput, BadValuesOfEveryOption) {
    TempFolder folder;
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--alpha", "1.5"}, "--alpha"},       {{"--alpha", "half"}, "--alpha"},
        {{"--from", "1,2,3"}, "--from"},        {{"--to", "aa:0,0,0,90"}, "--to"},
        {{"--pane", "left"}, "--pane"},         {{"--font-size", "3"}, "--font-size"},
        {{"--frames", "0"}, "--frames"},        {{"--frames", "2.5"}, "--frames"},
        {{"--sheet", "3"}, "--sheet"},          {{"--sheet", "0x2"}, "--sheet"},
        {{"--frames", "2", "--sheet", "2x1"}, "exclude"}, {{"--bogus"}, "unknown option"},
        {{"--size"}, "--size: expected a value"},
        {{"--euler", "XXY"}, "--euler"},        {{"--turns", "4"}, "--turns"},
        {{"--turns", "half"}, "--turns"},       {{"--from", "euler:QQQ:1,2,3"}, "--from"},
        {{"--time", "soon"}, "--time"},         {{"--time", "1.5"}, "--time: expected a number in [0, 1] (2 keys)"},
        {{"--scheme", "cubic"}, "--scheme"},    {{"--fix-flips"}, "--fix-flips: only with --keys"},
        {{"--alpha", "0.5", "--time", "0.5"}, "exclude each other"},
    };
    for (const auto& [extra, phrase] : cases) {
        std::vector<std::string> args = {"capture", "-o", folder / "x.png"};
        args.insert(args.end(), extra.begin(), extra.end());
        expectBadInput(runRotlab(args), phrase, folder);
    }
}

// One rule for every option: given twice, or with an option it excludes, is one line and
// exit 2 before anything is written (neither the last one winning, -o a.png -o b.png writing
// b.png, nor --keys k.csv --to Q replacing the file's last key).
TEST(CaptureBadInput, ARepeatedOptionOrAConflictingPairWritesNothing) {
    TempFolder folder;
    writeFile(folder / "k.csv", "1,0,0,0\n0.96592582628906831,0,0.25881904510252074,0\n");
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"-o", folder / "a.png", "-o", folder / "b.png"}, "capture -o: given more than once"},
        {{"-o", folder / "a.png", "--size", "100x100", "--size", "200x200"}, "capture --size: given more than once"},
        {{"-o", folder / "a.png", "--keys", folder / "k.csv", "--keys", folder / "k.csv"},
         "capture --keys: given more than once"},
        {{"-o", folder / "a.png", "--keys", folder / "k.csv", "--to", "1,0,0,0"},
         "capture: --keys and --to exclude each other"},
        {{"-o", folder / "a.png", "--scale", "5"}, "capture --scale: expected device pixels per logical pixel in [1, 4]"},
    };
    for (const auto& [args, phrase] : cases) {
        std::vector<std::string> all = {"capture"};
        all.insert(all.end(), args.begin(), args.end());
        expectBadInput(runRotlab(all), phrase, folder, {"k.csv"});
    }
}

// The window's command line is checked before the window opens (here: no display, which
// would otherwise be exit 1): a repeated option, a --screenshot it cannot write (the window
// writes PNG; w.webp got PNG bytes), and --list-demos with an argument.
TEST(WindowBadInput, RepeatsAScreenshotThatIsNotAPngAndListDemosArgumentsAreRefused) {
    TempFolder folder;
    expectBadInput(runRotlab({"--state", folder / "a.json", "--state", folder / "b.json"}),
                   "rotlab: --state: given more than once", folder);
    expectBadInput(runRotlab({"--frames", "2", "--screenshot", folder / "w.webp"}),
                   "is not a .png; the window writes PNG only", folder);
    expectBadInput(runRotlab({"--list-demos", "extra"}),
                   "rotlab: --list-demos: unexpected argument 'extra' (it takes none)", folder);
}

// --- more than two keys: --keys, --time, --scheme, --frames over the timeline ---

// Five keys about y at 0°, 30°, 60°, 90°, 120°: steps under the 45° jump flag, no sign flip
// (so nothing is printed but errors).
constexpr const char* kFiveKeysCsv =
    "w,x,y,z\n1,0,0,0\n0.96592582628906831,0,0.25881904510252074,0\n"
    "0.86602540378443871,0,0.5,0\n0.70710678118654757,0,0.70710678118654746,0\n"
    "0.50000000000000011,0,0.8660254037844386,0\n";

TEST(CaptureKeys, KeysFromACsvAndTheTimeAndSchemeGoIntoTheState) {
    TempFolder folder;
    writeFile(folder / "keys.csv", kFiveKeysCsv);
    const ProcessResult run = runRotlab(with({"capture", "-o", folder / "k.png", "--keys", folder / "keys.csv",
                                          "--time", "2.5", "--scheme", "squad", "--state-out",
                                          folder / "out.json"}));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(run.err, "");
    const sandbox::AppState out = app::loadStateFile(folder / "out.json");
    ASSERT_EQ(out.keys.size(), 5u);
    EXPECT_NEAR(out.keys[3].r.y, 0.70710678118654746, 1e-15);
    EXPECT_EQ(out.time, 2.5);
    EXPECT_EQ(out.scheme, SplineScheme::Squad);
}

TEST(CaptureKeys, AlphaIsRefusedWithMoreThanTwoKeysAndTheTimeIsCheckedAgainstN) {
    TempFolder folder;
    writeFile(folder / "keys.csv", kFiveKeysCsv);
    expectBadInput(runRotlab({"capture", "-o", folder / "x.png", "--keys", folder / "keys.csv", "--alpha", "0.5"}),
                   "capture --alpha: the state has 5 keys; --alpha is for two keys (use --time T in [0, 4])",
                   folder, {"keys.csv"});
    expectBadInput(runRotlab({"capture", "-o", folder / "x.png", "--keys", folder / "keys.csv", "--time", "4.5"}),
                   "capture --time: expected a number in [0, 4] (5 keys), got 4.5", folder, {"keys.csv"});
}

TEST(CaptureKeys, ABadCsvRowExits2NamingItsLineAndFlagsAreWarnings) {
    TempFolder folder;
    writeFile(folder / "bad.csv", "w,x,y,z\n1,0,0,0\n\n1,0,zero,0\n");
    expectBadInput(runRotlab({"capture", "-o", folder / "x.png", "--keys", folder / "bad.csv"}),
                   "bad.csv:4 (item 3 of 4): 'zero' is not a number", folder, {"bad.csv"});
    writeFile(folder / "one.csv", "1,0,0,0\n");
    expectBadInput(runRotlab({"capture", "-o", folder / "x.png", "--keys", folder / "one.csv"}),
                   "1 sample; a state holds 2 to 100000 keys", folder, {"bad.csv", "one.csv"});
    // A sign flip is flagged (and the capture goes on); --fix-flips negates the row.
    writeFile(folder / "flip.csv", "1,0,0,0\n-0.96592582628906831,0,-0.25881904510252074,0\n");
    const ProcessResult flagged = runRotlab(with({"capture", "-o", folder / "f.png", "--keys", folder / "flip.csv",
                                              "--state-out", folder / "f.json"}));
    ASSERT_EQ(flagged.exitCode, 0) << flagged.err;
    EXPECT_NE(flagged.err.find("flip.csv:2: sign flip from line 1"), std::string::npos) << flagged.err;
    EXPECT_LT(app::loadStateFile(folder / "f.json").keys[1].r.w, 0.0);
    const ProcessResult fixed = runRotlab(with({"capture", "-o", folder / "f.png", "--keys", folder / "flip.csv",
                                            "--fix-flips", "--state-out", folder / "f.json"}));
    ASSERT_EQ(fixed.exitCode, 0) << fixed.err;
    EXPECT_NE(fixed.err.find("fixed, rows from here negated"), std::string::npos) << fixed.err;
    EXPECT_GT(app::loadStateFile(folder / "f.json").keys[1].r.w, 0.0);
}

TEST(CaptureKeys, FramesSpanTheWholeTimeline) {
    TempFolder folder;
    writeFile(folder / "keys.csv", kFiveKeysCsv);
    const ProcessResult run = runRotlab(with({"capture", "-o", folder / "seq.png", "--keys", folder / "keys.csv",
                                          "--pane", "quat", "--frames", "3"}));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    // Frame i of 3 is the single picture at T = 2i: the middle one at key C, the last at E.
    for (const auto& [index, time] : {std::pair{1, "2"}, std::pair{2, "4"}}) {
        const ProcessResult single = runRotlab(with({"capture", "-o", folder / "single.png", "--keys",
                                                 folder / "keys.csv", "--pane", "quat", "--time", time}));
        ASSERT_EQ(single.exitCode, 0) << single.err;
        EXPECT_TRUE(readFile(folder / ("seq_00" + std::to_string(index) + ".png")) == readFile(folder / "single.png"))
            << "frame " << index;
    }
}

TEST(CaptureKeys, WithTwoKeysTimeIsAlphaAndAVersion1FileDrawsAsItsVersion2Twin) {
    TempFolder folder;
    writeFile(folder / "v1.json", R"({"version": 1, "keys": {"a": {"q": [1, 0, 0, 0]},
        "b": {"t": [0.2, 0, 0], "q": [0.5, 0.5, 0.5, 0.5]}}, "alpha": 0.3, "target": "a"})");
    app::saveStateFile(folder / "v2.json", app::loadStateFile(folder / "v1.json"));
    ASSERT_NE(readFile(folder / "v2.json").find("\"version\":3"), std::string::npos);
    for (const auto& [name, extra] :
         {std::pair{"v1.png", std::vector<std::string>{"--state", folder / "v1.json"}},
          std::pair{"v2.png", std::vector<std::string>{"--state", folder / "v2.json"}},
          std::pair{"time.png", std::vector<std::string>{"--state", folder / "v1.json", "--time", "0.3"}}}) {
        std::vector<std::string> args = {"capture", "-o", folder / name};
        args.insert(args.end(), extra.begin(), extra.end());
        const ProcessResult run = runRotlab(with(args));
        ASSERT_EQ(run.exitCode, 0) << run.err;
    }
    EXPECT_TRUE(readFile(folder / "v1.png") == readFile(folder / "v2.png"));
    EXPECT_TRUE(readFile(folder / "v1.png") == readFile(folder / "time.png"));
}

TEST(WindowKeys, ABadCsvRowExits2NamingItsLineBeforeAnyWindowOpens) {
    // DISPLAY is unset (support/run_process.h): reaching the window would fail on the display instead.
    TempFolder folder;
    writeFile(folder / "bad.csv", "t,w,x,y,z\n1,1,0,0,0\n0,1,0,0,0\n");
    expectBadInput(runRotlab({"--keys", folder / "bad.csv"}), "bad.csv:3: t = 0 is before the t of line 2",
                   folder, {"bad.csv"});
    expectBadInput(runRotlab({"--fix-flips"}), "--fix-flips: only with --keys", folder, {"bad.csv"});
}

// A double click in a pane, replayed as a user makes it: the eye frames every key, as key F
// frames them (sandbox::framingEye); the keys stay.
TEST(CaptureKeys, ADoubleClickInAPaneFramesTheKeys) {
    TempFolder folder;
    writeFile(folder / "keys.csv", kFiveKeysCsv);
    const auto run = [&](const std::vector<std::string>& extra) {
        std::vector<std::string> args = {"capture", "-o", folder / "t.png", "--keys", folder / "keys.csv",
                                         "--state-out", folder / "out.json"};
        args.insert(args.end(), extra.begin(), extra.end());
        const ProcessResult r = runRotlab(with(args, kMedium));
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return app::loadStateFile(folder / "out.json");
    };
    const sandbox::AppState before = run({});
    const sandbox::Layout layout = sandbox::computeLayout({960.0, 540.0}, before);
    const Viewport pane = layout.panes[sandbox::paneIndex(sandbox::PaneKind::EulerLerp)];
    const std::string at = std::to_string(pane.x + 0.5 * pane.width) + " " + std::to_string(pane.y + 0.4 * pane.height);
    // Frames 2 and 4 at the capture's 1/60 s a frame: 33 ms apart.
    writeFile(folder / "in.txt", "0 left move " + at + "\n2 left press " + at + "\n2 left release " + at +
                                     "\n4 left press " + at + "\n4 left release " + at + "\n");
    const sandbox::AppState after = run({"--input", folder / "in.txt"});
    const Rbt framed = sandbox::framingEye(before);
    EXPECT_EQ(after.eye.t, framed.t);
    EXPECT_EQ(after.eye.r, before.eye.r);
    EXPECT_NE(after.eye.t, before.eye.t);
    ASSERT_EQ(after.keys.size(), before.keys.size());
    for (std::size_t k = 0; k < after.keys.size(); ++k) EXPECT_EQ(after.keys[k].r, before.keys[k].r);
}

// The timeline, clicked and dragged as a user does (capture replays the events into Dear ImGui
// too): the pixels come from sandbox::timelineTrack, the geometry the timeline draws with.
TEST(CaptureKeys, TheTimelinesClicksSelectDragReorderAndTheButtonAdds) {
    TempFolder folder;
    writeFile(folder / "keys.csv", kFiveKeysCsv);
    sandbox::AppState five;
    five.keys.resize(5);
    five.fontSize = 10.0f;
    const sandbox::Layout layout = sandbox::computeLayout({960.0, 540.0}, five);
    const sandbox::TimelineTrack track = sandbox::timelineTrack(layout.timeline, 10.0);
    const auto keyX = [&](double k) { return std::to_string(sandbox::timelineX(track.x0, track.x1, 5, k)); };
    const std::string y = std::to_string(track.y);
    // The replay starts with the session's first frames, before any window exists: the pointer
    // first rests at the place for two frames (Dear ImGui hovers by the last frame's windows).
    const auto run = [&](const std::string& script) {
        // "2 left press X Y\n…": rest at the press's X Y in frames 0 and 1 first.
        const std::size_t from = script.find("press ") + 6;
        const std::string at = script.substr(from, script.find('\n') - from);
        writeFile(folder / "in.txt", "0 left move " + at + "\n1 left move " + at + "\n" + script);
        const ProcessResult r = runRotlab(with({"capture", "-o", folder / "t.png", "--keys", folder / "keys.csv",
                                            "--time", "0.5", "--input", folder / "in.txt", "--state-out",
                                            folder / "out.json"},
                                           kMedium));
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return app::loadStateFile(folder / "out.json");
    };
    // A click on D's marker selects key D (index 3); nothing moves.
    sandbox::AppState s = run("2 left press " + keyX(3) + " " + y + "\n3 left release " + keyX(3) + " " + y + "\n");
    EXPECT_EQ(s.selectedKey, 3u);
    EXPECT_EQ(s.target, sandbox::DragTarget::Key);
    EXPECT_EQ(s.time, 0.5);
    EXPECT_NEAR(s.keys[3].r.y, 0.70710678118654746, 1e-15);
    // Dragging A's marker onto D's place moves key A there: B C D A E.
    s = run("2 left press " + keyX(0) + " " + y + "\n3 left move " + keyX(1.2) + " " + y + "\n4 left move " +
            keyX(2.6) + " " + y + "\n5 left move " + keyX(3) + " " + y + "\n6 left release " + keyX(3) + " " + y +
            "\n");
    ASSERT_EQ(s.keys.size(), 5u);
    EXPECT_EQ(s.keys[3].r, Quat::identity()) << "key A now fourth";
    EXPECT_NEAR(s.keys[0].r.y, 0.25881904510252074, 1e-15) << "key B now first";
    EXPECT_EQ(s.selectedKey, 3u);
    // A click on the track between markers sets the time there.
    s = run("2 left press " + keyX(2.5) + " " + y + "\n3 left release " + keyX(2.5) + " " + y + "\n");
    EXPECT_NEAR(s.time, 2.5, 4.0 / (track.x1 - track.x0)) << "within a pixel";
    EXPECT_EQ(s.keys.size(), 5u);
    // "+ key" (the strip's first button) adds a key at the pose at T = 0.5, after key A.
    const std::string plusX = std::to_string(layout.timeline.x + 20.0), plusY = std::to_string(track.y);
    s = run("2 left press " + plusX + " " + plusY + "\n3 left release " + plusX + " " + plusY + "\n");
    ASSERT_EQ(s.keys.size(), 6u);
    EXPECT_EQ(s.selectedKey, 1u);
    EXPECT_EQ(s.time, 1.0);
    EXPECT_NEAR(2.0 * std::atan2(s.keys[1].r.y, s.keys[1].r.w), 15.0 * 3.14159265358979323846 / 180.0, 1e-12)
        << "the pose half-way from 0° to 30°";
}

// --- the input script parser ----------------------------------------------------------

TEST(InputScript, ParsesEventsSkippingCommentsAndBlankLines) {
    const auto events = app::parseInputScript(
        "# drag\n\n0 left press 10 20   # start\n  3\tright move 1.5 -2\n3 middle release 0 0\n",
        "test");
    ASSERT_EQ(events.size(), 3u);
    EXPECT_EQ(events[0].frame, 0);
    EXPECT_EQ(events[0].event.kind, sandbox::MouseEvent::Kind::Press);
    EXPECT_EQ(events[0].event.button, 0);
    EXPECT_EQ(events[0].event.position, Vec2(10.0, 20.0));
    EXPECT_EQ(events[0].line, 3);
    EXPECT_EQ(events[1].event.button, 1);
    EXPECT_EQ(events[1].event.position, Vec2(1.5, -2.0));
    EXPECT_EQ(events[2].event.kind, sandbox::MouseEvent::Kind::Release);
    EXPECT_EQ(events[2].event.button, 2);
    EXPECT_EQ(events[2].line, 5);
}

TEST(InputScript, OptionalSixthFieldIsTheModifierKeys) {
    const auto events = app::parseInputScript(
        "0 left press 10 20 shift\n1 left move 11 20\n2 left press 1 1 ctrl\n3 left press 1 1 shift+ctrl\n", "test");
    ASSERT_EQ(events.size(), 4u);
    EXPECT_TRUE(events[0].event.shift);
    EXPECT_FALSE(events[0].event.ctrl);
    EXPECT_FALSE(events[1].event.shift);
    EXPECT_FALSE(events[1].event.ctrl);
    EXPECT_TRUE(events[2].event.ctrl);
    EXPECT_FALSE(events[2].event.shift);
    EXPECT_TRUE(events[3].event.shift && events[3].event.ctrl);
    try {
        app::parseInputScript("0 left press 10 20 alt\n", "test");
        ADD_FAILURE() << "alt accepted";
    } catch (const app::UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("test:1: MODS must be shift, ctrl or shift+ctrl, got 'alt'"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace rotlab::testing
