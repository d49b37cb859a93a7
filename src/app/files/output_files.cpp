#include "app/files/output_files.h"

#include "app/cli/cli_args.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <deque>
#include <mutex>

#include <signal.h>
#include <unistd.h>

namespace rotlab::app {
namespace {

struct Staged {
    std::string temporary, target;
    bool targetExisted = false;
    int slot = -1;  // its registration (registerTemporaryFile)
};

// What the signal handler reads: plain pointers to paths that live as long as the process
// (a handler may neither lock nor free). A slot is null when free.
std::atomic<const char*> gTemporaries[kMaxTemporaryFiles];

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

struct Ledger {
    std::mutex mutex;
    std::vector<std::string> paths;
    bool transactionOpen = false;
    std::vector<Staged> staged;
};

// Unlinks every staged temporary (the transaction did not commit). Caller holds the lock.
void dropStaged(Ledger& l) {
    for (const Staged& s : l.staged) {
        ::unlink(s.temporary.c_str());
        unregisterTemporaryFile(s.slot);
    }
    l.staged.clear();
}

Ledger& ledger() {
    static Ledger instance;  // the process's one ledger
    return instance;
}

}  // namespace

void recordCreatedFile(const std::string& path) {
    Ledger& l = ledger();
    const std::lock_guard lock(l.mutex);
    l.paths.push_back(path);
}

std::vector<std::string> filesCreatedThisRun() {
    Ledger& l = ledger();
    const std::lock_guard lock(l.mutex);
    return l.paths;
}

void removeFilesCreatedThisRun() {
    Ledger& l = ledger();
    const std::lock_guard lock(l.mutex);
    dropStaged(l);
    for (auto it = l.paths.rbegin(); it != l.paths.rend(); ++it) ::unlink(it->c_str());
    l.paths.clear();
}

void forgetFilesCreatedThisRun() {
    Ledger& l = ledger();
    const std::lock_guard lock(l.mutex);
    l.paths.clear();
}

OutputTransaction::OutputTransaction() {
    Ledger& l = ledger();
    const std::lock_guard lock(l.mutex);
    l.transactionOpen = true;
    l.staged.clear();
}

OutputTransaction::~OutputTransaction() {
    Ledger& l = ledger();
    const std::lock_guard lock(l.mutex);
    dropStaged(l);
    l.transactionOpen = false;
}

void OutputTransaction::commit() {
    Ledger& l = ledger();
    const std::lock_guard lock(l.mutex);
    // A signal during the renames removes what is renamed so far, too (the files this run
    // created: each slot is pointed at its final name) and what is still staged.
    std::vector<int> renamed;
    const auto release = [&] {
        for (const int slot : renamed) unregisterTemporaryFile(slot);
    };
    for (std::size_t i = 0; i < l.staged.size(); ++i) {
        const Staged& s = l.staged[i];
        if (std::rename(s.temporary.c_str(), s.target.c_str()) != 0) {
            const int error = errno;
            l.staged.erase(l.staged.begin(), l.staged.begin() + static_cast<std::ptrdiff_t>(i));
            dropStaged(l);
            release();
            throw UsageError("cannot write " + quotedForMessage(s.target) + ": " + std::strerror(error));
        }
        if (s.targetExisted) {
            unregisterTemporaryFile(s.slot);
        } else {
            if (s.slot >= 0) {
                Registry& r = registry();
                const std::lock_guard registryLock(r.mutex);
                pointSlotAt(r, s.slot, s.target);
            }
            renamed.push_back(s.slot);
            l.paths.push_back(s.target);
        }
    }
    l.staged.clear();
    release();
}

bool stageForCommit(const std::string& temporary, const std::string& target, bool targetExisted,
                    int slot) {
    Ledger& l = ledger();
    const std::lock_guard lock(l.mutex);
    if (!l.transactionOpen) return false;
    l.staged.push_back({temporary, target, targetExisted, slot});
    return true;
}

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
