// Output files, written whole or not at all, in one of two explicit ways:
//   writeFileAtomically(path, bytes)   one file: its bytes written and synced beside it under
//                                      a temporary name, then renamed onto it
//   OutputTransaction                  the files of a run that writes several (capture: a
//                                      sequence's frames, the sheet, --state-out; the window:
//                                      --screenshot, --state-out): each staged the same way,
//                                      all renamed into place by commit(), all removed when
//                                      the transaction ends without it
// Both write through symbolic links (the file a link names is replaced, beside itself; the
// link stays a link), write a device or FIFO in place (there is nothing to stage beside it,
// and it is never replaced by a regular file), refuse a directory, and take "-" as standard
// output. A failure throws UsageError "cannot write 'PATH': <errno's reason>" and leaves no
// temporary behind; a signal during a capture removes the temporaries too
// (app/files/temporary_files.h).
#pragma once

#include <string>
#include <vector>

namespace rotlab::app {

// Writes `bytes` to `path` atomically (a temporary file in the target's folder, then rename):
// nothing appears at or changes at `path` on failure. UsageError naming the path and reason.
void writeFileAtomically(const std::string& path, const std::string& bytes);

// All or nothing for the files one run writes. write() stages a regular file (its bytes
// complete and synced beside the target under a temporary name, registered for removal on a
// signal); commit() renames them all, in the order written. Destroyed without commit() (an
// exception on the way out), it unlinks what it staged: no file of the user's is replaced
// and none is left half-done. Devices, FIFOs and standard output are written at once.
// Transactions are independent of one another; one is used by one thread at a time.
class OutputTransaction {
public:
    OutputTransaction();
    ~OutputTransaction();
    OutputTransaction(const OutputTransaction&) = delete;
    OutputTransaction& operator=(const OutputTransaction&) = delete;

    // Stages `bytes` for `path` (at once for "-", a device or a FIFO); UsageError as
    // writeFileAtomically's, and nothing is staged then.
    void write(const std::string& path, const std::string& bytes);
    // Renames every staged file into place. Throws UsageError naming the file and errno's
    // reason if a rename fails; the files this commit created so far and those not yet
    // renamed are unlinked then (a file it already replaced stays replaced).
    void commit();
    // The files commit() brought into existence (not the ones it replaced), oldest first.
    const std::vector<std::string>& created() const { return created_; }

    struct Staged;  // a file waiting for its rename (output_files.cpp)

private:
    // Unlinks every staged temporary and forgets them.
    void dropStaged();

    std::vector<Staged> staged_;
    std::vector<std::string> created_;
};

}  // namespace rotlab::app
