#include "lib/render/external_tools.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "lib/io/run_cleanup.hpp"

namespace eigenhand::render {
namespace {

// A private folder (mkdtemp) removed when the object goes.
class TempFolder {
 public:
  TempFolder() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/eigenhand-render-XXXXXX";
    if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot make a temporary folder in " + pattern);
    path_ = pattern;
    io::register_staging(path_);  // removed on a signal, too
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
    io::unregister_staging(path_);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

void write(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs argv[0] with argv (no shell; io::run_child, so that a signal that
// stops the run stops it too), its stderr into `log`; throws if it does not exit 0.
void run(const std::vector<std::string>& args, const std::string& log) {
  const int code = io::run_child(args, true, log);
  if (code < 0) throw std::runtime_error("cannot run " + args[0]);
  if (code != 0) {
    std::string why = read(log);
    if (why.size() > 400) why.resize(400);
    throw std::runtime_error(args[0] + " failed" + (why.empty() ? "" : ": " + why));
  }
}

}  // namespace

std::string find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::string candidate = dir + "/" + name;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
  }
  return "";
}

std::string svg_to_png(const std::string& rsvg_convert, const std::string& svg) {
  TempFolder tmp;
  const std::string in = tmp.path() + "/picture.svg", out = tmp.path() + "/picture.png";
  write(in, svg);
  run({rsvg_convert, "--format=png", "--output=" + out, in}, tmp.path() + "/log");
  return read(out);
}

std::string pngs_to_gif(const std::string& convert, const std::vector<std::string>& pngs, int delay_cs, int hold_cs) {
  if (pngs.empty()) throw std::runtime_error("no frames for the animation");
  TempFolder tmp;
  std::vector<std::string> args{convert, "-loop", "0"};
  for (std::size_t k = 0; k < pngs.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame-%05zu.png", k);
    write(tmp.path() + name, pngs[k]);
    args.push_back("-delay");
    args.push_back(std::to_string(k + 1 == pngs.size() ? hold_cs : delay_cs));
    args.push_back(tmp.path() + name);
  }
  const std::string out = tmp.path() + "/animation.gif";
  args.push_back("-layers");
  args.push_back("Optimize");
  args.push_back(out);
  run(args, tmp.path() + "/log");
  return read(out);
}

}  // namespace eigenhand::render
