// Killed by a signal: no temporary file left behind. The one process-wide registry of output
// files: the temporary files this run is writing or has staged (".NAME.tmp-PID-N" beside
// NAME, app/files/output_files.h) and ffmpeg's named scratch file
// (app/capture/animation/mp4_writer.cpp), each registered from just before it exists until
// it is renamed or unlinked; a file an OutputTransaction renamed into place during a commit
// still under way stays registered (by its final name, when the run created it) until the
// commit ends. A handler installed by removeTemporariesOnSignals() unlinks them all when
// SIGINT, SIGTERM or SIGHUP arrives, then ends the run by the signal's default action.
//
// Why global: a signal handler takes no argument and may run at any instruction, so what it
// removes must be reachable from a fixed place, readable without a lock or an allocation
// (async-signal-safe: a fixed array of atomic pointers to paths that live as long as the
// process, unlink, raise). It changes no write: it only lists what a signal removes.
#pragma once

#include <string>

namespace rotlab::app {

// Registers `path` for removal on a signal; returns its slot for unregisterTemporaryFile (-1
// when all kMaxTemporaryFiles slots are taken: the file is then not removed on a signal).
int registerTemporaryFile(const std::string& path);
// The file in `slot` is now at `path` (renamed; still removed on a signal). -1: nothing.
void retargetTemporaryFile(int slot, const std::string& path);
// The file in `slot` is renamed for good or gone (-1: nothing).
void unregisterTemporaryFile(int slot);
// Installs the handler for SIGINT, SIGTERM and SIGHUP (capture; the window stops its loop
// on them instead and writes its outputs).
void removeTemporariesOnSignals();
// A --frames sequence stages every picture before it commits them, so: all of them at once.
inline constexpr int kMaxTemporaryFiles = 10000 + 64;

}  // namespace rotlab::app
