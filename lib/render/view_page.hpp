// The viewer page of `eigenhand view`: one self-contained HTML file made of the
// page template (tools/view/viewer.html), the viewer's script (tools/view/viewer.js),
// three.js and its OrbitControls (Debian's libjs-three, MIT licence) and a scene
// (eigenhand-scene/1 JSON), all inlined, so that the page needs no network and
// opens from file://. docs/viewer.md describes the page.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace eigenhand::render {

// The texts the page is made of.
struct ViewAssets {
  std::string page_template;      // with the markers @@TITLE@@, @@SCENE_JSON@@, @@THREE_JS@@,
                                  // @@ORBIT_CONTROLS_JS@@, @@VIEWER_JS@@, each once
  std::string viewer_js;
  std::string three_js;           // build/three.min.js
  std::string orbit_controls_js;  // examples/js/controls/OrbitControls.js
};

// Debian's three.js folder holds build/three.min.js and examples/js/controls/OrbitControls.js.
// The first of `candidates` that holds both; throws std::runtime_error naming every folder
// looked in and the fix (install libjs-three) when none does.
std::filesystem::path find_three_dir(const std::vector<std::filesystem::path>& candidates);

// The folders find_three_dir searches by default: $EIGENHAND_THREE_DIR when set, then
// /usr/share/javascript/three (libjs-three).
std::vector<std::filesystem::path> default_three_dirs();

// Reads viewer.html and viewer.js from `view_dir` and three.js from `three_dir`.
// Throws std::runtime_error naming a file that cannot be read.
ViewAssets load_view_assets(const std::filesystem::path& view_dir, const std::filesystem::path& three_dir);

// The page: the template with its markers replaced. `scene_json` is embedded in a
// <script type="application/json"> with every '<' written as \u003c (so no text in it can
// close the element); `title` is HTML-escaped. Throws std::runtime_error when the template
// lacks a marker or has one twice, or when a script contains "</script" or "<!--", which
// would end or confuse its inline <script> element.
std::string view_page(const std::string& scene_json, const std::string& title, const ViewAssets& assets);

}  // namespace eigenhand::render
