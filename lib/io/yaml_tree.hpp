// A YAML document held compactly (a flat node array, one text arena), built
// from yaml-cpp's parser events with the checks its own node tree cannot make:
// a key given twice in one map (yaml-cpp keeps the first value silently),
// nesting deeper than limits::kMaxNestingDepth, and aliases that together
// repeat more than limits::kMaxAliasNodes nodes (lib/io/input_limits.hpp).
// An alias shares the node it names: nothing is copied.
//
// Optionally the items of one top-level list (a pool's `grasps`) are handed
// to a callback one at a time as each is complete and then dropped, so that
// the tree never holds more than one of them (unless an item defines an
// anchor, which later nodes may name: then it is kept).
#pragma once

#include <cstdint>
#include <functional>
#include <istream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace eigenhand::io {

enum class YamlKind : std::uint8_t { null, scalar, sequence, map };

class YamlTree {
 public:
  static constexpr std::uint32_t npos = 0xffffffffu;

  explicit YamlTree(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  std::uint32_t root() const { return root_; }  // npos for an empty stream
  YamlKind kind(std::uint32_t i) const { return nodes_[i].kind; }
  int line(std::uint32_t i) const { return nodes_[i].line; }           // 1-based, 0 if unknown
  std::int64_t offset(std::uint32_t i) const { return nodes_[i].pos; }  // 0-based character offset
  std::string_view scalar(std::uint32_t i) const;  // the text of a scalar, empty otherwise
  // Sequences: the number of items; maps: the number of key-value pairs.
  std::uint32_t size(std::uint32_t i) const;
  std::uint32_t item(std::uint32_t i, std::uint32_t k) const { return children_[nodes_[i].first + k]; }
  std::uint32_t key(std::uint32_t i, std::uint32_t k) const { return children_[nodes_[i].first + 2 * k]; }
  std::uint32_t value(std::uint32_t i, std::uint32_t k) const { return children_[nodes_[i].first + 2 * k + 1]; }

 private:
  friend class YamlTreeBuilder;
  struct Entry {
    std::int64_t pos;
    std::uint32_t first;  // scalar: offset in text_; container: offset in children_
    std::uint32_t count;  // scalar: length; container: number of children (keys and values for maps)
    int line;
    YamlKind kind;
  };
  std::string file_;
  std::vector<Entry> nodes_;
  std::vector<std::uint32_t> children_;
  std::string text_;
  std::uint32_t root_ = npos;
};

// Streams the items of the top-level map's list `key`. Each callback gets the
// tree being built and node indices; an item's nodes are dropped after its call.
using YamlTreePtr = std::shared_ptr<const YamlTree>;
struct YamlStream {
  std::string key;
  std::function<void(const YamlTreePtr&, std::uint32_t key)> on_root_key;  // each top-level key, as it is read
  std::function<void(const YamlTreePtr&, std::uint32_t key, std::uint32_t value)> on_root_value;  // each top-level value, complete
  std::function<void(const YamlTreePtr&, std::uint32_t item, std::uint32_t index)> on_item;  // each item of `key`'s list
  // The text is read again from its start (the fast reader, lib/io/yaml_fast_scanner.hpp,
  // met something outside its subset): forget what the callbacks were given.
  std::function<void()> on_restart;
};

// Parses the first document of `in` (the contents of the tree's file).
// Throws InputError: YAML syntax, duplicate keys, depth, alias expansion.
// A streamed read takes the fast reader first and yaml-cpp's parser for a text
// outside its subset; others take yaml-cpp's parser (the same events).
std::shared_ptr<YamlTree> parse_yaml(const std::string& file, std::istream& in, const YamlStream* stream = nullptr);

}  // namespace eigenhand::io
