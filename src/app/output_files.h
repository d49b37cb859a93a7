// The files this run created: a small ledger, so that a run that fails leaves nothing
// behind (all or nothing). writeFileAtomically (app/state_file.h) records each path it
// brought into existence; main() removes them all on a failing exit (frames of a sequence
// written before the failing one, a --state-out written before the PNG failed).
// A file that existed before the run and was replaced is not "created" and is kept.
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

}  // namespace rotlab::app
