#include "lib/io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>
#include <vector>

#include "lib/io/output_plan.hpp"
#include "lib/io/run_cleanup.hpp"

namespace eigenhand::io {
namespace fs = std::filesystem;

std::string staging_prefix(const std::string& target) {
  return "." + fs::path(target).filename().string() + ".eh-";
}

void remove_stale_staging(const std::string& target) {
  const fs::path t(target);
  const fs::path dir = t.has_parent_path() ? t.parent_path() : fs::path(".");
  const std::string prefix = staging_prefix(target);
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid <= 0 || pid == static_cast<long>(getpid())) continue;
    if (kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // that run is still going
    std::error_code rm;
    fs::remove_all(it->path(), rm);
  }
}

namespace {

// A temporary beside `target` holding `content`, flushed to disk if `flush`.
std::string make_temporary(const std::string& target, const std::string& content, bool flush) {
  const fs::path t(target);
  const fs::path dir = t.has_parent_path() ? t.parent_path() : fs::path(".");
  std::string tmpl = (dir / (staging_prefix(target) + std::to_string(getpid()) + "-XXXXXX")).string();
  const int fd = mkstemp(tmpl.data());
  if (fd < 0) throw std::runtime_error(target + ": cannot create a temporary file: " + std::strerror(errno));
  register_staging(tmpl);
  const auto fail = [&](const std::string& why) {
    ::close(fd);
    std::remove(tmpl.c_str());
    unregister_staging(tmpl);
    throw std::runtime_error(target + ": " + why);
  };
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(std::string("write failed: ") + std::strerror(errno));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  ::fchmod(fd, 0644);
  if (flush && ::fsync(fd) != 0) fail("cannot flush the file");
  if (::close(fd) != 0) {
    std::remove(tmpl.c_str());
    unregister_staging(tmpl);
    throw std::runtime_error(target + ": cannot flush the file");
  }
  return tmpl;
}

// fsync of a closed file, through a fresh descriptor (Linux flushes the
// file's data whatever descriptor asks); "" or the reason it failed.
std::string flush_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::string("cannot open the file to flush it: ") + std::strerror(errno);
  const bool ok = ::fsync(fd) == 0;
  const std::string why = ok ? "" : std::string("cannot flush the file: ") + std::strerror(errno);
  ::close(fd);
  return why;
}

}  // namespace

std::string write_temporary(const std::string& target, const std::string& content) { return make_temporary(target, content, true); }

std::string write_temporary_unflushed(const std::string& target, const std::string& content) {
  return make_temporary(target, content, false);
}

void flush_temporaries(const std::vector<std::string>& temporaries) {
  constexpr std::size_t kMaxThreads = 8;  // fsyncs mostly wait on the disk, not on a core
  const std::size_t n = temporaries.size(), threads = std::min(n, kMaxThreads);
  std::vector<std::string> why(n);
  const auto flush_every = [&](std::size_t first) {
    for (std::size_t i = first; i < n; i += threads) why[i] = flush_file(temporaries[i]);
  };
  if (threads <= 1) {
    flush_every(0);
  } else {
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(flush_every, t);
    flush_every(0);
    for (auto& th : pool) th.join();
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!why[i].empty()) throw std::runtime_error(temporaries[i] + ": " + why[i]);
}

void remove_temporary(const std::string& temporary) {
  std::remove(temporary.c_str());
  unregister_staging(temporary);
}

void rename_into_place(const std::string& temporary, const std::string& target) {
  if (std::rename(temporary.c_str(), target.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temporary.c_str());
    unregister_staging(temporary);
    throw std::runtime_error(target + ": cannot rename the temporary file: " + why);
  }
  unregister_staging(temporary);
}

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string target = resolve_output_path(path);
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw std::runtime_error(path + ": exists and is not a regular file (a folder, device or fifo); give a file path");
  rename_into_place(write_temporary(target, content), target);
}

}  // namespace eigenhand::io
