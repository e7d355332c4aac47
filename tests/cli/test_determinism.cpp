// Every command that writes results gives byte-identical files when run twice
// on the same input, and for 1 or 2 threads where it has --threads.
// Each run is small (the shipped pools, at most 140 grasps; a few
// candidates) so the whole file stays within a few seconds; optimize draws
// its plots once. Under EIGENHAND_TEST_SCALE < 1 (sanitizer runs) some
// variants are left out, never the comparison of 1 and 2 threads or of two runs.
//
// Outputs go to the same paths in every run: some files name their inputs and
// outputs (the pool header of build-planar, the pool path in analyze --json),
// so comparing runs written to different paths would compare those names.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "tests/support/run_command.hpp"
#include "tests/support/temp_files.hpp"
#include "tests/support/test_scale.hpp"

using eigenhand::test::read_text;
using eigenhand::test::run;
namespace fs = std::filesystem;

namespace {

const std::string data = EIGENHAND_DATA_DIR;

// Every regular file under `root` (relative path -> bytes).
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) files[fs::relative(e.path(), root).string()] = read_text(e.path().string());
  return files;
}

void expect_same(const std::map<std::string, std::string>& a, const std::map<std::string, std::string>& b, const std::string& what) {
  ASSERT_FALSE(a.empty()) << what << ": nothing written";
  std::vector<std::string> names_a, names_b;
  for (const auto& [n, _] : a) names_a.push_back(n);
  for (const auto& [n, _] : b) names_b.push_back(n);
  ASSERT_EQ(names_a, names_b) << what << ": different files written";
  for (const auto& [n, bytes] : a) {
    EXPECT_FALSE(bytes.empty()) << what << ": " << n << " is empty";
    EXPECT_TRUE(bytes == b.at(n)) << what << ": " << n << " differs between runs (" << bytes.size() << " vs " << b.at(n).size()
                                  << " bytes)";
  }
}

class Determinism : public ::testing::Test {
 protected:
  eigenhand::test::TempDir dir;
  fs::path out() const { return dir.path() / "out"; }
  // Runs `args` (which write below out()) from a clean out() and returns what it wrote.
  std::map<std::string, std::string> run_and_collect(const std::string& args) {
    fs::remove_all(out());
    fs::create_directories(out());
    const auto r = run(args);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.output;
    return snapshot(out());
  }
};

}  // namespace

TEST_F(Determinism, AnalyzeJsonAndCsvOverThreadsAndRuns) {
  const std::string o = out().string();
  for (const char* pool : {"pools/household-2f.yaml", "pools/gripper2f-basics.yaml"}) {
    const std::string args = "analyze -q --pool " + data + "/" + pool + " --json " + o + "/r.json --csv " + o + "/r.csv";
    const auto one = run_and_collect(args + " --threads 1");
    ASSERT_EQ(one.size(), 2u);
    if (eigenhand::test::full_scale())
      expect_same(one, run_and_collect(args + " --threads 1"), std::string("analyze --threads 1, twice: ") + pool);
    expect_same(one, run_and_collect(args + " --threads 2"), std::string("analyze --threads 1 vs 2: ") + pool);
    expect_same(one, run_and_collect(args + " --threads 2"), std::string("analyze --threads 2, twice: ") + pool);
  }
  // The reference backend and a fixed tendon force: other code paths, same promise.
  const std::string ipopt = "analyze -q --backend ipopt --tendon-force 1 --json " + o + "/r.json --csv " + o + "/r.csv";
  const auto one = run_and_collect(ipopt + " --threads 1");
  expect_same(one, run_and_collect(ipopt + " --threads 2"), "analyze --backend ipopt --threads 1 vs 2");
  expect_same(one, run_and_collect(ipopt + " --threads 2"), "analyze --backend ipopt --threads 2, twice");
}

