// eigenhand view: one self-contained HTML page (lib/render/view_page) that shows grasps in 3-D.
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "lib/io/input_error.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/render/scene_check.hpp"
#include "lib/render/view_page.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/commands.hpp"

namespace eigenhand::cli {
namespace {

struct ViewOptions {
  std::string scene;  // --scene: a scene document written elsewhere
  std::string out;
  std::string title;
  bool quiet = false;
};

std::string read_input(const std::string& path, const std::string& flag) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::InputError(path, 0, flag + ": cannot read the file (check the path)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int run_view(const ViewOptions& o) {
  io::OutputPlan plan("view");
  plan.input("--scene", o.scene);
  plan.file("-o", o.out);
  const std::string scene = read_input(o.scene, "--scene");
  render::check_scene(scene, o.scene);
  const auto assets = render::load_view_assets(data_path("tools/view"), render::find_three_dir(render::default_three_dirs()));
  const std::string title = o.title.empty() ? "eigenhand view: " + o.scene : o.title;
  plan.put(o.out, render::view_page(scene, title, assets));
  plan.publish();
  if (!o.quiet) std::cout << "wrote " << o.out << "\n";
  return kOk;
}

}  // namespace

Runner add_view_command(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  app.description(
      "Write one self-contained HTML page (three.js inlined, no network) that shows grasps in 3-D: the hand, the\n"
      "object, contacts, normals, friction cones and forces, a list of the grasps and their closing (docs/viewer.md).\n"
      "Exit 0 on success, 2 on bad input, 1 when three.js (Debian's libjs-three) is missing.");
  app.add_option("--scene", o->scene, "a scene document (eigenhand-scene/1 JSON) to show")->required();
  app.add_option("-o,--output", o->out, "the HTML page to write")->required();
  app.add_option("--title", o->title, "the page's title (default: names the inputs)");
  app.add_flag("--quiet,-q", o->quiet, "print nothing");
  return [o] { return run_view(*o); };
}

}  // namespace eigenhand::cli
