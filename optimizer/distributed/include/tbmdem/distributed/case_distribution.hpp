#pragma once
// Independent cases (the points of a sweep, the perturbed lab runs of one
// calibration Jacobian, the settings of a fidelity study) spread over the ranks of
// a RankGroup. Each case's result is a string (the caller's JSON), computed by
// exactly one rank and known to rank 0 as soon as it is done.
//
// Rank r computes the cases i with i mod K = r, in increasing i (static: no rank
// waits for a master, and which rank computes a case never changes a result,
// because every case is deterministic on its own). The other ranks send each result
// to rank 0 when it is done; rank 0 takes them in between its own cases and at the
// end, and hands every result to `on_result` in the order they arrive (that is where
// the caller writes its cache entry, atomically). So when a rank dies, what the
// others finished is already on disk, and a rerun computes only what is missing.
// Then rank 0 sends the whole vector to every rank, so that a caller whose next
// step depends on the results (an optimizer's next point) runs in lockstep on all
// ranks; only rank 0 writes files. The returned vector, in case order, is the same
// with 1 or K ranks, on every rank.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "tbmdem/distributed/rank_group.hpp"

namespace tbmdem::distributed {

using CaseEvaluator = std::function<std::string(std::size_t case_index)>;
using CaseResultSink = std::function<void(std::size_t case_index, const std::string& result)>;

/// Evaluates cases [0, n) over `ranks` and returns every result, in case order, on
/// every rank. `on_result` (if set) runs on rank 0 only, once per case.
/// An exception in `evaluate` on any rank aborts the job with exit code 3 after
/// printing the message (one line, naming the rank and the case) on stderr.
std::vector<std::string> evaluate_cases(const RankGroup& ranks, std::size_t n, const CaseEvaluator& evaluate,
                                        const CaseResultSink& on_result = {});

/// The rank that computes case `i` of a K-rank job.
inline int rank_of_case(std::size_t i, int ranks) { return int(i % std::size_t(ranks)); }

}  // namespace tbmdem::distributed
