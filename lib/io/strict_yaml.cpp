#include "lib/io/strict_yaml.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "lib/io/input_limits.hpp"

namespace eigenhand::io {

namespace {

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// Opens `file` for parse_yaml, refusing folders and files beyond the size cap.
std::ifstream open_yaml(const std::string& file) {
  std::error_code ec;  // a folder opens as a stream and reads as an empty document: say what it is
  if (std::filesystem::is_directory(file, ec)) throw InputError(file, 0, "is a folder, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, 0, "cannot open file");
  const auto bytes = std::filesystem::file_size(file, ec);
  if (!ec && bytes > limits::kMaxYamlFileBytes)
    throw InputError(file, 0, "the file holds " + std::to_string(bytes) + " bytes; at most " +
                                  std::to_string(limits::kMaxYamlFileBytes) + " (256 MiB, the limit) are read (split it)");
  return in;
}

Node root_of(const YamlTreePtr& tree) {
  if (tree->root() == YamlTree::npos || tree->kind(tree->root()) == YamlKind::null)
    throw InputError(tree->file(), 1, "empty document");
  return Node(tree, tree->root(), "");
}

}  // namespace

Node Node::load_file(const std::string& file) {
  std::ifstream in = open_yaml(file);
  return root_of(parse_yaml(file, in));
}

Node Node::load_file(const std::string& file, const Streamed& streamed) {
  std::ifstream in = open_yaml(file);
  YamlStream stream;
  stream.key = streamed.key;
  const std::string item_path = streamed.key + "[";
  if (streamed.on_root_key)
    stream.on_root_key = [&](const YamlTreePtr& t, std::uint32_t key) { streamed.on_root_key(Node(t, key, "")); };
  if (streamed.on_root_value)
    stream.on_root_value = [&](const YamlTreePtr& t, std::uint32_t key, std::uint32_t value) {
      streamed.on_root_value(Node(t, key, ""), Node(t, value, std::string(t->scalar(key))));
    };
  stream.on_item = [&](const YamlTreePtr& t, std::uint32_t item, std::uint32_t index) {
    streamed.on_item(Node(t, item, item_path + std::to_string(index) + "]"), index);
  };
  stream.on_restart = streamed.on_restart;
  return root_of(parse_yaml(file, in, &stream));
}

int Node::line() const { return tree_->line(index_); }

int Node::offset() const { return static_cast<int>(tree_->offset(index_)); }

void Node::fail(const std::string& reason) const {
  throw InputError(file(), line(), (path_.empty() ? std::string() : path_ + ": ") + reason);
}

void Node::expect_map(std::initializer_list<const char*> allowed) const {
  if (!is_map()) fail("expected a map");
  const YamlTree& t = *tree_;
  for (std::uint32_t k = 0; k < t.size(index_); ++k) {
    const std::uint32_t key_node = t.key(index_, k);
    const std::string_view key = t.scalar(key_node);
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      Node(tree_, key_node, path_).fail("unknown key '" + std::string(key) + "' (allowed: " + list + ")");
    }
  }
}

std::optional<Node> Node::find(const std::string& key) const {
  const YamlTree& t = *tree_;
  for (std::uint32_t k = 0; k < t.size(index_); ++k) {
    const std::uint32_t key_node = t.key(index_, k);
    if (t.kind(key_node) == YamlKind::scalar && t.scalar(key_node) == key)
      return Node(tree_, t.value(index_, k), child_path(path_, key));
  }
  return std::nullopt;
}

bool Node::has(const std::string& key) const { return is_map() && find(key).has_value(); }

Node Node::at(const std::string& key) const {
  if (!is_map()) fail("expected a map");
  auto child = find(key);
  if (!child) fail("missing required key '" + key + "'");
  return std::move(*child);
}

std::optional<Node> Node::get(const std::string& key) const {
  if (!is_map()) fail("expected a map");
  return find(key);
}

std::vector<std::pair<std::string, Node>> Node::entries() const {
  if (!is_map()) fail("expected a map");
  const YamlTree& t = *tree_;
  std::vector<std::pair<std::string, Node>> out;
  for (std::uint32_t k = 0; k < t.size(index_); ++k) {
    // (a key given twice is refused when the document is read)
    const std::string key(t.scalar(t.key(index_, k)));
    out.emplace_back(key, Node(tree_, t.value(index_, k), child_path(path_, key)));
  }
  return out;
}

std::vector<Node> Node::items() const {
  if (!is_sequence()) fail("expected a list");
  const YamlTree& t = *tree_;
  std::vector<Node> out;
  out.reserve(t.size(index_));
  for (std::uint32_t i = 0; i < t.size(index_); ++i) out.emplace_back(tree_, t.item(index_, i), path_ + "[" + std::to_string(i) + "]");
  return out;
}

std::size_t Node::item_count() const { return is_sequence() ? tree_->size(index_) : 0; }

std::string Node::as_string() const {
  if (!is_scalar()) fail("expected a string");
  return std::string(tree_->scalar(index_));
}

double Node::as_double() const {
  if (!is_scalar()) fail("expected a number");
  const std::string s(tree_->scalar(index_));
  // strtod, not std::stod: stod throws on underflow, so a subnormal such as
  // 3.335e-321 (which eigenhand's own writers can print, e.g. the mean of
  // fitted postures; fuzz finding 20) was refused although it is a finite
  // number. Underflow gives the subnormal (or 0); overflow gives inf and is
  // refused below.
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end == s.c_str() || static_cast<std::size_t>(end - s.c_str()) != s.size())
    fail("expected a number, got '" + s + "'");
  if (!std::isfinite(v)) fail("expected a finite number, got '" + s + "'");
  return v;
}

int Node::as_int() const {
  if (!is_scalar()) fail("expected an integer");
  const std::string s(tree_->scalar(index_));
  std::size_t used = 0;
  long v = 0;
  try {
    v = std::stol(s, &used);
  } catch (const std::exception&) {
    fail("expected an integer, got '" + s + "'");
  }
  if (used != s.size() || v < -1000000000L || v > 1000000000L) fail("expected an integer, got '" + s + "'");
  return static_cast<int>(v);
}

bool Node::as_bool() const {
  if (!is_scalar()) fail("expected true or false");
  const std::string s(tree_->scalar(index_));
  if (s == "true") return true;
  if (s == "false") return false;
  fail("expected true or false, got '" + s + "'");
}

Eigen::Vector3d Node::as_vector3() const {
  if (!is_sequence() || item_count() != 3) fail("expected a list of 3 numbers");
  const auto xs = items();
  return Eigen::Vector3d(xs[0].as_double(), xs[1].as_double(), xs[2].as_double());
}

double get_double(const Node& map, const std::string& key, double fallback) {
  const auto n = map.get(key);
  return n ? n->as_double() : fallback;
}

std::string get_string(const Node& map, const std::string& key, const std::string& fallback) {
  const auto n = map.get(key);
  return n ? n->as_string() : fallback;
}

}  // namespace eigenhand::io
