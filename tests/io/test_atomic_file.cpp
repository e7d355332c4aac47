// Temporaries written unflushed and flushed together (lib/io/atomic_file.hpp):
// the bytes survive the flush and the rename unchanged, and a flush that cannot
// reach a file names it.
#include <gtest/gtest.h>

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/io/atomic_file.hpp"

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

}  // namespace
