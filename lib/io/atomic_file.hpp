// Output files appear whole or not at all: content goes to a temporary file
// in the target's folder, is flushed, and is renamed over the target. A
// symlink is written through (its target is replaced, the link stays); an
// existing target that is not a regular file (a device, a fifo, a folder) is
// refused.
#pragma once

#include <string>
#include <vector>

namespace eigenhand::io {

// Throws std::runtime_error naming the file if it cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);

// The pieces, for callers that publish several files together (output_plan.hpp).
// `target` must already be resolved (resolve_output_path).
// A fresh hidden temporary beside `target` (".NAME.eh-<pid>-XXXXXX") holding
// `content`, registered for removal on a signal; returns its path.
std::string write_temporary(const std::string& target, const std::string& content);
// The same without the flush, for callers that flush several temporaries
// together with flush_temporaries.
std::string write_temporary_unflushed(const std::string& target, const std::string& content);
// Flushes every temporary to disk, their fsyncs at once from a few threads:
// the file system then commits them in one journal transaction, not one
// each (about 3x less waiting for six files). Throws std::runtime_error
// naming the first one that fails (they stay registered; the caller removes them).
void flush_temporaries(const std::vector<std::string>& temporaries);
// Removes a temporary made by write_temporary and not renamed.
void remove_temporary(const std::string& temporary);
// Renames `temporary` over `target` and unregisters it; removes it on failure.
void rename_into_place(const std::string& temporary, const std::string& target);
// The prefix of every staging name of `target` (".NAME.eh-"), and the removal
// of those left by processes that no longer run (a SIGKILLed earlier run).
std::string staging_prefix(const std::string& target);
void remove_stale_staging(const std::string& target);

}  // namespace eigenhand::io
