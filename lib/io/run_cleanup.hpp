// What a stopped run leaves behind: nothing. The staging files and folders of
// the outputs (output_plan.hpp) and the child processes a run starts (the
// plotting scripts, rsvg-convert) are registered here; on SIGINT, SIGTERM or
// SIGHUP a watcher thread removes the staging, terminates the children and exits with
// 128 + the signal's number. This is the one piece of process-wide state in
// the library: a signal has to find them.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace eigenhand::io {

// Blocks the three signals in the calling thread (so in every thread it starts
// later) and starts the watcher. Call first thing in main(), before any
// thread exists. Without it, registration is harmless bookkeeping.
void install_signal_cleanup();

// A staged path (file or folder, removed recursively on a signal) that this
// run created; unregister it once published or removed.
void register_staging(const std::string& path);
void unregister_staging(const std::string& path);

// Runs argv[0] (an absolute path) with argv, waits for it and returns its exit
// code (-1 if it could not start, 128 + signal if a signal ended it). The
// child starts with the default signal dispositions and an empty signal mask,
// and is terminated if this run is stopped by a signal. `quiet`: its stdout
// goes to /dev/null; `stderr_path` (if not empty): its stderr goes to that file.
int run_child(const std::vector<std::string>& argv, bool quiet = false, const std::string& stderr_path = "");

}  // namespace eigenhand::io
