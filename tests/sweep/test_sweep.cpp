// Design sweeps (lib/sweep): grid values, spec errors, normalization on hand-
// made counts, and on the SDM hand: threads and ranks give the same cells,
// a checkpoint resumes without redoing finished cells, a cell the design
// refuses is reported failed, and a checkpoint of another spec is not reused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "lib/io/input_error.hpp"
#include "lib/sweep/design_search.hpp"
#include "lib/sweep/sweep_report.hpp"
#include "tests/support/temp_files.hpp"
#include "lib/geometry/mesh.hpp"
#include "lib/model/link_shapes.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/sim/candidates.hpp"

namespace eigenhand::sweep {
namespace {
namespace fs = std::filesystem;
const std::string data = EIGENHAND_DATA_DIR;

TEST(SweepSpec, GridValuesHaveNoDrift) {
  EXPECT_EQ(grid_values(0.2, 1.0, 0.2), (std::vector<double>{0.2, 0.4, 0.6, 0.8, 1.0}));
  const auto s = grid_values(0.1, 1.0, 0.1);
  ASSERT_EQ(s.size(), 10u);
  EXPECT_EQ(s[2], 0.3);  // not 0.30000000000000004
  EXPECT_EQ(s[9], 1.0);
  EXPECT_EQ(grid_values(1.0, 1.0, 0.5), std::vector<double>{1.0});
  EXPECT_TRUE(grid_values(1.0, 0.0, 0.5).empty());
}

TEST(SweepSpec, GridValuesStayInsideFromAndTo) {
  // 0.1234567890123456 rounds to 12 digits as 0.123456789012, below `from`;
  // a `to` within 1e-9 of a step short of the last value would fall below it.
  const double from = 0.1234567890123456, to = 0.5234567890123999;
  const auto v = grid_values(from, to, 0.1);
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v.front(), from);
  EXPECT_LE(v.back(), to);
  EXPECT_GT(v.back(), 0.5234567890);
  const auto w = grid_values(0.0, 1.0 - 1e-12, 0.25);  // 1 - 1e-12 counts as the fifth value
  ASSERT_EQ(w.size(), 5u);
  EXPECT_EQ(w.back(), 1.0 - 1e-12);
}

std::string small_spec(const std::string& grid, int candidates = 4) {
  return "format: eigenhand-sweep/1\n"
         "design: " + data + "/designs/sdm4f\n"
         "candidates: " + std::to_string(candidates) + "\n"
         "objects:\n"
         "  - " + data + "/pools/objects/cylinder.obj\n"
         "  - {mesh: " + data + "/pools/objects/mug.obj, name: cup, candidates: 3}\n"
         "grid:\n" + grid;
}

TEST(SweepSpec, ReadsObjectsAndGrid) {
  test::TempDir dir;
  const SweepSpec s = load_sweep_spec(
      dir.write("s.yaml", small_spec("  torque_ratio: [0.4, 0.8]\n  stiffness_ratio: {from: 0.1, to: 0.5, step: 0.2}\n")));
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].name, "cylinder");
  EXPECT_EQ(s.objects[0].count, 4);
  EXPECT_EQ(s.objects[1].name, "cup");
  EXPECT_EQ(s.objects[1].count, 3);
  ASSERT_EQ(s.axes.size(), 2u);
  EXPECT_EQ(s.cells(), 6);
  EXPECT_EQ(s.cell_values(0), (std::vector<double>{0.4, 0.1}));
  EXPECT_EQ(s.cell_values(4), (std::vector<double>{0.8, 0.3}));  // first parameter slowest
}

