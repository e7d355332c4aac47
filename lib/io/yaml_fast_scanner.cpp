#include "lib/io/yaml_fast_scanner.hpp"

#include <yaml-cpp/emitterstyle.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>

#include <string>
#include <vector>

namespace eigenhand::io {
namespace {

[[noreturn]] void unsupported() { throw FastYamlUnsupported{}; }

bool is_key_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.' || c == '/';
}

bool key_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'; }

// Plain scalars that yaml-cpp reads as null: left to yaml-cpp.
bool is_null_word(std::string_view s) { return s == "~" || s == "null" || s == "Null" || s == "NULL"; }

// The first character of a plain scalar this reader takes: a letter, a digit,
// '_', '.', '+', '/', or '-' before a digit or '.'. (YAML's indicators, quotes
// and the rest are left to yaml-cpp.)
bool plain_start(std::string_view s) {
  if (s.empty()) return false;
  const char c = s[0];
  if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '+' || c == '/')
    return true;
  return c == '-' && s.size() > 1 && ((s[1] >= '0' && s[1] <= '9') || s[1] == '.');
}

class Scanner {
 public:
  Scanner(std::string_view text, YAML::EventHandler& h) : text_(text), h_(h) {}

  void run() {
    h_.OnDocumentStart(mark(0));
    std::size_t start = 0;
    while (start < text_.size()) {
      std::size_t end = text_.find('\n', start);
      if (end == std::string_view::npos) end = text_.size();
      line_start_ = start;
      this->line(text_.substr(start, end - start));
      ++line_no_;
      start = end + 1;
    }
    if (pending_value_) unsupported();  // `key:` with nothing under it: a null, left to yaml-cpp
    if (!root_opened_) unsupported();
    while (!stack_.empty()) close();
    h_.OnDocumentEnd();
  }

 private:
  struct Block {
    bool map;
    int indent;
  };

  YAML::Mark mark(std::size_t column) const {
    YAML::Mark m;
    m.pos = static_cast<int>(line_start_ + column);
    m.line = line_no_;
    m.column = static_cast<int>(column);
    return m;
  }

  void close() {
    if (stack_.back().map)
      h_.OnMapEnd();
    else
      h_.OnSequenceEnd();
    stack_.pop_back();
  }

  void open(bool map, int indent, std::size_t column) {
    if (map)
      h_.OnMapStart(mark(column), "?", 0, YAML::EmitterStyle::Block);
    else
      h_.OnSequenceStart(mark(column), "?", 0, YAML::EmitterStyle::Block);
    stack_.push_back({map, indent});
  }

  // `- ` at `c` (or `-` ending the line).
  bool is_item(std::string_view l, std::size_t c) const { return l[c] == '-' && (c + 1 == l.size() || l[c + 1] == ' '); }

  // A block key at `c`: a letter, digit or '_', then key characters, then ':'
  // ending the line or before a space.
  bool is_key(std::string_view l, std::size_t c) const {
    if (c >= l.size() || !key_start(l[c])) return false;
    std::size_t e = c;
    while (e < l.size() && is_key_char(l[e])) ++e;
    return e > c && e < l.size() && l[e] == ':' && (e + 1 == l.size() || l[e + 1] == ' ');
  }

  void line(std::string_view l) {
    for (const char ch : l)
      if (static_cast<unsigned char>(ch) < 0x20 || static_cast<unsigned char>(ch) >= 0x7f) unsupported();  // tabs, CR, non-ASCII
    std::size_t c = 0;
    while (c < l.size() && l[c] == ' ') ++c;
    if (c == l.size() || l[c] == '#') return;  // blank or comment
    if (c == 0 && (l[0] == '%' || l.substr(0, 3) == "---" || l.substr(0, 3) == "...")) unsupported();
    const int indent = static_cast<int>(c);
    if (pending_value_) {  // the block under `key:`
      pending_value_ = false;
      if (is_item(l, c) && indent >= pending_indent_)
        open(false, indent, c);
      else if (indent > pending_indent_ && is_key(l, c))
        open(true, indent, c);
      else
        unsupported();
    } else {
      while (!stack_.empty() && (stack_.back().indent > indent || (!stack_.back().map && stack_.back().indent == indent && !is_item(l, c))))
        close();
      if (stack_.empty()) {
        if (root_opened_ || indent != 0 || !is_key(l, c)) unsupported();
        root_opened_ = true;
        open(true, 0, c);
      }
      if (stack_.back().indent != indent) unsupported();
    }
    if (stack_.back().map) {
      key_value(l, c);
      return;
    }
    if (!is_item(l, c) || c + 1 == l.size()) unsupported();
    std::size_t v = c + 1;
    while (v < l.size() && l[v] == ' ') ++v;
    if (v == l.size() || l[v] == '#') unsupported();
    if (is_key(l, v)) {  // `- key: ...`: a map inside the item
      open(true, static_cast<int>(v), v);
      key_value(l, v);
    } else {
      inline_value(l, v);
    }
  }

