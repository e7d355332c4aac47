#include "lib/geometry/obj_reader.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string_view>

#include "lib/geometry/mesh_text.hpp"
#include "lib/io/input_error.hpp"

namespace eigenhand::geometry {
namespace {

using mesh_text::shown;
std::vector<std::string_view> split_words(std::string_view line) { return mesh_text::split_words(line, " \t"); }

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  ObjPolygons read() {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw io::InputError(path_, 0, "cannot read mesh: cannot open file");
    std::stringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw io::InputError(path_, 0, "cannot read mesh: read error");
    const std::string text = buffer.str();

    std::string logical;  // a line with its continuations joined
    int first_line = 0;
    std::size_t at = 0;
    int line_no = 0;
    while (at < text.size()) {
      std::size_t end = text.find('\n', at);
      if (end == std::string::npos) end = text.size();
      std::string_view line(text.data() + at, end - at);
      at = end + 1;
      ++line_no;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      if (logical.empty()) first_line = line_no;
      if (!line.empty() && line.back() == '\\') {  // continues on the next line
        logical.append(line.substr(0, line.size() - 1));
        logical += ' ';
        continue;
      }
      logical.append(line);
      line_ = first_line;
      statement(logical);
      logical.clear();
    }
    if (!logical.empty()) {
      line_ = first_line;
      statement(logical);
    }
    finish();
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& reason) const { throw io::InputError(path_, line_, reason); }

  void statement(std::string_view line) {
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    const std::vector<std::string_view> w = split_words(line);
    if (w.empty()) return;
    const std::string_view key = w[0];
    if (key == "v") return vertex(w);
    if (key == "f" || key == "fo") return face(w);
    if (key == "vt") return counted(w, 1, 3, "texture coordinate (u [v [w]])", &texture_count_);
    if (key == "vn") return counted(w, 3, 3, "normal (i j k)", &normal_count_);
    if (key == "vp") return counted(w, 1, 3, "parameter-space vertex (u [v [w]])", nullptr);
    static const std::set<std::string_view> ignored = {"l",   "p",       "o",        "g",     "s",         "mg",
                                                       "mtllib", "usemtl", "usemap", "maplib", "lod",    "bevel",
                                                       "c_interp", "d_interp", "shadow_obj", "trace_obj", "call", "csh"};
    if (ignored.count(key)) return;
    static const std::set<std::string_view> free_form = {"cstype", "deg", "bmat", "step",  "curv", "curv2", "surf",
                                                         "parm",   "trim", "hole", "scrv", "sp",   "end",   "con", "ctech", "stech"};
    if (free_form.count(key))
      fail(std::string(key) + ": free-form curves and surfaces are not supported (export the object as polygons)");
    fail("unknown statement '" + shown(key) + "'");
  }

  // A number of a v, vt, vn or vp line, as float (what assimp keeps).
  float number(std::string_view s, const std::string& field) const {
    std::string_view t = s;
    if (t.size() > 1 && t[0] == '+') t.remove_prefix(1);  // from_chars takes no '+'
    float v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec == std::errc::result_out_of_range) fail(field + " '" + shown(s) + "' is out of range (beyond single precision)");
    if (ec != std::errc() || end != t.data() + t.size()) fail(field + " '" + shown(s) + "' is not a number");
    if (!std::isfinite(v)) fail(field + " '" + shown(s) + "' is not a finite number");
    return v;
  }

  void vertex(const std::vector<std::string_view>& w) {
    const std::size_t n = w.size() - 1;
    if (n != 3 && n != 4 && n != 6)
      fail("v: expected x y z, x y z w or x y z r g b, got " + std::to_string(n) + " number(s)");
    static const char* const names[] = {"x", "y", "z", "w", "r", "g", "b"};
    float c[6];
    for (std::size_t i = 0; i < n; ++i) c[i] = number(w[i + 1], std::string("v: ") + (n == 6 && i >= 3 ? names[i + 1] : names[i]));
    if (n == 4) {
      if (c[3] == 0) fail("v: w is 0 (homogeneous coordinates x/w, y/w, z/w)");
      for (int i = 0; i < 3; ++i) {
        c[i] /= c[3];
        if (!std::isfinite(c[i])) fail("v: " + std::string(names[i]) + "/w is beyond single precision");
      }
    }
    out_.vertices.emplace_back(c[0], c[1], c[2]);
  }

