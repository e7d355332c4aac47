#include "lib/io/strict_yaml.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace eigenhand::io {

Node Node::load_file(const std::string& file) {
  std::error_code ec;  // a folder opens as a stream and reads as an empty document: say what it is
  if (std::filesystem::is_directory(file, ec)) throw InputError(file, 0, "is a folder, not a file");
  std::ifstream in(file);
  if (!in) throw InputError(file, 0, "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  try {
    YAML::Node root = YAML::Load(text.str());
    if (!root.IsDefined() || root.IsNull()) throw InputError(file, 1, "empty document");
    return Node(root, file, "");
  } catch (const YAML::ParserException& e) {
    throw InputError(file, e.mark.line + 1, "YAML syntax error: " + e.msg);
  }
}

int Node::line() const {
  const YAML::Mark m = node_.Mark();
  return m.line >= 0 ? m.line + 1 : 0;
}

int Node::offset() const { return node_.Mark().pos; }

void Node::fail(const std::string& reason) const {
  throw InputError(file_, line(), (path_.empty() ? std::string() : path_ + ": ") + reason);
}

void Node::expect_map(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) fail("expected a map");
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      Node(kv.first, file_, path_).fail("unknown key '" + key + "' (allowed: " + list + ")");
    }
  }
}

bool Node::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

Node Node::at(const std::string& key) const {
  if (!node_.IsMap()) fail("expected a map");
  const YAML::Node child = node_[key];
  if (!child.IsDefined()) fail("missing required key '" + key + "'");
  return Node(child, file_, child_path(path_, key));
}

std::optional<Node> Node::get(const std::string& key) const {
  if (!node_.IsMap()) fail("expected a map");
  const YAML::Node child = node_[key];
  if (!child.IsDefined()) return std::nullopt;
  return Node(child, file_, child_path(path_, key));
}

std::vector<std::pair<std::string, Node>> Node::entries() const {
  if (!node_.IsMap()) fail("expected a map");
  std::vector<std::pair<std::string, Node>> out;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    for (const auto& seen : out)
      if (seen.first == key) Node(kv.first, file_, path_).fail("duplicate key '" + key + "'");
    out.emplace_back(key, Node(kv.second, file_, child_path(path_, key)));
  }
  return out;
}

std::vector<Node> Node::items() const {
  if (!node_.IsSequence()) fail("expected a list");
  std::vector<Node> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.emplace_back(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
  return out;
}

std::string Node::as_string() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

double Node::as_double() const {
  if (!node_.IsScalar()) fail("expected a number");
  const std::string s = node_.Scalar();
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
  if (!node_.IsScalar()) fail("expected an integer");
  const std::string s = node_.Scalar();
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
  if (!node_.IsScalar()) fail("expected true or false");
  const std::string s = node_.Scalar();
  if (s == "true") return true;
  if (s == "false") return false;
  fail("expected true or false, got '" + s + "'");
}

Eigen::Vector3d Node::as_vector3() const {
  if (!node_.IsSequence() || node_.size() != 3) fail("expected a list of 3 numbers");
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
