#include "lib/geometry/ply_reader.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>

#include "lib/geometry/mesh_text.hpp"
#include "lib/io/input_error.hpp"
#include "lib/io/number_format.hpp"

namespace eigenhand::geometry {
namespace {

using mesh_text::shown;
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
std::vector<std::string_view> split_words(std::string_view line) { return mesh_text::split_words(line, " \t\r"); }

enum class Type : std::uint8_t { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct TypeName {
  std::string_view name;
  Type type;
};
constexpr TypeName type_names[] = {
    {"char", Type::int8},     {"int8", Type::int8},     {"uchar", Type::uint8},    {"uint8", Type::uint8},
    {"short", Type::int16},   {"int16", Type::int16},   {"ushort", Type::uint16},  {"uint16", Type::uint16},
    {"int", Type::int32},     {"int32", Type::int32},   {"uint", Type::uint32},    {"uint32", Type::uint32},
    {"float", Type::float32}, {"float32", Type::float32}, {"double", Type::float64}, {"float64", Type::float64}};

std::size_t size_of(Type t) {
  switch (t) {
    case Type::int8:
    case Type::uint8: return 1;
    case Type::int16:
    case Type::uint16: return 2;
    case Type::int32:
    case Type::uint32:
    case Type::float32: return 4;
    case Type::float64: return 8;
  }
  return 8;
}

bool is_integer(Type t) { return t != Type::float32 && t != Type::float64; }

// The values an integer type holds.
std::pair<long long, long long> range_of(Type t) {
  switch (t) {
    case Type::int8: return {-128, 127};
    case Type::uint8: return {0, 255};
    case Type::int16: return {-32768, 32767};
    case Type::uint16: return {0, 65535};
    case Type::int32: return {std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max()};
    case Type::uint32: return {0, std::numeric_limits<std::uint32_t>::max()};
    default: return {0, 0};
  }
}

enum class Role : std::uint8_t { ignored, x, y, z, corners };

struct Property {
  std::string name, type_name, count_type_name;  // the type names as the header spells them
  bool list = false;
  Type count_type = Type::uint8, type = Type::float32;
  Role role = Role::ignored;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  int line = 0;
  std::vector<Property> properties;
};

enum class Format { ascii, binary_little_endian, binary_big_endian };

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  PlyPolygons read() {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw io::InputError(path_, 0, "cannot read mesh: cannot open file");
    std::stringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw io::InputError(path_, 0, "cannot read mesh: read error");
    text_ = buffer.str();
    header();
    body();
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& reason) const { throw io::InputError(path_, line_, reason); }

  Type type_of(std::string_view name) const {
    for (const TypeName& t : type_names)
      if (t.name == name) return t.type;
    fail("property: unknown type '" + shown(name) +
         "' (char, uchar, short, ushort, int, uint, float, double, or int8, uint8, ..., float32, float64)");
  }

  // ---- header ----

  void header() {
    std::size_t at = 0;
    int line_no = 0;
    bool format_seen = false;
    for (;;) {
      if (at >= text_.size()) {
        line_ = 0;
        if (line_no == 0) fail("ply: empty file (a PLY file starts with the line 'ply')");
        fail("end_header: missing (the header runs to the end of the file)");
      }
      std::size_t end = text_.find('\n', at);
      if (end == std::string::npos) end = text_.size();
      std::string_view line(text_.data() + at, end - at);
      at = std::min(end + 1, text_.size());
      line_ = ++line_no;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      if (line_no == 1) {
        if (line != "ply") fail("ply: the first line must be 'ply', got '" + shown(line) + "'");
        continue;
      }
      const std::vector<std::string_view> w = split_words(line);
      if (w.empty()) continue;
      const std::string_view key = w[0];
      if (key == "comment" || key == "obj_info") continue;
      if (key == "format") {
        if (format_seen) fail("format: a second format line");
        format(w);
        format_seen = true;
        continue;
      }
      if (key != "element" && key != "property" && key != "end_header")
        fail("unknown header keyword '" + shown(key) + "' (format, comment, obj_info, element, property, end_header)");
      if (!format_seen) fail(std::string(key) + ": before the format line");
      if (key == "element") {
        close_element();
        element(w);
      } else if (key == "property") {
        property(w, line);
      } else {
        if (w.size() != 1) fail("end_header: unexpected '" + shown(w[1]) + "' after it");
        close_element();
        body_start_ = at;
        body_line_ = line_no + 1;
        break;
      }
    }
    check_counts();
  }

