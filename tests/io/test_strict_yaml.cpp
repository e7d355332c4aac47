// io::Node's document-level checks: a key given twice in any map, aliases
// that repeat too many nodes, nesting too deep, files too large; and the
// streamed reading of one top-level list. The expected lines and counts are
// worked out by hand from the texts below.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "lib/io/input_limits.hpp"
#include "lib/io/strict_yaml.hpp"
#include "tests/support/temp_files.hpp"

namespace {

using eigenhand::io::InputError;
using eigenhand::io::Node;
namespace limits = eigenhand::io::limits;

class StrictYaml : public ::testing::Test {
 protected:
  eigenhand::test::TempDir dir;
  // Loads `text`; returns what() of the InputError it must throw.
  std::string refusal(const std::string& text) {
    const std::string f = dir.write("doc.yaml", text);
    try {
      Node::load_file(f);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "accepted: " << text.substr(0, 200);
    return "";
  }
  std::string path() const { return dir.file("doc.yaml"); }
};

// yaml-cpp's own node tree keeps the first value and drops the second.
TEST_F(StrictYaml, DuplicateKeyNamesTheKeyAndBothLines) {
  EXPECT_EQ(refusal("a: 1\nb: 2\na: 3\n"), path() + ":3: duplicate key 'a' (first at line 1)");
  // In a nested block map, in a flow map and with the key quoted once.
  EXPECT_EQ(refusal("top:\n  x: 1\n  y:\n    z: 1\n    w: 2\n    z: 3\n"), path() + ":6: duplicate key 'z' (first at line 4)");
  EXPECT_EQ(refusal("list:\n  - {friction: 0.8, model: soft,\n     friction: 0.5}\n"),
            path() + ":3: duplicate key 'friction' (first at line 2)");
  EXPECT_EQ(refusal("\"grasps\": []\nformat: x\ngrasps: []\n"), path() + ":3: duplicate key 'grasps' (first at line 1)");
}

TEST_F(StrictYaml, DuplicateKeyInAMapOfManyKeys) {
  // Past 16 keys the check uses a hash map: the same answer.
  std::string text;
  for (int i = 0; i < 40; ++i) text += "k" + std::to_string(i) + ": " + std::to_string(i) + "\n";
  text += "k7: again\n";
  EXPECT_EQ(refusal(text), path() + ":41: duplicate key 'k7' (first at line 8)");
}

TEST_F(StrictYaml, EqualKeysInDifferentMapsAndEqualValuesAreFine) {
  const std::string f = dir.write("ok.yaml", "a: {x: 1, y: 1}\nb: {x: 2, y: 2}\nc: [x, x]\n");
  const Node root = Node::load_file(f);
  EXPECT_EQ(root.at("b").at("x").as_int(), 2);
  EXPECT_EQ(root.at("c").items()[1].as_string(), "x");
  EXPECT_EQ(root.at("b").line(), 2);
}

TEST_F(StrictYaml, AliasesAreSharedAndRead) {
  const std::string f = dir.write("ok.yaml", "a: &p [1.5, 2.5, 3.5]\nb: *p\n");
  const Node root = Node::load_file(f);
  EXPECT_EQ(root.at("b").as_vector3(), Eigen::Vector3d(1.5, 2.5, 3.5));
  EXPECT_EQ(root.at("b").line(), 1);  // the anchored node's line, as yaml-cpp gives it
}

// Level k is a list of ten aliases to level k-1, so it stands for
// (10^(k+1) - 1) / 9 nodes; its ten aliases repeat 10 (10^k - 1) / 9 nodes.
// Levels 1..5 repeat 10 + 110 + 1,110 + 11,110 + 111,110 = 123,450 nodes; each
// alias of level 6 repeats 111,111 more, so the 8th takes the total to
// 1,012,338, past the limit of 1,000,000: the refusal is at level 6's line.
TEST_F(StrictYaml, AliasBombIsRefusedAtTheAliasThatPassesTheLimit) {
  ASSERT_EQ(limits::kMaxAliasNodes, 1000000u);
  std::string text = "l0: &l0 x\n";
  for (int k = 1; k <= 7; ++k) {
    text += "l" + std::to_string(k) + ": &l" + std::to_string(k) + " [";
    for (int i = 0; i < 10; ++i) text += std::string(i ? ", " : "") + "*l" + std::to_string(k - 1);
    text += "]\n";
  }
  EXPECT_EQ(refusal(text),
            path() + ":7: alias '*l5': aliases would repeat more than 1000000 nodes (the limit; write the repeated parts out instead)");
  // Five levels (123,450 repeated nodes) load.
  const auto cut = text.find("l6:");
  const Node root = Node::load_file(dir.write("five.yaml", text.substr(0, cut)));
  EXPECT_EQ(root.at("l5").items()[9].items()[9].items()[9].items()[9].items()[9].as_string(), "x");
}

TEST_F(StrictYaml, AliasInsideTheNodeItNamesIsRefused) {
  EXPECT_EQ(refusal("a: &a [1, *a]\n"), path() + ":1: alias '*a' names a node that contains it (a cycle)");
}

// The root map is level 1, so `a:` followed by n nested lists is n + 1 levels.
TEST_F(StrictYaml, NestingDepthLimit) {
  ASSERT_EQ(limits::kMaxNestingDepth, 64);
  auto nested = [](int n) { return std::string(static_cast<std::size_t>(n), '[') + std::string(static_cast<std::size_t>(n), ']'); };
  const Node ok = Node::load_file(dir.write("ok.yaml", "a: 1\nb: " + nested(63) + "\n"));
  EXPECT_TRUE(ok.at("b").is_sequence());
  EXPECT_EQ(refusal("a: 1\nb: " + nested(64) + "\n"), path() + ":2: maps and lists nest deeper than 64 levels (the limit)");
  // Far deeper than yaml-cpp's own guard (which says only "bad file").
  EXPECT_EQ(refusal("a: 1\n\nb: " + nested(20000) + "\n"), path() + ":3: maps and lists nest deeper than 64 levels (the limit)");
}

TEST_F(StrictYaml, FileLargerThanTheCapIsRefusedBeforeReading) {
  const std::string f = dir.file("big.yaml");
  { std::ofstream(f) << "a: 1\n"; }
  std::filesystem::resize_file(f, limits::kMaxYamlFileBytes + 1);  // sparse: nothing is written
  try {
    Node::load_file(f);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              f + ": the file holds 268435457 bytes; at most 268435456 (256 MiB, the limit) are read (split it)");
  }
}

TEST_F(StrictYaml, StreamedListGoesItemByItemInFileOrder) {
  const std::string f = dir.write("s.yaml",
                                  "head: 1\n"
                                  "items:\n"
                                  "  - &first {id: a, v: [1, 2]}\n"
                                  "  - {id: b, v: [3]}\n"
                                  "  - *first\n"
                                  "tail: 2\n");
  std::vector<std::string> log;
  Node::Streamed s;
  s.key = "items";
  s.on_root_key = [&](const Node& k) { log.push_back("key " + k.as_string()); };
  s.on_root_value = [&](const Node& k, const Node& v) { log.push_back("value " + k.as_string() + " line " + std::to_string(v.line())); };
  s.on_item = [&](const Node& item, std::uint32_t i) {
    log.push_back("item " + std::to_string(i) + " " + item.at("id").as_string() + " " + item.path() + " line " +
                  std::to_string(item.line()) + " n " + std::to_string(item.at("v").item_count()));
  };
  s.on_restart = [&] { log.push_back("restart"); };
  const Node root = Node::load_file(f, s);
  // The anchor is outside the fast reader's subset: it stops there and yaml-cpp reads the file again.
  const std::vector<std::string> expected = {"key head",          "value head line 1",
                                             "key items",         "restart",
                                             "key head",          "value head line 1",
                                             "key items",         "item 0 a items[0] line 3 n 2",
                                             "item 1 b items[1] line 4 n 1",  // the second item was dropped, the anchored first kept
                                             "item 2 a items[2] line 3 n 2", "value items line 3",
                                             "key tail",          "value tail line 6"};
  EXPECT_EQ(log, expected);
  EXPECT_EQ(root.at("items").item_count(), 0u);
  EXPECT_EQ(root.at("tail").as_int(), 2);
}

TEST_F(StrictYaml, StreamedLoadMakesTheSameChecks) {
  Node::Streamed s;
  s.key = "items";
  s.on_item = [](const Node& item, std::uint32_t) { item.expect_map({"id"}); };
  const std::string f = dir.write("s.yaml", "items:\n  - {id: a}\n  - {id: b, id: c}\n");
  try {
    Node::load_file(f, s);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), f + ":3: duplicate key 'id' (first at line 3)");
  }
  const std::string g = dir.write("t.yaml", "items:\n  - {id: a}\n  - {id: b, idd: c}\n");
  try {
    Node::load_file(g, s);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), g + ":3: items[1]: unknown key 'idd' (allowed: id)");
  }
}

}  // namespace
