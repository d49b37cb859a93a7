// Hostile input through `rotlab capture` as a user runs it: outputs never replace what is not ours
// (symlink written through, device and FIFO in place, `-o -` to standard output), a failing
// run removes every file it created, the replay's cost follows the events, the state is
// validated whole at load, and messages show control bytes escaped.
#include "support/pixel_checks.h"
#include "support/run_process.h"
#include "support/temp_folder.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <functional>
#include <thread>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

namespace rotlab::testing {
namespace {

const std::vector<std::string> kSmall = {"--size", "480x270", "--font-size", "10"};

std::vector<std::string> small(std::vector<std::string> args) {
    args.insert(args.end(), kSmall.begin(), kSmall.end());
    return args;
}

// ROTLAB_BINARY with `args`; stopped after `limitSeconds` (exit code -1: a hang guard far
// above the real cost, not a speed assertion: the figures are in scripts/bench-replay.sh).
ProcessResult runCaptured(const std::vector<std::string>& args, int limitSeconds = 120) {
    return runRotlab(args, {.limitSeconds = limitSeconds});
}

void expectOneLineFailure(const ProcessResult& run, const std::string& phrase) {
    EXPECT_EQ(run.exitCode, 2) << run.err;
    EXPECT_NE(run.err.find(phrase), std::string::npos) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
}

bool isPng(const std::string& bytes) { return bytes.starts_with("\x89PNG\r\n\x1a\n"); }

// --- never replace what is not ours ------------------------------------------------

TEST(CaptureOutputs, ASymlinkIsWrittenThroughAndStaysALink) {
    TempFolder folder;
    writeFile(folder / "real.png", "old");
    std::filesystem::create_symlink("real.png", folder.path() / "link.png");
    const ProcessResult run = runCaptured(small({"capture", "-o", folder / "link.png"}));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(std::filesystem::is_symlink(std::filesystem::symlink_status(folder.path() / "link.png")));
    EXPECT_EQ(readPng(folder / "real.png").width, 480);
    EXPECT_EQ(folder.files(), (std::vector<std::string>{"link.png", "real.png"}));
}

TEST(CaptureOutputs, ADeviceIsWrittenInPlaceNeverReplaced) {
    TempFolder folder;
    const std::string null = folder / "null";
    ASSERT_EQ(::mknod(null.c_str(), S_IFCHR | 0666, ::makedev(1, 3)), 0)
        << "mknod needs root (CAP_MKNOD), to make the device this test writes to: " << std::strerror(errno);
    const ProcessResult run = runCaptured(small({"capture", "-o", null}));
    EXPECT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(std::filesystem::is_character_file(std::filesystem::symlink_status(null)));
    EXPECT_EQ(folder.files(), std::vector<std::string>{"null"});
}

TEST(CaptureOutputs, AFifoGetsThePngInPlace) {
    TempFolder folder;
    const std::string fifo = folder / "pipe";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::string received;
    std::thread reader([&] {  // a reader, as `rotlab capture -o pipe & viewer < pipe` has
        const int fd = ::open(fifo.c_str(), O_RDONLY);
        char buffer[65536];
        for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) received.append(buffer, static_cast<std::size_t>(n));
        ::close(fd);
    });
    const ProcessResult run = runCaptured(small({"capture", "-o", fifo}));
    reader.join();
    EXPECT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(isPng(received));
    EXPECT_EQ(render::decodePng(received).width, 480);
    EXPECT_TRUE(std::filesystem::is_fifo(std::filesystem::symlink_status(fifo)));
}

// --frames N with .png writes OUT_000.png ... beside OUT: beside a device or a FIFO those were
// regular files (/dev/null_000, ...). Refused before rendering, one line; nothing is made.
TEST(CaptureOutputs, ASequenceOntoADeviceOrFifoIsRefusedWithNoFilesBesideIt) {
    TempFolder folder;
    const std::string null = folder / "null";
    ASSERT_EQ(::mknod(null.c_str(), S_IFCHR | 0666, ::makedev(1, 3)), 0)
        << "mknod needs root (CAP_MKNOD), to make the device this test writes to: " << std::strerror(errno);
    const std::string fifo = folder / "ff";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    for (const std::string& target : {null, fifo}) {
        expectOneLineFailure(runCaptured(small({"capture", "-o", target, "--frames", "2"})),
                             "capture -o: '" + target + "' is a device or FIFO; --frames N writes numbered files");
        EXPECT_EQ(folder.files(), (std::vector<std::string>{"ff", "null"}));
    }
}

TEST(CaptureOutputs, DashWritesThePngToStandardOutput) {
    TempFolder folder;
    const ProcessResult run = runCaptured(small({"capture", "-o", "-"}));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(isPng(run.out));
    EXPECT_EQ(render::decodePng(run.out).height, 270);
    EXPECT_TRUE(folder.files().empty());
    expectOneLineFailure(runCaptured(small({"capture", "-o", "-", "--frames", "2"})),
                         "standard output takes one PNG");
}

TEST(CaptureOutputs, ADirectoryIsRefused) {
    TempFolder folder;
    std::filesystem::create_directory(folder.path() / "dir");
    std::filesystem::create_symlink("dir", folder.path() / "link");
    expectOneLineFailure(runCaptured(small({"capture", "-o", folder / "link"})), "folder");
    EXPECT_EQ(folder.files(), (std::vector<std::string>{"dir", "link"}));
}

// --- all or nothing ---------------------------------------------------------------------

// The PNG fails (a 4 KB file-size limit, `ulimit -f`): the state that would have been written
// beside it is not left behind, and the message names the reason.
TEST(CaptureOutputs, AFailedPngLeavesNoStateOut) {
    TempFolder folder;
    std::signal(SIGXFSZ, SIG_IGN);  // inherited: even a rotlab that did not ignore it gets EFBIG
    rlimit saved{};
    ::getrlimit(RLIMIT_FSIZE, &saved);
    const rlimit limit{4096, saved.rlim_max};
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limit), 0);
    const ProcessResult run =
        runCaptured(small({"capture", "-o", folder / "out.png", "--state-out", folder / "state.json"}));
    ::setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, SIG_DFL);
    expectOneLineFailure(run, std::strerror(EFBIG));
    EXPECT_TRUE(folder.files().empty());
}

