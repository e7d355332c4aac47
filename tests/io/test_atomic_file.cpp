// Temporaries written unflushed and flushed together (lib/io/atomic_file.hpp):
// the bytes survive the flush and the rename unchanged, and a flush that cannot
// reach a file names it. A killed run's temporaries in an output folder are
// removed by the next run; a live run's are not (lib/io/output_plan.hpp).
#include <gtest/gtest.h>

#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/io/atomic_file.hpp"
#include "lib/io/input_error.hpp"
#include "lib/io/output_plan.hpp"

namespace {
namespace fs = std::filesystem;
namespace io = eigenhand::io;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Folder {
  fs::path path;
  Folder() {
    std::string t = (fs::temp_directory_path() / "atomic_file_XXXXXX").string();
    path = mkdtemp(t.data());
  }
  ~Folder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Eleven files (more than the flush's threads, so some thread flushes
// several), of sizes from empty to 1 MB.
TEST(AtomicFile, FlushedTogetherKeepEveryByte) {
  Folder d;
  std::vector<std::string> targets, contents, temporaries;
  for (int i = 0; i < 11; ++i) {
    targets.push_back((d.path / ("f" + std::to_string(i) + ".txt")).string());
    std::string c(i == 0 ? 0 : static_cast<std::size_t>(1) << (2 * i), '\0');
    for (std::size_t k = 0; k < c.size(); ++k) c[k] = static_cast<char>('a' + (k * 7 + static_cast<std::size_t>(i)) % 26);
    contents.push_back(c);
    temporaries.push_back(io::write_temporary_unflushed(targets.back(), c));
    EXPECT_NE(temporaries.back(), targets.back());
  }
  io::flush_temporaries(temporaries);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    EXPECT_EQ(read_all(temporaries[i]), contents[i]) << temporaries[i];
    io::rename_into_place(temporaries[i], targets[i]);
    EXPECT_EQ(read_all(targets[i]), contents[i]) << targets[i];
    EXPECT_FALSE(fs::exists(temporaries[i]));
  }
  io::flush_temporaries({});  // nothing to flush: no thread, no error
}

TEST(AtomicFile, AFlushThatCannotOpenItsFileNamesIt) {
  Folder d;
  const std::string kept = io::write_temporary_unflushed((d.path / "a.txt").string(), "a\n");
  const std::string gone = io::write_temporary_unflushed((d.path / "b.txt").string(), "b\n");
  io::remove_temporary(gone);
  try {
    io::flush_temporaries({kept, gone});
    ADD_FAILURE() << "no error for a missing temporary";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(gone + ": cannot open the file to flush it"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_all(kept), "a\n");
  io::remove_temporary(kept);
}

// A process id that was in use a moment ago and no longer is.
pid_t dead_pid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  waitpid(pid, nullptr, 0);
  return pid;
}

TEST(OutputPlan, AKilledRunsTemporariesInTheFolderAreRemovedALiveRunsAreNot) {
  Folder d;
  const fs::path out = d.path / "run";
  fs::create_directory(out);
  std::ofstream(out / "sweep.csv") << "old\n";
  // What SIGKILL leaves behind while the file was being written.
  const fs::path stale = out / (".sweep.csv.eh-" + std::to_string(dead_pid()) + "-AbC123");
  std::ofstream(stale) << "half";
  {
    io::OutputPlan plan("sweep");
    EXPECT_NO_THROW(plan.working_folder("--output", out.string(), {"sweep.csv", "cells/"}));
  }
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_EQ(read_all(out / "sweep.csv"), "old\n");
  // A temporary of a run that is still going (this test's parent) is not
  // ours to remove: the folder is refused, naming it.
  const std::string live_name = ".sweep.csv.eh-" + std::to_string(getppid()) + "-XyZ789";
  std::ofstream(out / live_name) << "being written";
  io::OutputPlan plan("sweep");
  try {
    plan.working_folder("--output", out.string(), {"sweep.csv", "cells/"});
    ADD_FAILURE() << "a live run's temporary was not noticed";
  } catch (const eigenhand::io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(live_name), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(out / live_name));
}

}  // namespace