  void key_value(std::string_view l, std::size_t c) {
    if (!is_key(l, c)) unsupported();
    std::size_t e = c;
    while (l[e] != ':') ++e;
    h_.OnScalar(mark(c), "?", 0, std::string(l.substr(c, e - c)));
    std::size_t v = e + 1;
    while (v < l.size() && l[v] == ' ') ++v;
    if (v == l.size() || l[v] == '#') {
      pending_value_ = true;
      pending_indent_ = static_cast<int>(c);
      return;
    }
    inline_value(l, v);
  }

  void inline_value(std::string_view l, std::size_t v) {
    if (l[v] == '[' || l[v] == '{') {
      std::size_t e = flow(l, v);
      while (e < l.size() && l[e] == ' ') ++e;
      if (e < l.size() && (l[e] != '#' || l[e - 1] != ' ')) unsupported();
      return;
    }
    // A block plain scalar: to the end of the line or a comment (" #").
    std::size_t e = l.find(" #", v);
    if (e == std::string_view::npos) e = l.size();
    while (e > v && l[e - 1] == ' ') --e;
    const std::string_view s = l.substr(v, e - v);
    if (!plain_start(s) || is_null_word(s) || s.back() == ':' || s.find(": ") != std::string_view::npos) unsupported();
    h_.OnScalar(mark(v), "?", 0, std::string(s));
  }

  // A flow list or map starting at `c` and closing on this line; returns the
  // position after it.
  std::size_t flow(std::string_view l, std::size_t c) {
    const bool map = l[c] == '{';
    const char close_char = map ? '}' : ']';
    if (map)
      h_.OnMapStart(mark(c), "?", 0, YAML::EmitterStyle::Flow);
    else
      h_.OnSequenceStart(mark(c), "?", 0, YAML::EmitterStyle::Flow);
    std::size_t p = skip(l, c + 1);
    if (p < l.size() && l[p] == close_char) {
      if (map) h_.OnMapEnd(); else h_.OnSequenceEnd();
      return p + 1;
    }
    for (;;) {
      if (map) {
        std::size_t e = p;
        while (e < l.size() && is_key_char(l[e])) ++e;
        if (e == p || !key_start(l[p]) || e + 1 >= l.size() || l[e] != ':' || l[e + 1] != ' ') unsupported();
        h_.OnScalar(mark(p), "?", 0, std::string(l.substr(p, e - p)));
        p = skip(l, e + 1);
      }
      p = skip(l, flow_value(l, p));
      if (p >= l.size()) unsupported();  // the flow goes on past the line
      if (l[p] == close_char) break;
      if (l[p] != ',') unsupported();
      p = skip(l, p + 1);
      if (p >= l.size() || l[p] == close_char) unsupported();  // a trailing comma
    }
    if (map) h_.OnMapEnd(); else h_.OnSequenceEnd();
    return p + 1;
  }

  std::size_t flow_value(std::string_view l, std::size_t p) {
    if (p >= l.size()) unsupported();
    if (l[p] == '[' || l[p] == '{') return flow(l, p);
    std::size_t e = p;
    while (e < l.size() && l[e] != ',' && l[e] != ']' && l[e] != '}') {
      const char ch = l[e];
      if (ch == '#' || ch == ':' || ch == '[' || ch == '{' || ch == '"' || ch == '\'' || ch == '&' || ch == '*' || ch == '!') unsupported();
      ++e;
    }
    std::size_t t = e;
    while (t > p && l[t - 1] == ' ') --t;
    const std::string_view s = l.substr(p, t - p);
    if (!plain_start(s) || is_null_word(s)) unsupported();
    h_.OnScalar(mark(p), "?", 0, std::string(s));
    return e;
  }

  static std::size_t skip(std::string_view l, std::size_t p) {
    while (p < l.size() && l[p] == ' ') ++p;
    return p;
  }

  std::string_view text_;
  YAML::EventHandler& h_;
  std::vector<Block> stack_;
  std::size_t line_start_ = 0;
  int line_no_ = 0;
  bool root_opened_ = false;
  bool pending_value_ = false;
  int pending_indent_ = 0;
};

}  // namespace

void scan_fast_yaml(std::string_view text, YAML::EventHandler& handler) { Scanner(text, handler).run(); }

}  // namespace eigenhand::io
