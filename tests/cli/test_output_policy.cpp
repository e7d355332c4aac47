// The output policy of every command (lib/io/output_plan.hpp), through the
// real binary: an output never overwrites an input, never deletes what the
// user owns, writes through symlinks, refuses devices and missing folders
// before any work (exit 2, `PATH: reason`), leaves nothing on failure, and a
// stop signal leaves no staging and no child process behind. Each case
// hashes the scratch tree before and after, so "nothing written or deleted"
// is checked byte for byte.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/run_command.hpp"
#include "tests/support/temp_files.hpp"

namespace fs = std::filesystem;
using eigenhand::test::CommandRun;
using eigenhand::test::read_text;
using eigenhand::test::run;

namespace {

const std::string kData = EIGENHAND_DATA_DIR;

// Every entry below `root`: relative path -> "dir", "link:TARGET" or the file's bytes.
std::map<std::string, std::string> tree(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const std::string rel = fs::relative(it->path(), root).string();
    if (it->is_symlink()) out[rel] = "link:" + fs::read_symlink(it->path()).string();
    else if (it->is_directory()) out[rel] = "dir";
    else out[rel] = read_text(it->path().string());
  }
  return out;
}

class OutputPolicy : public ::testing::Test {
 protected:
  eigenhand::test::TempDir dir;
  std::string d = dir.path().string();
  std::string pool = d + "/h.yaml";
  void SetUp() override {
    fs::copy_file(kData + "/pools/gripper2f-basics.yaml", pool);
    fs::create_directories(d + "/keep/notes");
    dir.write("keep/notes/t.txt", "the user's notes\n");
  }
  // Runs `args`; expects exit 2, `needle` in the output, and the tree unchanged.
  void expect_refused(const std::string& args, const std::string& needle) {
    const auto before = tree(dir.path());
    const CommandRun r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(needle), std::string::npos) << "expected '" << needle << "' in: " << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
    EXPECT_TRUE(tree(dir.path()) == before) << "the tree changed: " << args;
  }
};

TEST_F(OutputPolicy, AnOutputFolderWithTheUsersFilesIsRefusedAndKept) {
  fs::create_directories(d + "/out/notes");
  dir.write("out/notes/t.txt", "mine\n");
  fs::create_directories(d + "/out.old");
  dir.write("out.old/precious.txt", "also mine\n");
  expect_refused("optimize --pool " + pool + " -o " + d + "/out --no-plot -q", "pass --force");
  // With --force the user's files stay and optimize's appear beside them.
  const CommandRun r = run("optimize --pool " + pool + " -o " + d + "/out --no-plot -q --force");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(read_text(d + "/out/notes/t.txt"), "mine\n");
  EXPECT_EQ(read_text(d + "/out.old/precious.txt"), "also mine\n");
  EXPECT_TRUE(fs::is_regular_file(d + "/out/params.yaml"));
  EXPECT_TRUE(fs::is_regular_file(d + "/out/gripper2f/gripper2f.yaml"));
  // A folder holding only an earlier result is replaced whole, without --force.
  const CommandRun again = run("optimize --pool " + pool + " -o " + d + "/fresh --no-plot -q");
  ASSERT_EQ(again.code, 0) << again.output;
  const auto first = tree(d + "/fresh");
  const CommandRun rerun = run("optimize --pool " + pool + " -o " + d + "/fresh/ --no-plot -q");
  ASSERT_EQ(rerun.code, 0) << rerun.output;
  EXPECT_TRUE(tree(d + "/fresh") == first);
  for (const auto& e : fs::directory_iterator(d)) EXPECT_EQ(e.path().filename().string().find(".eh-"), std::string::npos) << e.path();
}

TEST_F(OutputPolicy, AnOutputThatIsAnInputIsRefusedByIdentity) {
  fs::create_symlink(pool, d + "/alias.yaml");
  expect_refused("analyze --pool " + pool + " --json " + pool + " -q", "would overwrite an input");
  expect_refused("analyze --pool " + pool + " --csv " + d + "/./alias.yaml -q", "would overwrite an input");
  expect_refused("quality --pool " + pool + " --min-epsilon 0.05 -o " + d + "/../" + fs::path(d).filename().string() + "/h.yaml -q",
                 "would overwrite an input");
  const std::string objects = d + "/o.yaml";
  fs::copy_file(kData + "/pools/objects/household-2f.yaml", objects);
  expect_refused("pool build-planar --objects " + objects + " -o " + objects + " -q", "would overwrite an input");
  dir.write("p.csv", "left_1,left_2,left_3,right_1,right_2,right_3\n0.1,0.2,0.3,0.1,0.2,0.3\n0.2,0.1,0.3,0.3,0.2,0.1\n0.3,0.3,0.1,0.2,0.1,0.2\n");
  expect_refused("eigengrasps fit " + d + "/p.csv -k 1 -o " + d + "/p.csv -q", "would overwrite an input");
  // The design: its folder as an output folder, or its YAML as an output file.
  fs::create_directories(d + "/hand");
  fs::copy(kData + "/designs/gripper2f", d + "/hand/gripper2f", fs::copy_options::recursive);
  expect_refused("optimize --design " + d + "/hand/gripper2f --pool " + pool + " -o " + d + "/hand/gripper2f --no-plot -q", "holds an input");
  expect_refused("analyze --design " + d + "/hand/gripper2f --pool " + pool + " --json " + d + "/hand/gripper2f/gripper2f.yaml -q", "would overwrite an input");
  // Two outputs on one path.
  expect_refused("analyze --pool " + pool + " --json " + d + "/a --csv " + d + "/a -q", "name the same output");
}

