// eigenhand bench pool-load: pool loading throughput (MB/s) and peak memory
// on a large pool, made by repeating the grasps of a shipped pool with new ids
// (`ID-rN`) until the file reaches --megabytes, or on a given --pool. The load
// runs in a child process so that its peak RSS is its own.
// A benchmark, not a test: it reports figures and asserts nothing.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "lib/io/atomic_file.hpp"
#include "lib/io/input_error.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/pool/pool.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/bench/benchmarks.hpp"

namespace eigenhand::cli {
namespace {

struct PoolLoadOptions {
  std::string design = data_path("designs/gripper2f");
  std::vector<std::string> package_path;  // --package-path
  std::string from = data_path("pools/household-2f.yaml");
  std::string pool;   // measure this file instead of a generated one
  std::string write;  // only write the generated pool here
  double megabytes = 50;
  bool no_geometry_check = false;
};

// Writes `from` with its grasps repeated until `bytes`: the lines up to
// `grasps:` once, then every grasp (from its `  - id: NAME` line to the next)
// again and again with the id NAME-rN. Line by line: constant memory.
std::uint64_t write_large_pool(const std::string& from, const std::string& out, std::uint64_t bytes) {
  std::ifstream in(from);
  if (!in) throw io::InputError(from, 0, "cannot open file");
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> grasps;
  bool in_grasps = false;
  for (std::string line; std::getline(in, line);) {
    if (!in_grasps) {
      header.push_back(line);
      in_grasps = line == "grasps:";
    } else if (line.rfind("  - id: ", 0) == 0) {
      grasps.push_back({line});
    } else if (!grasps.empty()) {
      grasps.back().push_back(line);
    }
  }
  if (grasps.empty()) throw io::InputError(from, 0, "no grasps in the writer's layout (lines '  - id: NAME' after 'grasps:')");
  std::ofstream o(out, std::ios::binary);
  if (!o) throw io::InputError(out, 0, "cannot write file");
  std::uint64_t written = 0;
  auto put = [&](const std::string& s) {
    o << s << '\n';
    written += s.size() + 1;
  };
  for (const auto& h : header) put(h);
  int copy = 0;
  while (written < bytes) {
    for (const auto& g : grasps) {
      put(g[0] + "-r" + std::to_string(copy));
      for (std::size_t i = 1; i < g.size(); ++i) put(g[i]);
    }
    ++copy;
  }
  if (!o.flush()) throw io::InputError(out, 0, "cannot write file");
  return written;
}

double peak_rss_mb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) / 1024.0;
}

int run_pool_load(const PoolLoadOptions& o) {
  const auto bytes = static_cast<std::uint64_t>(o.megabytes * 1e6);
  if (!o.write.empty()) {
    // The output policy's checks (not an input, no device, the folder
    // exists), then the pool line by line into a temporary beside it, renamed
    // into place when whole.
    io::OutputPlan plan("bench pool-load");
    plan.input("--from", o.from);
    plan.file("--write", o.write);
    const std::string target = io::resolve_output_path(o.write);
    const std::string tmp = io::write_temporary(target, "");
    std::uint64_t n = 0;
    try {
      n = write_large_pool(o.from, tmp, bytes);
    } catch (...) {
      io::remove_temporary(tmp);
      throw;
    }
    io::rename_into_place(tmp, target);
    std::printf("%s: %llu bytes\n", o.write.c_str(), static_cast<unsigned long long>(n));
    return kOk;
  }
  const model::HandModel m = load_hand(o.design, {}, o.package_path);
  std::string file = o.pool;
  std::filesystem::path scratch;
  if (file.empty()) {
    scratch = std::filesystem::temp_directory_path() / ("eigenhand-bench-pool-" + std::to_string(getpid()));
    std::filesystem::create_directories(scratch);
    file = (scratch / "pool.yaml").string();
    write_large_pool(o.from, file, bytes);
  }
  const double size_mb = static_cast<double>(std::filesystem::file_size(file)) / 1e6;
  std::printf("bench pool-load: %s, %.1f MB\n", o.pool.empty() ? ("'" + o.from + "' repeated").c_str() : file.c_str(), size_mb);
  std::printf("%10s %10s %8s %8s %14s %14s %10s\n", "grasps", "contacts", "time [s]", "MB/s", "peak RSS [MB]", "before [MB]", "RSS/size");
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    int code = 0;
    try {
      const double before = peak_rss_mb();
      const auto t0 = std::chrono::steady_clock::now();
      pool::PoolLoadOptions load;
      load.check_geometry = !o.no_geometry_check;
      const pool::Pool p = pool::load_pool(file, m, load);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::size_t contacts = 0;
      for (const auto& g : p.grasps) contacts += g.contacts.size();
      const double peak = peak_rss_mb();
      std::printf("%10zu %10zu %8.2f %8.1f %14.1f %14.1f %10.2f\n", p.grasps.size(), contacts, s, size_mb / s, peak, before,
                  peak / size_mb);
    } catch (const io::InputError& e) {
      std::printf("%s\n", e.what());
      code = 2;
    }
    std::fflush(stdout);
    _exit(code);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!scratch.empty()) std::filesystem::remove_all(scratch);
  if (!WIFEXITED(status)) {
    std::printf("(measurement failed)\n");
    return kInternal;
  }
  return WEXITSTATUS(status) == 0 ? kOk : kBadInput;
}

}  // namespace

Runner add_bench_pool_load_flags(CLI::App& app) {
  auto o = std::make_shared<PoolLoadOptions>();
  app.add_option("--design", o->design, "the design the pool is read against")->capture_default_str();
  add_package_path_flag(app, o->package_path);
  app.add_option("--from", o->from, "pool whose grasps are repeated (the writer's layout)")->capture_default_str();
  app.add_option("--megabytes", o->megabytes, "size of the generated pool (10^6 bytes)")->check(CLI::Range(0.001, 250.0))->capture_default_str();
  app.add_option("--pool", o->pool, "measure this pool file instead of a generated one");
  app.add_option("--write", o->write, "only write the generated pool to this file (for /usr/bin/time -v runs)");
  add_no_geometry_check_flag(app, o->no_geometry_check);
  return [o] { return run_pool_load(*o); };
}

}  // namespace eigenhand::cli
