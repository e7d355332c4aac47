// Crash-safe outputs: a command killed with SIGKILL at any
// moment leaves each of its output files either absent or complete, never
// partial. Every command writes through io::write_file_atomically (temporary
// file in the same folder, fsync, rename) and optimize publishes its output
// folder by renaming a fully written staging folder.
//
// For each results-writing command: one complete run gives the reference
// bytes (the outputs are deterministic, test_determinism.cpp), then the
// command is started again and again and killed (its whole process group,
// which includes optimize's rsvg-convert for its plot) at seeded pseudo-random moments
// spread over the reference run's duration. The first kills start from an
// empty folder, later ones from whatever the previous kill left, so both
// "no result yet" and "overwriting a previous result" are exercised. After
// every kill each output path must be absent or hold exactly the reference
// bytes, and every other entry in the folder must be a staging name (hidden
// ".NAME.eh-PID-XXXXXX" files and folders, lib/io/output_plan.hpp) or a
// folder that holds outputs. A last uninterrupted run must then succeed and
// give the reference again. Under EIGENHAND_TEST_SCALE < 1 (sanitizer runs)
// the inputs are smaller and there are fewer kills.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/build_tree.hpp"
#include "tests/support/temp_files.hpp"
#include "tests/support/test_scale.hpp"

using eigenhand::test::read_text;
using eigenhand::test::scaled;
namespace fs = std::filesystem;

namespace {

const std::string kDataDir = EIGENHAND_DATA_DIR;

std::vector<std::string> split(const std::string& args) {
  std::istringstream in(args);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// Starts the binary in its own process group, output to /dev/null.
pid_t spawn(const std::string& args) {
  const std::vector<std::string> words = split(args);
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    std::FILE* null = std::fopen("/dev/null", "w");
    if (null) {
      dup2(fileno(null), 1);
      dup2(fileno(null), 2);
    }
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(eigenhand::test::eigenhand_binary()));
    for (const auto& w : words) argv.push_back(const_cast<char*>(w.c_str()));
    argv.push_back(nullptr);
    execv(eigenhand::test::eigenhand_binary(), argv.data());
    _exit(127);
  }
  if (pid > 0) setpgid(pid, pid);  // also here, so that the kill cannot come before the child's own setpgid
  return pid;
}

