// `eigenhand sweep` end to end: 1 thread, 2 threads and 2 MPI
// ranks give byte-identical CSV and JSON; a sweep killed with SIGKILL and run
// again resumes from its checkpoint and gives the same files as an
// uninterrupted run; bad input exits 2 naming file and line, writing nothing;
// plots are written by tools/plot-sweep.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/build_tree.hpp"
#include "tests/support/temp_files.hpp"

namespace {
namespace fs = std::filesystem;
using eigenhand::test::read_text;
const std::string data = EIGENHAND_DATA_DIR;

std::string spec_text() {
  return "format: eigenhand-sweep/1\n"
         "design: " + data + "/designs/sdm4f\n"
         "candidates: 4\n"
         "objects:\n"
         "  - " + data + "/pools/objects/cylinder.obj\n"
         "  - {mesh: " + data + "/pools/objects/mug.obj, candidates: 3}\n"
         "grid:\n"
         "  torque_ratio: [0.4, 0.8]\n"
         "  stiffness_ratio: {from: 0.3, to: 0.6, step: 0.3}\n";
}

// Runs a shell command line, returns its exit code; output in *out.
int shell(const std::string& cmd, std::string* out = nullptr) {
  std::string full = cmd + " 2>&1";
  FILE* p = popen(full.c_str(), "r");
  std::string text;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
  const int status = pclose(p);
  if (out) *out = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string sweep(const std::string& spec, const std::string& out, const std::string& extra = "") {
  return std::string(eigenhand::test::eigenhand_binary()) + " sweep " + spec + " -o " + out + " --no-plots -q " + extra;
}

class SweepCli : public ::testing::Test {
 protected:
  eigenhand::test::TempDir dir;
  std::string spec = dir.write("spec.yaml", spec_text());
};

TEST_F(SweepCli, ThreadsAndMpiRanksGiveIdenticalFiles) {
  ASSERT_EQ(shell(sweep(spec, dir.file("t1"), "--threads 1")), 0);
  ASSERT_EQ(shell(sweep(spec, dir.file("t2"), "--threads 2")), 0);
  const std::string csv = read_text(dir.file("t1/sweep.csv")), json = read_text(dir.file("t1/sweep.json"));
  ASSERT_NE(csv.find("cell,torque_ratio,stiffness_ratio,object,candidates,touched,stable,normalized,status,message\n"),
            std::string::npos);
  EXPECT_NE(csv.find("3,0.8,0.6,average,"), std::string::npos) << csv;
  EXPECT_EQ(read_text(dir.file("t2/sweep.csv")), csv);
  EXPECT_EQ(read_text(dir.file("t2/sweep.json")), json);
  // The MPI module is loaded with RTLD_DEEPBIND (tools/eigenhand/mpi_session.cpp),
  // which AddressSanitizer's runtime refuses (google/sanitizers#611): the ranks
  // are compared in the plain build: the thread comparison above still ran, the
  // rank comparison is reported as skipped here.
  if (eigenhand::test::code_under_test_sanitized())
    GTEST_SKIP() << "MPI ranks not compared under AddressSanitizer (RTLD_DEEPBIND); the plain build compares them";
  // Two ranks (the set-up script installs Open MPI; CI runs as root).
  std::string log;
  const int code = shell("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -np 2 --oversubscribe " +
                             sweep(spec, dir.file("mpi"), "--threads 1"),
                         &log);
  ASSERT_EQ(code, 0) << log;
  EXPECT_EQ(read_text(dir.file("mpi/sweep.csv")), csv);
  EXPECT_EQ(read_text(dir.file("mpi/sweep.json")), json);
}

TEST_F(SweepCli, KilledAndResumedGivesTheUninterruptedResult) {
  ASSERT_EQ(shell(sweep(spec, dir.file("ref"), "--threads 1")), 0);
  const std::string csv = read_text(dir.file("ref/sweep.csv"));
  // Kill once the first cell is saved (so that there is something to resume,
  // however the run's time splits between setting up and closing), then
  // once the second run, which resumes the first's cells, has saved one
  // more (a kill timed by the clock let a resumed run finish on a loaded
  // machine, leaving nothing to resume).
  int resumed_cells = 0;
  const auto saved_cells = [&] {
    int n = 0;
    if (fs::exists(dir.file("run/cells")))
      for (const auto& e : fs::directory_iterator(dir.file("run/cells"))) n += e.path().filename().string().rfind("cell-", 0) == 0;
    return n;
  };
  int saved_before = 0;
  for (int kill_round = 0; kill_round < 2; ++kill_round) {
    const pid_t pid = fork();
    if (pid == 0) {
      setpgid(0, 0);
      execl("/bin/sh", "sh", "-c", sweep(spec, dir.file("run"), "--threads 1").c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    setpgid(pid, pid);
    const auto start = std::chrono::steady_clock::now();
    while (saved_cells() <= saved_before && std::chrono::steady_clock::now() - start < std::chrono::seconds(60) &&
           waitpid(pid, nullptr, WNOHANG) == 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    kill(-pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    // Nothing partial: the checkpoint holds whole cells only, no results yet
    // unless the run had finished.
    if (fs::exists(dir.file("run/cells")))
      for (const auto& e : fs::directory_iterator(dir.file("run/cells"))) {
        const std::string name = e.path().filename().string();
        if (name[0] == '.') continue;  // a temporary being written when killed
        EXPECT_EQ(read_text(e.path().string()).substr(read_text(e.path().string()).size() - 4), "end\n") << name;
      }
    if (fs::exists(dir.file("run/sweep.csv"))) EXPECT_EQ(read_text(dir.file("run/sweep.csv")), csv);
    saved_before = saved_cells();
  }
  if (fs::exists(dir.file("run/cells")))
    for (const auto& e : fs::directory_iterator(dir.file("run/cells"))) resumed_cells += e.path().filename().string()[0] != '.';
  // Each killed run saved a cell.
  EXPECT_GE(resumed_cells, 2);
  std::string log;
  ASSERT_EQ(shell(std::string(eigenhand::test::eigenhand_binary()) + " sweep " + spec + " -o " + dir.file("run") + " --no-plots --threads 1", &log), 0) << log;
  EXPECT_NE(log.find(std::to_string(resumed_cells) + " resumed"), std::string::npos) << log;
  EXPECT_EQ(read_text(dir.file("run/sweep.csv")), csv);
  EXPECT_EQ(read_text(dir.file("run/sweep.json")), read_text(dir.file("ref/sweep.json")));
}

TEST_F(SweepCli, BadInputExitsTwoAndWritesNothing) {
  const std::string bad = dir.write("bad.yaml", eigenhand::test::replace_once(spec_text(), "candidates: 4", "candidates: four"));
  std::string log;
  EXPECT_EQ(shell(sweep(bad, dir.file("out")), &log), 2);
  EXPECT_NE(log.find(bad + ":3"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir.file("out")));
  const std::string unknown = dir.write("unknown.yaml", eigenhand::test::replace_once(spec_text(), "torque_ratio:", "torque_ratoi:"));
  EXPECT_EQ(shell(sweep(unknown, dir.file("out2")), &log), 2);
  EXPECT_NE(log.find("no parameter 'torque_ratoi'"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir.file("out2/sweep.csv")));
}

TEST_F(SweepCli, WritesContourPlots) {
  std::string log;
  ASSERT_EQ(shell(std::string(eigenhand::test::eigenhand_binary()) + " sweep " + spec + " -o " + dir.file("p") + " -q --threads 2", &log), 0)
      << log;
  for (const char* f : {"sweep-cylinder.svg", "sweep-mug.png", "sweep-average.svg", "sweep-average.png"})
    EXPECT_TRUE(fs::exists(dir.file(std::string("p/plots/") + f))) << f;
}

}  // namespace
