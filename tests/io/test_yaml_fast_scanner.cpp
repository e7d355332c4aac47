// The fast reader against yaml-cpp's parser, the second implementation: on
// every text it takes, the same events with the same marks (line, column,
// offset) and values; every text outside its subset it leaves to yaml-cpp.
#include <gtest/gtest.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <yaml-cpp/exceptions.h>

#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "lib/io/yaml_fast_scanner.hpp"
#include "tests/support/temp_files.hpp"

namespace {

using eigenhand::io::FastYamlUnsupported;
using eigenhand::io::scan_fast_yaml;

// Every event as one line of text: kind, mark, anchor and value.
class Recorder : public YAML::EventHandler {
 public:
  std::vector<std::string> events;
  void OnDocumentStart(const YAML::Mark&) override { events.push_back("doc"); }
  void OnDocumentEnd() override { events.push_back("end doc"); }
  void OnNull(const YAML::Mark& m, YAML::anchor_t a) override { add("null", m, a, ""); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t a) override { add("alias", m, a, ""); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t a, const std::string& v) override { add("scalar", m, a, v); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a, YAML::EmitterStyle::value) override {
    add("seq", m, a, "");
  }
  void OnSequenceEnd() override { events.push_back("end seq"); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a, YAML::EmitterStyle::value) override {
    add("map", m, a, "");
  }
  void OnMapEnd() override { events.push_back("end map"); }

 private:
  void add(const char* kind, const YAML::Mark& m, YAML::anchor_t a, const std::string& v) {
    events.push_back(std::string(kind) + " " + std::to_string(m.line) + ":" + std::to_string(m.column) + "@" +
                     std::to_string(m.pos) + " &" + std::to_string(a) + " '" + v + "'");
  }
};

std::vector<std::string> yaml_cpp_events(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  Recorder r;
  parser.HandleNextDocument(r);
  return r.events;
}

// True if the fast reader takes `text`; then its events must be yaml-cpp's.
bool fast_takes(const std::string& text) {
  Recorder r;
  try {
    scan_fast_yaml(text, r);
  } catch (const FastYamlUnsupported&) {
    return false;
  }
  EXPECT_EQ(r.events, yaml_cpp_events(text)) << text.substr(0, 300);
  return true;
}

const std::string kShippedDir = EIGENHAND_DATA_DIR;

TEST(FastYamlScanner, ShippedPoolsGiveYamlCppsEvents) {
  for (const char* pool : {"pools/household-2f.yaml", "pools/gripper2f-basics.yaml"}) {
    const std::string text = eigenhand::test::read_text(kShippedDir + "/" + pool);
    EXPECT_TRUE(fast_takes(text)) << pool;
  }
}

// Every shipped YAML file the fast reader takes (designs, specs, objects, seeds) reads as yaml-cpp reads it.
TEST(FastYamlScanner, EveryShippedYamlFileItTakesGivesYamlCppsEvents) {
  int taken = 0, files = 0;
  for (const char* folder : {"designs", "examples", "pools", "tests/fuzz/seeds"})
    for (const auto& e : std::filesystem::recursive_directory_iterator(kShippedDir + "/" + folder)) {
      if (e.path().extension() != ".yaml") continue;
      ++files;
      taken += fast_takes(eigenhand::test::read_text(e.path().string()));
    }
  EXPECT_GE(files, 20);
  EXPECT_GE(taken, 10);
}

TEST(FastYamlScanner, BlockAndFlowFormsGiveYamlCppsEvents) {
  const std::vector<std::string> texts = {
      "a: 1\n",
      "a: 1\nb: x y z   # comment\n# a comment line\n\nc: -0.5\n",
      "a:\n  b: 1\n  c:\n    d: [1, 2.5e-3, -4]\n  e: {x: 1, y: [a b, c], z: {}}\nf: []\n",
      "grasps:\n- id: a\n  v: 1\n- id: b\n- plain\n- [1, 2]\n- {k: v}\nafter: 1\n",
      "grasps:\n  - id: a\n    contacts:\n      - {link: l, position: [0.0, 1.0, 2.0]}\n      - link: m\n        friction: 0.8\n  - id: b\n",
      "a: x#y\nb: http//x\nc: .inf\nd: +1\ne: a, b [c]\n",
      "a: [ 1 ,2 ,  3 ]  # spaces\nb: {  k:  v  ,  l: w }\n",
      "a: 1",  // no final newline
      "a:\n- 1\n- 2\nb: 3\n",
      "key_with-dash.and/slash: v\n",
  };
  for (const auto& t : texts) EXPECT_TRUE(fast_takes(t)) << t;
}

// Seeded random edits (a character deleted, inserted or replaced, one to
// three a text) of the start of the household pool: every edited text the
// fast reader takes, yaml-cpp reads without error and to the same events.
TEST(FastYamlScanner, RandomEditsItTakesGiveYamlCppsEvents) {
  const std::string full = eigenhand::test::read_text(kShippedDir + "/pools/household-2f.yaml");
  const std::string head = full.substr(0, full.find("\n  - id:", 3000) + 1);  // whole grasps
  const std::string chars = " :-[]{},#\n0a.";
  std::mt19937 rng(20261224);
  int taken = 0;
  for (int it = 0; it < 1500; ++it) {
    std::string t = head;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < edits; ++k) {
      const std::size_t p = rng() % t.size();
      const char c = chars[rng() % chars.size()];
      switch (rng() % 3) {
        case 0: t.erase(p, 1); break;
        case 1: t.insert(t.begin() + static_cast<std::ptrdiff_t>(p), c); break;
        default: t[p] = c;
      }
    }
    Recorder r;
    try {
      scan_fast_yaml(t, r);
    } catch (const FastYamlUnsupported&) {
      continue;
    }
    ++taken;
    std::vector<std::string> expected;
    try {
      expected = yaml_cpp_events(t);
    } catch (const YAML::Exception& e) {
      ADD_FAILURE() << "the fast reader took a text yaml-cpp refuses (" << e.what() << "):\n" << t;
      continue;
    }
    EXPECT_EQ(r.events, expected) << t;
  }
  EXPECT_GE(taken, 300);  // a third to a half of the edited texts stay inside the subset
}

TEST(FastYamlScanner, LeavesEverythingElseToYamlCpp) {
  const std::vector<std::string> texts = {
      "a: 'quoted'\n", "a: \"quoted\"\n", "\"a\": 1\n", "a: &x 1\nb: *x\n", "a: !!str 1\n", "a: |\n  block\n",
      "a: >\n  folded\n", "a:\nb: 1\n",  // an empty value (null)
      "a: ~\n", "a: null\n", "a: [1, null]\n", "a: [1,\n  2]\n",  // a flow over two lines
      "a: b\n  c\n",                                              // a plain scalar over two lines
      "a: 1\n---\nb: 2\n", "%YAML 1.2\n---\na: 1\n", "a:\t1\n", "a: 1\r\nb: 2\r\n", "a: \xc3\xa9\n", "- 1\n- 2\n",  // a root list
      "a: [1, 2,]\n", "a: {b: 1, c}\n", "a: b: c\n", "? a\n: 1\n", "a:\n  - - 1\n", "  a: 1\n", "a: [1] x\n", "a: 1\n b: 2\n",
      "a: -\n", "a: {b:1}\n", "a: @x\n", "", "# only a comment\n",
  };
  for (const auto& t : texts) EXPECT_FALSE(fast_takes(t)) << t;
}

}  // namespace
