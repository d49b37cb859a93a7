#include "support/run_process.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string_view>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace rotlab::testing {
namespace {

// A temporary file that captures one stream; removed when done.
class CaptureFile {
public:
    CaptureFile() {
        char name[] = "/tmp/rotlab-test-XXXXXX";
        const int fd = ::mkstemp(name);
        if (fd < 0) throw std::runtime_error("mkstemp failed");
        ::close(fd);
        path_ = name;
    }
    ~CaptureFile() { ::unlink(path_.c_str()); }
    CaptureFile(const CaptureFile&) = delete;
    CaptureFile& operator=(const CaptureFile&) = delete;

    const std::string& path() const { return path_; }
    std::string contents() const {
        std::ifstream in(path_, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

private:
    std::string path_;
};

// waitpid, again when a signal interrupts it.
int waitFor(pid_t pid, const std::string& program) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) throw std::runtime_error("waitpid failed for " + program);
    }
    return status;
}

}  // namespace

ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
                         const RunOptions& options) {
    CaptureFile out, err;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.path().c_str(), O_WRONLY | O_TRUNC, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.path().c_str(), O_WRONLY | O_TRUNC, 0);

    std::vector<std::string> argStorage;
    argStorage.push_back(program);
    argStorage.insert(argStorage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : argStorage) argv.push_back(s.data());
    argv.push_back(nullptr);

    std::vector<std::string> envStorage;
    for (char** e = environ; *e != nullptr; ++e) {
        if (!std::string_view(*e).starts_with("DISPLAY=")) envStorage.emplace_back(*e);
    }
    envStorage.insert(envStorage.end(), options.environment.begin(), options.environment.end());
    std::vector<char*> envp;
    for (std::string& e : envStorage) envp.push_back(e.data());
    envp.push_back(nullptr);

    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) throw std::runtime_error("cannot spawn " + program);

    int status = 0;
    bool timedOut = false;
    if (options.limitSeconds <= 0 && !options.stopWhen) {
        status = waitFor(pid, program);
    } else {
        // Polled: the run ends by itself, or is stopped when stopWhen holds or at the limit.
        const auto start = std::chrono::steady_clock::now();
        for (;;) {
            if (::waitpid(pid, &status, WNOHANG) == pid) break;
            timedOut = options.limitSeconds > 0 &&
                       std::chrono::steady_clock::now() - start > std::chrono::seconds(options.limitSeconds);
            if (timedOut || (options.stopWhen && options.stopWhen(pid))) {
                ::kill(pid, options.stopSignal);
                status = waitFor(pid, program);
                break;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
    }
    ProcessResult result;
    result.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    result.exitCode = timedOut ? -1 : WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    result.out = out.contents();
    result.err = err.contents();
    return result;
}

}  // namespace rotlab::testing