// Runs to the end; returns the wall time in seconds (exit code in *code).
double run_to_end(const std::string& args, int* code) {
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = spawn(args);
  int status = 0;
  waitpid(pid, &status, 0);
  *code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Starts the command and SIGKILLs its process group after `seconds`; true if
// the kill came before it exited by itself.
bool run_and_kill(const std::string& args, double seconds) {
  const pid_t pid = spawn(args);
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  int status = 0;
  const bool still_running = waitpid(pid, &status, WNOHANG) == 0;
  kill(-pid, SIGKILL);
  if (still_running) waitpid(pid, &status, 0);
  // Give the killed group's other members (a plot's child) a moment to go
  // (briefly: once dead they may linger as zombies nobody reaps, still in the group).
  for (int i = 0; i < 20 && kill(-pid, 0) == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return still_running && WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

// Every regular file below `p` (relative name -> bytes); a file is {"" -> bytes}.
std::map<std::string, std::string> contents(const fs::path& p) {
  std::map<std::string, std::string> out;
  if (fs::is_regular_file(p)) {
    out[""] = read_text(p.string());
  } else if (fs::is_directory(p)) {
    for (const auto& e : fs::recursive_directory_iterator(p))
      if (e.is_regular_file()) out[fs::relative(e.path(), p).string()] = read_text(e.path().string());
  }
  return out;
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// `rel` (a path relative to the test folder) is a temporary of one of the
// outputs, or lies inside one (a staging folder's contents).
bool is_temporary(const fs::path& rel, const std::vector<std::string>& outputs) {
  for (fs::path a = rel; !a.empty(); a = a.parent_path())
    for (const auto& o : outputs)
      for (fs::path op(o); !op.empty(); op = op.parent_path()) {  // the output, or the folder that holds it
        if (a.parent_path() != op.parent_path()) continue;
        if (starts_with(a.filename().string(), "." + op.filename().string() + ".eh-")) return true;  // staged, or a result being replaced
      }
  return false;
}

// `rel` is an input, an output, inside an output folder, or a folder that holds outputs.
bool is_expected(const std::string& rel, const std::vector<std::string>& outputs, const std::vector<std::string>& inputs) {
  for (const auto& i : inputs)
    if (rel == i) return true;
  for (const auto& o : outputs)
    if (rel == o || starts_with(rel, o + "/") || starts_with(o, rel + "/")) return true;
  return false;
}

class CrashSafety : public ::testing::Test {
 protected:
  eigenhand::test::TempDir dir;

  // `args` write `outputs` (paths relative to dir: files, or folders published
  // whole). Kills it `kills` times. `inputs`: files in dir the command reads.
  void check(const std::string& args, const std::vector<std::string>& outputs, int kills, unsigned seed,
             const std::vector<std::string>& inputs = {"input.yaml"}) {
    int code = -1;
    const double t = run_to_end(args, &code);
    ASSERT_EQ(code, 0) << args;
    std::map<std::string, std::map<std::string, std::string>> reference;
    for (const auto& o : outputs) {
      reference[o] = contents(dir.path() / o);
      ASSERT_FALSE(reference[o].empty()) << o << " not written by " << args;
    }
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> when(0.02 * t, 1.0 * t);
    int killed = 0;
    // Kills are drawn over the reference run's duration; under load that run
    // can take twice as long as the later ones, so when none of the planned
    // kills lands mid-run, up to three more come early in the run.
    std::uniform_real_distribution<double> early(0.02 * t, 0.3 * t);
    for (int k = 0; k < kills || (killed == 0 && k < kills + 3); ++k) {
      if (k < (kills + 1) / 2)
        for (const auto& o : outputs) fs::remove_all(dir.path() / o);  // first half: no previous result
      const double at = k < kills ? when(rng) : early(rng);
      killed += run_and_kill(args, at);
      for (const auto& o : outputs) {
        const fs::path p = dir.path() / o;
        if (!fs::exists(p)) continue;
        EXPECT_TRUE(contents(p) == reference[o]) << o << " is partial or differs after SIGKILL at " << at << " s of " << t << " s: " << args;
      }
      for (auto e = fs::recursive_directory_iterator(dir.path()); e != fs::recursive_directory_iterator(); ++e) {
        const fs::path rel = fs::relative(e->path(), dir.path());
        if (is_temporary(rel, outputs)) {
          e.disable_recursion_pending();
          continue;
        }
        EXPECT_TRUE(is_expected(rel.string(), outputs, inputs)) << "unexpected entry " << rel << " after SIGKILL at " << at << " s";
      }
    }
    EXPECT_GT(killed, 0) << "every run ended before its kill: " << args << " (" << t << " s)";
    // Whatever the kills left, a complete run still succeeds and writes the same.
    run_to_end(args, &code);
    ASSERT_EQ(code, 0) << args;
    for (const auto& o : outputs) EXPECT_TRUE(contents(dir.path() / o) == reference[o]) << o << " after a final complete run";
    std::cerr << "[          ] " << split(args)[0] << ": reference run " << t << " s, " << killed << " of " << kills << " killed mid-run\n";
  }
};

// A big generated pool: the shipped household pool, its grasps repeated `copies` times under new ids.
std::string big_pool(int copies) {
  const std::string text = read_text(kDataDir + "/pools/household-2f.yaml");
  const std::string marker = "grasps:\n";
  const auto at = text.find(marker);
  if (at == std::string::npos) throw std::runtime_error("household-2f.yaml: no 'grasps:'");
  const std::string head = text.substr(0, at + marker.size()), body = text.substr(at + marker.size());
  std::string out = head;
  for (int c = 0; c < copies; ++c) {
    std::string copy = body;
    const std::string from = "  - id: ", to = "  - id: c" + std::to_string(c) + "-";
    for (auto p = copy.find(from); p != std::string::npos; p = copy.find(from, p + to.size())) copy.replace(p, from.size(), to);
    out += copy;
  }
  return out;
}

}  // namespace

TEST_F(CrashSafety, AnalyzeOnABigPool) {
  const std::string pool = dir.write("input.yaml", big_pool(scaled(20, 3)));  // 1,400 grasps at full scale
  const std::string d = dir.path().string();
  check("analyze -q --threads 2 --pool " + pool + " --json " + d + "/r.json --csv " + d + "/r.csv", {"r.json", "r.csv"}, scaled(5, 2), 9001);
}

TEST_F(CrashSafety, OptimizeHouseholdWithPlots) {
  // The main job's spec (household pool with transposes, 140 grasps; at a
  // smaller test scale the basics pool, 30), output here, plots included.
  const std::string pool = eigenhand::test::full_scale() ? "household-2f.yaml" : "gripper2f-basics.yaml";
  const std::string spec = dir.write("input.yaml", "format: eigenhand-optimize/1\ndesign: " + kDataDir + "/designs/gripper2f\npool: " + kDataDir +
                                                       "/pools/" + pool + "\ntranspose: true\noutput: opt\n");
  check("optimize -q " + spec, {"opt"}, scaled(4, 2), 9002);
}

TEST_F(CrashSafety, Quality) {
  const std::string d = dir.path().string();
  check("quality -q --pool " + kDataDir + "/pools/gripper2f-basics.yaml --json " + d + "/q.json --csv " + d + "/q.csv --min-epsilon 0.01 -o " +
            d + "/pruned.yaml",
        {"q.json", "q.csv", "pruned.yaml"}, scaled(4, 2), 9003);
}

TEST_F(CrashSafety, PoolBuildPlanar) {
  check("pool build-planar -q --transpose --objects " + kDataDir + "/pools/objects/household-2f.yaml -o " + dir.path().string() + "/pool.yaml",
        {"pool.yaml"}, scaled(4, 2), 9004);
}

// Closing on a candidate start of the default design (sdm4f) and object
// (cylinder.obj): --json and --trace.
TEST_F(CrashSafety, Simulate) {
  const std::string d = dir.path().string();
  check("simulate -q --candidate 0 -n 8 --json " + d + "/s.json --trace " + d + "/s.csv", {"s.json", "s.csv"}, scaled(6, 3), 9005, {});
}

TEST_F(CrashSafety, CandidatesOneObjectPoolAndCsv) {
  const std::string d = dir.path().string();
  check("candidates -q --threads 2 --object " + kDataDir + "/pools/objects/mug.obj -n " + std::to_string(scaled(8, 4)) + " -o " + d +
            "/mug.yaml --csv " + d + "/mug.csv",
        {"mug.yaml", "mug.csv"}, scaled(4, 2), 9006, {});
}

TEST_F(CrashSafety, CandidatesSeveralObjectsIntoAFolder) {
  // One pool per object and candidates.csv in the folder, each file whole or absent.
  const std::string d = dir.path().string(), o = kDataDir + "/pools/objects/";
  check("candidates -q --threads 2 --object " + o + "cylinder.obj --object " + o + "box.obj --object " + o + "sphere.obj -n 4 -o " + d + "/pools",
        {"pools/sdm4f-cylinder.yaml", "pools/sdm4f-box.yaml", "pools/sdm4f-sphere.yaml", "pools/candidates.csv"}, scaled(4, 2), 9007, {});
}
