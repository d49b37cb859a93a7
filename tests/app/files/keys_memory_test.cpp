// The key reader's memory, measured: this binary counts every byte operator new hands out, so
// the peak while a 100,000-row recording is read is known. The stated bound: the kept samples'
// vector at its last growth (old and new buffers, at most 3 N sizeof(KeySample)) plus 1 MiB
// (one line, the warnings, the fields of a row) — the file's text itself is never held.
#include "app/files/keys_csv.h"
#include "support/tum_recording.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>

namespace {

std::size_t gInUse = 0, gPeak = 0;

}  // namespace

void* operator new(std::size_t size) {
    void* p = std::malloc(size + 16);
    if (p == nullptr) throw std::bad_alloc();
    *static_cast<std::size_t*>(p) = size;
    gInUse += size;
    if (gInUse > gPeak) gPeak = gInUse;
    return static_cast<char*>(p) + 16;
}
void operator delete(void* p) noexcept {
    if (p == nullptr) return;
    char* base = static_cast<char*>(p) - 16;
    gInUse -= *reinterpret_cast<std::size_t*>(base);
    std::free(base);
}
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }

namespace {

TEST(KeysMemory, AHundredThousandRowFileIsReadWithinThreeSampleVectorsAndOneMebibyte) {
    const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / "rotlab_keys_memory.txt";
    std::uintmax_t fileBytes = 0;
    rotlab::testing::writeTumRecording(path, 100'000, /*withHeader=*/false);
    fileBytes = std::filesystem::file_size(path);
    const std::size_t before = gInUse;
    gPeak = gInUse;
    rotlab::app::KeysCsv csv = rotlab::app::readKeysCsv(path.string());
    const std::size_t peak = gPeak - before;
    std::filesystem::remove(path);
    ASSERT_EQ(csv.samples.size(), 100'000u);
    const std::size_t bound = 3 * csv.samples.size() * sizeof(rotlab::app::KeySample) + (1u << 20);
    std::printf("file %ju bytes; peak heap %zu bytes; bound %zu bytes\n", fileBytes, peak, bound);
    EXPECT_LE(peak, bound);
}

}  // namespace
