#include "lib/render/view_page.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "lib/io/xml_escape.hpp"

namespace eigenhand::render {
namespace {

const char* const kThreeFile = "build/three.min.js";
const char* const kOrbitFile = "examples/js/controls/OrbitControls.js";

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error(p.string() + ": cannot read the viewer asset");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// JSON text safe inside <script>: '<' only occurs inside JSON strings, where \u003c means the same.
std::string script_safe_json(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

bool contains_ci(const std::string& text, const std::string& needle) {
  auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
  for (std::size_t i = 0; i + needle.size() <= text.size(); ++i) {
    std::size_t k = 0;
    while (k < needle.size() && lower(text[i + k]) == needle[k]) ++k;
    if (k == needle.size()) return true;
  }
  return false;
}

void check_script(const std::string& what, const std::string& js) {
  for (const char* bad : {"</script", "<!--"})
    if (contains_ci(js, bad))
      throw std::runtime_error(what + ": contains \"" + bad + "\", which cannot be inlined in a <script> element");
}

// Where `marker` is in the template; it must be there exactly once.
std::size_t marker_at(const std::string& page, const std::string& marker) {
  const std::size_t at = page.find(marker);
  if (at == std::string::npos) throw std::runtime_error("viewer template: no " + marker + " marker");
  if (page.find(marker, at + marker.size()) != std::string::npos)
    throw std::runtime_error("viewer template: the marker " + marker + " appears twice");
  return at;
}

}  // namespace

std::vector<std::filesystem::path> default_three_dirs() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("EIGENHAND_THREE_DIR"); env && *env) dirs.emplace_back(env);
  dirs.emplace_back("/usr/share/javascript/three");
  return dirs;
}

std::filesystem::path find_three_dir(const std::vector<std::filesystem::path>& candidates) {
  std::string looked;
  for (const auto& d : candidates) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(d / kThreeFile, ec) && std::filesystem::is_regular_file(d / kOrbitFile, ec))
      return d;
    looked += (looked.empty() ? "" : ", ") + d.string();
  }
  throw std::runtime_error(std::string("three.js not found: no folder of ") + (looked.empty() ? "(none)" : looked) +
                           " holds " + kThreeFile + " and " + kOrbitFile +
                           " (install Debian's libjs-three: apt-get install libjs-three, or set EIGENHAND_THREE_DIR)");
}

ViewAssets load_view_assets(const std::filesystem::path& view_dir, const std::filesystem::path& three_dir) {
  return ViewAssets{read_text(view_dir / "viewer.html"), read_text(view_dir / "viewer.js"),
                    read_text(three_dir / kThreeFile), read_text(three_dir / kOrbitFile)};
}

std::string view_page(const std::string& scene_json, const std::string& title, const ViewAssets& assets) {
  check_script("three.js", assets.three_js);
  check_script("OrbitControls.js", assets.orbit_controls_js);
  check_script("viewer.js", assets.viewer_js);
  // Every marker is located in the template itself, so no inlined text is ever searched for one.
  const std::string& t = assets.page_template;
  std::vector<std::pair<std::size_t, std::pair<std::string, std::string>>> parts;
  for (const auto& [marker, text] : std::vector<std::pair<std::string, std::string>>{
           {"@@TITLE@@", io::xml_escape(title)},
           {"@@SCENE_JSON@@", script_safe_json(scene_json)},
           {"@@THREE_JS@@", assets.three_js},
           {"@@ORBIT_CONTROLS_JS@@", assets.orbit_controls_js},
           {"@@VIEWER_JS@@", assets.viewer_js}})
    parts.push_back({marker_at(t, marker), {marker, text}});
  std::sort(parts.begin(), parts.end());
  std::string page;
  std::size_t from = 0;
  for (const auto& [at, mt] : parts) {
    page.append(t, from, at - from);
    page += mt.second;
    from = at + mt.first.size();
  }
  page.append(t, from, std::string::npos);
  return page;
}

}  // namespace eigenhand::render