// Frame 1 of 3 cannot be written (its name is taken by a folder): frame 0 is removed again.
TEST(CaptureOutputs, AFailedSequenceFrameRemovesTheFramesBeforeIt) {
    TempFolder folder;
    std::filesystem::create_directory(folder.path() / "seq_001.png");
    writeFile(folder / "seq_002.png", "an earlier run's");
    const ProcessResult run = runCaptured(small({"capture", "-o", folder / "seq.png", "--frames", "3"}));
    expectOneLineFailure(run, "is a directory");
    EXPECT_EQ(folder.files(), (std::vector<std::string>{"seq_001.png", "seq_002.png"}));
    EXPECT_EQ(readFile(folder / "seq_002.png"), "an earlier run's");
}

// --state-out fails last (a full device, like /dev/full): the PNGs this run made go too, and
// a file that was there before the run is not even replaced (the run is all or nothing).
TEST(CaptureOutputs, AFailedStateOutRemovesThePicturesThisRunMade) {
    TempFolder folder;
    const std::string full = folder / "full";
    ASSERT_EQ(::mknod(full.c_str(), S_IFCHR | 0666, ::makedev(1, 7)), 0)
        << "mknod needs root (CAP_MKNOD): " << std::strerror(errno);
    writeFile(folder / "seq_000.png", "mine");
    const ProcessResult run =
        runCaptured(small({"capture", "-o", folder / "seq.png", "--frames", "2", "--state-out", full}));
    expectOneLineFailure(run, std::strerror(ENOSPC));
    EXPECT_EQ(folder.files(), (std::vector<std::string>{"full", "seq_000.png"}));
    EXPECT_EQ(readFile(folder / "seq_000.png"), "mine");  // staged, never renamed over it
}

// An MP4 is one of the run's outputs like the rest. --state-out fails last (a full
// device): the MP4 this run encoded is not left behind, nor is ffmpeg's scratch file, and a
// file that was there before is not replaced.
TEST(CaptureOutputs, AFailedStateOutLeavesNoMp4AndReplacesNone) {
    TempFolder folder;
    const std::string full = folder / "full";
    ASSERT_EQ(::mknod(full.c_str(), S_IFCHR | 0666, ::makedev(1, 7)), 0)
        << "mknod needs root (CAP_MKNOD): " << std::strerror(errno);
    const std::vector<std::string> args =
        small({"capture", "-o", folder / "anim.mp4", "--frames", "2", "--state-out", full});
    expectOneLineFailure(runCaptured(args), std::strerror(ENOSPC));
    EXPECT_EQ(folder.files(), (std::vector<std::string>{"full"}));
    writeFile(folder / "anim.mp4", "mine");
    expectOneLineFailure(runCaptured(args), std::strerror(ENOSPC));
    EXPECT_EQ(folder.files(), (std::vector<std::string>{"anim.mp4", "full"}));
    EXPECT_TRUE(readFile(folder / "anim.mp4") == "mine");  // (no byte dump of an MP4 on failure)
}

// Whether a process whose parent is `parent` exists (/proc/PID/stat's fourth field).
bool hasChildProcess(pid_t parent) {
    for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
        const std::string name = entry.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        const std::string stat = readFile(entry.path() / "stat");
        const std::size_t end = stat.rfind(')');  // after the command name, which may hold spaces
        if (end == std::string::npos) continue;
        int ppid = 0;
        char state = 0;
        if (std::sscanf(stat.c_str() + end + 1, " %c %d", &state, &ppid) == 2 && ppid == parent) {
            return true;
        }
    }
    return false;
}

// Runs `rotlab capture ARGS` and, once `ready(pid)` holds (or after 120 s), sends it `signal`.
ProcessResult signalWhen(const std::vector<std::string>& args, const std::function<bool(pid_t)>& ready,
                         int signal) {
    return runRotlab(args, {.limitSeconds = 120, .stopWhen = ready, .stopSignal = signal});
}