TEST_F(Determinism, OptimizeOutputFolder) {
  // The shipped spec's design and pool; the small pool with transposes (30 grasps) keeps it fast.
  const std::string spec = dir.write("spec.yaml", "format: eigenhand-optimize/1\ndesign: " + data + "/designs/gripper2f\npool: " + data +
                                                      "/pools/gripper2f-basics.yaml\ntranspose: true\noutput: out/opt\n");
  for (const char* backend : {"ipopt", "ipm"}) {
    const std::string args = "optimize " + spec + " -q --no-plot --backend " + backend;
    const auto a = run_and_collect(args);
    for (const char* f : {"opt/params.yaml", "opt/params.json", "opt/per_grasp.csv", "opt/gripper2f/gripper2f.yaml", "opt/gripper2f/gripper2f.urdf"})
      EXPECT_TRUE(a.count(f)) << backend << ": " << f << " missing";
    expect_same(a, run_and_collect(args), std::string("optimize --backend ") + backend);
    // The published folder is readable like its files (it was mkdtemp's 0700 before).
    EXPECT_EQ(fs::status(out() / "opt").permissions() & fs::perms::others_read, fs::perms::others_read);
  }
  // With the plots (per_grasp.svg drawn by the library, per_grasp.png through rsvg-convert).
  const auto a = run_and_collect("optimize " + spec + " -q");
  EXPECT_TRUE(a.count("opt/per_grasp.png"));
  EXPECT_TRUE(a.count("opt/per_grasp.svg"));
  expect_same(a, run_and_collect("optimize " + spec + " -q"), "optimize with plots");
}

TEST_F(Determinism, PoolBuildPlanar) {
  for (const char* extra : {" --transpose", ""}) {
    if (*extra == '\0' && !eigenhand::test::full_scale()) break;  // --transpose builds the plain grasps too
    const std::string args = "pool build-planar -q --objects " + data + "/pools/objects/household-2f.yaml -o " + out().string() +
                             "/pool.yaml" + extra;
    expect_same(run_and_collect(args), run_and_collect(args), std::string("pool build-planar") + extra);
  }
}

TEST_F(Determinism, Quality) {
  const std::string o = out().string();
  const std::string args = "quality -q --pool " + data + "/pools/gripper2f-basics.yaml --json " + o + "/q.json --csv " + o +
                           "/q.csv --min-epsilon 0.01 -o " + o + "/pruned.yaml";
  const auto a = run_and_collect(args);
  EXPECT_EQ(a.size(), 3u);
  expect_same(a, run_and_collect(args), "quality");
}

TEST_F(Determinism, ContactReport) {
  // contact writes no file: its result is stdout, which must not change either.
  const std::string args = "contact --model hertz --load 0.1 --friction 0.5 --finger-radii 0.01 inf --object-radii 0.02 0.03 "
                           "--angle 0.3 --finger-modulus 1e6 --finger-poisson 0.45 --object-modulus inf --object-poisson 0.3";
  for (const char* extra : {"", " --json", " --formula exact --json"}) {
    const auto a = run(args + extra);
    ASSERT_EQ(a.code, 0) << a.output;
    EXPECT_FALSE(a.output.empty());
    EXPECT_EQ(run(args + extra).output, a.output) << extra;
  }
}

TEST_F(Determinism, SimulateJsonAndTrace) {
  // simulate has no --threads: two runs. Candidate starts of the default
  // design and object (sdm4f, cylinder.obj): 0 closes stable, 1 misses.
  const std::string o = out().string();
  for (const char* k : {"0", "1"}) {
    const std::string args = std::string("simulate -q --candidate ") + k + " -n 8 --json " + o + "/s.json --trace " + o + "/s.csv";
    const auto a = run_and_collect(args);
    ASSERT_EQ(a.size(), 2u);
    EXPECT_NE(a.at("s.json").find("\"outcome\": \""), std::string::npos);
    expect_same(a, run_and_collect(args), std::string("simulate --candidate ") + k);
  }
  // From a given pose rather than a candidate start.
  const std::string args = "simulate -q --position 0 0 0.08 --rpy 1.5708 0 0 --json " + o + "/s.json --trace " + o + "/s.csv";
  expect_same(run_and_collect(args), run_and_collect(args), "simulate --position --rpy");
}

