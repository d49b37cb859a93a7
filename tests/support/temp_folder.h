// A fresh folder under /tmp for one test, removed afterwards, and the few ways the tests read
// and write the files in it.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace rotlab::testing {

// The whole file's bytes ("" when it cannot be read).
inline std::string readFile(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

// Replaces the file's bytes with `text`.
inline void writeFile(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// The names of the folder's entries, sorted.
inline std::vector<std::string> filesIn(const std::filesystem::path& folder) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(folder))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// A folder named for the running test (/tmp/rotlab-SUITE-TEST-PID), made empty when it is
// constructed and removed with everything in it when it is destroyed.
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
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::string operator/(const std::string& name) const { return (path_ / name).string(); }
    // The names of the files in the folder, sorted.
    std::vector<std::string> files() const { return filesIn(path_); }

private:
    std::filesystem::path path_;
};

// A test fixture base: a fresh folder from mkdtemp (/tmp/rotlab-test-XXXXXX) for each test,
// removed afterwards.
class TempFolderTest : public ::testing::Test {
protected:
    void SetUp() override {
        char name[] = "/tmp/rotlab-test-XXXXXX";
        ASSERT_NE(::mkdtemp(name), nullptr);
        dir_ = name;
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }

    // The names of the folder's entries, sorted.
    std::vector<std::string> filesInDir() const { return filesIn(dir_); }
    // The whole file's bytes ("" when it cannot be read).
    static std::string read(const std::filesystem::path& p) { return readFile(p); }
    std::string at(const char* name) const { return (dir_ / name).string(); }

    std::filesystem::path dir_;
};

}  // namespace rotlab::testing
