#pragma once
// The processes of one job: the MPI ranks when the program was started by mpirun
// (or srun) and built with MPI, else this process alone. Every tbm command that
// spreads independent evaluations holds one RankGroup for its whole run.
//
// Without a launcher nothing is initialised, so a plain `tbm sweep` never touches
// MPI (no start-up cost, no launcher needed, the same code path as a 1-rank job).

#include <string>

namespace tbmdem::distributed {

class RankGroup {
 public:
  /// Joins the job's ranks if a launcher started this process (MPI_Init_thread,
  /// funneled); otherwise a group of one. Only one may exist at a time.
  RankGroup();
  ~RankGroup();
  RankGroup(const RankGroup&) = delete;
  RankGroup& operator=(const RankGroup&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }
  bool uses_mpi() const { return mpi_; }

  /// Ranks of this job on this machine (the launcher's local size; 1 without MPI):
  /// a rank's default thread count is the machine's cores over this.
  int ranks_on_this_machine() const { return local_size_; }

  /// Rank 0's `text` on every rank.
  std::string broadcast(const std::string& text) const;

  /// Waits until every rank got here.
  void barrier() const;

  /// Ends the whole job with `exit_code` (a rank that cannot go on must not leave
  /// the others waiting for it).
  [[noreturn]] void abort(int exit_code) const;

  /// On every rank but 0: stdout and stderr go to /dev/null (rank 0 prints the
  /// job's output and progress once), except what report_error() writes.
  void silence_followers();

  /// One line on this rank's real stderr, even when silenced.
  void report_error(const std::string& line) const;

  /// "rank 1 of 2" or "" for a group of one (for progress lines).
  std::string label() const;

 private:
  int rank_ = 0, size_ = 1, local_size_ = 1;
  int error_fd_ = 2;  ///< the real stderr (a duplicate once silenced)
  bool mpi_ = false;
};

/// Whether this program was built with MPI.
bool built_with_mpi();

}  // namespace tbmdem::distributed
