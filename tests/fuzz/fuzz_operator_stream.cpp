// The operator stream of `eigenhand plan --interactive --input STREAM.csv`
// (planner::read_operator_stream) against the shipped gripper2f eigengrasps
// (flexion, curl): either an io::InputError, or samples whose times are
// finite, non-negative and non-decreasing, wrists rigid (finite, orthonormal
// rotations), and targets inside their eigengrasp's amplitudes with
// confidences in [0, 1].
#include <cmath>
#include <cstdint>

#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/planner/interactive_planner.hpp"
#include "tests/fuzz/fuzz_support.hpp"

using namespace eigenhand;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const model::HandModel gripper2f = model::load_design(EIGENHAND_DATA_DIR "/designs/gripper2f");
  static const planner::EigengraspFile eg = planner::load_eigengrasps(EIGENHAND_DATA_DIR "/designs/gripper2f", gripper2f);
  const std::string file = fuzz::Scratch::get().write("stream.csv", data, size);
  planner::OperatorStream s;
  try {
    s = planner::read_operator_stream(file, eg.space);
  } catch (const io::InputError& e) {
    EIGENHAND_FUZZ_CHECK(e.file() == file && !e.reason().empty());
    return 0;
  }
  EIGENHAND_FUZZ_CHECK(s.file == file && !s.samples.empty());
  double last = 0.0;
  for (const planner::OperatorSample& o : s.samples) {
    EIGENHAND_FUZZ_CHECK(std::isfinite(o.time) && o.time >= last && o.line > 1);
    last = o.time;
    EIGENHAND_FUZZ_CHECK(o.wrist.matrix().allFinite());
    const Eigen::Matrix3d r = o.wrist.linear();
    EIGENHAND_FUZZ_CHECK((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9);
    EIGENHAND_FUZZ_CHECK(std::fabs(r.determinant() - 1.0) < 1e-9);
    EIGENHAND_FUZZ_CHECK(static_cast<int>(o.amplitudes.size()) == eg.space.size());
    for (int e = 0; e < eg.space.size(); ++e) {
      const auto& t = o.amplitudes[static_cast<std::size_t>(e)];
      if (!t) continue;
      EIGENHAND_FUZZ_CHECK(t->value >= eg.space.amplitude_min()[e] && t->value <= eg.space.amplitude_max()[e]);
      EIGENHAND_FUZZ_CHECK(t->confidence >= 0.0 && t->confidence <= 1.0);
    }
  }
  return 0;
}
