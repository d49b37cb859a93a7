// A test fixture base: a fresh folder under /tmp for each test, removed afterwards, and the
// few ways the tests look into it.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace rotlab::testing {

class TempFolderTest : public ::testing::Test {
protected:
    void SetUp() override {
        char name[] = "/tmp/rotlab-test-XXXXXX";
        ASSERT_NE(::mkdtemp(name), nullptr);
        dir_ = name;
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }

    // The names of the folder's entries, sorted.
    std::vector<std::string> filesInDir() const {
        std::vector<std::string> names;
        for (const auto& entry : std::filesystem::directory_iterator(dir_))
            names.push_back(entry.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }
    // The whole file's bytes ("" when it cannot be read).
    static std::string read(const std::filesystem::path& p) {
        std::ifstream in(p, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }
    std::string at(const char* name) const { return (dir_ / name).string(); }

    std::filesystem::path dir_;
};

}  // namespace rotlab::testing