TEST_F(OutputPolicy, SymlinksAreWrittenThroughAndDevicesRefused) {
  dir.write("real.csv", "old\n");
  fs::create_symlink("real.csv", d + "/link.csv");
  const CommandRun r = run("analyze --pool " + pool + " --csv " + d + "/link.csv -q");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::is_symlink(d + "/link.csv"));
  EXPECT_EQ(read_text(d + "/real.csv").rfind("id,object,status,", 0), 0u);
  // A dangling link: the file it names is created.
  fs::create_symlink("made.json", d + "/dangling.json");
  ASSERT_EQ(run("analyze --pool " + pool + " --json " + d + "/dangling.json -q").code, 0);
  EXPECT_TRUE(fs::is_symlink(d + "/dangling.json"));
  EXPECT_TRUE(fs::is_regular_file(d + "/made.json"));
  struct stat before {};
  ASSERT_EQ(stat("/dev/null", &before), 0);
  expect_refused("analyze --pool " + pool + " --csv /dev/null -q", "is a device or a fifo");
  struct stat after {};
  ASSERT_EQ(stat("/dev/null", &after), 0);
  EXPECT_TRUE(S_ISCHR(after.st_mode));
  EXPECT_EQ(before.st_ino, after.st_ino);
  expect_refused("analyze --pool " + pool + " --json " + d + "/keep -q", "is a folder");
}

TEST_F(OutputPolicy, BadPathsAreRefusedBeforeAnyWorkAndNothingIsLeft) {
  expect_refused("analyze --pool " + pool + " --json " + d + "/a.json --csv " + d + "/nodir/a.csv -q", "does not exist");
  expect_refused("export mjcf -o " + d + "/missing/x.xml -q", "does not exist");
  expect_refused("optimize --pool " + pool + " -o " + d + "/nodir/out --no-plot -q", "does not exist");
  expect_refused("analyze --pool " + pool + " --json " + d + "/a.json/ -q", "names a folder");
  // A trailing slash on a new output folder is the folder.
  const CommandRun r = run("optimize --pool " + pool + " -o " + d + "/new/ --no-plot -q");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(d + "/new/params.json"));
}

// Every command's output flags against the same bad paths: a missing folder,
// an existing folder, a device, an input. Exit 2 and nothing changed, each.
TEST_F(OutputPolicy, EveryCommandsOutputFlagsRefuseTheSameBadPaths) {
  const std::string obj = kData + "/pools/objects/cylinder.obj";
  const std::string design = kData + "/designs/gripper2f";
  const std::vector<std::string> commands = {
      "analyze --pool " + pool + " -q --json OUT",
      "analyze --pool " + pool + " -q --csv OUT",
      "quality --pool " + pool + " -q --json OUT",
      "quality --pool " + pool + " -q --csv OUT",
      "quality --pool " + pool + " -q --min-epsilon 0.01 -o OUT",
      "stiffness --pool " + pool + " -q --json OUT",
      "stiffness --pool " + pool + " -q --csv OUT",
      "pool build-planar --objects " + kData + "/pools/objects/household-2f.yaml -q -o OUT",
      "simulate -q --candidate 0 -n 4 --json OUT",
      "simulate -q --candidate 0 -n 4 --trace OUT",
      "candidates -q -n 2 --object " + obj + " -o OUT",
      "candidates -q -n 2 --object " + obj + " --csv OUT",
      "export mjcf -q -o OUT",
      "validate -q --candidate 0 -n 4 --json OUT",
      "plan -q --design " + design + " --object " + obj + " --iterations 10 --csv OUT",
      "bench validate -n 2 --object " + obj + " --csv OUT",
      "bench pool-load --megabytes 1 --from " + pool + " --write OUT",
  };
  const std::vector<std::pair<std::string, std::string>> bad = {
      {d + "/nodir/x", "does not exist"}, {d + "/keep", "is a folder"}, {"/dev/null", "is a device"}, {pool, "would overwrite an input"}};
  for (const auto& c : commands)
    for (const auto& [path, why] : bad) {
      if (path == pool && c.find(pool) == std::string::npos) continue;  // h.yaml is not this command's input
      std::string args = c;
      args.replace(args.find("OUT"), 3, path);
      SCOPED_TRACE(args);
      expect_refused(args, why);
    }
}