  void format(const std::vector<std::string_view>& w) {
    if (w.size() != 3) fail("format: expected 'format ascii 1.0', 'format binary_little_endian 1.0' or 'format binary_big_endian 1.0'");
    if (w[1] == "ascii") {
      format_ = Format::ascii;
    } else if (w[1] == "binary_little_endian") {
      format_ = Format::binary_little_endian;
    } else if (w[1] == "binary_big_endian") {
      format_ = Format::binary_big_endian;
    } else {
      fail("format: unknown format '" + shown(w[1]) + "' (ascii, binary_little_endian or binary_big_endian)");
    }
    if (w[2] != "1.0") fail("format: version '" + shown(w[2]) + "' is not supported (1.0 only)");
  }

  void element(const std::vector<std::string_view>& w) {
    if (w.size() != 3) fail("element: expected 'element NAME COUNT', got " + std::to_string(w.size() - 1) + " word(s) after 'element'");
    const std::string name(w[1]);
    std::uint64_t count = 0;
    const auto [end, ec] = std::from_chars(w[2].data(), w[2].data() + w[2].size(), count);
    if (ec == std::errc::result_out_of_range)
      fail("element " + shown(name) + ": count " + shown(w[2]) + " is more than the file can hold");
    if (ec != std::errc() || end != w[2].data() + w[2].size())
      fail("element " + shown(name) + ": count '" + shown(w[2]) + "' is not a non-negative integer");
    for (const Element& e : elements_)
      if ((name == "vertex" || name == "face") && e.name == name) fail("element: a second '" + name + "' element");
    elements_.push_back(Element{name, count, line_, {}});
    open_ = true;
  }

  void property(const std::vector<std::string_view>& w, std::string_view line) {
    if (elements_.empty()) fail("property: before any element");
    Element& e = elements_.back();
    Property p;
    if (w.size() == 3 && w[1] != "list") {
      p.type = type_of(w[1]);
      p.type_name = w[1];
      p.name = w[2];
    } else if (w.size() == 5 && w[1] == "list") {
      p.list = true;
      p.count_type = type_of(w[2]);
      p.count_type_name = w[2];
      if (!is_integer(p.count_type)) fail("property list: the count type '" + shown(w[2]) + "' is not an integer type");
      p.type = type_of(w[3]);
      p.type_name = w[3];
      p.name = w[4];
    } else {
      fail("property: expected 'property TYPE NAME' or 'property list COUNTTYPE ITEMTYPE NAME', got '" + shown(line) + "'");
    }
    for (const Property& q : e.properties)
      if (q.name == p.name) fail("property: a second '" + shown(p.name) + "' in element '" + shown(e.name) + "'");
    if (e.name == "vertex" && (p.name == "x" || p.name == "y" || p.name == "z")) {
      if (p.list) fail("property: vertex " + p.name + " is a list (a coordinate is one number)");
      p.role = p.name == "x" ? Role::x : p.name == "y" ? Role::y : Role::z;
    }
    if (e.name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index")) {
      if (!p.list) fail("property: face " + p.name + " is not a list (property list COUNTTYPE INDEXTYPE " + p.name + ")");
      if (!is_integer(p.type)) fail("property: face " + p.name + " of type '" + p.type_name + "' (vertex indices are integers)");
      for (const Property& q : e.properties)
        if (q.role == Role::corners) fail("property: face has both " + q.name + " and " + p.name);
      p.role = Role::corners;
    }
    e.properties.push_back(std::move(p));
  }

