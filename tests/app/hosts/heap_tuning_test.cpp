// retainFreedHeapMemory under glibc's malloc: a block of some megabytes (the size of
// llvmpipe's per-frame scene) comes from the heap, not from mmap, and stays in the heap
// after it is freed, so the next frame's allocation touches no new page.
#include "app/hosts/heap_tuning.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <malloc.h>

namespace rotlab::app {
namespace {

constexpr std::size_t kFrameScratchBytes = 8u << 20;  // 8 MiB

TEST(RetainFreedHeapMemory, ServesMegabyteBlocksFromTheHeapAndKeepsThemAfterFree) {
    retainFreedHeapMemory();
    retainFreedHeapMemory();  // both GL hosts call it: twice is the same as once
    const std::size_t mappedBefore = mallinfo2().hblkhd;  // bytes in mmap()ed blocks
    void* block = std::malloc(kFrameScratchBytes);
    ASSERT_NE(block, nullptr);
    std::memset(block, 1, kFrameScratchBytes);
    // Not an mmap()ed block (glibc's default threshold, 128 KiB, would make it one).
    EXPECT_EQ(mallinfo2().hblkhd, mappedBefore);
    const std::size_t heapWithBlock = mallinfo2().arena;  // bytes the heap holds from sbrk
    std::free(block);
    // Freed, the memory stays in the heap (the default trim threshold, 128 KiB, would give
    // it back to the kernel).
    EXPECT_EQ(mallinfo2().arena, heapWithBlock);
    EXPECT_GE(mallinfo2().fordblks, kFrameScratchBytes);  // free bytes kept in the heap
}

}  // namespace
}  // namespace rotlab::app
