#include "tools/eigenhand/cli_common.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "lib/io/input_error.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"
#include "tools/eigenhand/install_paths.hpp"

namespace eigenhand::cli {

std::string data_path(const std::string& relative) { return (data_dir() / relative).string(); }

std::vector<std::string> objects_or_the_five(const std::vector<std::string>& given) {
  if (!given.empty()) return given;
  std::vector<std::string> out;
  for (const char* n : {"glass", "flask", "mug", "phone", "airplane"})
    out.push_back(data_path(std::string("pools/objects/") + n + ".obj"));
  return out;
}

namespace {

bool spells_nan(std::string w) {
  if (!w.empty() && (w[0] == '+' || w[0] == '-')) w.erase(0, 1);
  for (char& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return w == "nan" || w.rfind("nan(", 0) == 0;
}

}  // namespace

int refuse_nan_arguments(int argc, char** argv) {
  std::string option;  // the last option word before this one
  for (int i = 1; i < argc; ++i) {
    std::string word = argv[i];
    const auto eq = word.find('=');
    const bool is_option = word.size() > 1 && word[0] == '-' && !std::isdigit(static_cast<unsigned char>(word[1])) && word[1] != '.' &&
                           !spells_nan(word) && word.rfind("-inf", 0) != 0;
    if (is_option) {
      option = word.substr(0, eq);
      if (word.rfind("--", 0) != 0 || eq == std::string::npos) continue;
      word = word.substr(eq + 1);  // --flag=value
    }
    for (std::size_t start = 0;;) {  // CLI11 also splits "x,y,z"
      const std::size_t comma = word.find(',', start);
      if (spells_nan(word.substr(start, comma == std::string::npos ? std::string::npos : comma - start))) {
        std::cerr << "error: " << (option.empty() ? "argument '" + std::string(argv[i]) + "'" : option + " '" + word + "'")
                  << ": NaN is not a number any option accepts\n";
        return kBadInput;
      }
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return kOk;
}

void show_shipped_defaults(CLI::App& app) {
  const std::string prefix = data_dir().string() + "/";
  for (CLI::Option* opt : app.get_options()) {
    const std::string d = opt->get_default_str();
    if (d.rfind(prefix, 0) == 0) opt->default_str(d.substr(prefix.size()) + " (shipped)");
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) show_shipped_defaults(*sub);
}

void add_help_examples(CLI::App& app) {
  // command -> examples (run from the top of the repository)
  static const std::map<std::string, std::string> examples = {
      {"analyze", "  eigenhand analyze\n"
                  "  eigenhand analyze --design designs/gripper2f --pool pools/household-2f.yaml --csv verdicts.csv\n"
                  "  eigenhand analyze --pool my-pool.yaml --tendon-force 1 --json verdicts.json"},
      {"optimize", "  eigenhand optimize                      (the main job: examples/gripper2f-household.yaml)\n"
                   "  eigenhand optimize my-spec.yaml -o out\n"
                   "  eigenhand optimize --design my-hand --pool my-pool.yaml --objective reweighted"},
      {"quality", "  eigenhand quality --pool pools/household-2f.yaml --csv quality.csv\n"
                  "  eigenhand quality --pool my-pool.yaml --min-epsilon 0.05 -o pruned.yaml"},
      {"stiffness", "  eigenhand stiffness --pool pools/household-2f.yaml --grasp pencil-01 --json stiffness.json"},
      {"simulate", "  eigenhand simulate --object pools/objects/mug.obj --candidate 0 -n 20 --json grasp.json\n"
                   "  eigenhand simulate --object my-object.obj --position 0 0.1 0.05 --rpy 0 0 0 --trace trace.csv"},
      {"candidates", "  eigenhand candidates --object pools/objects/mug.obj -n 100 -o mug-pool.yaml\n"
                     "  eigenhand candidates --object pools/objects/glass.obj --object pools/objects/mug.obj -o pools-folder"},
      {"sweep", "  eigenhand sweep examples/sweep-sdm4f-small.yaml -o sweep-small\n"
                "  eigenhand sweep my-sweep.yaml --threads 2 --no-search"},
      {"validate", "  eigenhand validate --object pools/objects/mug.obj --candidate 3 -n 20 --json mug.json\n"
                   "  eigenhand validate --table -n 40 --csv table.csv"},
      {"render", "  eigenhand render --pool pools/gripper2f-basics.yaml --grasp pinch-cyl-r025 -o pinch.svg --png\n"
                 "  eigenhand render --pool pools/household-2f.yaml -o household-sheet.svg\n"
                 "  eigenhand render --simulate-json grasp.json --trace trace.csv -o closing.svg"},
      {"view", "  eigenhand view --pool pools/gripper2f-basics.yaml -o basics.html\n"
               "  eigenhand view --design designs/sdm4f --simulate-json grasp.json --trace trace.csv -o closing.html"},
      {"plan", "  eigenhand plan --object pools/objects/glass.obj --iterations 2000 -o planned.yaml"},
      {"bench", "  eigenhand bench analyze --seconds 1\n"
                "  eigenhand bench optimize --sizes 140 2000"},
  };
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    const auto it = examples.find(sub->get_name());
    if (it != examples.end()) sub->footer("Examples:\n" + it->second);
  }
}

void plan_design_inputs(io::OutputPlan& plan, const std::string& given, const model::HandModel& m) {
  plan.input("--design", given);
  plan.input("--design", m.design_file);
  plan.input("--design", m.urdf_file);
}

void add_package_path_flag(CLI::App& app, std::vector<std::string>& dirs) {
  app.add_option("--package-path", dirs,
                 "folder holding ROS packages (or a package itself), for package://NAME/... mesh paths in the URDF; "
                 "repeatable, searched in order before ROS_PACKAGE_PATH");
}

model::DesignSettings design_settings(const std::vector<std::string>& package_path) {
  model::DesignSettings s;
  s.package_path = package_path;
  return s;
}

model::HandModel load_hand(const std::string& path, const std::map<std::string, double>& overrides,
                           const std::vector<std::string>& package_path) {
  model::HandModel m = model::load_design(path, overrides, design_settings(package_path));
  for (const auto& w : m.warnings) std::cerr << "warning: " << w << "\n";
  return m;
}

pool::Pool load_command_pool(const std::string& path, const model::HandModel& m, bool no_geometry_check) {
  pool::PoolLoadOptions load;
  load.check_geometry = !no_geometry_check;
  pool::Pool p = pool::load_pool(path, m, load);
  for (const auto& w : p.warnings) std::cerr << "warning: " << w << "\n";
  return p;
}

std::string object_name(const std::string& mesh_path) { return std::filesystem::path(mesh_path).stem().string(); }

void add_no_geometry_check_flag(CLI::App& app, bool& off) {
  app.add_flag("--no-geometry-check", off,
               "accept pool contacts that are off their link's collision geometry or whose normal points into the link "
               "(checked by default, to 0.1 mm)");
}

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const io::InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return kInternal;
  }
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(static_cast<double>(v.size() - 1), p * static_cast<double>(v.size())))];
}

}  // namespace eigenhand::cli
