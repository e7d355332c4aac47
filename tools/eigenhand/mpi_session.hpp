// MPI for commands that split their work across processes (sweep). MPI is
// started only when the process was launched by mpirun/mpiexec (Open MPI's
// OMPI_COMM_WORLD_SIZE or a PMI/PMIx rank in the environment), so a plain
// run never pays for, or prints from, MPI start-up. Without MPI support
// compiled in, a launched run says so and stops.
#pragma once

namespace eigenhand::cli {

class MpiSession {
 public:
  MpiSession();  // MPI_Init if launched by mpirun
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool active() const { return active_; }
  void barrier() const;
  // Largest value of `v` over the ranks (v itself without MPI).
  int max_over_ranks(int v) const;

 private:
  int rank_ = 0, size_ = 1;
  bool active_ = false;
};

// Whether the environment says mpirun started this process.
bool launched_by_mpirun();

}  // namespace eigenhand::cli
