#include "lib/io/output_plan.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "lib/io/atomic_file.hpp"
#include "lib/io/input_error.hpp"
#include "lib/io/run_cleanup.hpp"

namespace eigenhand::io {
namespace fs = std::filesystem;
namespace {

fs::path strip_trailing_separators(const std::string& path) {
  std::string p = path;
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  return fs::path(p);
}

// Inputs inside a folder are inputs too; a folder with more entries than this
// (a home folder given as a design) is recorded as a folder only.
constexpr int kMaxInputFolderEntries = 10000;

}  // namespace

std::string resolve_output_path(const std::string& path) {
  if (path.empty()) throw InputError(path, 0, "empty output path");
  fs::path p = fs::absolute(strip_trailing_separators(path));
  for (int hops = 0;; ++hops) {
    if (hops > 40) throw InputError(path, 0, "too many levels of symbolic links");
    // Symlinks in the folders above are followed by the canonical form of the parent.
    if (p.has_parent_path() && p.has_filename()) {
      std::error_code ec;
      const fs::path parent = fs::weakly_canonical(p.parent_path(), ec);
      if (!ec) p = parent / p.filename();
    }
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) break;
    const fs::path link = fs::read_symlink(p);
    p = (link.is_absolute() ? link : p.parent_path() / link).lexically_normal();
  }
  return strip_trailing_separators(p.lexically_normal().string()).string();
}

OutputPlan::OutputPlan(std::string command, bool force) : command_(std::move(command)), force_(force) {}

OutputPlan::~OutputPlan() {
  for (const auto& t : temporaries_) {
    std::remove(t.c_str());
    unregister_staging(t);
  }
  for (const auto& f : folders_) {
    if (f.staging.empty()) continue;
    std::error_code ec;
    fs::remove_all(f.staging, ec);
    unregister_staging(f.staging);
  }
}

void OutputPlan::input(const std::string& what, const std::string& path) {
  if (path.empty()) return;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;
  const std::string shown = what + " " + path;
  inputs_[{static_cast<unsigned long long>(st.st_dev), static_cast<unsigned long long>(st.st_ino)}] = shown;
  if (!S_ISDIR(st.st_mode)) return;
  std::error_code ec;
  input_folders_.emplace_back(fs::canonical(path, ec).string(), shown);
  int n = 0;
  for (fs::recursive_directory_iterator it(path, fs::directory_options::skip_permission_denied, ec), end;
       !ec && it != end && n < kMaxInputFolderEntries; it.increment(ec), ++n) {
    struct stat fst {};
    if (::stat(it->path().c_str(), &fst) == 0 && S_ISREG(fst.st_mode))
      inputs_[{static_cast<unsigned long long>(fst.st_dev), static_cast<unsigned long long>(fst.st_ino)}] =
          what + " " + it->path().string();
  }
}

void OutputPlan::check_not_input(const std::string& what, const std::string& shown, const std::string& resolved) const {
  struct stat st {};
  if (::stat(resolved.c_str(), &st) != 0) return;
  const auto it = inputs_.find({static_cast<unsigned long long>(st.st_dev), static_cast<unsigned long long>(st.st_ino)});
  if (it != inputs_.end())
    throw InputError(shown, 0, what + " would overwrite an input of this run (" + it->second + "); choose another path");
}

void OutputPlan::check_parent(const std::string& what, const std::string& shown, const std::string& resolved) const {
  const fs::path parent = fs::path(resolved).parent_path();
  if (!fs::path(resolved).has_filename() || parent.empty()) throw InputError(shown, 0, what + ": not a usable output path");
  if (working_.count(parent.string())) return;  // a working folder: checked as a folder already
  struct stat st {};
  if (::stat(parent.c_str(), &st) != 0)
    throw InputError(shown, 0, what + ": folder '" + parent.string() + "' does not exist (create it first)");
  if (!S_ISDIR(st.st_mode)) throw InputError(shown, 0, what + ": '" + parent.string() + "' is not a folder");
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    throw InputError(shown, 0, what + ": folder '" + parent.string() + "' is not writable");
}

