// Strict reading of YAML documents: every node remembers its file and line,
// a map must name each of its keys in the schema (an unknown or misspelt key
// is an error), and each typed read says which field was wrong and where.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "lib/io/input_error.hpp"

namespace eigenhand::io {

class Node {
 public:
  Node(YAML::Node node, std::string file, std::string path) : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  // Loads a whole file; a missing file or a YAML syntax error is an InputError.
  static Node load_file(const std::string& file);

  int line() const;  // 1-based line of this node (0 if unknown)
  int offset() const;  // 0-based character offset of this node in its file (-1 if unknown)
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }  // e.g. grasps[3].contacts[0].normal
  [[noreturn]] void fail(const std::string& reason) const;

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }

  // Map access. `expect_map` checks this is a map and that every key is one of `allowed`.
  void expect_map(std::initializer_list<const char*> allowed) const;
  bool has(const std::string& key) const;
  Node at(const std::string& key) const;  // required key
  std::optional<Node> get(const std::string& key) const;
  std::vector<std::pair<std::string, Node>> entries() const;  // map entries in file order

  // Sequence access.
  std::vector<Node> items() const;

  // Scalars.
  std::string as_string() const;
  double as_double() const;  // finite only
  int as_int() const;
  bool as_bool() const;
  Eigen::Vector3d as_vector3() const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

// Common typed reads of an optional key with a default.
double get_double(const Node& map, const std::string& key, double fallback);
std::string get_string(const Node& map, const std::string& key, const std::string& fallback);

}  // namespace eigenhand::io
