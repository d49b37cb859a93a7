// Output files: a write never replaces what is not ours (a symlink is written through, a
// device or FIFO in place, a directory refused, "-" is standard output) and names errno's
// reason; an OutputTransaction replaces nothing until it commits, knows the files its commit
// created and removes them when the commit fails; a signal removes the temporaries.
#include "app/files/output_files.h"
#include "app/files/temporary_files.h"
#include "support/error_message.h"

#include "support/temp_folder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using rotlab::app::OutputTransaction;
using rotlab::app::writeFileAtomically;
using rotlab::testing::usageErrorOf;

class OutputFiles : public rotlab::testing::TempFolderTest {};

TEST_F(OutputFiles, ASymlinkIsWrittenThroughAndStaysALink) {
    writeFileAtomically(at("target.png"), "old");
    fs::create_symlink("target.png", dir_ / "link.png");  // relative, as `ln -s` makes it
    writeFileAtomically(at("link.png"), "new bytes");
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "link.png")));
    EXPECT_EQ(read(dir_ / "target.png"), "new bytes");
    EXPECT_EQ(filesInDir(), (std::vector<std::string>{"link.png", "target.png"}));  // no temporary
}

TEST_F(OutputFiles, AChainOfSymlinksIntoAnotherFolderWritesTheFinalFileBesideItself) {
    fs::create_directory(dir_ / "real");
    writeFileAtomically(at("real/out.json"), "old");
    fs::create_symlink(dir_ / "real" / "out.json", dir_ / "b");
    fs::create_symlink("b", dir_ / "a");
    writeFileAtomically(at("a"), "{}");
    EXPECT_EQ(read(dir_ / "real" / "out.json"), "{}");
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "a")));
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "b")));
    std::vector<std::string> real;
    for (const auto& e : fs::directory_iterator(dir_ / "real")) real.push_back(e.path().filename().string());
    EXPECT_EQ(real, std::vector<std::string>{"out.json"});
}

TEST_F(OutputFiles, ADanglingSymlinkCreatesTheFileItNames) {
    fs::create_symlink("made.txt", dir_ / "link");
    OutputTransaction outputs;
    outputs.write(at("link"), "x");
    outputs.commit();
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "link")));
    EXPECT_EQ(read(dir_ / "made.txt"), "x");
    EXPECT_EQ(outputs.created(), std::vector<std::string>{at("made.txt")});
}

TEST_F(OutputFiles, ASymlinkLoopIsRefusedWithItsReason) {
    fs::create_symlink("loop2", dir_ / "loop1");
    fs::create_symlink("loop1", dir_ / "loop2");
    EXPECT_NE(usageErrorOf([&] { writeFileAtomically(at("loop1"), "x"); }).find(std::strerror(ELOOP)),
              std::string::npos);
    EXPECT_EQ(filesInDir(), (std::vector<std::string>{"loop1", "loop2"}));
}

TEST_F(OutputFiles, AFifoIsWrittenInPlaceNotReplaced) {
    const std::string fifo = at("pipe");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
    const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);  // so the writer's open succeeds
    ASSERT_GE(reader, 0);
    OutputTransaction outputs;
    outputs.write(fifo, "through the pipe");  // at once: there is nothing to stage beside it
    char buffer[64] = {};
    const ssize_t n = ::read(reader, buffer, sizeof buffer);
    ::close(reader);
    outputs.commit();
    EXPECT_EQ(std::string(buffer, n > 0 ? static_cast<std::size_t>(n) : 0), "through the pipe");
    EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
    EXPECT_EQ(filesInDir(), std::vector<std::string>{"pipe"});
    EXPECT_TRUE(outputs.created().empty());
}

// A private /dev/full (the same device numbers, in our folder; mknod needs root, which CI
// runs as): the device is written in place, kept, and the message is errno's reason.
TEST_F(OutputFiles, AFullDeviceIsWrittenInPlaceAndTheMessageNamesNoSpace) {
    const std::string full = at("full");
    ASSERT_EQ(::mknod(full.c_str(), S_IFCHR | 0666, ::makedev(1, 7)), 0)
        << "mknod needs root (CAP_MKNOD): " << std::strerror(errno);
    const std::string message = usageErrorOf([&] { writeFileAtomically(full, std::string(100, 'x')); });
    EXPECT_EQ(message, "cannot write '" + full + "': " + std::strerror(ENOSPC));
    EXPECT_TRUE(fs::is_character_file(fs::symlink_status(full)));
    EXPECT_EQ(filesInDir(), std::vector<std::string>{"full"});
}

