// The eigengrasp subspace file (eigenhand-eigengrasps/1): load_eigengrasps
// against the shipped design it names (gripper2f, else sdm4f: a file naming
// another design is refused by the first and tried with the second), then
// the subspace checked (eigengrasp_checks.hpp): postures projected onto it
// and back finite and inside the joint limits, and the file
// render_eigengrasps writes read back to the same doubles.
#include <cstdint>

#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/planner/eigengrasps.hpp"
#include "tests/fuzz/eigengrasp_checks.hpp"

using namespace eigenhand;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const model::HandModel gripper2f = model::load_design(EIGENHAND_DATA_DIR "/designs/gripper2f");
  static const model::HandModel sdm4f = model::load_design(EIGENHAND_DATA_DIR "/designs/sdm4f");
  const std::string file = fuzz::Scratch::get().write("eigengrasps.yaml", data, size);
  for (const model::HandModel* m : {&gripper2f, &sdm4f}) {
    try {
      const planner::EigengraspFile f = planner::load_eigengrasps(file, *m);
      EIGENHAND_FUZZ_CHECK(f.file == file);
      fuzz::check_eigengrasp_file(f, *m);
      fuzz::check_round_trip(f, *m, "rendered.yaml");
      return 0;
    } catch (const io::InputError& e) {
      // Another design named: try the next one; any other error is the answer.
      if (e.reason().find("eigengrasps for design '") == std::string::npos) return 0;
    }
  }
  return 0;
}