TEST_F(Determinism, CandidatesOneObjectOverThreadsAndRuns) {
  const std::string o = out().string();
  const std::string args = "candidates -q --object " + data + "/pools/objects/mug.obj -n " + std::to_string(eigenhand::test::scaled(8, 4)) +
                           " -o " + o + "/mug.yaml --csv " + o + "/mug.csv";
  const auto one = run_and_collect(args + " --threads 1");
  ASSERT_EQ(one.size(), 2u);  // the pool and the CSV
  expect_same(one, run_and_collect(args + " --threads 2"), "candidates --threads 1 vs 2");
  expect_same(one, run_and_collect(args + " --threads 2"), "candidates --threads 2, twice");
}

TEST_F(Determinism, CandidatesFolderOfSeveralObjectsOverThreads) {
  const std::string o = out().string(), objects = data + "/pools/objects/";
  const std::string args = "candidates -q --object " + objects + "cylinder.obj --object " + objects + "box.obj --object " + objects +
                           "sphere.obj -n 4 -o " + o + "/pools";
  const auto one = run_and_collect(args + " --threads 1");
  for (const char* f : {"pools/sdm4f-cylinder.yaml", "pools/sdm4f-box.yaml", "pools/sdm4f-sphere.yaml", "pools/candidates.csv"})
    EXPECT_TRUE(one.count(f)) << f << " missing";
  expect_same(one, run_and_collect(args + " --threads 2"), "candidates, several objects, --threads 1 vs 2");
  expect_same(one, run_and_collect(args + " --threads 2"), "candidates, several objects, --threads 2 twice");
}

TEST_F(Determinism, PlanPoolCsvAndTraceOverThreads) {
  const std::string o = out().string();
  const std::string args = "plan -q --object " + data + "/pools/objects/cylinder.obj --iterations 3000 --best 5 -o " + o +
                           "/pool.yaml --csv " + o + "/plan.csv --trace " + o + "/trace.csv --trace-every 500";
  const auto one = run_and_collect(args + " --threads 1");
  ASSERT_EQ(one.size(), 3u);
  expect_same(one, run_and_collect(args + " --threads 2"), "plan --threads 1 vs 2");
  expect_same(one, run_and_collect(args + " --threads 2"), "plan --threads 2, twice");
}

TEST_F(Determinism, PlanInteractiveOverThreads) {
  const std::string o = out().string();
  eigenhand::test::TempDir in;
  const std::string stream = in.write("still.csv", "time,x,y,z,rx,ry,rz\n0,0,-0.09,0,0,0,0\n0.2,0.01,-0.09,0,0,0,0\n");
  const std::string args = "plan --interactive -q --input " + stream + " --object " + data +
                           "/pools/objects/cylinder.obj --approach 0 1 0 --duration 0.4 --restart-every 500 -o " + o +
                           "/pool.yaml --csv " + o + "/found.csv";
  const auto one = run_and_collect(args + " --threads 1");
  ASSERT_EQ(one.size(), 2u);
  expect_same(one, run_and_collect(args + " --threads 2"), "plan --interactive --threads 1 vs 2");
  expect_same(one, run_and_collect(args + " --threads 2"), "plan --interactive --threads 2, twice");
}

TEST_F(Determinism, ValidateTableAndOneGraspOverThreads) {
  // MuJoCo rollouts are single-threaded with a fixed step; the files leave
  // out the measured times unless --timings is given.
  const std::string o = out().string();
  const std::string table = "validate --table -n 4 -q --hold-time 0.2 --object " + data + "/pools/objects/cylinder.obj --csv " +
                            o + "/t.csv --json " + o + "/t.json";
  const auto one = run_and_collect(table + " --threads 1");
  ASSERT_EQ(one.size(), 2u);
  expect_same(one, run_and_collect(table + " --threads 2"), "validate --table --threads 1 vs 2");
  const std::string single = "validate -q --hold-time 0.2 --candidate 0 -n 4 --object " + data +
                             "/pools/objects/cylinder.obj --json " + o + "/v.json";
  const auto first = run_and_collect(single);
  expect_same(first, run_and_collect(single), "validate --json, twice");
  // With --timings the times are in the files (and then they differ).
  run_and_collect(single + " --timings");
  EXPECT_NE(read_text(o + "/v.json").find("\"seconds\""), std::string::npos);
}
