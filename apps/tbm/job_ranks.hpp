#pragma once
// The ranks of this tbm job (one without mpirun): made once at start-up by main(),
// so that commands spreading independent evaluations (sweep, optimize, design,
// calibrate, study) share one MPI initialisation. Only rank 0 prints and writes.
#include "tbmdem/distributed/rank_group.hpp"

namespace tbmdem::app {

const distributed::RankGroup& job_ranks();

/// Threads of this rank when the user asked for `threads` on the machine: the
/// machine's share of this rank (at least 1).
int threads_per_rank(int threads);

/// Called by main() before any command runs.
void start_job_ranks();

}  // namespace tbmdem::app