  // The element just declared is complete: does it have what it needs?
  void close_element() {
    if (!open_) return;
    open_ = false;
    const Element& e = elements_.back();
    const int line = line_;
    line_ = e.line;
    const auto has = [&](Role r) {
      return std::any_of(e.properties.begin(), e.properties.end(), [r](const Property& p) { return p.role == r; });
    };
    if (e.name == "vertex")
      for (const auto& [role, axis] : {std::pair{Role::x, "x"}, std::pair{Role::y, "y"}, std::pair{Role::z, "z"}})
        if (!has(role)) fail(std::string("element vertex: no property ") + axis + " (a vertex needs x, y and z)");
    if (e.name == "face" && !has(Role::corners))
      fail("element face: no property list vertex_indices (or vertex_index)");
    if (e.properties.empty() && e.count > 0)
      fail("element " + shown(e.name) + ": " + std::to_string(e.count) + " records without properties");
    line_ = line;
  }

  // Each record takes at least two bytes a value in ASCII (a digit and a
  // space or line end; the last line may lack its end) and its scalars' and
  // list counts' sizes in binary: counts larger than the rest of the file can
  // hold are refused before anything is allocated for them.
  void check_counts() {
    const std::uint64_t after_header = text_.size() - body_start_;
    const std::uint64_t room = after_header + (format_ == Format::ascii ? 1 : 0);
    std::uint64_t taken = 0;  // at least, by the elements before
    for (const Element& e : elements_) {
      std::uint64_t per_record = 0;
      for (const Property& p : e.properties) per_record += format_ == Format::ascii ? 2 : size_of(p.list ? p.count_type : p.type);
      if (per_record == 0) continue;  // no properties, no records (close_element)
      const std::uint64_t left = room - taken;
      if (e.count > left / per_record) {
        line_ = e.line;
        fail("element " + shown(e.name) + ": " + std::to_string(e.count) + " records of at least " + std::to_string(per_record) +
             " bytes each do not fit in the rest of the file (" + std::to_string(after_header) + " bytes after the header" +
             (taken > 0 ? ", at least " + std::to_string(std::min(taken, after_header)) + " of them taken by the elements before" : std::string()) +
             ")");
      }
      taken += e.count * per_record;
      if (e.name == "vertex") {
        if (e.count > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
          line_ = e.line;
          fail("element vertex: more than " + std::to_string(std::numeric_limits<int>::max()) + " vertices");
        }
        vertex_count_ = static_cast<long long>(e.count);
      }
    }
  }

  // ---- body ----

  // Where a value stands, for messages: "face 2: vertex_indices: corner 3".
  struct Where {
    const Element* element;
    std::uint64_t record;
    const Property* property;  // null: the record as a whole
    long long item = -1;       // list item, 0-based; -1: the property (scalar or list count)
  };
  static std::string where(const Where& w) {
    std::string s = shown(w.element->name) + " " + std::to_string(w.record);
    if (!w.property) return s;
    s += ": " + shown(w.property->name);
    if (w.item >= 0) s += (w.property->role == Role::corners ? ": corner " : ": item ") + std::to_string(w.item + 1);
    return s;
  }

  void body() {
    ascii_ = format_ == Format::ascii;
    swap_ = (format_ == Format::binary_little_endian) != (std::endian::native == std::endian::little);
    pos_ = body_start_;
    body_line_no_ = body_line_ - 1;
    line_ = ascii_ ? body_line_ : 0;
    out_.face_start.assign(1, 0);
    const Element* last = nullptr;  // the last element with records
    for (const Element& e : elements_) {
      if (e.name == "vertex") out_.vertices.reserve(static_cast<std::size_t>(e.count));
      if (e.name == "face") out_.face_start.reserve(static_cast<std::size_t>(e.count) + 1);
      for (std::uint64_t r = 0; r < e.count; ++r) record(e, r);
      if (e.count > 0) last = &e;
    }
    // Nothing may follow the last record.
    const std::string after = last ? " after the last record (" + shown(last->name) + " " + std::to_string(last->count - 1) + ")" : " after the header";
    if (ascii_) {
      if (next_line()) fail("trailing data: '" + shown(line_text()) + "'" + after);
    } else if (pos_ < text_.size()) {
      fail("trailing data: " + std::to_string(text_.size() - pos_) + " byte(s)" + after);
    }
  }

