// Files and text `rotlab capture` is given, hostile ones included: a card too long to draw is
// refused at load (one line, exit 2) instead of aborting in Dear ImGui, a card at every limit
// renders, a demo or script is read only up to its limit, and a caption must be UTF-8.
#include "app/files/input_script.h"
#include "app/files/state_file.h"
#include "support/pixel_checks.h"
#include "support/run_process.h"
#include "support/temp_folder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace rotlab::testing {
namespace {

// capture_cli_test.cpp's kSmall under a name of its own: the unity build compiles both files as one.
const std::vector<std::string> kSmallFrame = {"--size", "480x270", "--font-size", "10"};

void expectOneLineRefusal(const ProcessResult& run, const std::string& phrase) {
    EXPECT_EQ(run.exitCode, 2) << run.err;
    EXPECT_NE(run.err.find(phrase), std::string::npos) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
}

std::vector<std::string> capture(const TempFolder& folder, std::vector<std::string> args) {
    std::vector<std::string> all = {"capture", "-o", folder / "x.png"};
    all.insert(all.end(), args.begin(), args.end());
    all.insert(all.end(), kSmallFrame.begin(), kSmallFrame.end());
    return all;
}

// `count` bytes of words, as a lecturer's long text would be.
std::string words(std::size_t count) {
    std::string text;
    while (text.size() < count) text += "the quaternion power turns at constant speed ";
    return text.substr(0, count);
}

// A 25 KB card text or a 30,000-character title made one text item of 100,000 vertices or
// more: SIGABRT in Dear ImGui ("too many vertices ... 16-bit indices").
TEST(CaptureFiles, ACardTooLongToDrawIsRefusedAtLoadNamingTheMember) {
    TempFolder folder;
    writeFile(folder / "text.json", R"({"version": 2, "card": {"title": "t", "text": ")" + words(25'000) + R"("}})");
    writeFile(folder / "title.json", R"({"version": 2, "card": {"title": ")" + std::string(30'000, 'x') + R"("}})");
    expectOneLineRefusal(runRotlab(capture(folder, {"--state", folder / "text.json"})),
                         "card.text: too long: 25000 bytes (at most 4096)");
    expectOneLineRefusal(runRotlab(capture(folder, {"--demo", folder / "title.json"})),
                         "card.title: too long: 30000 bytes (at most 256)");
    EXPECT_EQ(folder.files(), (std::vector<std::string>{"text.json", "title.json"}));
}

TEST(CaptureFiles, ACardAtEveryLimitRendersAtTheSmallestAndLargestFont) {
    TempFolder folder;
    writeFile(folder / "card.json", R"({"version": 2, "card": {"title": ")" + words(app::kMaxCardTitleBytes) +
                                        R"(", "text": ")" + words(app::kMaxCardTextBytes) + R"(", "claim": ")" +
                                        words(app::kMaxCardClaimBytes) + R"("}})");
    for (const char* font : {"10", "48"}) {
        const ProcessResult run = runRotlab({"capture", "-o", folder / "card.png", "--demo", folder / "card.json",
                                         "--size", "960x540", "--font-size", font});
        ASSERT_EQ(run.exitCode, 0) << font << ": " << run.err;
        EXPECT_EQ(readPng(folder / "card.png").width, 960);
    }
}

TEST(CaptureFiles, ADemoOrStateFromAnEndlessFileStopsAtItsLimit) {
    TempFolder folder;
    expectOneLineRefusal(runRotlab(capture(folder, {"--demo", "/dev/zero"})),
                         "demo file '/dev/zero': too large (a demo file is at most 1048576 bytes)");
    expectOneLineRefusal(runRotlab(capture(folder, {"--state", "/dev/zero"})),
                         "state file '/dev/zero': too large (a state file is at most 33554432 bytes)");
    expectOneLineRefusal(runRotlab(capture(folder, {"--input", "/dev/zero"})),
                         "--input '/dev/zero': too large (a script is at most 4194304 bytes)");
    // A key file is read line by line: an endless one stops at its first line too long.
    expectOneLineRefusal(runRotlab(capture(folder, {"--keys", "/dev/zero"})),
                         "key file '/dev/zero': line 1 is longer than 65536 bytes");
    EXPECT_TRUE(folder.files().empty());
}

// Malformed UTF-8 in a caption is refused, not drawn as '?'.
TEST(CaptureFiles, ACaptionThatIsNotUtf8IsRefused) {
    TempFolder folder;
    expectOneLineRefusal(runRotlab(capture(folder, {"--caption", "ab\xff"})),
                         "capture --caption: not valid UTF-8 (byte 0xff at offset 2)");
    expectOneLineRefusal(runRotlab(capture(folder, {"--caption", "\xc0\xaf overlong"})),
                         "capture --caption: not valid UTF-8 (byte 0xc0 at offset 0)");
    expectOneLineRefusal(runRotlab(capture(folder, {"--caption", "x \xed\xa0\x80"})),
                         "capture --caption: not valid UTF-8 (byte 0xed at offset 2)");
    expectOneLineRefusal(runRotlab(capture(folder, {"--caption", "cut \xce"})),
                         "capture --caption: not valid UTF-8 (byte 0xce at offset 4)");
    EXPECT_TRUE(folder.files().empty());
    const ProcessResult run = runRotlab(capture(folder, {"--caption", "θ = 2φ, α ∈ [0, 1]"}));
    EXPECT_EQ(run.exitCode, 0) << run.err;
}

TEST(CaptureFiles, AScriptAndAKeyFileStartingWithAUtf8ByteOrderMarkAreRead) {
    TempFolder folder;
    writeFile(folder / "in.txt", "\xEF\xBB\xBF" "0 left press 10 20\n1 left move 12 20\n");
    const auto events = app::loadInputScript(folder / "in.txt");
    ASSERT_EQ(events.size(), 2u);
    EXPECT_EQ(events[0].line, 1);
    writeFile(folder / "k.csv", "\xEF\xBB\xBFw,x,y,z\r\n1,0,0,0\r\n0.96592582628906831,0,0.25881904510252074,0\r\n");
    const ProcessResult run = runRotlab(capture(folder, {"--keys", folder / "k.csv"}));
    EXPECT_EQ(run.exitCode, 0) << run.err;
}

}  // namespace
}  // namespace rotlab::testing