  void counted(const std::vector<std::string_view>& w, std::size_t lo, std::size_t hi, const char* what, int* count) {
    const std::string key(w[0]);
    const std::size_t n = w.size() - 1;
    if (n < lo || n > hi)
      fail(key + ": expected a " + what + ", got " + std::to_string(n) + " number(s)");
    for (std::size_t i = 1; i < w.size(); ++i) number(w[i], key + ": component " + std::to_string(i));
    if (count) ++*count;
  }

  // One index of a face corner: 1-based or negative (relative to `count`, the
  // elements read so far). Returns it 0-based; a forward reference (positive,
  // beyond `count`) is checked against the final count in finish().
  long long index(std::string_view s, int count, const char* what, int corner, std::string_view text) {
    long long v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    const std::string where = "f: corner " + std::to_string(corner) + " '" + shown(text) + "': ";
    if (s.empty()) fail(where + "empty " + what + " index");
    if (ec != std::errc() || end != s.data() + s.size() || v < -std::numeric_limits<int>::max() || v > std::numeric_limits<int>::max())
      fail(where + what + " index '" + shown(s) + "' is not an integer (1-based, or negative from the last)");
    if (v == 0) fail(where + what + " index 0 (indices start at 1; negative ones count back from the last)");
    if (v < 0) {
      if (-v > count)
        fail(where + what + " index " + std::to_string(v) + " reaches before the first (" + std::to_string(count) + " read so far)");
      return count + v;
    }
    return v - 1;
  }

  void face(const std::vector<std::string_view>& w) {
    const std::size_t n = w.size() - 1;
    if (n < 3) fail("f: a face needs at least 3 corners, got " + std::to_string(n));
    const int vertices_so_far = static_cast<int>(out_.vertices.size());
    for (std::size_t k = 1; k < w.size(); ++k) {
      const int corner = static_cast<int>(k);
      const std::string_view c = w[k];
      const std::size_t s1 = c.find('/');
      const std::string_view vs = c.substr(0, s1);
      out_.corners.push_back(static_cast<int>(index(vs, vertices_so_far, "vertex", corner, c)));
      if (s1 == std::string_view::npos) continue;
      const std::string_view rest = c.substr(s1 + 1);
      const std::size_t s2 = rest.find('/');
      const std::string_view ts = rest.substr(0, s2);
      if (s2 != std::string_view::npos && rest.find('/', s2 + 1) != std::string_view::npos)
        fail("f: corner " + std::to_string(corner) + " '" + shown(c) + "': more than v/vt/vn");
      if (s2 == std::string_view::npos || !ts.empty()) {
        const long long t = index(ts, texture_count_, "texture", corner, c);
        if (t >= texture_count_) forward_texture_.emplace_back(t, line_);
      }
      if (s2 != std::string_view::npos) {
        const long long nn = index(rest.substr(s2 + 1), normal_count_, "normal", corner, c);
        if (nn >= normal_count_) forward_normal_.emplace_back(nn, line_);
      }
    }
    out_.face_start.push_back(static_cast<int>(out_.corners.size()));
    out_.face_line.push_back(line_);
  }

  void finish() {
    const int nv = static_cast<int>(out_.vertices.size());
    for (int f = 0; f < out_.faces(); ++f)
      for (int k = out_.face_start[static_cast<std::size_t>(f)]; k < out_.face_start[static_cast<std::size_t>(f) + 1]; ++k)
        if (out_.corners[static_cast<std::size_t>(k)] >= nv) {
          line_ = out_.face_line[static_cast<std::size_t>(f)];
          fail("f: vertex index " + std::to_string(out_.corners[static_cast<std::size_t>(k)] + 1) + " is out of range (the file has " +
               std::to_string(nv) + " vertices)");
        }
    for (const auto& [i, line] : forward_texture_)
      if (i >= texture_count_) {
        line_ = line;
        fail("f: texture index " + std::to_string(i + 1) + " is out of range (the file has " + std::to_string(texture_count_) +
             " texture coordinates)");
      }
    for (const auto& [i, line] : forward_normal_)
      if (i >= normal_count_) {
        line_ = line;
        fail("f: normal index " + std::to_string(i + 1) + " is out of range (the file has " + std::to_string(normal_count_) +
             " normals)");
      }
  }

  std::string path_;
  int line_ = 0;
  int texture_count_ = 0, normal_count_ = 0;
  std::vector<std::pair<long long, int>> forward_texture_, forward_normal_;  // (0-based index, line) past the count at the time
  ObjPolygons out_{{}, {}, {0}, {}};
};

}  // namespace

ObjPolygons read_obj(const std::string& path) { return Reader(path).read(); }

}  // namespace eigenhand::geometry