  void record(const Element& e, std::uint64_t r) {
    const Where rec{&e, r, nullptr};
    if (ascii_ ? !next_line() : pos_ >= text_.size())
      fail(where(rec) + ": truncated: the file ends after " + std::to_string(r) + " of " + std::to_string(e.count) + " " + shown(e.name) + " records");
    double c[3] = {0, 0, 0};
    for (const Property& p : e.properties) {
      const Where at{&e, r, &p};
      if (!p.list) {
        const double v = value(p.type, at);
        if (p.role == Role::x || p.role == Role::y || p.role == Role::z)
          c[static_cast<int>(p.role) - static_cast<int>(Role::x)] = coordinate(v, at);
        continue;
      }
      const double count = value(p.count_type, at);
      if (count < 0) fail(where(at) + ": negative list length " + std::to_string(static_cast<long long>(count)));
      const auto n = static_cast<std::uint64_t>(count);
      if (p.role == Role::corners && n < 3) fail(where(at) + ": a face needs at least 3 corners, got " + std::to_string(n));
      if (!ascii_ && n > (text_.size() - pos_) / size_of(p.type))
        fail(where(at) + ": truncated: " + std::to_string(n) + " items of " + std::to_string(size_of(p.type)) +
             " bytes, the file has " + std::to_string(text_.size() - pos_) + " left");
      for (std::uint64_t k = 0; k < n; ++k) {
        const Where item{&e, r, &p, static_cast<long long>(k)};
        const double v = value(p.type, item, n);
        if (p.role != Role::corners) continue;
        if (v < 0 || v >= static_cast<double>(vertex_count_))
          fail(where(item) + ": vertex index " + std::to_string(static_cast<long long>(v)) + " is out of range (the file has " +
               std::to_string(vertex_count_) + " vertices)");
        out_.corners.push_back(static_cast<int>(v));
      }
      if (p.role == Role::corners) out_.face_start.push_back(out_.corners.size());
    }
    if (ascii_) {
      const std::string_view extra = token();
      if (!extra.empty())
        fail(where(rec) + ": '" + shown(extra) + "' after the last property (" + shown(e.properties.back().name) + ")");
      pos_ = std::min(line_end_ + 1, text_.size());
    }
    if (e.name == "vertex") out_.vertices.emplace_back(c[0], c[1], c[2]);
  }

  // A vertex coordinate, as float (what assimp keeps).
  double coordinate(double v, const Where& at) const {
    if (std::isfinite(v) && std::fabs(v) <= static_cast<double>(std::numeric_limits<float>::max()))
      return static_cast<double>(static_cast<float>(v));
    std::string text;
    if (ascii_) {
      text = " '" + shown(token_) + "'";
    } else {
      text = " = " + io::format_significant(v, 6);
    }
    if (!std::isfinite(v)) fail(where(at) + text + " is not a finite number");
    fail(where(at) + text + " is out of range (beyond single precision)");
  }

  // The next value of type t: integers exactly, floats widened to double.
  // `items` is the length of the list an item belongs to (for messages).
  double value(Type t, const Where& at, std::uint64_t items = 0) {
    return ascii_ ? ascii_value(t, at, items) : binary_value(t, at);
  }

  double binary_value(Type t, const Where& at) {
    const std::size_t n = size_of(t);
    if (text_.size() - pos_ < n) fail(where(at) + ": truncated: the file ends inside the record");
    unsigned char b[8];
    std::memcpy(b, text_.data() + pos_, n);
    pos_ += n;
    if (swap_) std::reverse(b, b + n);
    switch (t) {
      case Type::int8: return static_cast<double>(static_cast<std::int8_t>(b[0]));
      case Type::uint8: return static_cast<double>(b[0]);
      case Type::int16: return static_cast<double>(load<std::int16_t>(b));
      case Type::uint16: return static_cast<double>(load<std::uint16_t>(b));
      case Type::int32: return static_cast<double>(load<std::int32_t>(b));
      case Type::uint32: return static_cast<double>(load<std::uint32_t>(b));
      case Type::float32: return static_cast<double>(load<float>(b));
      case Type::float64: return load<double>(b);
    }
    return 0;
  }
  template <class T>
  static T load(const unsigned char* b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return v;
  }