void OutputPlan::claim(const std::string& what, const std::string& resolved) {
  for (const auto& [path, flag] : claimed_) {
    const bool same = path == resolved || fs::path(resolved).string().rfind(path + "/", 0) == 0 ||
                      fs::path(path).string().rfind(resolved + "/", 0) == 0;
    if (same) throw InputError(resolved, 0, what + " and " + flag + " name the same output; give each its own path");
  }
  claimed_[resolved] = what;
}

void OutputPlan::file(const std::string& what, const std::string& path) {
  if (path.empty()) return;
  if (path.back() == '/') throw InputError(path, 0, what + " names a folder; give a file name");
  const std::string resolved = resolve_output_path(path);
  struct stat st {};
  if (::stat(resolved.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw InputError(path, 0, what + " is a folder; give a file name");
    if (!S_ISREG(st.st_mode)) throw InputError(path, 0, what + " is a device or a fifo, not a file; give a regular file path");
  }
  check_not_input(what, path, resolved);
  check_parent(what, path, resolved);
  claim(what, resolved);
  files_[path] = resolved;
  remove_stale_staging(resolved);
}

bool OutputPlan::check_folder(const std::string& what, const std::string& path, const std::string& resolved,
                              const std::vector<std::string>& owned) {
  struct stat st {};
  const bool exists = ::stat(resolved.c_str(), &st) == 0;
  if (exists && !S_ISDIR(st.st_mode)) throw InputError(path, 0, what + " exists and is not a folder; give a folder path");
  for (const auto& [folder, shown] : input_folders_)
    if (folder == resolved || folder.rfind(resolved + "/", 0) == 0)
      throw InputError(path, 0, what + " holds an input of this run (" + shown + "); choose another folder");
  check_not_input(what, path, resolved);
  for (const auto& rel : owned)
    if (rel.back() != '/') check_not_input(what, (fs::path(path) / rel).string(), (fs::path(resolved) / rel).string());
  check_parent(what, path, resolved);
  claim(what, resolved);
  if (!exists) return true;
  // Temporaries of our files left by a run that was killed (SIGKILL leaves
  // no chance to clean up) are ours to remove; a live run's stay.
  for (const auto& rel : owned)
    if (rel.back() != '/') remove_stale_staging((fs::path(resolved) / rel).string());
  // Our files, the folders above them, and whole subfolders named with a trailing '/'.
  std::set<std::string> ours;
  std::vector<std::string> subfolders;
  for (const auto& rel : owned) {
    if (rel.back() == '/') subfolders.push_back(rel);
    for (fs::path p(strip_trailing_separators(rel)); !p.empty(); p = p.parent_path()) ours.insert(p.string());
  }
  bool only_ours = true;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(resolved, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string rel = fs::relative(it->path(), resolved).string();
    const bool in_subfolder = std::any_of(subfolders.begin(), subfolders.end(), [&](const std::string& f) { return rel.rfind(f, 0) == 0; });
    if (in_subfolder || (ours.count(rel) && (it->is_directory() || it->is_regular_file()))) continue;
    if (!force_)
      throw InputError(path, 0,
                       what + " is a folder that holds files " + command_ + " does not write (such as '" + rel +
                           "'); give a new or empty folder, or pass --force to replace only the files " + command_ +
                           " writes and keep the rest");
    if (ours.count(rel)) throw InputError(path, 0, what + ": '" + rel + "' is in the way (not a regular file); move it away");
    only_ours = false;
  }
  return only_ours;
}

std::string OutputPlan::folder(const std::string& what, const std::string& path, const std::vector<std::string>& files) {
  const std::string resolved = resolve_output_path(path);
  Folder f{path, resolved, "", files, check_folder(what, path, resolved, files)};
  remove_stale_staging(resolved);
  std::string tmpl = (fs::path(resolved).parent_path() / (staging_prefix(resolved) + std::to_string(getpid()) + "-XXXXXX")).string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error(resolved + ": cannot create a staging folder");
  register_staging(tmpl);
  fs::permissions(tmpl, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                            fs::perms::others_exec);
  f.staging = tmpl;
  folders_.push_back(f);
  return tmpl;
}

void OutputPlan::working_folder(const std::string& what, const std::string& path, const std::vector<std::string>& owned) {
  const std::string resolved = resolve_output_path(path);
  check_folder(what, path, resolved, owned);
  claimed_.erase(resolved);  // its files are claimed one by one
  working_.insert(resolved);  // made by the run once its inputs are checked, not here
}

void OutputPlan::put(const std::string& path, std::string content) {
  if (const auto it = files_.find(path); it != files_.end()) {
    contents_.emplace_back(it->second, std::move(content));
    return;
  }
  for (const auto& f : folders_) {
    const std::string prefix = strip_trailing_separators(f.what).string() + "/";
    if (path.rfind(prefix, 0) != 0) continue;
    const std::string rel = path.substr(prefix.size());
    if (std::find(f.files.begin(), f.files.end(), rel) == f.files.end()) break;
    contents_.emplace_back((fs::path(f.staging) / rel).string(), std::move(content));
    return;
  }
  throw std::logic_error("output '" + path + "' was not declared to the output plan");
}

void OutputPlan::publish() {
  std::vector<std::pair<std::string, std::string>> staged;  // temporary, target
  std::vector<std::string> written;
  for (const auto& [target, content] : contents_) {
    fs::create_directories(fs::path(target).parent_path());
    const std::string tmp = write_temporary_unflushed(target, content);
    temporaries_.push_back(tmp);
    staged.emplace_back(tmp, target);
    written.push_back(tmp);
  }
  flush_temporaries(written);  // all on disk before any is renamed into place
  for (const auto& [tmp, target] : staged) {
    rename_into_place(tmp, target);
    temporaries_.erase(std::find(temporaries_.begin(), temporaries_.end(), tmp));
  }
  contents_.clear();
  for (auto& f : folders_) publish_folder(f);
}

void OutputPlan::publish_folder(Folder& f) {
  const fs::path target(f.target);
  if (f.replace_whole) {
    std::error_code ec;
    if (fs::exists(target) && !fs::is_empty(target)) {
      // Holds only an earlier result of this command: set it aside, move the
      // new one in, then remove the old one.
      std::string old = (target.parent_path() / (staging_prefix(f.target) + std::to_string(getpid()) + "-XXXXXX")).string();
      if (!mkdtemp(old.data())) throw std::runtime_error(f.target + ": cannot create a staging folder");
      register_staging(old);
      if (std::rename(f.target.c_str(), old.c_str()) != 0) throw std::runtime_error(f.target + ": cannot replace the folder");
      if (std::rename(f.staging.c_str(), f.target.c_str()) != 0) {
        std::rename(old.c_str(), f.target.c_str());
        throw std::runtime_error(f.target + ": cannot move the new results into place");
      }
      fs::remove_all(old, ec);
      unregister_staging(old);
    } else if (std::rename(f.staging.c_str(), f.target.c_str()) != 0) {
      throw std::runtime_error(f.target + ": cannot move the new results into place");
    }
  } else {
    for (const auto& rel : f.files) {
      if (!fs::is_regular_file(fs::path(f.staging) / rel)) continue;  // not written this time
      const fs::path dst = target / rel;
      fs::create_directories(dst.parent_path());
      const std::string resolved = resolve_output_path(dst.string());
      if (std::rename((fs::path(f.staging) / rel).c_str(), resolved.c_str()) != 0)
        throw std::runtime_error(dst.string() + ": cannot move the new file into place");
    }
    std::error_code ec;
    fs::remove_all(f.staging, ec);
  }
  unregister_staging(f.staging);
  f.staging.clear();
}

}  // namespace eigenhand::io
