#include "lib/sweep/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <memory>
#include <mutex>
#include <sstream>
#include <yaml-cpp/yaml.h>

#include "lib/model/link_shapes.hpp"
#include "lib/io/atomic_file.hpp"
#include "lib/io/fnv1a.hpp"
#include "lib/io/number_format.hpp"
#include "lib/io/input_error.hpp"
#include "lib/parallel/parallel_for.hpp"
#include "lib/model/design_loader.hpp"

namespace eigenhand::sweep {
namespace fs = std::filesystem;

namespace {

using Fnv = io::Fnv1a;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}


// The approaches of one hand at rest (sim::approach_fingerprint) to every
// candidate of every object, computed once by whichever thread needs one
// first and shared by all cells whose hands approach identically: in a
// sweep over ratios that leave the rest posture alone, all of them.
struct ApproachCache {
  std::vector<std::vector<sim::Approach>> approaches;  // per object, per candidate
  std::vector<std::unique_ptr<std::once_flag[]>> once;
};

struct CellWork {
  CellResult result;
  ApproachCache* approaches = nullptr;
  std::unique_ptr<model::HandModel> model;
  std::vector<double> values;
  std::unique_ptr<sim::HandGeometry> hand;
  std::unique_ptr<sim::ClosingModel> closing;  // the cell's hand with the spec's closing settings, built once
  sim::HandAxes axes;
  std::vector<std::vector<sim::CandidatePose>> starts;  // per object
  std::vector<std::vector<signed char>> outcome;        // per object per candidate: 0 miss/none, 1 touched, 2 stable
  std::vector<std::vector<char>> failed;                // solver_failure
  std::atomic<long> remaining{0};
  long first_item = 0, items = 0;
};

void save_cell(const std::string& dir, const std::string& fingerprint, const SweepSpec& spec, const CellResult& c) {
  std::ostringstream o;
  o << "eigenhand-sweep-cell/1\nfingerprint " << fingerprint << "\ncell " << c.cell << "\nvalues";
  for (double v : c.values) o << " " << io::format_shortest(v);
  o << "\nstatus " << (c.ok ? "ok" : "failed") << "\nmessage " << c.message << "\n";
  for (std::size_t k = 0; k < c.objects.size(); ++k) {
    const ObjectCounts& n = c.objects[k];
    o << "object " << spec.objects[k].name << " " << n.candidates << " " << n.touched << " " << n.stable << " "
      << n.solver_failures << "\n";
  }
  o << "end\n";
  io::write_file_atomically(cell_file(dir, c.cell), o.str());
}

}  // namespace

std::string cell_file(const std::string& dir, int cell) {
  char name[32];
  std::snprintf(name, sizeof name, "cell-%06d.txt", cell);
  return (fs::path(dir) / name).string();
}

bool read_cell(const std::string& path, const std::string& fingerprint, const SweepSpec& spec, CellResult& out) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line, word;
  CellResult c;
  if (!std::getline(in, line) || line != "eigenhand-sweep-cell/1") return false;
  if (!std::getline(in, line) || line != "fingerprint " + fingerprint) return false;
  if (!std::getline(in, line)) return false;
  {
    std::istringstream ls(line);
    if (!(ls >> word >> c.cell) || word != "cell") return false;
  }
  if (!std::getline(in, line)) return false;
  {
    std::istringstream ls(line);
    ls >> word;
    if (word != "values") return false;
    double v;
    while (ls >> v) c.values.push_back(v);
    if (c.values.size() != spec.axes.size()) return false;
  }
  if (!std::getline(in, line)) return false;
  if (line == "status ok") c.ok = true;
  else if (line != "status failed") return false;
  if (!std::getline(in, line) || line.rfind("message ", 0) != 0) return false;
  c.message = line.substr(8);
  for (const auto& o : spec.objects) {
    if (!std::getline(in, line)) return false;
    std::istringstream ls(line);
    std::string name;
    ObjectCounts n;
    if (!(ls >> word >> name >> n.candidates >> n.touched >> n.stable >> n.solver_failures) || word != "object" ||
        name != o.name)
      return false;
    c.objects.push_back(n);
  }
  if (!std::getline(in, line) || line != "end") return false;
  out = c;
  return true;
}

