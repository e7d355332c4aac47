// The postures CSV of `eigenhand eigengrasps fit POSTURES.csv`
// (planner::read_postures_csv) against the shipped gripper2f design, or
// sdm4f when the header names a joint gripper2f lacks; then what the command
// does with a table: fit_eigengrasps for every k (stopping at the first the
// data refuse: std::invalid_argument, documented), each fit checked
// (eigengrasp_checks.hpp), the recorded postures projected onto it, and the
// file `fit -o` writes (render_eigengrasps) loaded back to the same doubles.
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/planner/posture_pca.hpp"
#include "tests/fuzz/eigengrasp_checks.hpp"

using namespace eigenhand;

namespace {

void check_table(const planner::PostureTable& t, const model::HandModel& m, const std::string& file) {
  EIGENHAND_FUZZ_CHECK(t.file == file);
  EIGENHAND_FUZZ_CHECK(t.postures.rows() >= 2 && t.postures.cols() == m.dofs());
  EIGENHAND_FUZZ_CHECK(t.lines.size() == static_cast<std::size_t>(t.postures.rows()));
  for (std::size_t r = 0; r < t.lines.size(); ++r) EIGENHAND_FUZZ_CHECK(t.lines[r] > (r ? t.lines[r - 1] : 1));
  Eigen::VectorXd lower, upper;
  planner::joint_limits(m, lower, upper);
  for (Eigen::Index r = 0; r < t.postures.rows(); ++r)
    for (int c = 0; c < m.dofs(); ++c) {
      const double v = t.postures(r, c);
      EIGENHAND_FUZZ_CHECK(std::isfinite(v) && v >= lower[c] && v <= upper[c]);
    }
}

void check_fit(const planner::PcaFit& f, const planner::PostureTable& t, const model::HandModel& m, int k) {
  const int d = m.dofs();
  EIGENHAND_FUZZ_CHECK(f.samples == t.postures.rows());
  EIGENHAND_FUZZ_CHECK(f.eigenvalues.size() == d && f.eigenvalues.allFinite());
  for (int i = 0; i < d; ++i) EIGENHAND_FUZZ_CHECK(f.eigenvalues[i] >= 0 && (i == 0 || f.eigenvalues[i] <= f.eigenvalues[i - 1]));
  EIGENHAND_FUZZ_CHECK(std::isfinite(f.total_variance) && f.total_variance > 0);
  EIGENHAND_FUZZ_CHECK(f.components.rows() == d && f.components.cols() == d && f.components.allFinite());
  EIGENHAND_FUZZ_CHECK((f.components.transpose() * f.components - Eigen::MatrixXd::Identity(d, d)).cwiseAbs().maxCoeff() < 1e-9);
  EIGENHAND_FUZZ_CHECK(f.eigengrasps.space.size() == k && static_cast<int>(f.eigengrasps.variance.size()) == k);
  fuzz::check_eigengrasp_file(f.eigengrasps, m);
  for (Eigen::Index r = 0; r < std::min<Eigen::Index>(t.postures.rows(), 16); ++r)
    fuzz::check_projection(f.eigengrasps.space, t.postures.row(r).transpose());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const model::HandModel gripper2f = model::load_design(EIGENHAND_DATA_DIR "/designs/gripper2f");
  static const model::HandModel sdm4f = model::load_design(EIGENHAND_DATA_DIR "/designs/sdm4f");
  const std::string file = fuzz::Scratch::get().write("postures.csv", data, size);
  for (const model::HandModel* m : {&gripper2f, &sdm4f}) {
    planner::PostureTable t;
    try {
      t = planner::read_postures_csv(file, *m);
    } catch (const io::InputError& e) {
      // A header naming another design's joint: try the next design; any other error is the answer.
      if (e.reason().find("is not a joint of design '") == std::string::npos) return 0;
      continue;
    }
    check_table(t, *m, file);
    for (int k = 1; k <= m->dofs(); ++k) {
      planner::PcaFit f;
      try {
        f = planner::fit_eigengrasps(t.postures, k, *m);
      } catch (const std::invalid_argument&) {  // no variance along component k
        break;
      }
      check_fit(f, t, *m, k);
      // The file `eigengrasps fit -o` writes (with f.eigengrasps.file unset, as there).
      fuzz::check_round_trip(f.eigengrasps, *m, "fitted.yaml");
    }
    return 0;
  }
  return 0;
}
