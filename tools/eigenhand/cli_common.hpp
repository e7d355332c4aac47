// Pieces every eigenhand command shares: exit codes, default data paths,
// error reporting, a progress line on stderr.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace eigenhand::io {
class OutputPlan;
}
namespace eigenhand::model {
struct HandModel;
struct DesignSettings;
}
namespace eigenhand::pool {
struct Pool;
}

namespace eigenhand::cli {

enum ExitCode { kOk = 0, kInternal = 1, kBadInput = 2 };

// Shipped data (designs/, pools/, ...) in the data folder found at run time
// (install_paths.hpp: $EIGENHAND_DATA_DIR, beside the executable, or the prefix).
std::string data_path(const std::string& relative);

// The object meshes given, or when none the thesis' five test objects
// (Figure 6.2: glass, flask, mug, phone, airplane) from the shipped data.
std::vector<std::string> objects_or_the_five(const std::vector<std::string>& given);

// The p-quantile of v by nearest rank (the benchmarks' medians; 0 if empty).
double percentile(std::vector<double> v, double p);

// NaN is never a meaningful value, but CLI11 reads "nan" as a double and lets
// it through range checks (comparisons with NaN are false). Returns
// kBadInput, with a message naming the argument, if any command-line word (or
// the value of a --flag=value word) spells NaN; kOk otherwise.
int refuse_nan_arguments(int argc, char** argv);

// --help shows defaults inside the shipped data as they are named in the
// docs ("designs/gripper2f (shipped)"), not as this machine's absolute path;
// the values themselves are unchanged. Call once every command is registered.
void show_shipped_defaults(CLI::App& app);

// Examples of use, as the footer of each command's --help.
void add_help_examples(CLI::App& app);

// Declares a loaded design's files (the folder or YAML given, the YAML read,
// the URDF) as inputs of the run, so that no output can overwrite them.
void plan_design_inputs(io::OutputPlan& plan, const std::string& given, const model::HandModel& m);

// --package-path DIR (repeatable): folders that package://NAME/... mesh
// paths of a design's URDF resolve through, before ROS_PACKAGE_PATH.
void add_package_path_flag(CLI::App& app, std::vector<std::string>& dirs);
model::DesignSettings design_settings(const std::vector<std::string>& package_path);

// model::load_design with those settings, printing the design's warnings
// on stderr ("warning: FILE:LINE: ..."); they stay in m.warnings for JSON.
model::HandModel load_hand(const std::string& path, const std::map<std::string, double>& overrides = {},
                           const std::vector<std::string>& package_path = {});

// pool::load_pool for design m, with the contact geometry check unless
// no_geometry_check, printing the pool's warnings on stderr ("warning:
// FILE:LINE: ..."); they stay in the pool's warnings for JSON.
pool::Pool load_command_pool(const std::string& path, const model::HandModel& m, bool no_geometry_check);

// An object's name in reports: its mesh file's name without the extension.
std::string object_name(const std::string& mesh_path);

// Runs `body`, turning io::InputError (and std::invalid_argument) into a
// message on stderr and exit code 2, any other exception into exit code 1.
int guarded(const std::function<int()>& body);

// --no-geometry-check: the pool loader then skips its contact-on-the-link check
// (lib/pool/contact_geometry_check.hpp). For every command that loads a pool.
void add_no_geometry_check_flag(CLI::App& app, bool& off);

// How long runs report progress on stderr (--progress, a global flag):
// auto = a bar on a terminal, else lines; bar = "\r[analyze] 120/140 (86%)
// ETA 0.2s" redrawn at most ten times a second; lines = one line every 5 s
// (the first after 2 s, so that short runs print nothing); none = silent.
enum class ProgressMode { automatic, bar, lines, none };
void set_progress_mode(ProgressMode mode);
ProgressMode progress_mode_from_string(const std::string& s);  // throws std::invalid_argument

// A task's progress, "done of total" items; the ETA comes from the items
// finished so far ("ETA --" before the first). update() may be called from
// any thread.
class Progress {
 public:
  Progress(std::string label, bool quiet);
  void update(std::size_t done, std::size_t total);
  void finish();

 private:
  std::string label_;
  ProgressMode mode_;
  bool drawn_ = false;
  std::size_t done_ = 0, total_ = 0;
  std::chrono::steady_clock::time_point start_, last_;
  std::string line(std::size_t done, std::size_t total, double elapsed) const;
};

}  // namespace eigenhand::cli