void remove_checkpoints(const std::string& dir, const std::string& prefix) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const bool ours = name.size() == prefix.size() + 10 && name.rfind(prefix, 0) == 0 &&
                      name.compare(name.size() - 4, 4, ".txt") == 0 &&
                      std::all_of(name.begin() + static_cast<long>(prefix.size()), name.end() - 4, [](char ch) { return ch >= '0' && ch <= '9'; });
    if (ours && it->is_regular_file()) fs::remove(it->path());
  }
}

std::string sweep_fingerprint(const SweepSpec& spec, const std::vector<geometry::Mesh>& meshes) {
  Fnv f;
  f.add(std::string("eigenhand-sweep-cell/1"));
  // The spec as data, without the sections no cell depends on (the search
  // that follows the grid, the output folder) and without comments or
  // layout: adding a search to a finished sweep reuses its cells.
  {
    YAML::Node doc = YAML::LoadFile(spec.file);
    if (doc.IsMap()) {
      doc.remove("search");
      doc.remove("output");
    }
    YAML::Emitter out;
    out << doc;
    f.add(std::string(out.c_str()));
  }
  const fs::path design(spec.design);
  // (a bare "hand.yaml" lies in the working folder: its parent path is empty)
  const fs::path folder = fs::is_directory(design) ? design : design.has_parent_path() ? design.parent_path() : fs::path(".");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& p : files) {
    f.add(p.filename().string());
    f.add(read_text(p.string()));
  }
  for (const auto& m : meshes) {
    f.add(m.vertices.data(), sizeof(double) * static_cast<std::size_t>(m.vertices.size()));
    f.add(m.triangles.data(), sizeof(int) * static_cast<std::size_t>(m.triangles.size()));
  }
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(f.h));
  return buf;
}

