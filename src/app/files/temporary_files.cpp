#include "app/files/temporary_files.h"

#include <atomic>
#include <csignal>
#include <deque>
#include <mutex>
#include <vector>

#include <signal.h>
#include <unistd.h>

namespace rotlab::app {
namespace {

// What the signal handler reads: plain pointers to paths that live as long as the process
// (a handler may neither lock nor free). A slot is null when free.
std::atomic<const char*> gTemporaries[kMaxTemporaryFiles];

// The slots' bookkeeping, for the threads that register (never read by the handler).
struct Registry {
    std::mutex mutex;
    std::deque<std::string> names;  // never shrinks: a handler may be reading any of them
    std::vector<int> freeSlots;
    int nextSlot = 0;
};
Registry& registry() {
    static Registry instance;
    return instance;
}

// Points `slot` at a copy of `path` (caller holds the registry's lock).
void pointSlotAt(Registry& r, int slot, const std::string& path) {
    r.names.push_back(path);
    gTemporaries[slot].store(r.names.back().c_str());
}

extern "C" void removeTemporariesAndRaise(int signal) {
    for (std::atomic<const char*>& slot : gTemporaries) {
        const char* path = slot.load();
        if (path != nullptr) ::unlink(path);
    }
    // SA_RESETHAND restored the default action: pending now, it ends the run on return.
    ::raise(signal);
}

}  // namespace

int registerTemporaryFile(const std::string& path) {
    Registry& r = registry();
    const std::lock_guard lock(r.mutex);
    int slot = -1;
    if (!r.freeSlots.empty()) {
        slot = r.freeSlots.back();
        r.freeSlots.pop_back();
    } else if (r.nextSlot < kMaxTemporaryFiles) {
        slot = r.nextSlot++;
    } else {
        return -1;
    }
    pointSlotAt(r, slot, path);
    return slot;
}

void retargetTemporaryFile(int slot, const std::string& path) {
    if (slot < 0 || slot >= kMaxTemporaryFiles) return;
    Registry& r = registry();
    const std::lock_guard lock(r.mutex);
    pointSlotAt(r, slot, path);
}

void unregisterTemporaryFile(int slot) {
    if (slot < 0 || slot >= kMaxTemporaryFiles) return;
    Registry& r = registry();
    const std::lock_guard lock(r.mutex);
    gTemporaries[slot].store(nullptr);
    r.freeSlots.push_back(slot);
}

void removeTemporariesOnSignals() {
    struct sigaction action {};
    action.sa_handler = removeTemporariesAndRaise;
    sigemptyset(&action.sa_mask);
    for (const int signal : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&action.sa_mask, signal);
    action.sa_flags = SA_RESETHAND;
    for (const int signal : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(signal, &action, nullptr);
}

}  // namespace rotlab::app
