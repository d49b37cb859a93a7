#include "app/output_files.h"

#include <mutex>

#include <unistd.h>

namespace rotlab::app {
namespace {

struct Ledger {
    std::mutex mutex;
    std::vector<std::string> paths;
};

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
    for (auto it = l.paths.rbegin(); it != l.paths.rend(); ++it) ::unlink(it->c_str());
    l.paths.clear();
}

void forgetFilesCreatedThisRun() {
    Ledger& l = ledger();
    const std::lock_guard lock(l.mutex);
    l.paths.clear();
}

}  // namespace rotlab::app