namespace {

// What every step of a sweep reads: the spec, the objects and the settings.
struct SweepContext {
  const SweepSpec& spec;
  const std::vector<geometry::Mesh>& meshes;
  const SweepSettings& st;
  std::vector<geometry::CollisionMesh> objects;
  std::string fingerprint;  // "" without a checkpoint folder
  bool checkpoints() const { return !st.checkpoint_dir.empty(); }
};

using ApproachCaches = std::map<std::uint64_t, std::unique_ptr<ApproachCache>>;

// One cell's hand (the design with the cell's values), axes and candidate
// starts, sharing the approaches of any earlier hand that approaches the
// same; nullptr, with `failed` filled in, when the design refuses the values.
std::unique_ptr<CellWork> prepare_cell(const SweepContext& x, int cell, ApproachCaches& caches, CellResult& failed) {
  const SweepSpec& spec = x.spec;
  auto w = std::make_unique<CellWork>();
  w->result.cell = cell;
  w->result.values = spec.cell_values(cell);
  std::map<std::string, double> overrides;
  for (std::size_t k = 0; k < spec.axes.size(); ++k) overrides[spec.axes[k].parameter] = w->result.values[k];
  try {
    w->model = std::make_unique<model::HandModel>(model::load_design(spec.design, overrides, model::DesignSettings{spec.package_path}));
    w->values = w->model->parameter_values();
    w->hand = std::make_unique<sim::HandGeometry>(sim::make_hand_geometry(*w->model, model::load_link_meshes(*w->model)));
    w->axes = sim::infer_hand_axes(*w->model, w->values, *w->hand, spec.candidates);
    w->closing = std::make_unique<sim::ClosingModel>(*w->model, w->values, *w->hand, spec.candidates.closing);
  } catch (const std::exception& e) {
    failed = w->result;
    failed.ok = false;
    failed.message = e.what();
    failed.objects.assign(spec.objects.size(), ObjectCounts{});
    return nullptr;
  }
  for (std::size_t o = 0; o < spec.objects.size(); ++o) {
    sim::CandidateSettings cs = spec.candidates;
    cs.count = spec.objects[o].count;
    w->starts.push_back(sim::candidate_poses(x.meshes[o], w->axes, cs));
    w->outcome.emplace_back(w->starts.back().size(), 0);
    w->failed.emplace_back(w->starts.back().size(), 0);
    w->items += static_cast<long>(w->starts.back().size());
  }
  auto& cache = caches[sim::approach_fingerprint(*w->model, w->values, *w->hand, w->axes)];
  if (!cache) {
    cache = std::make_unique<ApproachCache>();
    for (const auto& starts : w->starts) {
      cache->approaches.emplace_back(starts.size());
      cache->once.emplace_back(std::make_unique<std::once_flag[]>(starts.size()));
    }
  }
  w->approaches = cache.get();
  w->remaining = w->items;
  return w;
}

// A cell whose candidates are all closed: its counts per object.
CellResult cell_counts(const SweepSpec& spec, const CellWork& w) {
  CellResult r = w.result;
  r.ok = true;
  int failures = 0;
  for (std::size_t o = 0; o < spec.objects.size(); ++o) {
    ObjectCounts n;
    n.candidates = static_cast<int>(w.outcome[o].size());
    for (std::size_t i = 0; i < w.outcome[o].size(); ++i) {
      n.touched += w.outcome[o][i] >= 1;
      n.stable += w.outcome[o][i] == 2;
      n.solver_failures += w.failed[o][i];
    }
    failures += n.solver_failures;
    r.objects.push_back(n);
  }
  if (failures) r.message = std::to_string(failures) + " closing(s) ended in solver_failure (not counted stable)";
  return r;
}

// Candidate c of object o of a cell: approached (once per approach cache)
// and closed in the worker's `data`; its outcome recorded.
void close_one(const SweepContext& x, CellWork& w, std::size_t o, std::size_t c, sim::ClosingData& data) {
  sim::CandidateSettings cs = x.spec.candidates;
  cs.threads = 1;
  std::call_once(w.approaches->once[o][c], [&] {
    w.approaches->approaches[o][c] =
        sim::approach_candidate(*w.model, w.values, *w.hand, x.objects[o], w.axes, w.starts[o][c], cs);
  });
  const sim::CandidateResult r =
      sim::close_candidate(*w.closing, data, x.objects[o], w.starts[o][c], w.approaches->approaches[o][c]);
  w.outcome[o][c] = static_cast<signed char>(!r.miss && sim::is_stable(r.closing.status) ? 2 : sim::touched(r) ? 1 : 0);
  w.failed[o][c] = !r.miss && r.closing.status == sim::ClosingStatus::solver_failure;
}

// The candidates of all pending cells, shared by the threads in order; each
// cell is saved as soon as its last candidate is closed. `base` and `total`:
// the progress before this batch and in all.
std::vector<CellResult> close_batch(const SweepContext& x, std::vector<std::unique_ptr<CellWork>>& work, long items,
                                    long base, long total) {
  std::mutex error_mutex;
  std::string error;
  auto keep_error = [&](const std::exception& e) {
    std::lock_guard<std::mutex> lock(error_mutex);
    if (error.empty()) error = e.what();
  };
  std::vector<CellResult> finished(work.size());
  auto finish_cell = [&](std::size_t k) {
    CellWork& w = *work[k];
    finished[k] = cell_counts(x.spec, w);
    if (x.checkpoints()) save_cell(x.st.checkpoint_dir, x.fingerprint, x.spec, finished[k]);
    w.closing.reset();  // free the cell's hand as soon as it is done
    w.model.reset();
    w.hand.reset();
  };
  // Each worker's cursor into `work`: items come in increasing order, so a
  // worker's next item is never in an earlier cell than its last one.
  const int workers = parallel::worker_count(static_cast<std::size_t>(items), x.st.threads);
  std::vector<std::size_t> cursor(static_cast<std::size_t>(workers), 0);
  std::vector<sim::ClosingData> data(static_cast<std::size_t>(workers));  // each worker's closing workspace
  auto job = [&](std::size_t item, int worker) {
    const long i = static_cast<long>(item);
    std::size_t& k = cursor[static_cast<std::size_t>(worker)];
    while (i >= work[k]->first_item + work[k]->items) ++k;
    CellWork& w = *work[k];
    long j = i - w.first_item;
    std::size_t o = 0;
    while (j >= static_cast<long>(w.starts[o].size())) j -= static_cast<long>(w.starts[o].size()), ++o;
    try {
      close_one(x, w, o, static_cast<std::size_t>(j), data[static_cast<std::size_t>(worker)]);
    } catch (const std::exception& e) {
      keep_error(e);
    }
    if (--w.remaining == 0) {
      try {
        finish_cell(k);
      } catch (const std::exception& e) {
        keep_error(e);
      }
    }
  };
  parallel::parallel_for(
      static_cast<std::size_t>(items), x.st.threads, job,
      [&](std::size_t done, std::size_t) {
        if (x.st.progress) x.st.progress(static_cast<std::size_t>(base) + done, static_cast<std::size_t>(total));
      },
      std::chrono::milliseconds(200));
  if (!error.empty()) throw std::runtime_error("sweep: " + error);
  return finished;
}

// Approaches no cell of this batch used are not kept for later batches
// (with kinematic parameters every cell has its own); they would only be
// recomputed, identically, if a later cell needed them.
void drop_unused(ApproachCaches& caches, const std::vector<std::unique_ptr<CellWork>>& work) {
  std::set<const ApproachCache*> used;
  for (const auto& w : work) used.insert(w->approaches);
  for (auto it = caches.begin(); it != caches.end();) it = used.count(it->second.get()) ? std::next(it) : caches.erase(it);
}

}  // namespace

