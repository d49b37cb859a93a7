// The files this run created: a small ledger, so that a run that fails leaves nothing
// behind (all or nothing). writeFileAtomically (app/state_file.h) records each path it
// brought into existence; main() removes them all on a failing exit (frames of a sequence
// written before the failing one, a --state-out written before the PNG failed).
// A file that existed before the run and was replaced is not "created" and is kept; inside an
// OutputTransaction it is not even replaced until the whole run has succeeded.
#pragma once

#include <string>
#include <vector>

namespace rotlab::app {

// Records that this run created `path` (it did not exist before the write).
void recordCreatedFile(const std::string& path);
// The paths recorded so far, oldest first.
std::vector<std::string> filesCreatedThisRun();
// Unlinks every recorded path (ignoring ones already gone) and empties the ledger.
void removeFilesCreatedThisRun();
// Empties the ledger without touching the files (a run that succeeded; tests).
void forgetFilesCreatedThisRun();

// All or nothing for a run that writes several files (capture: a sequence's frames, the
// sheet, --state-out). While one is open, writeFileAtomically stages each regular file (its
// bytes written and synced beside the target under a temporary name) instead of renaming it
// into place; commit() renames them all, in order, at the end. A transaction that ends
// without commit() (an exception on the way out) unlinks what it staged: no file of the
// user's is replaced and none is left half-done. Devices, FIFOs and standard output are
// written at once (there is nothing to stage them beside). One open at a time.
class OutputTransaction {
public:
    OutputTransaction();
    ~OutputTransaction();
    OutputTransaction(const OutputTransaction&) = delete;
    OutputTransaction& operator=(const OutputTransaction&) = delete;
    // Renames every staged file into place (recording the ones it creates). Throws
    // UsageError naming the file and errno's reason if a rename fails; the files not yet
    // renamed are unlinked then.
    void commit();
};

// For writeFileAtomically: when a transaction is open, takes `temporary` (complete, synced)
// to be renamed onto `target` at commit and returns true; otherwise returns false.
bool stageForCommit(const std::string& temporary, const std::string& target, bool targetExisted);

}  // namespace rotlab::app
