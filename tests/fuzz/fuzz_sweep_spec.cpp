// The sweep spec (eigenhand-sweep/1): load_sweep_spec, then every cell's
// values (the first 20,000 cells and the last: the loader refuses more than
// 100,000), and, when the design it names is one of the shipped ones, what
// run_sweep does first with a cell: the design reloaded with the cell's
// values as overrides (first, middle and last cell), each model checked.
// The spec is written as examples/spec.yaml in a scratch folder holding
// copies of designs/ and pools/objects/, so that the relative paths of the
// shipped examples (../designs/sdm4f, ../pools/objects/mug.obj) resolve; the
// meshes are not loaded (fuzz_obj, fuzz_ply and fuzz_mesh read those).
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/sweep/sweep_spec.hpp"
#include "tests/fuzz/model_checks.hpp"

using namespace eigenhand;
namespace fs = std::filesystem;

namespace {

// Whether the design loads (cached: it is the same few folders over and over).
bool design_loads(const std::string& path) {
  static std::map<std::string, bool> cache;
  if (const auto it = cache.find(path); it != cache.end()) return it->second;
  if (cache.size() > 256) cache.clear();
  bool ok = true;
  try {
    model::load_design(path);
  } catch (const io::InputError&) {
    ok = false;
  }
  return cache[path] = ok;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fuzz::Scratch& scratch = []() -> const fuzz::Scratch& {
    const fuzz::Scratch& s = fuzz::Scratch::get();
    fs::copy(EIGENHAND_DATA_DIR "/designs", s.dir() / "designs", fs::copy_options::recursive);
    fs::create_directories(s.dir() / "pools");
    fs::copy(EIGENHAND_DATA_DIR "/pools/objects", s.dir() / "pools/objects", fs::copy_options::recursive);
    fs::create_directories(s.dir() / "examples");
    return s;
  }();
  const std::string file = scratch.write("examples/spec.yaml", data, size);
  try {
    const sweep::SweepSpec s = sweep::load_sweep_spec(file);
    EIGENHAND_FUZZ_CHECK(s.file == file);
    EIGENHAND_FUZZ_CHECK(!s.design.empty());
    EIGENHAND_FUZZ_CHECK(!s.objects.empty());
    std::set<std::string> names;
    for (const auto& o : s.objects) {
      EIGENHAND_FUZZ_CHECK(!o.mesh.empty() && !o.name.empty() && o.name != "average");
      EIGENHAND_FUZZ_CHECK(names.insert(o.name).second);
      EIGENHAND_FUZZ_CHECK(o.count >= 1);
    }
    EIGENHAND_FUZZ_CHECK(s.axes.size() == 1 || s.axes.size() == 2);
    long long product = 1;
    std::set<std::string> parameters;
    for (const auto& a : s.axes) {
      EIGENHAND_FUZZ_CHECK(parameters.insert(a.parameter).second);
      EIGENHAND_FUZZ_CHECK(!a.values.empty());
      std::set<double> distinct;
      for (const double v : a.values) {
        EIGENHAND_FUZZ_CHECK(std::isfinite(v));
        EIGENHAND_FUZZ_CHECK(distinct.insert(v).second);  // every value a cell of its own
      }
      product *= static_cast<long long>(a.values.size());
    }
    EIGENHAND_FUZZ_CHECK(product >= 1 && product <= 100000);
    EIGENHAND_FUZZ_CHECK(s.cells() == product);
    const int cells = s.cells();
    auto check_cell = [&](int k) {
      const std::vector<double> v = s.cell_values(k);
      EIGENHAND_FUZZ_CHECK(v.size() == s.axes.size());
      // Cell k: axis 0 index k / n1, axis 1 index k % n1 (first parameter slowest).
      const std::size_t n1 = s.axes.size() == 2 ? s.axes[1].values.size() : 1;
      const std::size_t k0 = static_cast<std::size_t>(k) / n1;
      EIGENHAND_FUZZ_CHECK(v[0] == s.axes[0].values[k0]);
      if (s.axes.size() == 2) EIGENHAND_FUZZ_CHECK(v[1] == s.axes[1].values[static_cast<std::size_t>(k) % n1]);
    };
    for (int k = 0; k < std::min(cells, 20000); ++k) check_cell(k);
    check_cell(cells - 1);
    std::string why;
    EIGENHAND_FUZZ_CHECK(s.candidates.closing.IsValid(&why));
    EIGENHAND_FUZZ_CHECK(std::isfinite(s.candidates.margin) && s.candidates.margin > 0);
    if (s.search) {
      EIGENHAND_FUZZ_CHECK(s.search->IsValid(&why));
      EIGENHAND_FUZZ_CHECK(s.search->bounds.empty() || s.search->bounds.size() == s.search->parameters.size());
      for (const auto& [lo, hi] : s.search->bounds) EIGENHAND_FUZZ_CHECK(std::isfinite(lo) && std::isfinite(hi) && lo < hi);
      const auto& p = s.search->parameters;
      EIGENHAND_FUZZ_CHECK(std::set<std::string>(p.begin(), p.end()).size() == p.size());
    }
    // A design inside the scratch folder (the shipped ones): each cell's
    // values as overrides, as run_sweep loads them; a value the design
    // refuses is an input error (a failed cell), else the model is sound.
    const std::string dir = scratch.dir().string() + "/";
    if (s.design.rfind(dir, 0) == 0 && design_loads(s.design))
      for (const int k : {0, cells / 2, cells - 1}) {
        const std::vector<double> v = s.cell_values(k);
        std::map<std::string, double> overrides;
        for (std::size_t a = 0; a < s.axes.size(); ++a) overrides[s.axes[a].parameter] = v[a];
        try {
          fuzz::check_model(model::load_design(s.design, overrides));
        } catch (const io::InputError&) {
        }
      }
  } catch (const io::InputError&) {
  }
  return 0;
}