SweepRun run_sweep(const SweepSpec& spec, const std::vector<geometry::Mesh>& meshes, const SweepSettings& st) {
  if (meshes.size() != spec.objects.size()) throw std::invalid_argument("run_sweep: one mesh per object");
  if (st.ranks < 1 || st.rank < 0 || st.rank >= st.ranks || st.threads < 1)
    throw std::invalid_argument("run_sweep: bad rank or thread count");
  check_grid_against_design(spec, model::load_design(spec.design, {}, model::DesignSettings{spec.package_path}));  // before any cell or checkpoint
  SweepContext x{spec, meshes, st, {}, {}};
  for (const auto& m : meshes) x.objects.emplace_back(m);
  x.fingerprint = st.checkpoint_dir.empty() ? "" : sweep_fingerprint(spec, meshes);
  if (x.checkpoints()) fs::create_directories(st.checkpoint_dir);

  SweepRun run;
  ApproachCaches approach_caches;
  // Cells are prepared and closed a batch at a time, so that memory stays
  // bounded by the batch (each pending cell holds its hand and start poses),
  // not by the grid: a 20,000-cell sweep needs no more than a 64-cell one.
  const int batch_cells = std::max(64, 8 * st.threads);
  int next_cell = st.rank;
  long per_cell = 0, base = 0;  // progress: candidates per cell, and those of cells already done
  for (const auto& o : spec.objects) per_cell += o.count;
  const long total = per_cell * ((spec.cells() - st.rank + st.ranks - 1) / st.ranks);
  while (next_cell < spec.cells()) {
    std::vector<std::unique_ptr<CellWork>> work;
    long items = 0;
    for (; next_cell < spec.cells() && static_cast<int>(work.size()) < batch_cells; next_cell += st.ranks) {
      const int cell = next_cell;
      CellResult done;
      if (x.checkpoints() && read_cell(cell_file(st.checkpoint_dir, cell), x.fingerprint, spec, done) && done.cell == cell) {
        run.cells.push_back(done);
        ++run.resumed;
        base += per_cell;
        continue;
      }
      std::unique_ptr<CellWork> w = prepare_cell(x, cell, approach_caches, done);
      if (!w) {  // the design refused the cell's values: a failed cell
        if (x.checkpoints()) save_cell(st.checkpoint_dir, x.fingerprint, spec, done);
        run.cells.push_back(done);
        ++run.computed;
        base += per_cell;
        continue;
      }
      w->first_item = items;
      items += w->items;
      work.push_back(std::move(w));
    }
    for (auto& r : close_batch(x, work, items, base, total)) {
      run.cells.push_back(r);
      ++run.computed;
    }
    base += items;
    drop_unused(approach_caches, work);
  }
  std::sort(run.cells.begin(), run.cells.end(), [](const CellResult& a, const CellResult& b) { return a.cell < b.cell; });
  return run;
}

}  // namespace eigenhand::sweep
