// Strict reading of YAML documents: every node remembers its file and line,
// a map must name each of its keys in the schema (an unknown or misspelt key
// is an error), a key given twice in any map is an error naming both lines,
// and each typed read says which field was wrong and where. Files, nesting
// and aliases are bounded (lib/io/input_limits.hpp, lib/io/yaml_tree.hpp).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lib/io/input_error.hpp"
#include "lib/io/yaml_tree.hpp"

namespace eigenhand::io {

class Node {
 public:
  Node(std::shared_ptr<const YamlTree> tree, std::uint32_t index, std::string path)
      : tree_(std::move(tree)), index_(index), path_(std::move(path)) {}

  // Loads a whole file; a missing file or a YAML syntax error is an InputError.
  static Node load_file(const std::string& file);

  // Loads a file whose top-level map holds a long list under `key` (a pool's
  // `grasps`), handing each item of that list to `on_item` as soon as it is
  // read and dropping it after (only one item is held at a time). The other
  // top-level entries go to `on_root_key` (the key, as it is read) and
  // `on_root_value` (key and value) in file order, so that they can be
  // checked before the items that follow them. Returns the root, where
  // `key`'s list is left empty.
  struct Streamed {
    std::string key;
    std::function<void(const Node& key)> on_root_key;
    std::function<void(const Node& key, const Node& value)> on_root_value;
    std::function<void(const Node& item, std::uint32_t index)> on_item;
    std::function<void()> on_restart;  // the file is read again from its start: forget what was given so far
  };
  static Node load_file(const std::string& file, const Streamed& streamed);

  int line() const;  // 1-based line of this node (0 if unknown)
  int offset() const;  // 0-based character offset of this node in its file (-1 if unknown)
  const std::string& file() const { return tree_->file(); }
  const std::string& path() const { return path_; }  // e.g. grasps[3].contacts[0].normal
  [[noreturn]] void fail(const std::string& reason) const;

  bool is_map() const { return kind() == YamlKind::map; }
  bool is_sequence() const { return kind() == YamlKind::sequence; }
  bool is_scalar() const { return kind() == YamlKind::scalar; }

  // Map access. `expect_map` checks this is a map and that every key is one of `allowed`.
  void expect_map(std::initializer_list<const char*> allowed) const;
  bool has(const std::string& key) const;
  Node at(const std::string& key) const;  // required key
  std::optional<Node> get(const std::string& key) const;
  std::vector<std::pair<std::string, Node>> entries() const;  // map entries in file order

  // Sequence access.
  std::vector<Node> items() const;
  std::size_t item_count() const;  // 0 unless a list

  // Scalars.
  std::string as_string() const;
  double as_double() const;  // finite only
  int as_int() const;
  bool as_bool() const;
  Eigen::Vector3d as_vector3() const;

 private:
  YamlKind kind() const { return tree_->kind(index_); }
  std::optional<Node> find(const std::string& key) const;

  std::shared_ptr<const YamlTree> tree_;
  std::uint32_t index_;
  std::string path_;
};

// Common typed reads of an optional key with a default.
double get_double(const Node& map, const std::string& key, double fallback);
std::string get_string(const Node& map, const std::string& key, const std::string& fallback);

}  // namespace eigenhand::io