  double ascii_value(Type t, const Where& at, std::uint64_t items) {
    token_ = token();
    if (token_.empty()) {
      if (at.item >= 0)
        fail(where({at.element, at.record, at.property}) + ": the line ends after " + std::to_string(at.item) + " of " +
             std::to_string(items) + (at.property->role == Role::corners ? " corners" : " items"));
      fail(where({at.element, at.record, nullptr}) + ": the line ends before " + shown(at.property->name));
    }
    std::string_view s = token_;
    if (s.size() > 1 && s[0] == '+') s.remove_prefix(1);  // from_chars takes no '+'
    const char* const b = s.data();
    const char* const e = s.data() + s.size();
    if (is_integer(t)) {
      long long v = 0;
      const auto [end, ec] = std::from_chars(b, e, v);
      const auto [lo, hi] = range_of(t);
      if (ec == std::errc::result_out_of_range || (ec == std::errc() && end == e && (v < lo || v > hi)))
        fail(where(at) + " '" + shown(token_) + "' is out of range for " + (at.item >= 0 || !at.property->list ? at.property->type_name : at.property->count_type_name) +
             " (" + std::to_string(lo) + " to " + std::to_string(hi) + ")");
      if (ec != std::errc() || end != e) fail(where(at) + " '" + shown(token_) + "' is not an integer");
      return static_cast<double>(v);
    }
    if (t == Type::float32) {
      float v = 0;
      const auto [end, ec] = std::from_chars(b, e, v);
      if (ec == std::errc::result_out_of_range) fail(where(at) + " '" + shown(token_) + "' is out of range (beyond single precision)");
      if (ec != std::errc() || end != e) fail(where(at) + " '" + shown(token_) + "' is not a number");
      return static_cast<double>(v);
    }
    double v = 0;
    const auto [end, ec] = std::from_chars(b, e, v);
    if (ec == std::errc::result_out_of_range) fail(where(at) + " '" + shown(token_) + "' is out of range (beyond double precision)");
    if (ec != std::errc() || end != e) fail(where(at) + " '" + shown(token_) + "' is not a number");
    return v;
  }

  // ASCII: moves to the next line that is not blank (true), or to the end of
  // the file (false); line_ is its number.
  bool next_line() {
    while (pos_ < text_.size()) {
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string::npos) end = text_.size();
      line_ = ++body_line_no_;
      std::size_t i = pos_;
      while (i < end && is_blank(text_[i])) ++i;
      if (i < end) {
        pos_ = i;
        line_end_ = end;
        return true;
      }
      pos_ = std::min(end + 1, text_.size());
    }
    return false;
  }
  std::string_view line_text() const { return std::string_view(text_).substr(pos_, line_end_ - pos_); }
  // ASCII: the next word on the current line ("" at its end).
  std::string_view token() {
    while (pos_ < line_end_ && is_blank(text_[pos_])) ++pos_;
    const std::size_t start = pos_;
    while (pos_ < line_end_ && !is_blank(text_[pos_])) ++pos_;
    return std::string_view(text_).substr(start, pos_ - start);
  }

  std::string path_;
  std::string text_;
  int line_ = 0;
  Format format_ = Format::ascii;
  std::vector<Element> elements_;
  bool open_ = false;  // the last element may still get properties
  std::size_t body_start_ = 0;
  int body_line_ = 0;       // line of the first body byte (ASCII)
  long long vertex_count_ = 0;
  // body
  bool ascii_ = true, swap_ = false;
  std::size_t pos_ = 0, line_end_ = 0;
  int body_line_no_ = 0;
  std::string_view token_;  // ASCII: the value last read
  PlyPolygons out_;
};

}  // namespace

PlyPolygons read_ply(const std::string& path) { return Reader(path).read(); }

}  // namespace eigenhand::geometry
