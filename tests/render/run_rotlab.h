// Running the built `rotlab` binary (or another program) from a test: exit code, stderr, and
// files in a fresh temporary folder. DISPLAY is always unset: capture must not need it.
#pragma once

#include "render/image.h"
#include "render/png.h"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace rotlab::testing {

struct RunResult {
    int exitCode = -1;
    std::string stderrText;
};

inline std::string readFile(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

inline void writeFile(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// Runs argv[0] (a path) with `argv`; `extraEnvironment` entries are "NAME=value".
inline RunResult runProcess(std::vector<std::string> argStorage,
                            const std::vector<std::string>& extraEnvironment = {}) {
    const std::filesystem::path errPath =
        std::filesystem::temp_directory_path() / ("rotlab-test-stderr-" + std::to_string(getpid()));
    std::vector<char*> argv;
    for (std::string& a : argStorage) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> envStorage;
    for (char** e = environ; *e != nullptr; ++e) {
        if (std::string_view(*e).starts_with("DISPLAY=")) continue;
        envStorage.emplace_back(*e);
    }
    envStorage.insert(envStorage.end(), extraEnvironment.begin(), extraEnvironment.end());
    std::vector<char*> envp;
    for (std::string& e : envStorage) envp.push_back(e.data());
    envp.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 2, errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    pid_t pid = 0;
    RunResult result;
    if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data()) == 0) {
        int status = 0;
        waitpid(pid, &status, 0);
        result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    posix_spawn_file_actions_destroy(&actions);
    result.stderrText = readFile(errPath);
    std::filesystem::remove(errPath);
    return result;
}

// Runs ROTLAB_BINARY with `args`.
inline RunResult runRotlab(const std::vector<std::string>& args,
                           const std::vector<std::string>& extraEnvironment = {}) {
    std::vector<std::string> argv{ROTLAB_BINARY};
    argv.insert(argv.end(), args.begin(), args.end());
    return runProcess(argv, extraEnvironment);
}

// A fresh, empty folder for one test, removed afterwards.
class TempFolder {
public:
    TempFolder() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::temp_directory_path() /
                ("rotlab-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" +
                 std::to_string(getpid()));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempFolder() { std::filesystem::remove_all(path_); }
    const std::filesystem::path& path() const { return path_; }
    std::string operator/(const std::string& name) const { return (path_ / name).string(); }
    // The names of the files in the folder, sorted.
    std::vector<std::string> files() const {
        std::vector<std::string> names;
        for (const auto& entry : std::filesystem::directory_iterator(path_)) {
            names.push_back(entry.path().filename().string());
        }
        std::sort(names.begin(), names.end());
        return names;
    }

private:
    std::filesystem::path path_;
};

inline render::RgbaImage readPng(const std::string& path) {
    return render::decodePng(readFile(path));
}

}  // namespace rotlab::testing
