#include "app/hosts/heap_tuning.h"

#if __has_include(<malloc.h>)
#include <malloc.h>
#endif

namespace rotlab::app {

void retainFreedHeapMemory() {
#if defined(__GLIBC__) && defined(M_TRIM_THRESHOLD) && defined(M_MMAP_THRESHOLD)
    // Blocks up to 32 MiB (glibc's largest mmap threshold) come from the heap, not from mmap,
    // whose blocks go back to the kernel on every free; and the heap keeps 256 MiB of them.
    constexpr int kMmapThresholdBytes = 32 << 20;
    constexpr int kTrimThresholdBytes = 256 << 20;
    mallopt(M_MMAP_THRESHOLD, kMmapThresholdBytes);
    mallopt(M_TRIM_THRESHOLD, kTrimThresholdBytes);
#endif
}

}  // namespace rotlab::app
