#include "lib/io/yaml_tree.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <unordered_map>

#include "lib/io/input_error.hpp"
#include "lib/io/input_limits.hpp"
#include "lib/io/yaml_fast_scanner.hpp"

namespace eigenhand::io {

std::string_view YamlTree::scalar(std::uint32_t i) const {
  const Entry& e = nodes_[i];
  if (e.kind != YamlKind::scalar) return {};
  return std::string_view(text_).substr(e.first, e.count);
}

std::uint32_t YamlTree::size(std::uint32_t i) const {
  const Entry& e = nodes_[i];
  if (e.kind == YamlKind::map) return e.count / 2;
  if (e.kind == YamlKind::sequence) return e.count;
  return 0;
}

// Builds a YamlTree from parser events. Open containers sit on a stack; the
// children of each wait in `pending_` until it closes, then move into
// children_ contiguously.
class YamlTreeBuilder : public YAML::EventHandler {
 public:
  YamlTreeBuilder(std::shared_ptr<YamlTree> tree, const YamlStream* stream) : tree_(tree), view_(tree), stream_(stream) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    begin_node();
    const std::uint32_t i = add_entry(YamlKind::null, mark, 0, 0);
    finish_node(i, 1, anchor, mark);
  }

  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string& value) override {
    begin_node();
    auto& t = *tree_;
    if (t.text_.size() + value.size() > 0xffffffffull) fail(mark, "the document's text exceeds 4 GiB");
    const auto at = static_cast<std::uint32_t>(t.text_.size());
    t.text_ += value;
    const std::uint32_t i = add_entry(YamlKind::scalar, mark, at, static_cast<std::uint32_t>(value.size()));
    finish_node(i, 1, anchor, mark);
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    begin_node();
    if (anchor == 0 || anchor > anchors_.size()) fail(mark, "alias to an unknown anchor");
    const Anchor& a = anchors_[anchor - 1];
    const std::string name = "*" + a.name;
    if (a.node == YamlTree::npos) fail(mark, "alias '" + name + "' names a node that contains it (a cycle)");
    alias_nodes_ += a.expanded;
    if (alias_nodes_ > limits::kMaxAliasNodes)
      fail(mark, "alias '" + name + "': aliases would repeat more than " + std::to_string(limits::kMaxAliasNodes) +
                     " nodes (the limit; write the repeated parts out instead)");
    add_child(a.node, a.expanded, mark);
  }

  void OnAnchor(const YAML::Mark&, const std::string& name) override {
    anchor_names_.push_back(name);
    item_has_anchor_ = true;  // (only read while a streamed item is open)
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(YamlKind::sequence, mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(YamlKind::map, mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    std::uint32_t node;
    std::size_t pending_start;
    std::uint64_t expanded = 1;  // this node and everything under it, aliases expanded
    YAML::anchor_t anchor = 0;
    YAML::Mark mark;
    bool streamed = false;  // the list whose items go to stream_->on_item
    std::uint32_t streamed_count = 0;
    std::unique_ptr<std::unordered_map<std::string, int>> keys;  // maps with many keys: key -> line
  };
  struct Anchor {
    std::string name;
    std::uint32_t node = YamlTree::npos;  // npos while the anchored node is still open
    std::uint64_t expanded = 0;
  };
  // Where the tree stood when the current item of the streamed list began.
  struct ItemStart {
    std::size_t nodes = 0, children = 0, text = 0;
  };

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& reason) const {
    throw InputError(tree_->file(), mark.line >= 0 ? mark.line + 1 : 0, reason);
  }

  std::uint32_t add_entry(YamlKind kind, const YAML::Mark& mark, std::uint32_t first, std::uint32_t count) {
    auto& nodes = tree_->nodes_;
    if (nodes.size() >= YamlTree::npos - 1) fail(mark, "the document has too many nodes");
    nodes.push_back({static_cast<std::int64_t>(mark.pos), first, count, mark.line >= 0 ? mark.line + 1 : 0, kind});
    return static_cast<std::uint32_t>(nodes.size() - 1);
  }

  // Called at the start of every node: remembers where an item of the
  // streamed list begins, so that it can be dropped once read.
  void begin_node() {
    if (!stack_.empty() && stack_.back().streamed)
      item_start_ = {tree_->nodes_.size(), tree_->children_.size(), tree_->text_.size()};
  }

  // The anchor a node defines, now that it is complete.
  void register_anchor(YAML::anchor_t anchor, std::uint32_t node, std::uint64_t expanded) {
    if (anchor == 0) return;
    if (anchors_.size() < anchor) anchors_.resize(anchor);
    Anchor& a = anchors_[anchor - 1];
    if (anchor <= anchor_names_.size()) a.name = anchor_names_[anchor - 1];
    a.node = node;
    a.expanded = expanded;
  }

  void finish_node(std::uint32_t node, std::uint64_t expanded, YAML::anchor_t anchor, const YAML::Mark& mark) {
    register_anchor(anchor, node, expanded);
    add_child(node, expanded, mark);
  }

  void open(YamlKind kind, const YAML::Mark& mark, YAML::anchor_t anchor) {
    begin_node();
    if (stack_.size() >= static_cast<std::size_t>(limits::kMaxNestingDepth))
      fail(mark, "maps and lists nest deeper than " + std::to_string(limits::kMaxNestingDepth) + " levels (the limit)");
    if (anchor != 0) {  // an alias inside the node to the node itself is a cycle
      if (anchors_.size() < anchor) anchors_.resize(anchor);
      anchors_[anchor - 1] = Anchor{anchor <= anchor_names_.size() ? anchor_names_[anchor - 1] : std::string(), YamlTree::npos, 0};
    }
    Frame f;
    f.node = add_entry(kind, mark, 0, 0);
    f.pending_start = pending_.size();
    f.anchor = anchor;
    f.mark = mark;
    // The streamed list: the value of `stream_->key` in the top-level map.
    f.streamed = stream_ && kind == YamlKind::sequence && stack_.size() == 1 && stack_[0].streamed_count % 2 == 1 &&
                 current_root_key_ == stream_->key;
    if (f.streamed) item_has_anchor_ = false;
    stack_.push_back(std::move(f));
  }

  void close() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    auto& t = *tree_;
    const std::size_t n = pending_.size() - f.pending_start;
    if (t.children_.size() + n > 0xffffffffull) fail(f.mark, "the document has too many nodes");
    auto& e = t.nodes_[f.node];
    e.first = static_cast<std::uint32_t>(t.children_.size());
    e.count = static_cast<std::uint32_t>(n);
    t.children_.insert(t.children_.end(), pending_.begin() + static_cast<std::ptrdiff_t>(f.pending_start), pending_.end());
    pending_.resize(f.pending_start);
    finish_node(f.node, f.expanded, f.anchor, f.mark);
  }

  void add_child(std::uint32_t node, std::uint64_t expanded, const YAML::Mark& mark) {
    auto& t = *tree_;
    if (stack_.empty()) {  // the document's root
      if (t.root_ == YamlTree::npos) t.root_ = node;
      return;
    }
    Frame& f = stack_.back();
    f.expanded += expanded;
    if (f.streamed) {
      stream_->on_item(view_, node, f.streamed_count++);
      // Drop the item unless it defined an anchor (a later alias may name it).
      if (!item_has_anchor_) {
        t.nodes_.resize(item_start_.nodes);
        t.children_.resize(item_start_.children);
        t.text_.resize(item_start_.text);
      }
      item_has_anchor_ = false;  // an anchor on the next item comes before its first node
      return;
    }
    const bool is_key = t.nodes_[f.node].kind == YamlKind::map && (pending_.size() - f.pending_start) % 2 == 0;
    if (is_key) check_duplicate(f, node, mark);
    pending_.push_back(node);
    if (stack_.size() == 1 && stream_ && t.nodes_[f.node].kind == YamlKind::map) {
      ++f.streamed_count;  // counts the top-level map's keys and values
      if (is_key) {
        current_root_key_ = std::string(t.scalar(node));
        current_root_key_node_ = node;
        if (stream_->on_root_key) stream_->on_root_key(view_, node);
      } else if (stream_->on_root_value) {
        stream_->on_root_value(view_, current_root_key_node_, node);
      }
    }
  }

  // A key the open map already holds: an error naming both lines.
  void check_duplicate(Frame& f, std::uint32_t key, const YAML::Mark& mark) {
    const auto& t = *tree_;
    if (t.kind(key) != YamlKind::scalar) return;  // the schemas take scalar keys only (expect_map says so)
    const std::string_view k = t.scalar(key);
    const int line = mark.line >= 0 ? mark.line + 1 : 0;
    const std::size_t keys = (pending_.size() - f.pending_start) / 2;
    auto refuse = [&](int first) {
      fail(mark, "duplicate key '" + std::string(k) + "' (first at line " + std::to_string(first) + ")");
    };
    if (keys < 16) {  // small maps: a linear scan
      for (std::size_t p = f.pending_start; p < pending_.size(); p += 2)
        if (t.kind(pending_[p]) == YamlKind::scalar && t.scalar(pending_[p]) == k) refuse(t.line(pending_[p]));
      return;
    }
    if (!f.keys) {
      f.keys = std::make_unique<std::unordered_map<std::string, int>>();
      for (std::size_t p = f.pending_start; p < pending_.size(); p += 2)
        if (t.kind(pending_[p]) == YamlKind::scalar) f.keys->emplace(std::string(t.scalar(pending_[p])), t.line(pending_[p]));
    }
    const auto [it, inserted] = f.keys->emplace(std::string(k), line);
    if (!inserted) refuse(it->second);
  }

  std::shared_ptr<YamlTree> tree_;
  YamlTreePtr view_;  // the same tree, as the callbacks see it
  const YamlStream* stream_;
  std::vector<Frame> stack_;
  std::vector<std::uint32_t> pending_;
  std::vector<std::string> anchor_names_;  // by anchor id - 1, in the order the parser numbers them
  std::vector<Anchor> anchors_;
  std::uint64_t alias_nodes_ = 0;
  std::string current_root_key_;
  std::uint32_t current_root_key_node_ = YamlTree::npos;
  ItemStart item_start_;
  bool item_has_anchor_ = false;
};

