// One output policy for every command: a run declares what it reads and what
// it will write before it does any work, the plan refuses paths that would
// destroy something the user owns, and the outputs are published together at
// the end (or none of them, on an error or a signal).
//
// Rules (docs/outputs.md):
// - An output may not be an input of the same run (compared by file identity:
//   device and inode, so `./a.yaml`, `a.yaml` and a symlink to it are one file),
//   nor name a device, a fifo or a folder where a file is meant, nor be given
//   twice. Its parent folder must exist and be writable.
// - A symlink is written through: the file it points to is replaced (the
//   temporary file is made in the target's folder), the link stays.
// - An output folder is created if missing. An existing folder is used only if
//   it is empty or holds nothing but files this command writes; a folder that
//   holds anything else is refused unless `force`, and with `force` only the
//   files this command writes are replaced. Nothing the run did not create is
//   ever deleted.
// - Everything is staged first (hidden temporary names beside the targets,
//   ".NAME.eh-<pid>-XXXXXX"); publish() renames them into place. A run that
//   stops early removes its staging (also on SIGINT/SIGTERM, run_cleanup.hpp);
//   after a SIGKILL, the next run removes stagings whose process is gone.
// Violations throw InputError("PATH", 0, reason), which the CLI reports as
// `PATH: reason` with exit code 2.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace eigenhand::io {

// A path with every symlink followed (also a dangling one, to where it points),
// made absolute; trailing separators removed. Throws InputError on a symlink loop.
std::string resolve_output_path(const std::string& path);

class OutputPlan {
 public:
  // `command` names the command in messages ("optimize"); `force` allows a
  // non-empty output folder that holds other files (they are kept).
  explicit OutputPlan(std::string command, bool force = false);
  ~OutputPlan();  // removes whatever is still staged
  OutputPlan(const OutputPlan&) = delete;
  OutputPlan& operator=(const OutputPlan&) = delete;

  // A file or folder the run reads (`what`: a flag or key, for messages). A
  // folder's files are inputs too. Missing paths are ignored (their loader
  // reports them). Declare inputs before outputs.
  void input(const std::string& what, const std::string& path);

  // An output file (`what`: its flag). Checked at once; empty `path` = not asked for.
  void file(const std::string& what, const std::string& path);

  // An output folder and the files (relative paths) this run may write in it:
  // checked at once. Returns the folder's staging path, where the run writes
  // those files (directly, or by put()); publish() moves them into place.
  std::string folder(const std::string& what, const std::string& path, const std::vector<std::string>& files);

  // A folder that the run fills as it goes (a sweep's checkpoints): checked
  // like folder() — `owned` are the files and subfolders (ending in '/') this
  // command writes — but not created (the run makes it when it starts
  // writing, after its own checks); nothing is staged. Its files are then
  // declared with file() like any other.
  void working_folder(const std::string& what, const std::string& path, const std::vector<std::string>& owned);

  // Content for a declared output file, or for a file of a declared folder
  // given as folder/relative (as declared). Kept in memory until publish().
  void put(const std::string& path, std::string content);

  // Writes every put() file and moves every staged folder's files into place.
  // Throws (naming the path) if something cannot be written; what was already
  // renamed into place stays (each file whole), everything else is removed.
  void publish();

 private:
  struct Identity {
    unsigned long long dev = 0, ino = 0;
    bool operator<(const Identity& o) const { return dev != o.dev ? dev < o.dev : ino < o.ino; }
  };
  struct Folder {
    std::string what, target, staging;
    std::vector<std::string> files;
    bool replace_whole = false;  // target missing, empty, or holding only our files
  };
  void check_not_input(const std::string& what, const std::string& shown, const std::string& resolved) const;
  void check_parent(const std::string& what, const std::string& shown, const std::string& resolved) const;
  void claim(const std::string& what, const std::string& resolved);
  // Checks an output folder; true if it is missing, empty or holds only `owned`.
  bool check_folder(const std::string& what, const std::string& path, const std::string& resolved,
                    const std::vector<std::string>& owned);
  void publish_folder(Folder& f);

  std::string command_;
  bool force_;
  std::map<Identity, std::string> inputs_;       // identity -> "flag path"
  std::vector<std::pair<std::string, std::string>> input_folders_;  // resolved folder, "flag path"
  std::map<std::string, std::string> claimed_;   // resolved output path -> flag
  std::map<std::string, std::string> files_;     // declared path as given -> resolved
  std::vector<std::pair<std::string, std::string>> contents_;  // resolved path -> content, in put() order
  std::vector<Folder> folders_;
  std::vector<std::string> temporaries_;  // staged files not yet renamed
  std::set<std::string> working_;         // resolved working folders
};

}  // namespace eigenhand::io
