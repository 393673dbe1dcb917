#pragma once
// Batches of evaluations: the cache is consulted first, the misses go to a
// CaseRunner, and every result is written to the cache as soon as it is known (a
// killed batch keeps the cases that finished).
//
// The runner is the seam for distribution: a runner gets the canonical
// cases that must be simulated, hands each result to the sink as it finishes, and
// returns them all in the same order. The local runner here spreads them over TBB
// threads without oversubscription; the MPI runner (distributed_runner.hpp) gives
// rank r the cases i ≡ r (mod K), and only rank 0 calls the sink (writes the cache).
//
// The engine is deterministic across thread counts, so a result is bitwise the same
// whether its cut ran alone on all threads or beside others on one.

#include <functional>
#include <span>
#include <vector>

#include "tbmdem/design/evaluation_cache.hpp"
#include "tbmdem/design/objective.hpp"

namespace tbmdem::design {

/// One simulated case: its evaluation and (DEM) its force history.
struct CaseResult {
  Evaluation evaluation;
  std::vector<dem::ForceSample> history;
};

/// Called once per case as soon as its result is known (in the order they finish).
using CaseSink = std::function<void(std::size_t case_index, const CaseResult&)>;
using CaseRunner =
    std::function<std::vector<CaseResult>(const Objective&, std::span<const CanonicalCase>, const CaseSink&)>;

/// Reported after each case of a batch finishes (from the thread that ran it).
struct BatchProgress {
  std::size_t done = 0, total = 0;  ///< cases finished and to run in this batch
  Evaluation evaluation;
  int threads_per_case = 1;
};

/// TBB runner on `threads` threads: n cases run min(n, threads) at a time, each on
/// threads/min(n, threads) threads (a lone case gets them all; a large batch runs
/// one single-thread cut per thread, which DESIGN.md measured as the faster use of
/// two cores).
CaseRunner local_runner(int threads, std::function<void(const BatchProgress&)> progress = {});

/// Threads per case and cases at a time for `cases` cases on `threads` threads.
struct BatchShape {
  int concurrent = 1, threads_per_case = 1;
};
BatchShape batch_shape(std::size_t cases, int threads);

/// Evaluations at `cases`, in order. CFM is computed directly (cheaper than a file
/// read). DEM: identical cases are run once; the cache (if given) is read first and
/// written with every new result.
std::vector<Evaluation> evaluate_cases(const Objective& objective, std::span<const DesignCase> cases,
                                       const EvaluationCache* cache, const CaseRunner& runner);

}  // namespace tbmdem::design