// SIGTERM half-way through a sequence: the frames staged so far (.seq_NNN.png.tmp-PID-N) and
// the one being written go with the run, which ends as killed by the signal; nothing of the
// sequence is left.
TEST(CaptureOutputs, SigtermMidSequenceLeavesNoTemporaryAndNoPicture) {
    TempFolder folder;
    // As soon as the first frame's temporary shows.
    const ProcessResult run = signalWhen(small({"capture", "-o", folder / "seq.png", "--frames", "400"}),
                                         [&](pid_t) { return !folder.files().empty(); }, SIGTERM);
    ASSERT_NE(run.signal, 0) << "exit status " << run.exitCode;
    EXPECT_EQ(run.signal, SIGTERM);
    EXPECT_EQ(folder.files(), std::vector<std::string>{});
}

// SIGINT half-way through an MP4, once ffmpeg runs: nothing is left of its output, then or
// after it has ended (it writes a file without a name: no scratch file to leave behind).
TEST(CaptureOutputs, SigintMidMp4LeavesNoScratchFile) {
    TempFolder folder;
    const ProcessResult run = signalWhen(small({"capture", "-o", folder / "anim.mp4", "--frames", "400"}),
                                         hasChildProcess, SIGINT);
    ASSERT_NE(run.signal, 0) << "exit status " << run.exitCode;
    EXPECT_EQ(run.signal, SIGINT);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_EQ(folder.files(), std::vector<std::string>{});
}

// --- limits -----------------------------------------------------------------------------

// `100000 left move 10 10` costs one frame, not 100,001 (~11 minutes, 2.4 GB): frames without
// events are not rendered (the figure: scripts/bench-replay.py).
TEST(CaptureLimits, AFarFrameNumberCostsOneFrame) {
    TempFolder folder;
    writeFile(folder / "far.txt", "100000 left move 10 10\n");
    const ProcessResult run =
        runCaptured(small({"capture", "-o", folder / "x.png", "--input", folder / "far.txt"}), 60);
    EXPECT_EQ(run.exitCode, 0) << run.err;
    writeFile(folder / "far.txt", "100001 left move 10 10\n");
    expectOneLineFailure(runCaptured(small({"capture", "-o", folder / "y.png", "--input", folder / "far.txt"})),
                         "FRAME must be a whole number in 0..100000");
}

TEST(CaptureLimits, TheWindowAndCaptureShareOneFrameLimit) {
    TempFolder folder;
    expectOneLineFailure(runCaptured({"--frames", "1e9"}), "--frames: expected a whole number in 1..10000");
    expectOneLineFailure(runCaptured({"--frames", "10001"}), "1..10000");
    expectOneLineFailure(runCaptured(small({"capture", "-o", folder / "x.png", "--frames", "10001"})),
                         "--frames: expected a whole number in 1..10000");
}

TEST(CaptureLimits, AHugeStateFileOrScriptIsRefusedWithoutReadingIt) {
    TempFolder folder;
    writeFile(folder / "big.json", "{\"version\": 1, \"x\": [" + std::string(33 << 20, '1') + "]}");
    expectOneLineFailure(runCaptured(small({"capture", "-o", folder / "x.png", "--state", folder / "big.json"})),
                         "too large");
    expectOneLineFailure(runCaptured(small({"capture", "-o", folder / "x.png", "--state", "/dev/zero"})),
                         "too large");
    expectOneLineFailure(runCaptured(small({"capture", "-o", folder / "x.png", "--input", "/dev/zero"})),
                         "too large");
    EXPECT_EQ(folder.files(), std::vector<std::string>{"big.json"});
}

// --- the state validated at load, messages escaped, at the process level ------------------

TEST(CaptureState, AStateTheFrameCannotDrawIsRefusedAtLoadNamingTheMember) {
    TempFolder folder;
    const std::vector<std::pair<std::string, std::string>> cases = {
        {R"({"version": 1, "alpha": 1e308})", "alpha: expected a number in [0, 1]"},
        {R"({"version": 1, "font_size": 1000})", "font_size: expected pixels in [10, 48]"},
        {R"({"version": 1, "last_drag": {"v0": [0, 0, 0], "v1": [0, 0, 1], "quat": [1, 0, 0, 0]}})",
         "last_drag.v0: expected a non-zero vector"},
    };
    for (const auto& [text, phrase] : cases) {
        writeFile(folder / "s.json", text);
        expectOneLineFailure(runCaptured(small({"capture", "-o", folder / "x.png", "--state", folder / "s.json"})),
                             phrase);
    }
    EXPECT_EQ(folder.files(), std::vector<std::string>{"s.json"});
}

TEST(CaptureState, ControlBytesInAMessageAreShownEscaped) {
    TempFolder folder;
    const ProcessResult run = runCaptured({"capture", "-o", folder / "x.png", "--pane", "\x1b[31mred\x0c"});
    expectOneLineFailure(run, "\\x1b[31mred\\x0c");
    EXPECT_EQ(run.err.find('\x1b'), std::string::npos);
    EXPECT_EQ(run.err.find('\x0c'), std::string::npos);
}

}  // namespace
}  // namespace rotlab::testing