TEST_F(OutputFiles, ANullDeviceTakesTheBytesAndStaysADevice) {
    const std::string null = at("null");
    ASSERT_EQ(::mknod(null.c_str(), S_IFCHR | 0666, ::makedev(1, 3)), 0)
        << "mknod needs root (CAP_MKNOD): " << std::strerror(errno);
    writeFileAtomically(null, std::string(100000, 'x'));
    EXPECT_TRUE(fs::is_character_file(fs::symlink_status(null)));
    EXPECT_EQ(filesInDir(), std::vector<std::string>{"null"});
}

TEST_F(OutputFiles, ADirectoryIsRefusedAndKept) {
    fs::create_directory(dir_ / "taken");
    EXPECT_EQ(usageErrorOf([&] { writeFileAtomically(at("taken"), "x"); }),
              "cannot write '" + at("taken") + "': is a directory");
    fs::create_symlink("taken", dir_ / "link-to-dir");
    EXPECT_NE(usageErrorOf([&] { writeFileAtomically(at("link-to-dir"), "x"); }).find("is a directory"),
              std::string::npos);
    EXPECT_EQ(filesInDir(), (std::vector<std::string>{"link-to-dir", "taken"}));
}

TEST_F(OutputFiles, DashIsStandardOutput) {
    const std::string captured = at("stdout.bin");
    std::fflush(stdout);
    const int saved = ::dup(STDOUT_FILENO);
    const int file = ::open(captured.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    ASSERT_GE(file, 0);
    ::dup2(file, STDOUT_FILENO);
    ::close(file);
    writeFileAtomically("-", std::string("\x89PNG\r\n\x1a\n", 8));
    ::dup2(saved, STDOUT_FILENO);
    ::close(saved);
    EXPECT_EQ(read(captured), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_EQ(filesInDir(), std::vector<std::string>{"stdout.bin"});  // no file named "-"
}

// The ledger is the transaction's list of the files its commit created: a commit whose last
// rename fails (a folder took the name after staging) removes those and keeps the one it
// replaced, and the files an earlier commit created.
TEST_F(OutputFiles, TheLedgerHoldsOnlyFilesThisRunCreatedAndRemovesThem) {
    std::ofstream(dir_ / "existing.txt") << "mine before";
    OutputTransaction earlier;
    earlier.write(at("kept.txt"), "0");
    earlier.commit();
    OutputTransaction outputs;
    outputs.write(at("existing.txt"), "replaced");
    outputs.write(at("new1.txt"), "1");
    outputs.write(at("new2.txt"), "2");
    outputs.commit();
    EXPECT_EQ(outputs.created(), (std::vector<std::string>{at("new1.txt"), at("new2.txt")}));
    outputs.write(at("existing.txt"), "again");
    outputs.write(at("new3.txt"), "3");
    outputs.write(at("blocked"), "4");
    fs::create_directory(dir_ / "blocked");
    EXPECT_EQ(usageErrorOf([&] { outputs.commit(); }),
              "cannot write '" + at("blocked") + "': " + std::strerror(EISDIR));
    EXPECT_EQ(filesInDir(),
              (std::vector<std::string>{"blocked", "existing.txt", "kept.txt", "new1.txt", "new2.txt"}));
    EXPECT_EQ(read(dir_ / "existing.txt"), "again");  // replaced before the failing rename
    EXPECT_EQ(outputs.created(), (std::vector<std::string>{at("new1.txt"), at("new2.txt")}));
}

TEST_F(OutputFiles, ATransactionReplacesNothingUntilItCommits) {
    std::ofstream(dir_ / "kept.txt") << "mine";
    {
        OutputTransaction outputs;
        outputs.write(at("kept.txt"), "new");
        outputs.write(at("made.txt"), "new");
        EXPECT_EQ(read(dir_ / "kept.txt"), "mine");
        EXPECT_FALSE(fs::exists(dir_ / "made.txt"));
    }  // no commit: an exception left the run
    EXPECT_EQ(filesInDir(), std::vector<std::string>{"kept.txt"});  // no temporary either
    EXPECT_EQ(read(dir_ / "kept.txt"), "mine");
    OutputTransaction outputs;
    outputs.write(at("kept.txt"), "new");
    outputs.write(at("made.txt"), "made");
    outputs.commit();
    EXPECT_EQ(read(dir_ / "kept.txt"), "new");
    EXPECT_EQ(read(dir_ / "made.txt"), "made");
    EXPECT_EQ(outputs.created(), std::vector<std::string>{at("made.txt")});
    EXPECT_EQ(filesInDir(), (std::vector<std::string>{"kept.txt", "made.txt"}));
}

// A plain write is its own: an open transaction does not stage it, and ending that
// transaction without a commit does not take it back.
TEST_F(OutputFiles, APlainWriteIsNotStagedByAnOpenTransaction) {
    {
        OutputTransaction outputs;
        outputs.write(at("staged.txt"), "later");
        writeFileAtomically(at("plain.txt"), "now");
        EXPECT_EQ(read(dir_ / "plain.txt"), "now");
        EXPECT_FALSE(fs::exists(dir_ / "staged.txt"));
    }
    EXPECT_EQ(filesInDir(), std::vector<std::string>{"plain.txt"});
    EXPECT_EQ(read(dir_ / "plain.txt"), "now");
}

// Two transactions open at once: each commits, or drops, only what it staged.
TEST_F(OutputFiles, TwoTransactionsCommitOrDropOnlyTheirOwnFiles) {
    OutputTransaction first;
    first.write(at("first.txt"), "1");
    {
        OutputTransaction second;
        second.write(at("second.txt"), "2");
        EXPECT_EQ(filesInDir().size(), 2u);  // two hidden temporaries
    }  // dropped: its temporary goes, the first's stays staged
    EXPECT_EQ(filesInDir().size(), 1u);
    first.commit();
    EXPECT_EQ(filesInDir(), std::vector<std::string>{"first.txt"});
    EXPECT_EQ(read(dir_ / "first.txt"), "1");
}

// A file-size limit (ulimit -f) in a child process: the write fails with EFBIG, the message
// names it, and neither the temporary nor the target is left.
TEST_F(OutputFiles, AFileSizeLimitFailsCleanlyNamingTheReason) {
    int pipeFds[2];
    ASSERT_EQ(::pipe(pipeFds), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        ::close(pipeFds[0]);
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{1000, RLIM_INFINITY};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        const std::string message =
            usageErrorOf([&] { writeFileAtomically(at("big.bin"), std::string(5000, 'x')); });
        (void)!::write(pipeFds[1], message.data(), message.size());
        ::_exit(0);
    }
    ::close(pipeFds[1]);
    std::string message;
    char buffer[256];
    for (ssize_t n; (n = ::read(pipeFds[0], buffer, sizeof buffer)) > 0;) message.append(buffer, static_cast<std::size_t>(n));
    ::close(pipeFds[0]);
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_EQ(message, "cannot write '" + at("big.bin") + "': " + std::strerror(EFBIG));
    EXPECT_TRUE(filesInDir().empty());
}

// In a child process: files staged by an open transaction and one registered by hand are
// unlinked when SIGTERM arrives, one unregistered is not, and the child ends by SIGTERM.
TEST_F(OutputFiles, ASignalRemovesTheStagedAndRegisteredTemporariesAndEndsByIt) {
    std::ofstream(dir_ / "kept.txt") << "mine";
    std::ofstream(dir_ / "scratch") << "registered";
    std::ofstream(dir_ / "done") << "unregistered";
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        rotlab::app::removeTemporariesOnSignals();
        OutputTransaction outputs;
        outputs.write(at("kept.txt"), "new");  // staged: two hidden temporaries
        outputs.write(at("made.txt"), "new");
        rotlab::app::registerTemporaryFile(at("scratch"));
        rotlab::app::unregisterTemporaryFile(rotlab::app::registerTemporaryFile(at("done")));
        if (filesInDir().size() != 5) ::_exit(3);
        ::raise(SIGTERM);
        ::_exit(4);  // not reached: the handler ends the process by the signal
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "exit status " << status;
    EXPECT_EQ(WTERMSIG(status), SIGTERM);
    EXPECT_EQ(filesInDir(), (std::vector<std::string>{"done", "kept.txt"}));
    EXPECT_EQ(read(dir_ / "kept.txt"), "mine");
}

}  // namespace
