// Keeping freed heap memory for the next frame. llvmpipe allocates its per-frame scene (the
// binned commands and vertices, some megabytes) and frees it when the frame is done; glibc
// then returns the top of the heap to the kernel, and the next frame takes every page back
// as a page fault: ~250 faults a frame, a frame twice as slow under llvmpipe on a VM. Both
// GL hosts call this before they create a context.
#pragma once

namespace rotlab::app {

// M_MMAP_THRESHOLD = 32 MiB, M_TRIM_THRESHOLD = 256 MiB: glibc serves blocks up to 32 MiB
// from the heap and keeps up to 256 MiB of freed memory there instead of returning it.
// Idempotent; a no-op without glibc.
void retainFreedHeapMemory();

}  // namespace rotlab::app
