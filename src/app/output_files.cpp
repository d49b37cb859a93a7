#include "app/output_files.h"

#include "app/cli_args.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>

#include <unistd.h>

namespace rotlab::app {
namespace {

struct Staged {
    std::string temporary, target;
    bool targetExisted = false;
};

struct Ledger {
    std::mutex mutex;
    std::vector<std::string> paths;
    bool transactionOpen = false;
    std::vector<Staged> staged;
};

// Unlinks every staged temporary (the transaction did not commit). Caller holds the lock.
void dropStaged(Ledger& l) {
    for (const Staged& s : l.staged) ::unlink(s.temporary.c_str());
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
    for (std::size_t i = 0; i < l.staged.size(); ++i) {
        const Staged& s = l.staged[i];
        if (std::rename(s.temporary.c_str(), s.target.c_str()) != 0) {
            const int error = errno;
            l.staged.erase(l.staged.begin(), l.staged.begin() + static_cast<std::ptrdiff_t>(i));
            dropStaged(l);
            throw UsageError("cannot write " + quotedForMessage(s.target) + ": " + std::strerror(error));
        }
        if (!s.targetExisted) l.paths.push_back(s.target);
    }
    l.staged.clear();
}

bool stageForCommit(const std::string& temporary, const std::string& target, bool targetExisted) {
    Ledger& l = ledger();
    const std::lock_guard lock(l.mutex);
    if (!l.transactionOpen) return false;
    l.staged.push_back({temporary, target, targetExisted});
    return true;
}

}  // namespace rotlab::app