TEST(SweepSpec, ErrorsNameTheFileAndLine) {
  test::TempDir dir;
  auto line_of_error = [&](const std::string& text) {
    const std::string f = dir.write("bad.yaml", text);
    try {
      load_sweep_spec(f);
    } catch (const io::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
      return e.line();
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return -1;
  };
  const std::string good = small_spec("  torque_ratio: [0.4]\n");
  EXPECT_EQ(line_of_error(good + "colour: blue\n"), 9);  // unknown key: its own line
  EXPECT_EQ(line_of_error(test::replace_once(good, "[0.4]", "{from: 0.4, to: 0.2, step: 0.1}")), 8);
  EXPECT_EQ(line_of_error(test::replace_once(good, "candidates: 4", "candidates: 0")), 3);
  EXPECT_EQ(line_of_error(test::replace_once(good, "candidates: 4", "candidates: 100001")), 3);  // memory and days: refused at load
  EXPECT_EQ(line_of_error(test::replace_once(good, "candidates: 3", "candidates: 1000000000")), 6);
  EXPECT_EQ(line_of_error(test::replace_once(good, "name: cup", "name: average")), 6);
  EXPECT_GT(line_of_error(good + "closing: {friction: -1}\n"), 0);
}

// The InputError of loading `text` as a spec: "LINE: reason" ("" if it loads).
std::string spec_error(const test::TempDir& dir, const std::string& text) {
  try {
    load_sweep_spec(dir.write("bad.yaml", text));
  } catch (const io::InputError& e) {
    return std::to_string(e.line()) + ": " + e.reason();
  }
  return "";
}

TEST(SweepSpec, HugeGridsAreRefusedBeforeAnyAllocation) {
  test::TempDir dir;
  // A step of 1e-300 would be 1e300 values: refused by the count, not built.
  EXPECT_EQ(spec_error(dir, small_spec("  torque_ratio: {from: 0, to: 1, step: 1.0e-300}\n")),
            "8: grid.torque_ratio: more than 10000 values");
  EXPECT_EQ(spec_error(dir, small_spec("  torque_ratio: {from: -1.0e308, to: 1.0e308, step: 1}\n")),
            "8: grid.torque_ratio: more than 10000 values");
  // Two lists of 46341 values: 2,147,488,281 cells, past INT_MAX (the product
  // was an int: it wrapped negative and the grid was accepted).
  std::string list = "[";
  for (int i = 0; i < 46341; ++i) list += (i ? ", " : "") + std::to_string(i);
  list += "]";
  EXPECT_EQ(spec_error(dir, small_spec("  torque_ratio: " + list + "\n  stiffness_ratio: " + list + "\n")),
            "8: grid: more than 100000 cells");  // the grid map starts at its first parameter
}

TEST(SweepSpec, EveryCellIsACellOfItsOwn) {
  test::TempDir dir;
  // A value given twice, 0 and -0 the same value.
  EXPECT_EQ(spec_error(dir, small_spec("  torque_ratio: [0.4,\n    0.8, 0.4]\n")), "9: grid.torque_ratio[2]: value 0.4 is given twice");
  EXPECT_EQ(spec_error(dir, small_spec("  torque_ratio: [0, -0]\n")), "8: grid.torque_ratio[1]: value -0 is given twice");
  // A step below the 12 significant digits the values are rounded to.
  EXPECT_EQ(spec_error(dir, small_spec("  torque_ratio:\n    from: 1\n    to: 1.000000000001\n    step: 1.0e-13\n")),
            "11: grid.torque_ratio.step: step is too small for the values (12 significant digits): 1 would repeat");
  EXPECT_EQ(spec_error(dir, small_spec("  torque_ratio: {from: 0.5, to: 0.5000000001, step: 1.0e-10}\n")), "");
}

TEST(SweepSpec, SearchAndObjectErrorsAreFoundAtLoad) {
  test::TempDir dir;
  const std::string good = small_spec("  torque_ratio: [0.4]\n");
  // Before, bounds [max, min] waited for the search, after the whole grid had run.
  EXPECT_EQ(spec_error(dir, good + "search:\n  parameters: [torque_ratio]\n  bounds: [[1.0, 0.2]]\n"),
            "11: search.bounds[0]: expected [min, max] with min < max");
  EXPECT_EQ(spec_error(dir, good + "search:\n  parameters: [torque_ratio, torque_ratio]\n"),
            "10: search.parameters[1]: parameter 'torque_ratio' is listed twice");
  // A mesh path naming a folder gave an object without a name.
  EXPECT_EQ(spec_error(dir, test::replace_once(good, data + "/pools/objects/cylinder.obj", data + "/pools/objects/")),
            "5: objects[0]: mesh '" + data + "/pools/objects/' names a folder, not a file");
  EXPECT_EQ(spec_error(dir, test::replace_once(good, "{mesh: " + data + "/pools/objects/mug.obj", "{mesh: ''")),
            "6: objects[1].mesh: mesh '' names a folder, not a file");
}

CellResult cell(int k, std::vector<double> v, std::vector<int> stable, bool ok = true) {
  CellResult c;
  c.cell = k;
  c.values = std::move(v);
  c.ok = ok;
  for (int s : stable) c.objects.push_back({10, 8, s, 0});
  if (!ok) c.message = "refused";
  return c;
}

// Hand-computed: object A's best is 4, B's best is 2 (twice: first wins).
TEST(SweepReport, NormalizesPerObjectAndAverages) {
  SweepSpec spec;
  spec.axes = {{"p", {1, 2, 3, 4}}};
  spec.objects = {{"A", "a.obj", 10}, {"B", "b.obj", 10}};
  const std::vector<CellResult> cells = {cell(0, {1}, {1, 2}), cell(1, {2}, {4, 1}), cell(2, {3}, {0, 0}, false),
                                         cell(3, {4}, {2, 2})};
  const SweepSummary s = summarize(spec, cells);
  EXPECT_DOUBLE_EQ(s.normalized[0][0], 0.25);
  EXPECT_DOUBLE_EQ(s.normalized[0][1], 1.0);
  EXPECT_DOUBLE_EQ(s.average[0], 0.625);
  EXPECT_DOUBLE_EQ(s.average[1], 0.75);
  EXPECT_DOUBLE_EQ(s.average[3], 0.75);
  EXPECT_TRUE(std::isnan(s.average[2]));
  EXPECT_EQ(s.best, 1);  // 0.75 first reached at cell 1
  EXPECT_EQ(s.best_per_object, (std::vector<int>{1, 0}));
  EXPECT_EQ(s.failed, 1);
  const std::string csv = sweep_csv(spec, cells, s);
  EXPECT_NE(csv.find("cell,p,object,candidates,touched,stable,normalized,status,message\n"), std::string::npos);
  EXPECT_NE(csv.find("1,2,A,10,8,4,1,ok,\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("0,1,average,,,,0.625,ok,\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("2,3,A,,,,,failed,refused\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("2,3,average,,,,,failed,refused\n"), std::string::npos) << csv;
  const std::string json = sweep_json(spec, cells, s);
  EXPECT_NE(json.find("\"best\": {\n    \"cell\": 1"), std::string::npos) << json;
}

struct Sweep {
  test::TempDir dir;
  SweepSpec spec;
  std::vector<geometry::Mesh> meshes;
  explicit Sweep(const std::string& grid) {
    spec = load_sweep_spec(dir.write("s.yaml", small_spec(grid)));
    for (const auto& o : spec.objects) meshes.push_back(geometry::load_mesh(o.mesh));
  }
  std::string csv(const SweepRun& r) const { return sweep_csv(spec, r.cells, summarize(spec, r.cells)); }
};

TEST(SweepSdm4f, ThreadsRanksAndResumeGiveTheSameCells) {
  Sweep w("  torque_ratio: [0.4, 0.8]\n  stiffness_ratio: [0.3, 0.6]\n");
  SweepSettings one;
  const SweepRun a = run_sweep(w.spec, w.meshes, one);
  ASSERT_EQ(a.cells.size(), 4u);
  int touched = 0;
  for (const auto& c : a.cells) {
    EXPECT_TRUE(c.ok) << c.message;
    EXPECT_EQ(c.objects[0].candidates, 4);
    EXPECT_EQ(c.objects[1].candidates, 3);
    touched += c.objects[0].touched + c.objects[1].touched;
  }
  EXPECT_GT(touched, 0);
  const std::string reference = w.csv(a);

  SweepSettings two = one;
  two.threads = 2;
  two.checkpoint_dir = w.dir.file("ck");
  const SweepRun b = run_sweep(w.spec, w.meshes, two);
  EXPECT_EQ(w.csv(b), reference);
  EXPECT_EQ(b.computed, 4);
  EXPECT_TRUE(fs::exists(cell_file(two.checkpoint_dir, 3)));

  // Resume: a lost cell is recomputed, the others are read back.
  fs::remove(cell_file(two.checkpoint_dir, 2));
  const SweepRun c = run_sweep(w.spec, w.meshes, two);
  EXPECT_EQ(c.resumed, 3);
  EXPECT_EQ(c.computed, 1);
  EXPECT_EQ(w.csv(c), reference);

  // Two ranks into one folder: each computes its cells; together, the same.
  SweepSettings r0 = one, r1 = one;
  r0.checkpoint_dir = r1.checkpoint_dir = w.dir.file("ranks");
  r0.ranks = r1.ranks = 2;
  r1.rank = 1;
  const SweepRun p0 = run_sweep(w.spec, w.meshes, r0), p1 = run_sweep(w.spec, w.meshes, r1);
  EXPECT_EQ(p0.cells.size(), 2u);
  EXPECT_EQ(p0.cells[1].cell, 2);
  EXPECT_EQ(p1.cells[0].cell, 1);
  std::vector<CellResult> all(4);
  const std::string fp = sweep_fingerprint(w.spec, w.meshes);
  for (int k = 0; k < 4; ++k) ASSERT_TRUE(read_cell(cell_file(r0.checkpoint_dir, k), fp, w.spec, all[static_cast<std::size_t>(k)]));
  EXPECT_EQ(sweep_csv(w.spec, all, summarize(w.spec, all)), reference);

  // A checkpoint of another spec (here: one more candidate) is not reused.
  Sweep other("  torque_ratio: [0.4, 0.8]\n  stiffness_ratio: [0.3, 0.6]\n");
  other.spec = load_sweep_spec(other.dir.write("s.yaml", test::replace_once(small_spec("  torque_ratio: [0.4, 0.8]\n  stiffness_ratio: [0.3, 0.6]\n"), "candidates: 4", "candidates: 5")));
  EXPECT_NE(sweep_fingerprint(other.spec, other.meshes), fp);
  CellResult ignored;
  EXPECT_FALSE(read_cell(cell_file(two.checkpoint_dir, 0), sweep_fingerprint(other.spec, other.meshes), other.spec, ignored));

  // What no cell depends on leaves the fingerprint alone: a search after the
  // grid, another output folder, comments and layout.
  Sweep same("  torque_ratio: [0.4, 0.8]\n  stiffness_ratio: [0.3, 0.6]\n");
  same.spec = load_sweep_spec(same.dir.write(
      "s.yaml", "# a comment\n" + small_spec("  torque_ratio: [0.4,   0.8]\n  stiffness_ratio: [0.3, 0.6]  # ratios\n") +
                    "output: elsewhere\nsearch:\n  global: direct_l\n  global_evaluations: 4\n"));
  ASSERT_TRUE(same.spec.search.has_value());
  EXPECT_EQ(sweep_fingerprint(same.spec, same.meshes), fp);
}

// The sweep computes each candidate's approach once and shares it between
// the cells whose hands are identical at rest (sim::approach_fingerprint).
// The cells' counts must be those of candidates run from scratch with each
// cell's design, and the fingerprint must tell hands that rest differently.
TEST(SweepSdm4f, SharedApproachesGiveTheCountsOfCandidatesRunAlone) {
  Sweep w("  torque_ratio: [0.4, 1.0]\n  stiffness_ratio: [0.2, 0.9]\n");
  const SweepRun run = run_sweep(w.spec, w.meshes, SweepSettings{});
  ASSERT_EQ(run.cells.size(), 4u);
  std::vector<std::uint64_t> prints;
  int stable = 0;
  for (const CellResult& c : run.cells) {
    ASSERT_TRUE(c.ok) << c.message;
    const model::HandModel m = model::load_design(
        w.spec.design, {{"torque_ratio", c.values[0]}, {"stiffness_ratio", c.values[1]}});
    const sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
    const sim::HandAxes axes = sim::infer_hand_axes(m, m.parameter_values(), hand, w.spec.candidates);
    prints.push_back(sim::approach_fingerprint(m, m.parameter_values(), hand, axes));
    for (std::size_t o = 0; o < w.spec.objects.size(); ++o) {
      sim::CandidateSettings cs = w.spec.candidates;
      cs.count = w.spec.objects[o].count;
      const auto alone = sim::run_candidates(m, m.parameter_values(), hand, geometry::CollisionMesh(w.meshes[o]), cs);
      int touched = 0, held = 0;
      for (const auto& r : alone) {
        touched += sim::touched(r);
        held += !r.miss && sim::is_stable(r.closing.status);
      }
      EXPECT_EQ(c.objects[o].touched, touched) << "cell " << c.cell << " object " << o;
      EXPECT_EQ(c.objects[o].stable, held) << "cell " << c.cell << " object " << o;
      stable += held;
    }
  }
  EXPECT_GT(stable, 0);  // the comparison includes grasps that hold
  for (const std::uint64_t p : prints) EXPECT_EQ(p, prints[0]);  // the ratios leave the rest posture alone
  // Another distal rest angle: another approach.
  const model::HandModel bent = model::load_design(w.spec.design, {{"rest_dist", 0.6}});
  const sim::HandGeometry hand = sim::make_hand_geometry(bent, model::load_link_meshes(bent));
  EXPECT_NE(sim::approach_fingerprint(bent, bent.parameter_values(), hand,
                                      sim::infer_hand_axes(bent, bent.parameter_values(), hand, w.spec.candidates)),
            prints[0]);
}

TEST(SweepSdm4f, GridValuesOutsideTheDesignsRangeAreBadInputBeforeAnyCell) {
  // The design bounds torque_ratio to [0.2, 1.0]: 1.5 would fail its cell
  // only, the error left in the CSV rows; it is refused, at its line, before
  // any cell runs.
  Sweep w("  torque_ratio: [0.6, 1.5]\n");
  try {
    run_sweep(w.spec, w.meshes, SweepSettings{});
    ADD_FAILURE() << "a grid value outside the design's range ran";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.line(), w.spec.axes.at(0).line);
    EXPECT_NE(std::string(e.what()).find("grid: torque_ratio: value 1.5 lies outside the design's range [0.2, 1]"), std::string::npos)
        << e.what();
  }
  // A parameter the design does not have is bad input, before any work.
  Sweep bad("  torque_ratoi: [0.6]\n");
  EXPECT_THROW(run_sweep(bad.spec, bad.meshes, SweepSettings{}), io::InputError);
}

// NLopt's DIRECT-L starts at the centre of the box (the design's bounds:
// torque_ratio [0.2, 1.0], stiffness_ratio [0.1, 1.0]), stays inside it,
// keeps to its budget, and the search is reproducible; with the count
// objective the objective is the normalized average itself.
TEST(SweepSearch, DirectLStartsAtTheCentreStaysInBoundsAndRepeats) {
  Sweep w("  torque_ratio: [0.6]\n  stiffness_ratio: [0.3]\n");
  w.spec.objects.resize(1);
  w.meshes.resize(1);
  w.spec.objects[0].count = 3;
  SearchSettings s;
  s.global_evaluations = 5;
  s.local = "none";
  s.objective = "count";
  const SearchResult a = search_design(w.spec, w.meshes, {2}, s);
  ASSERT_GE(a.evaluations.size(), 1u);
  EXPECT_LE(a.evaluations.size(), 5u);
  EXPECT_NEAR(a.evaluations[0].x[0], 0.6, 1e-12);
  EXPECT_NEAR(a.evaluations[0].x[1], 0.55, 1e-12);
  for (const auto& e : a.evaluations) {
    EXPECT_GE(e.x[0], 0.2);
    EXPECT_LE(e.x[0], 1.0);
    EXPECT_GE(e.x[1], 0.1);
    EXPECT_LE(e.x[1], 1.0);
    EXPECT_TRUE(e.cell.ok) << e.cell.message;
    EXPECT_DOUBLE_EQ(e.objective, e.average);
    EXPECT_DOUBLE_EQ(e.average, e.cell.objects[0].stable / 2.0);  // normalized by the reference 2
  }
  const SearchResult b = search_design(w.spec, w.meshes, {2}, s);
  EXPECT_EQ(search_csv(w.spec, a), search_csv(w.spec, b));
  SearchSettings bad = s;
  bad.parameters = {"torque_ratio", "nope"};
  EXPECT_THROW(search_design(w.spec, w.meshes, {2}, bad), io::InputError);
}

// A search stopped part way resumes from its checkpoint: a second run with
// the same checkpoint folder replays the saved evaluations (it does not
// recompute them: an edited saved objective comes back as edited), asks
// NLopt the same points, and gives the same result as the uninterrupted run;
// a checkpoint of other settings is not reused; the files are one per
// evaluation.
TEST(SweepSearch, AStoppedSearchResumesFromItsCheckpoint) {
  Sweep w("  torque_ratio: [0.6]\n  stiffness_ratio: [0.3]\n");
  w.spec.objects.resize(1);
  w.meshes.resize(1);
  w.spec.objects[0].count = 3;
  SearchSettings s;
  s.global_evaluations = 5;
  s.local = "none";
  const SearchResult plain = search_design(w.spec, w.meshes, {2}, s);
  s.checkpoint_dir = w.dir.file("search-checkpoint");
  const SearchResult first = search_design(w.spec, w.meshes, {2}, s);
  ASSERT_EQ(search_csv(w.spec, first), search_csv(w.spec, plain));
  const std::size_t n = first.evaluations.size();
  ASSERT_GE(n, 3u);
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(s.checkpoint_dir)) files.push_back(e.path().filename().string());
  EXPECT_EQ(files.size(), n);
  // As if stopped after two evaluations: the later files are gone.
  char name[40];
  for (std::size_t i = 2; i < n; ++i) {
    std::snprintf(name, sizeof name, "evaluation-%06zu.txt", i);
    ASSERT_TRUE(std::filesystem::remove(std::filesystem::path(s.checkpoint_dir) / name));
  }
  const SearchResult resumed = search_design(w.spec, w.meshes, {2}, s);
  EXPECT_EQ(search_csv(w.spec, resumed), search_csv(w.spec, plain));
  // Evaluation 0 is read back, not recomputed: edit its saved average.
  const std::string f0 = (std::filesystem::path(s.checkpoint_dir) / "evaluation-000000.txt").string();
  std::string text = test::read_text(f0);
  const auto at = text.find("\naverage ");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find('\n', at + 1) - at, "\naverage 0.123");
  std::ofstream(f0) << text;
  const SearchResult replayed = search_design(w.spec, w.meshes, {2}, s);
  EXPECT_DOUBLE_EQ(replayed.evaluations[0].average, 0.123);
  // Other settings (another normalization) do not reuse it.
  const SearchResult other = search_design(w.spec, w.meshes, {3}, s);
  EXPECT_DOUBLE_EQ(other.evaluations[0].average, plain.evaluations[0].average * 2.0 / 3.0);
}

// The search over a kinematic parameter, sdm4f's proximal link length
// (links: in the design; bounds [0.05, 0.12] from the design): the hand at
// rest changes with it, so every evaluation computes its own approaches,
// and the counts are those of candidates run alone with that length.
TEST(SweepSearch, OverTheProximalLinkLength) {
  Sweep w("  torque_ratio: [0.6]\n");
  w.spec.objects.resize(1);
  w.meshes.resize(1);
  w.spec.objects[0].count = 3;
  SearchSettings s;
  s.parameters = {"l_prox"};
  s.global_evaluations = 3;
  s.local = "none";
  const SearchResult r = search_design(w.spec, w.meshes, {2}, s);
  ASSERT_GE(r.evaluations.size(), 2u);
  EXPECT_NEAR(r.evaluations[0].x[0], 0.085, 1e-12);  // DIRECT-L starts at the centre
  std::set<std::uint64_t> prints;
  for (const auto& e : r.evaluations) {
    ASSERT_TRUE(e.cell.ok) << e.cell.message;
    EXPECT_GE(e.x[0], 0.05);
    EXPECT_LE(e.x[0], 0.12);
    const model::HandModel m = model::load_design(w.spec.design, {{"l_prox", e.x[0]}});
    EXPECT_NEAR(m.joints[static_cast<std::size_t>(m.joint_index("f1_2"))].origin.translation().norm(), e.x[0], 1e-15);
    const sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
    prints.insert(sim::approach_fingerprint(m, m.parameter_values(), hand,
                                            sim::infer_hand_axes(m, m.parameter_values(), hand, w.spec.candidates)));
    sim::CandidateSettings cs = w.spec.candidates;
    cs.count = 3;
    int touched = 0, held = 0;
    for (const auto& c : sim::run_candidates(m, m.parameter_values(), hand, geometry::CollisionMesh(w.meshes[0]), cs)) {
      touched += sim::touched(c);
      held += !c.miss && sim::is_stable(c.closing.status);
    }
    EXPECT_EQ(e.cell.objects[0].touched, touched) << e.x[0];
    EXPECT_EQ(e.cell.objects[0].stable, held) << e.x[0];
  }
  EXPECT_EQ(prints.size(), r.evaluations.size());  // each length its own hand at rest
}

// The surrogate leaves out unbalanced grasps that balancing would leave
// pruned: the closing then also takes their epsilon (on request only, with
// every status unchanged), and the objective is the sigmoid sum over the
// rest, recomputed here from candidates run alone.
TEST(SweepSearch, SurrogateLeavesOutUnbalancedGraspsThatWouldBePruned) {
  Sweep w("  torque_ratio: [0.8]\n  stiffness_ratio: [0.5]\n");
  w.spec.objects[0].count = 6;
  w.spec.objects[1].count = 16;
  w.spec.objects[1].name = "airplane";  // thin wings: many near misses
  w.meshes[1] = geometry::load_mesh(data + "/pools/objects/airplane.obj");
  const model::HandModel m = model::load_design(w.spec.design, {{"torque_ratio", 0.6}, {"stiffness_ratio", 0.55}});
  const sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
  const double force = m.actuators[0].force;
  double expected = 0;
  int unbalanced = 0, left_out = 0;
  const std::vector<int> reference = {3, 2};
  for (std::size_t o = 0; o < w.spec.objects.size(); ++o) {
    sim::CandidateSettings cs = w.spec.candidates;
    cs.count = w.spec.objects[o].count;
    const auto plain = sim::run_candidates(m, m.parameter_values(), hand, geometry::CollisionMesh(w.meshes[o]), cs);
    cs.closing.epsilon_when_unbalanced = true;
    const auto with = sim::run_candidates(m, m.parameter_values(), hand, geometry::CollisionMesh(w.meshes[o]), cs);
    ASSERT_EQ(plain.size(), with.size());
    double score = 0;
    for (std::size_t k = 0; k < plain.size(); ++k) {
      const sim::ClosingResult &a = plain[k].closing, &b = with[k].closing;
      ASSERT_EQ(plain[k].miss, with[k].miss);
      if (plain[k].miss) continue;
      EXPECT_EQ(a.status, b.status) << "candidate " << k;
      EXPECT_TRUE(a.final_unbalance == b.final_unbalance || (std::isnan(a.final_unbalance) && std::isnan(b.final_unbalance)))
          << "candidate " << k;
      if (a.status == sim::ClosingStatus::unbalanced) {
        ++unbalanced;
        EXPECT_TRUE(std::isnan(a.epsilon));
        EXPECT_FALSE(std::isnan(b.epsilon)) << "candidate " << k;
      } else if (!std::isnan(a.epsilon)) {
        EXPECT_EQ(a.epsilon, b.epsilon);
      }
      const bool counts = b.status == sim::ClosingStatus::stable ||
                          (b.status == sim::ClosingStatus::unbalanced && b.epsilon >= cs.closing.min_epsilon);
      left_out += b.status == sim::ClosingStatus::unbalanced && !counts;
      if (counts) score += 1 / (1 + std::exp((b.final_unbalance - 0.05 * force) / (0.02 * force)));
    }
    expected += score / reference[o];
  }
  expected /= static_cast<double>(w.spec.objects.size());
  EXPECT_GT(left_out, 0);  // measured: 3 unbalanced, 2 of them prunable
  EXPECT_LT(left_out, unbalanced);
  std::printf("[ measured ] %d unbalanced, %d of them left out as prunable\n", unbalanced, left_out);
  SearchSettings s;
  s.objective = "surrogate";
  s.global_evaluations = 1;  // DIRECT-L's first point: the box centre (0.6, 0.55)
  s.local = "none";
  const SearchResult r = search_design(w.spec, w.meshes, reference, s);
  ASSERT_GE(r.evaluations.size(), 1u);
  EXPECT_NEAR(r.evaluations[0].x[0], 0.6, 1e-12);
  EXPECT_NEAR(r.evaluations[0].x[1], 0.55, 1e-12);
  EXPECT_NEAR(r.evaluations[0].objective, expected, 1e-12);
}

}  // namespace
}  // namespace eigenhand::sweep