namespace {

// An istream over text held in memory (no copy).
class TextBuffer : public std::streambuf {
 public:
  explicit TextBuffer(std::string& text) { setg(text.data(), text.data(), text.data() + text.size()); }
};

std::shared_ptr<YamlTree> parse_with_yaml_cpp(const std::string& file, std::istream& in, const YamlStream* stream) {
  auto tree = std::make_shared<YamlTree>(file);
  YamlTreeBuilder builder(tree, stream);
  try {
    YAML::Parser parser(in);
    parser.HandleNextDocument(builder);  // the first document only, as YAML::Load
  } catch (const YAML::ParserException& e) {
    throw InputError(file, e.mark.line + 1, "YAML syntax error: " + e.msg);
  }
  return tree;
}

}  // namespace

std::shared_ptr<YamlTree> parse_yaml(const std::string& file, std::istream& in, const YamlStream* stream) {
  if (!stream) return parse_with_yaml_cpp(file, in, stream);
  std::string text;
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size >= 0) {
    in.seekg(0, std::ios::beg);
    text.resize(static_cast<std::size_t>(size));
    in.read(text.data(), size);
    text.resize(static_cast<std::size_t>(in.gcount()));
  } else {  // not seekable (a pipe): read to the end, within the size cap
    in.clear();
    char chunk[65536];
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
      text.append(chunk, static_cast<std::size_t>(in.gcount()));
      if (text.size() > limits::kMaxYamlFileBytes)
        throw InputError(file, 0, "the file holds more than " + std::to_string(limits::kMaxYamlFileBytes) +
                                      " bytes (256 MiB, the limit; split it)");
    }
  }
  try {
    auto tree = std::make_shared<YamlTree>(file);
    YamlTreeBuilder builder(tree, stream);
    scan_fast_yaml(text, builder);
    return tree;
  } catch (const FastYamlUnsupported&) {
    if (stream->on_restart) stream->on_restart();
  }
  TextBuffer buffer(text);
  std::istream again(&buffer);
  return parse_with_yaml_cpp(file, again, stream);
}

}  // namespace eigenhand::io
