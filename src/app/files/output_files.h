// The files this run created: a small ledger, so that a run that fails leaves nothing
// behind (all or nothing). writeFileAtomically (app/files/state_file.h) records each path it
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

// For writeFileAtomically: when a transaction is open, takes `temporary` (complete, synced;
// registered as `slot`, see below) to be renamed onto `target` at commit and returns true;
// otherwise returns false. The transaction unregisters the slot when it is done with it.
bool stageForCommit(const std::string& temporary, const std::string& target, bool targetExisted,
                    int slot);

// --- Killed by a signal: no temporary file left behind ---------------------------------
// Every temporary file this run is writing or has staged (".NAME.tmp-PID-N" beside NAME) is
// registered from just before it exists until it is renamed or unlinked; a file renamed into
// place by a commit still under way stays registered (by its final name, when the run
// created it) until the commit ends. A handler installed by removeTemporariesOnSignals()
// unlinks them all when SIGINT, SIGTERM or SIGHUP arrives, then ends the run by the signal's
// default action (async-signal-safe: a fixed array of paths, unlink, raise). (ffmpeg writes
// a file without a name: app/capture/animation/animation_writer.cpp.)

// Registers `path`; returns its slot for unregisterTemporaryFile (-1 when all
// kMaxTemporaryFiles slots are taken: the file is then not removed on a signal).
int registerTemporaryFile(const std::string& path);
// The file in `slot` is renamed or gone (-1: nothing).
void unregisterTemporaryFile(int slot);
// Installs the handler for SIGINT, SIGTERM and SIGHUP (capture; the window stops its loop
// on them instead and writes its outputs).
void removeTemporariesOnSignals();
// A --frames sequence stages every picture before it commits them, so: all of them at once.
inline constexpr int kMaxTemporaryFiles = 10000 + 64;

}  // namespace rotlab::app