// A sweep's folder: refused when it holds the user's files; --fresh removes
// only the sweep's own checkpoints, never a file the user put beside them.
TEST_F(OutputPolicy, ASweepKeepsToItsOwnFiles) {
  const std::string spec = dir.write("s.yaml", "format: eigenhand-sweep/1\ndesign: " + kData + "/designs/sdm4f\ncandidates: 1\nobjects:\n  - " +
                                                   kData + "/pools/objects/glass.obj\ngrid:\n  torque_ratio: [0.4, 0.8]\nclosing: {}\n");
  expect_refused("sweep " + spec + " -o " + d + "/keep --no-plots -q", "pass --force");
  ASSERT_EQ(run("sweep " + spec + " -o " + d + "/sw --no-plots -q").code, 0);
  EXPECT_TRUE(fs::is_regular_file(d + "/sw/cells/cell-000001.txt"));
  dir.write("sw/cells/mine.txt", "mine\n");
  const std::string csv = read_text(d + "/sw/sweep.csv");
  const CommandRun r = run("sweep " + spec + " -o " + d + "/sw --no-plots --fresh");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("2 cells computed, 0 resumed"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(d + "/sw/cells/mine.txt"), "mine\n");
  EXPECT_EQ(read_text(d + "/sw/sweep.csv"), csv);
}

// SIGTERM during optimize while its child runs (the PNG of the plot: here a
// stand-in rsvg-convert, first on PATH, that only sleeps; an object name with
// a character the built-in rasterizer's font lacks sends the plot to it): the
// exit code says the signal, no staging folder or temporary is left, and the
// child is gone.
TEST_F(OutputPolicy, ATerminatedRunLeavesNoStagingAndNoChild) {
  dir.write("h.yaml", eigenhand::test::replace_once(read_text(pool), "object: cyl-r025\n", "object: cyl-r025-\xe6\xbc\xa2\n"));
  eigenhand::test::TempDir tools;
  tools.write("rsvg-convert", "#!/bin/sh\nexec sleep 60\n");
  fs::permissions(tools.path() / "rsvg-convert", fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec);
  const std::string path = tools.path().string() + ":" + (std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin");
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    freopen("/dev/null", "w", stdout);
    freopen("/dev/null", "w", stderr);
    setenv("PATH", path.c_str(), 1);
    const std::string out = d + "/opt";
    execl(eigenhand::test::eigenhand_binary(), eigenhand::test::eigenhand_binary(), "optimize", "--pool", pool.c_str(), "-o", out.c_str(), "-q", static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);
  // Wait for the staging folder (made before the solve), then for the child
  // (the plot's PNG: the last step), then stop the run.
  bool staged = false;
  for (int i = 0; i < 3000 && !staged; ++i) {
    for (const auto& e : fs::directory_iterator(d)) staged |= e.path().filename().string().rfind(".opt.eh-", 0) == 0;
    if (!staged) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(staged) << "no staging folder appeared";
  // The plotting child: a process whose parent is the run.
  const auto child_of = [](pid_t parent) {
    for (const auto& e : fs::directory_iterator("/proc")) {
      const std::string name = e.path().filename().string();
      if (name.find_first_not_of("0123456789") != std::string::npos) continue;
      const std::string stat = read_text(e.path().string() + "/stat");
      const auto close = stat.rfind(')');
      if (close == std::string::npos) continue;
      char state = 0;
      int ppid = 0;
      if (std::sscanf(stat.c_str() + close + 1, " %c %d", &state, &ppid) == 2 && ppid == parent) return static_cast<pid_t>(std::stoi(name));
    }
    return static_cast<pid_t>(0);
  };
  // The stand-in runs until it is stopped: the signal comes while it runs.
  pid_t child = 0;
  const auto start = std::chrono::steady_clock::now();
  while (child == 0 && std::chrono::steady_clock::now() - start < std::chrono::seconds(60) && waitpid(pid, nullptr, WNOHANG) == 0) {
    child = child_of(pid);
    if (child == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_NE(child, 0) << "the plotting child was not seen";
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the run ended before the signal";
  ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of handling it";
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  for (const auto& e : fs::directory_iterator(d)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "h.yaml" || name == "keep") << "left behind: " << name;
  }
  bool group_alive = true;
  for (int i = 0; i < 200 && group_alive; ++i) {
    group_alive = kill(-pid, 0) == 0;
    if (group_alive) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_FALSE(group_alive) << "a child process outlived the run";
  EXPECT_NE(kill(child, 0), 0) << "the plotting child outlived the run";
}

}  // namespace
